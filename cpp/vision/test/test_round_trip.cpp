#include <gtest/gtest.h>

#include <cstdio>

#include "scene_fixture.hpp"

namespace leader_follower {
namespace vision {
namespace {

using test::frontPlateView;
using test::markerYaw;

constexpr double kDeg = M_PI / 180.0;

// The detection of `id` with a pose, copied out of the detector's result; has_pose false if none.
FiducialDetection find(const std::vector<FiducialDetection>& found, int id) {
  for (const auto& d : found) {
    if (d.id == id && d.has_pose) return d;
  }
  return FiducialDetection();
}

TEST(RoundTrip, PoseWithinTwoCentimetresAndThreeDegreesUpTo45DegreesOffAxis) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  const PinholeCamera camera = test::vga();
  double worst_position = 0.0, worst_yaw = 0.0;
  cv::Mat image;
  for (double range : {0.5, 1.0, 1.5, 2.0, 2.5}) {
    for (double off_axis_deg : {-45.0, -30.0, -15.0, 0.0, 15.0, 30.0, 45.0}) {
      const auto view = frontPlateView(range, off_axis_deg * kDeg);
      renderer.render(view.scene, view.camera_in_map, camera, "follower", &image);
      FiducialDetector detector(DetectorConfig{});
      const FiducialDetection d = find(detector.detect(image, &camera, 0.0), 0);
      ASSERT_TRUE(d.has_pose) << "range " << range << " off-axis " << off_axis_deg;
      const double position = (d.translation - view.marker_in_camera.translation()).norm();
      const double yaw = std::abs(markerYaw(d.rotation.toRotationMatrix()) -
                                  markerYaw(view.marker_in_camera.linear()));
      EXPECT_LE(position, 0.02) << "range " << range << " off-axis " << off_axis_deg;
      EXPECT_LE(yaw, 3.0 * kDeg) << "range " << range << " off-axis " << off_axis_deg;
      worst_position = std::max(worst_position, position);
      worst_yaw = std::max(worst_yaw, yaw);
    }
  }
  std::printf("worst position error %.4f m, worst yaw error %.2f deg\n", worst_position,
              worst_yaw / kDeg);
}

TEST(RoundTrip, MarkerAxesFollowOpenCvConvention) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  const PinholeCamera camera = test::vga();
  cv::Mat image;
  const auto view = frontPlateView(1.0, 0.0);
  renderer.render(view.scene, view.camera_in_map, camera, "follower", &image);
  FiducialDetector detector(DetectorConfig{});
  const FiducialDetection d = find(detector.detect(image, &camera, 0.0), 0);
  ASSERT_TRUE(d.has_pose);
  const Eigen::Matrix3d r = d.rotation.toRotationMatrix();
  EXPECT_LT(r.col(2).z(), -0.99);             // marker z out of its face, towards the camera
  EXPECT_LT(r.col(1).y(), -0.99);             // marker y up = optical -y
  EXPECT_GT(r.col(0).x(), 0.99);              // marker x right = optical x
  EXPECT_LT(d.corners[0].x, d.corners[1].x);  // corner 0 top-left, 1 top-right
  EXPECT_LT(d.corners[1].y, d.corners[2].y);
}

// The marker turns in front of the camera; the chosen IPPE solution must follow it without
// jumping to the mirrored one.
void expectNoFlip(double range, double lateral, int max_turn_deg) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  const PinholeCamera camera = test::vga();
  FiducialDetector detector(DetectorConfig{});
  cv::Mat image;
  double previous_error = 0.0;
  int frames = 0;
  for (int step = -max_turn_deg; step <= max_turn_deg; ++step) {
    const auto view = frontPlateView(range, step * kDeg, 0.03, lateral);
    renderer.render(view.scene, view.camera_in_map, camera, "follower", &image);
    const FiducialDetection d = find(detector.detect(image, &camera, 0.1 * frames), 0);
    ASSERT_TRUE(d.has_pose) << "turn " << step;
    const double error =
        markerYaw(d.rotation.toRotationMatrix()) - markerYaw(view.marker_in_camera.linear());
    EXPECT_LE(std::abs(error), 4.0 * kDeg) << "turn " << step << " deg at " << range << " m";
    if (frames > 0) {
      EXPECT_LE(std::abs(error - previous_error), 3.0 * kDeg) << "jump at turn " << step;
    }
    previous_error = error;
    ++frames;
  }
}

