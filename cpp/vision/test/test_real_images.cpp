#include <gtest/gtest.h>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aruco_compat.hpp"
#include "leader_follower/vision/detector.hpp"

// Camera images as a real camera makes them: a printed marker seen under a known pose,
// blurred a little, with sensor noise and lens distortion (plumb_bob).
namespace leader_follower {
namespace vision {
namespace {

constexpr double kDeg = M_PI / 180.0;

PinholeCamera distortedCamera() {
  PinholeCamera camera = PinholeCamera::fromHorizontalFov(640, 480, 1.3439);
  camera.cx = 323.4;
  camera.cy = 236.1;
  camera.distortion = {-0.28, 0.09, 0.0012, -0.0008, -0.012};
  return camera;
}

cv::Matx33d kOf(const PinholeCamera& c) { return {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1}; }
cv::Mat dOf(const PinholeCamera& c) { return cv::Mat(c.distortion).clone(); }

struct Printed {
  int id;
  double len;            // m, black square side
  cv::Vec3d rvec, tvec;  // marker in the camera
};

// Renders the printed markers (one-module white margin) through the pinhole, then distorts
// the picture: each output pixel samples the undistorted picture at its undistorted position.
cv::Mat photograph(const std::vector<Printed>& markers, const PinholeCamera& camera,
                   std::vector<std::vector<cv::Point2f>>* true_corners) {
  const cv::Size size(camera.width, camera.height);
  cv::Mat ideal(size, CV_8U, cv::Scalar(110));
  cv::randu(ideal, cv::Scalar(95), cv::Scalar(125));
  cv::GaussianBlur(ideal, ideal, cv::Size(0, 0), 3.0);
  for (const Printed& m : markers) {
    const int modules = markerBits(0) + 2, px = 40;
    cv::Mat sheet(px * (modules + 2), px * (modules + 2), CV_8U, cv::Scalar(235));
    cv::Mat bits = markerImage(0, m.id, px * modules);
    bits.setTo(25, bits < 128);
    bits.copyTo(sheet(cv::Rect(px, px, px * modules, px * modules)));
    const double h = 0.5 * m.len * (modules + 2) / modules;
    std::vector<cv::Point3d> sheet_corners = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    std::vector<cv::Point2d> image_points;
    cv::projectPoints(sheet_corners, m.rvec, m.tvec, kOf(camera), cv::noArray(), image_points);
    const float s = static_cast<float>(sheet.cols);
    std::vector<cv::Point2f> src = {
        {-0.5f, -0.5f}, {s - 0.5f, -0.5f}, {s - 0.5f, s - 0.5f}, {-0.5f, s - 0.5f}};
    std::vector<cv::Point2f> dst(image_points.begin(), image_points.end());
    const cv::Mat warp = cv::getPerspectiveTransform(src, dst);
    cv::Mat mask(sheet.size(), CV_8U, cv::Scalar(255)), warped, warped_mask;
    cv::warpPerspective(sheet, warped, warp, size, cv::INTER_AREA);
    cv::warpPerspective(mask, warped_mask, warp, size, cv::INTER_NEAREST);
    warped.copyTo(ideal, warped_mask);
    const double b = 0.5 * m.len;
    std::vector<cv::Point3d> corners = {{-b, b, 0}, {b, b, 0}, {b, -b, 0}, {-b, -b, 0}};
    std::vector<cv::Point2d> distorted;
    cv::projectPoints(corners, m.rvec, m.tvec, kOf(camera), dOf(camera), distorted);
    true_corners->emplace_back(distorted.begin(), distorted.end());
  }
  std::vector<cv::Point2f> pixels;
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) pixels.emplace_back(u, v);
  std::vector<cv::Point2f> undistorted;
  cv::undistortPoints(pixels, undistorted, kOf(camera), dOf(camera), cv::noArray(), kOf(camera));
  cv::Mat map(size, CV_32FC2, undistorted.data());
  cv::Mat photo;
  cv::remap(ideal, photo, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::GaussianBlur(photo, photo, cv::Size(0, 0), 0.6);
  cv::Mat noise(size, CV_16S);
  cv::randn(noise, 0, 2.0);
  cv::add(photo, noise, photo, cv::noArray(), CV_8U);
  if (std::getenv("LF_DUMP")) cv::imwrite("/tmp/lf_photo.png", photo);
  return photo;
}

// OpenCV's own detector with its sub-pixel refinement in a window of half a module (3 px),
// through either API generation.
std::vector<std::vector<cv::Point2f>> openCvCorners(const cv::Mat& grey, std::vector<int>* ids) {
  std::vector<std::vector<cv::Point2f>> corners;
#if CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7)
  cv::aruco::DetectorParameters params;
  params.cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  params.cornerRefinementWinSize = 3;
  cv::aruco::ArucoDetector(cv::aruco::getPredefinedDictionary(0), params)
      .detectMarkers(grey, corners, *ids);
#else
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  params->cornerRefinementWinSize = 3;
  cv::aruco::detectMarkers(grey, cv::aruco::getPredefinedDictionary(0), corners, *ids, params);
#endif
  return corners;
}

// A marker facing the camera (its z towards the camera), then turned by `turn` (axis-angle).
cv::Vec3d facing(const cv::Vec3d& turn) {
  cv::Matx33d r, flip(1, 0, 0, 0, -1, 0, 0, 0, -1);
  cv::Rodrigues(turn, r);
  cv::Vec3d rvec;
  cv::Rodrigues(r * flip, rvec);
  return rvec;
}

std::vector<Printed> twoMarkers() {
  return {{3, 0.15, facing(cv::Vec3d(0.05, 0.6, 0.02)), cv::Vec3d(-0.35, 0.05, 1.1)},
          {7, 0.15, facing(cv::Vec3d(-0.1, -0.4, 0.0)), cv::Vec3d(0.3, -0.12, 1.4)}};
}

TEST(RealImages, CornersAgreeWithOpenCvAndTruthOnADistortedPhoto) {
  const PinholeCamera camera = distortedCamera();
  std::vector<std::vector<cv::Point2f>> truth;
  const cv::Mat photo = photograph(twoMarkers(), camera, &truth);
  std::vector<int> cv_ids;
  const auto cv_corners = openCvCorners(photo, &cv_ids);
  ASSERT_EQ(cv_ids.size(), 2u);
  FiducialDetector detector(DetectorConfig{});
  const auto found = detector.detect(photo, &camera, 0.0);
  ASSERT_EQ(found.size(), 2u);
  for (const auto& d : found) {
    const size_t k = std::find(cv_ids.begin(), cv_ids.end(), d.id) - cv_ids.begin();
    ASSERT_LT(k, cv_ids.size());
    const size_t t = d.id == 3 ? 0 : 1;
    for (int i = 0; i < 4; ++i) {
      // Within 1 px of the truth and 1.5 px of OpenCV's at k1 = -0.28 (worst 0.79 and 1.14 px,
      // the marker 0.35 m aside and turned 34 deg; the refinement undistorts its edge points).
      EXPECT_LT(cv::norm(d.corners[i] - cv_corners[k][i]), 1.5) << "id " << d.id << " corner " << i;
      EXPECT_LT(cv::norm(d.corners[i] - truth[t][i]), 1.0) << "id " << d.id << " corner " << i;
      std::printf("id %d corner %d: ours %.2f px, OpenCV's %.2f px from the truth\n", d.id, i,
                  cv::norm(d.corners[i] - truth[t][i]), cv::norm(cv_corners[k][i] - truth[t][i]));
    }
  }
}

TEST(RealImages, PoseUsesTheCameraInfoDistortion) {
  const PinholeCamera camera = distortedCamera();
  std::vector<std::vector<cv::Point2f>> truth;
  const auto markers = twoMarkers();
  const cv::Mat photo = photograph(markers, camera, &truth);
  FiducialDetector detector(DetectorConfig{});
  PinholeCamera ignorant = camera;
  ignorant.distortion = {0, 0, 0, 0, 0};
  FiducialDetector ignorant_detector(DetectorConfig{});
  const auto found = detector.detect(photo, &camera, 0.0);
  const auto wrong = ignorant_detector.detect(photo, &ignorant, 0.0);
  ASSERT_EQ(found.size(), 2u);
  ASSERT_EQ(wrong.size(), 2u);
  for (size_t i = 0; i < found.size(); ++i) {
    const Printed& m = markers[found[i].id == 3 ? 0 : 1];
    const Eigen::Vector3d t(m.tvec[0], m.tvec[1], m.tvec[2]);
    cv::Matx33d r;
    cv::Rodrigues(m.rvec, r);
    Eigen::Matrix3d truth_rotation;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) truth_rotation(a, b) = r(a, b);
    EXPECT_LT((found[i].translation - t).norm(), 0.01) << "id " << found[i].id;
    EXPECT_LT(found[i].rotation.angularDistance(Eigen::Quaterniond(truth_rotation)), 2.0 * kDeg);
    EXPECT_GT((wrong[i].translation - t).norm(), 0.01) << "without D the pose must be off";
  }
}

TEST(RealImages, IgnoreFiducialsAndLengthOverrideBehaveAsArucoDetect) {
  const PinholeCamera camera = distortedCamera();
  std::vector<std::vector<cv::Point2f>> truth;
  const cv::Mat photo = photograph(twoMarkers(), camera, &truth);
  DetectorConfig ignoring;
  ignoring.ignore_fiducials = parseIgnoreFiducials("1, 3");
  FiducialDetector ignore_detector(ignoring);
  const auto kept = ignore_detector.detect(photo, &camera, 0.0);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].id, 7);

