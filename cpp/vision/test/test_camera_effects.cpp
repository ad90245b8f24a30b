#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "leader_follower/vision/camera_effects.hpp"
#include "scene_fixture.hpp"

namespace leader_follower {
namespace vision {
namespace {

constexpr double kDeg = M_PI / 180.0;

cv::Mat flat(const PinholeCamera& camera, int level) {
  return cv::Mat(camera.height, camera.width, CV_8UC3, cv::Scalar::all(level));
}

cv::Mat noDepth(const PinholeCamera& camera, float z = std::numeric_limits<float>::infinity()) {
  return cv::Mat(camera.height, camera.width, CV_32F, cv::Scalar(z));
}

// Mean and standard deviation of the centre 200 x 200 px of channel 0.
std::pair<double, double> centreStats(const cv::Mat& image) {
  cv::Mat centre;
  cv::extractChannel(image(cv::Rect(image.cols / 2 - 100, image.rows / 2 - 100, 200, 200)), centre,
                     0);
  cv::Scalar mean, sd;
  cv::meanStdDev(centre, mean, sd);
  return {mean[0], sd[0]};
}

TEST(CameraEffects, ReadAndShotNoiseHaveTheStatedSpread) {
  SensorEffects e;
  e.read_noise_sd = 2.0;
  e.shot_noise_gain = 0.06;
  const PinholeCamera camera = test::vga();
  for (int level : {40, 100, 200}) {
    CameraEffects effects(e);
    cv::Mat out;
    effects.apply(flat(camera, level), noDepth(camera), camera, CameraMotion(), &out);
    const auto [mean, sd] = centreStats(out);
    EXPECT_NEAR(mean, level, 0.2) << level;
    EXPECT_NEAR(sd, std::sqrt(4.0 + 0.06 * level), 0.1) << level;
  }
}

TEST(CameraEffects, NoiseIsSeeded) {
  SensorEffects e;
  e.read_noise_sd = 3.0;
  const PinholeCamera camera = test::vga();
  CameraEffects a(e), b(e);
  e.seed = 2;
  CameraEffects c(e);
  cv::Mat a1, a2, b1, c1;
  a.apply(flat(camera, 100), noDepth(camera), camera, CameraMotion(), &a1);
  a.apply(flat(camera, 100), noDepth(camera), camera, CameraMotion(), &a2);
  b.apply(flat(camera, 100), noDepth(camera), camera, CameraMotion(), &b1);
  c.apply(flat(camera, 100), noDepth(camera), camera, CameraMotion(), &c1);
  EXPECT_EQ(cv::norm(a1, b1, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a1, a2, cv::NORM_INF), 5.0);
  EXPECT_GT(cv::norm(a1, c1, cv::NORM_INF), 5.0);
}

// Columns of channel 0 on `row` strictly between black and white: the smear of an edge.
int smear(const cv::Mat& image, int row) {
  int n = 0;
  for (int u = 0; u < image.cols; ++u) {
    const uint8_t v = image.at<cv::Vec3b>(row, u)[0];
    n += v > 5 && v < 250;
  }
  return n;
}

cv::Mat verticalEdge(const PinholeCamera& camera, int column) {
  cv::Mat image = flat(camera, 0);
  image.colRange(column, camera.width).setTo(cv::Scalar::all(255));
  return image;
}

TEST(CameraEffects, TurningSmearsByFocalLengthTimesAngleOverTheExposure) {
  SensorEffects e;
  e.exposure_time = 0.02;
  const PinholeCamera camera = test::vga();
  CameraMotion turning;
  turning.angular = Eigen::Vector3d(0.0, -1.0, 0.0);  // 1 rad/s to the left
  CameraEffects effects(e);
  cv::Mat out;
  effects.apply(verticalEdge(camera, 320), noDepth(camera, 2.0f), camera, turning, &out);
  const double expected = camera.fx * 0.02;  // 7.7 px at the image centre
  EXPECT_NEAR(smear(out, 240), expected, 2.0);
  effects.apply(verticalEdge(camera, 320), noDepth(camera, 2.0f), camera, CameraMotion(), &out);
  EXPECT_EQ(smear(out, 240), 0);
}

TEST(CameraEffects, DrivingForwardBlursBySideAndDepth) {
  SensorEffects e;
  e.exposure_time = 0.02;
  const PinholeCamera camera = test::vga();
  CameraMotion forward;
  forward.linear = Eigen::Vector3d(0.0, 0.0, 0.5);  // 0.5 m/s along the optical axis
  CameraEffects effects(e);
  cv::Mat out;
  // At the principal point the image does not move; 280 px aside, at 0.5 m, it moves by
  // x * v * T / Z * fx = 280 * 0.01 / 0.5 = 5.6 px.
  effects.apply(verticalEdge(camera, 320), noDepth(camera, 0.5f), camera, forward, &out);
  EXPECT_LE(smear(out, 240), 1);
  effects.apply(verticalEdge(camera, 600), noDepth(camera, 0.5f), camera, forward, &out);
  EXPECT_NEAR(smear(out, 240), 5.6, 2.0);
}

TEST(CameraEffects, DistortionMovesEachRayWherePlumbBobSays) {
  PinholeCamera camera = test::vga();
  camera.distortion = {-0.08, 0.04, 0.0005, -0.0005, 0.0};
  CameraEffects effects;
  const PinholeCamera ideal = effects.idealCamera(camera);
  EXPECT_GT(ideal.width, camera.width);  // barrel: the corners see further out
  EXPECT_GT(ideal.height, camera.height);
  EXPECT_EQ(ideal.fx, camera.fx);
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const std::vector<double> d(camera.distortion.begin(), camera.distortion.end());
  for (const cv::Point3d ray :
       {cv::Point3d(0.6, 0.4, 1.0), cv::Point3d(-0.7, 0.1, 1.0), cv::Point3d(0.05, -0.5, 1.0)}) {
    cv::Mat image(ideal.height, ideal.width, CV_8UC3, cv::Scalar::all(0));
    const cv::Point2d at(ideal.fx * ray.x + ideal.cx, ideal.fy * ray.y + ideal.cy);
    cv::circle(image, cv::Point(std::lround(at.x * 16), std::lround(at.y * 16)), 3 * 16,
               cv::Scalar::all(255), cv::FILLED, cv::LINE_AA, 4);
    cv::Mat out;
    effects.apply(image, noDepth(ideal), camera, CameraMotion(), &out);
    cv::Mat grey;
    cv::extractChannel(out, grey, 0);
    const cv::Moments m = cv::moments(grey);
    std::vector<cv::Point2d> expected;
    cv::projectPoints(std::vector<cv::Point3d>{ray}, cv::Vec3d(), cv::Vec3d(), k, d, expected);
    EXPECT_NEAR(m.m10 / m.m00, expected[0].x, 0.3);
    EXPECT_NEAR(m.m01 / m.m00, expected[0].y, 0.3);
  }
}

TEST(CameraEffects, VignettingDarkensTheCorners) {
  SensorEffects e;
  e.vignetting = 0.3;
  const PinholeCamera camera = test::vga();
  CameraEffects effects(e);
  cv::Mat out;
  effects.apply(flat(camera, 200), noDepth(camera), camera, CameraMotion(), &out);
  EXPECT_NEAR(out.at<cv::Vec3b>(240, 320)[0], 200, 1);
  EXPECT_NEAR(out.at<cv::Vec3b>(0, 0)[0], 140, 1);
  EXPECT_NEAR(out.at<cv::Vec3b>(479, 639)[1], 140, 1);
}

TEST(CameraEffects, AutoExposureBringsBrightAndDarkScenesToTheTarget) {
  SensorEffects e;
  e.auto_exposure = true;
  const PinholeCamera camera = test::vga();
  for (int level : {30, 230}) {
    CameraEffects effects(e);
    cv::Mat out;
    for (int frame = 0; frame < 30; ++frame)
      effects.apply(flat(camera, level), noDepth(camera), camera, CameraMotion(), &out);
    EXPECT_NEAR(cv::mean(out)[0], 0.45 * 255, 3.0) << level;
  }
  CameraEffects dark(e);
  cv::Mat out;
  for (int frame = 0; frame < 60; ++frame)
    dark.apply(flat(camera, 5), noDepth(camera), camera, CameraMotion(), &out);
  EXPECT_DOUBLE_EQ(dark.exposureGain(), e.exposure_max_gain);
}

TEST(CameraEffects, CameraMotionOfAWaffleTurningInPlace) {
  const Eigen::Isometry3d camera_in_map = test::planarPose(1.0, 2.0, 0.0) * waffleCameraMount();
  const CameraMotion m = cameraMotion(camera_in_map, Eigen::Vector3d(1.0, 2.0, 0.0),
                                      Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1.0));
  const Eigen::Vector3d lever = waffleCameraMount().translation();
  EXPECT_NEAR(m.angular.y(), -1.0, 1e-9);  // optical y points down
  // The camera swings to the left (optical -x) by its forward offset, and moves along its
  // axis by its offset to the side.
  EXPECT_NEAR(m.linear.x(), -lever.x(), 1e-9);
  EXPECT_NEAR(m.linear.y(), 0.0, 1e-9);
  EXPECT_NEAR(m.linear.z(), -lever.y(), 1e-9);
}

// The R200 effects of config/camera.yaml (what the mission runs), turning at 0.5 rad/s: the
// position stays within the round trip's 2 cm at 1 and 2 m, frontal and 30 degrees off-axis;
// the yaw within 3 degrees at 1 m. At 2 m the marker is 29 px wide and a tenth of a pixel of
// corner noise tilts a frontal plane by degrees (docs/vision.md, detection reach).
TEST(CameraEffects, R200EffectsKeepThePose) {
  const YAML::Node yaml = YAML::LoadFile(std::string(LF_SOURCE_DIR) + "/config/camera.yaml");
  SensorEffects e;
  e.read_noise_sd = yaml["read_noise_sd"].as<double>();
  e.shot_noise_gain = yaml["shot_noise_gain"].as<double>();
  e.blur_sigma = yaml["blur_sigma"].as<double>();
  e.exposure_time = yaml["exposure_time"].as<double>();
  e.vignetting = yaml["vignetting"].as<double>();
  e.auto_exposure = yaml["auto_exposure"].as<bool>();
  PinholeCamera camera = test::vga();
  const auto d = yaml["distortion"].as<std::vector<double>>();
  std::copy(d.begin(), d.end(), camera.distortion.begin());
  Renderer renderer(test::roomMap(), Appearance(), true);
  renderer.setEffects(e);
  CameraMotion turning;
  turning.angular = Eigen::Vector3d(0.0, -0.5, 0.0);
  cv::Mat image;
  for (double range : {1.0, 2.0})
    for (double off_axis_deg : {0.0, 30.0}) {
      const auto view = test::frontPlateView(range, off_axis_deg * kDeg);
      for (int warm_up = 0; warm_up < 10; ++warm_up)  // auto exposure settles
        renderer.render(view.scene, view.camera_in_map, camera, "follower", &image, turning);
      FiducialDetector detector(DetectorConfig{});
      const auto found = detector.detect(image, &camera, 0.0);
      ASSERT_EQ(found.size(), 1u) << range << " m, " << off_axis_deg << " deg";
      EXPECT_LT((found[0].translation - view.marker_in_camera.translation()).norm(), 0.02)
          << range << " m, " << off_axis_deg << " deg";
      if (range > 1.5) continue;
      EXPECT_LT(std::abs(test::markerYaw(found[0].rotation.toRotationMatrix()) -
                         test::markerYaw(view.marker_in_camera.linear())),
                3.0 * kDeg)
          << range << " m, " << off_axis_deg << " deg";
    }
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