TEST(RoundTrip, NoFlipWhileTurningNear) { expectNoFlip(1.0, 0.0, 60); }
TEST(RoundTrip, NoFlipWhileTurningFarAndAside) { expectNoFlip(2.5, 0.4, 45); }

TEST(RoundTrip, ImageErrorAndAreaAsArucoDetectDefinesThem) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  const PinholeCamera camera = test::vga();
  cv::Mat image;
  const auto view = frontPlateView(1.0, 20 * kDeg);
  renderer.render(view.scene, view.camera_in_map, camera, "follower", &image);
  FiducialDetector detector(DetectorConfig{});
  const FiducialDetection d = find(detector.detect(image, &camera, 0.0), 0);
  ASSERT_TRUE(d.has_pose);
  // The black square's side is about f * size / 1.0 px; the area about its square times cos.
  const double size = test::course_marker::kSize;
  const double side = camera.fx * size / view.marker_in_camera.translation().norm();
  EXPECT_NEAR(d.fiducial_area, side * side * std::cos(20 * kDeg), 0.08 * side * side);
  EXPECT_LT(d.image_error, 0.05);
  const double diagonal =
      std::hypot(d.corners[0].x - d.corners[2].x, d.corners[0].y - d.corners[2].y);
  EXPECT_NEAR(d.object_error, d.image_error / diagonal * d.translation.norm() / size, 1e-12);
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower

namespace leader_follower {
namespace vision {
namespace {

// The leader driving away shows its back face (x -0.05 m, yaw pi) to the follower.
TEST(RoundTrip, BackFaceOfALeaderDrivingAway) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  const PinholeCamera camera = test::vga();
  const Eigen::Isometry3d follower = test::planarPose(0.0, 0.0, 0.0);
  const Eigen::Isometry3d leader = test::planarPose(1.5, 0.1, 0.2);
  const Eigen::Isometry3d back = test::backPlateOffset();
  Scene scene;
  scene.robots = {{"follower", follower}, {"leader", leader}};
  scene.plates = {{"leader", test::frontPlateOffset()}, {"leader", back}};
  const Eigen::Isometry3d camera_in_map = follower * waffleCameraMount();
  cv::Mat image;
  renderer.render(scene, camera_in_map, camera, "follower", &image);
  FiducialDetector detector(DetectorConfig{});
  const auto found = detector.detect(image, &camera, 0.0);
  ASSERT_EQ(found.size(), 1u);
  const Eigen::Isometry3d truth = camera_in_map.inverse() * leader * back;
  EXPECT_LT((found[0].translation - truth.translation()).norm(), 0.02);
  EXPECT_LT(found[0].rotation.angularDistance(Eigen::Quaterniond(truth.linear())), 3.0 * kDeg);
}

// Noise, blur and dim light cost some accuracy but keep the pose within the limits at 2 m.
TEST(RoundTrip, SensorEffectsKeepThePose) {
  Renderer renderer(test::roomMap(), Appearance(), true);
  SensorEffects effects;
  effects.read_noise_sd = 3.0;
  effects.blur_sigma = 0.7;
  effects.brightness = 0.7;
  renderer.setEffects(effects);
  const PinholeCamera camera = test::vga();
  cv::Mat image;
  for (double off_axis_deg : {0.0, 30.0}) {
    const auto view = frontPlateView(2.0, off_axis_deg * kDeg);
    renderer.render(view.scene, view.camera_in_map, camera, "follower", &image);
    FiducialDetector detector(DetectorConfig{});
    const FiducialDetection d = find(detector.detect(image, &camera, 0.0), 0);
    ASSERT_TRUE(d.has_pose) << off_axis_deg;
    EXPECT_LT((d.translation - view.marker_in_camera.translation()).norm(), 0.02);
    EXPECT_LT(std::abs(markerYaw(d.rotation.toRotationMatrix()) -
                       markerYaw(view.marker_in_camera.linear())),
              3.0 * kDeg);
  }
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