  FiducialDetector plain(DetectorConfig{});
  DetectorConfig overriding;
  overriding.fiducial_len_override = parseFiducialLenOverride("5-7: 0.3");
  FiducialDetector override_detector(overriding);
  const auto a = plain.detect(photo, &camera, 0.0);
  const auto b = override_detector.detect(photo, &camera, 0.0);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(a[i].id, b[i].id);
    const double scale = a[i].id == 7 ? 2.0 : 1.0;  // id 7 declared twice as large
    EXPECT_NEAR(b[i].translation.norm(), scale * a[i].translation.norm(), 1e-3);
    // aruco_detect scales object_error with fiducial_len, not with the override.
    EXPECT_NEAR(b[i].object_error,
                b[i].image_error / cv::norm(b[i].corners[0] - b[i].corners[2]) *
                    b[i].translation.norm() / 0.15,
                1e-9);
  }
}

TEST(RealImages, CornersOnlyWithoutCameraInfo) {
  const PinholeCamera camera = distortedCamera();
  std::vector<std::vector<cv::Point2f>> truth;
  const cv::Mat photo = photograph(twoMarkers(), camera, &truth);
  FiducialDetector detector(DetectorConfig{});
  const auto found = detector.detect(photo, nullptr, 0.0);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_FALSE(found[0].has_pose);
  EXPECT_GT(found[0].fiducial_area, 100.0);
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
