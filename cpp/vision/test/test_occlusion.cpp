#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "scene_fixture.hpp"

namespace leader_follower {
namespace vision {
namespace {

size_t countMarkers(const Renderer& renderer, const test::MarkerView& view) {
  const PinholeCamera camera = test::vga();
  cv::Mat image;
  renderer.render(view.scene, view.camera_in_map, camera, "follower", &image);
  FiducialDetector detector(DetectorConfig{});
  return detector.detect(image, &camera, 0.0).size();
}

TEST(Occlusion, WallBetweenHidesTheMarker) {
  const auto view = test::frontPlateView(2.0, 0.0);
  EXPECT_EQ(countMarkers(Renderer(test::roomMap(), Appearance(), true), view), 1u);
  OccupancyMap walled = test::roomMap();
  test::addWall(&walled, 1.0, -1.5, 1.0, 1.5);
  EXPECT_EQ(countMarkers(Renderer(walled, Appearance(), true), view), 0u);
}

TEST(Occlusion, RobotCloseInFrontHidesTheMarker) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  auto view = test::frontPlateView(2.5, 0.0);
  EXPECT_EQ(countMarkers(renderer, view), 1u);
  // A third Waffle whose back is 0.15 m ahead of the camera; its 0.141 m high body covers
  // the line of sight from the 0.117 m high camera to the 0.30 m high marker 2.5 m away.
  const Eigen::Vector3d camera = view.camera_in_map.translation();
  view.scene.robots.push_back(
      {"blocker", test::planarPose(camera.x() + 0.15 - world::waffle::kRearX, camera.y(), 0)});
  EXPECT_EQ(countMarkers(renderer, view), 0u);
}

TEST(Occlusion, TheSkippedRobotIsNotDrawn) {
  Appearance look;
  look.robot_colour = {250, 0, 250};
  const Renderer renderer(test::roomMap(), look, true);
  const PinholeCamera camera = test::vga();
  const auto view = test::frontPlateView(1.0, 0.0);
  cv::Mat drawn, skipped;
  renderer.render(view.scene, view.camera_in_map, camera, "follower", &drawn);
  renderer.render(view.scene, view.camera_in_map, camera, "leader", &skipped);
  const auto magenta = [](const cv::Mat& image) {
    cv::Mat mask;
    cv::inRange(image, cv::Scalar(180, 0, 180), cv::Scalar(255, 40, 255), mask);
    return cv::countNonZero(mask);
  };
  EXPECT_GT(magenta(drawn), 2000);  // the leader's body, 1 m ahead
  EXPECT_EQ(magenta(skipped), 0);
}

// The course's failure: a marker without a white border in front of a dark background.
TEST(DarkBackground, NoBorderIsUndetectedAndABorderFixesIt) {
  OccupancyMap map = test::roomMap();
  test::addWall(&map, 2.2, -3.0, 2.2, 3.0);  // a wall 1.1 m behind the marker
  Appearance dark;
  dark.dark_walls = true;
  const Renderer dark_renderer(map, dark, true);
  EXPECT_EQ(countMarkers(dark_renderer, test::frontPlateView(1.0, 0.0, 0.0)), 0u);
  EXPECT_EQ(countMarkers(dark_renderer, test::frontPlateView(1.0, 0.0, 0.03)), 1u);
  const Renderer light_renderer(map, Appearance(), true);
  EXPECT_EQ(countMarkers(light_renderer, test::frontPlateView(1.0, 0.0, 0.0)), 1u);
}

TEST(Renderer, RejectsATiltedCamera) {
  const Renderer renderer(test::roomMap(), Appearance(), true);
  auto view = test::frontPlateView(1.0, 0.0);
  view.camera_in_map.linear() =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix() *
      view.camera_in_map.linear();
  cv::Mat image;
  EXPECT_THROW(renderer.render(view.scene, view.camera_in_map, test::vga(), "follower", &image),
               std::invalid_argument);
}

TEST(Renderer, WallsAppearWhereTheGridHasThem) {
  // Facing a wall 2 m ahead: the image centre shows wall colour, the bottom rows floor.
  OccupancyMap map = test::roomMap();
  test::addWall(&map, 2.0, -3.0, 2.0, 3.0);
  Appearance look;
  look.wall_colour = {200, 10, 10};
  look.floor_colour = {10, 200, 10};
  const Renderer renderer(map, look, true);
  const PinholeCamera camera = test::vga();
  cv::Mat image;
  Scene empty;
  renderer.render(empty, test::planarPose(0, 0, 0) * waffleCameraMount(), camera, "", &image);
  const cv::Vec3b centre = image.at<cv::Vec3b>(240, 320), bottom = image.at<cv::Vec3b>(470, 320);
  EXPECT_GT(centre[0], 150);
  EXPECT_LT(centre[1], 30);
  EXPECT_GT(bottom[1], 120);
  // Wall top edge: at 2 m (minus the camera's x offset), height 1.0 m, above the camera.
  const Eigen::Vector3d mount = waffleCameraMount().translation();
  const double depth = 2.0 - mount.x();
  const int top_row = static_cast<int>(camera.cy + camera.fy * (mount.z() - 1.0) / depth);
  EXPECT_NE(image.at<cv::Vec3b>(top_row - 4, 320), centre);
  EXPECT_EQ(image.at<cv::Vec3b>(top_row + 4, 320), centre);
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
