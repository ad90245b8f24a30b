#pragma once

#include <cmath>
#include <string>

#include "../../core/test/walled_map.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/vision/camera_model.hpp"
#include "leader_follower/vision/detector.hpp"
#include "leader_follower/vision/renderer.hpp"
#include "leader_follower/world/course_marker.hpp"
#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace vision {
namespace test {

// A 12 m x 12 m room (5 cm cells) with walls one cell thick along its edges, origin at its
// lower-left corner; extra wall cells can be added with addWall.
inline OccupancyMap roomMap() {
  return leader_follower::test::walledMap(240, 240, 0.05, -6.0, -6.0);
}

// Marks the cells of the segment from (x0, y0) to (x1, y1) (m) as walls.
inline void addWall(OccupancyMap* map, double x0, double y0, double x1, double y1) {
  const int steps = static_cast<int>(std::hypot(x1 - x0, y1 - y0) / (0.25 * map->resolution)) + 1;
  for (int i = 0; i <= steps; ++i) {
    int cx = 0, cy = 0;
    const double f = static_cast<double>(i) / steps;
    if (map->worldToCell(x0 + f * (x1 - x0), y0 + f * (y1 - y0), &cx, &cy))
      map->data[static_cast<size_t>(cy) * map->width + cx] = OccupancyMap::kOccupied;
  }
}

inline Eigen::Isometry3d planarPose(double x, double y, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, 0.0);
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

// The follower at the origin looking along +x; the leader's back plate faces the camera.
struct MarkerView {
  Scene scene;
  Eigen::Isometry3d camera_in_map;
  Eigen::Isometry3d marker_in_camera;  // ground truth
};

// The course marker's faces in the leader's base_footprint.
namespace course_marker = world::course_marker;
inline Eigen::Isometry3d frontPlateOffset() {
  return uprightPlateOffset(course_marker::kFrontX, 0.0, course_marker::kHeight, 0.0);
}
inline Eigen::Isometry3d backPlateOffset() {
  return uprightPlateOffset(course_marker::kBackX, 0.0, course_marker::kHeight, M_PI);
}

// Leader placed so that its front plate (the course marker's) is `range` m ahead of the
// camera along its optical axis, turned by `off_axis` rad about the vertical.
inline MarkerView frontPlateView(double range, double off_axis,
                                 double border = course_marker::kBorder, double lateral = 0.0) {
  MarkerView view;
  const Eigen::Isometry3d follower = planarPose(0.0, 0.0, 0.0);
  view.camera_in_map = follower * waffleCameraMount();
  const Eigen::Vector3d cam = view.camera_in_map.translation();
  const double yaw = M_PI + off_axis;  // the front face looks back at the camera
  const Eigen::Isometry3d plate_offset = frontPlateOffset();
  // Place the leader so that the plate centre lands at (cam.x + range, cam.y + lateral).
  const Eigen::Vector2d plate_xy(cam.x() + range, cam.y() + lateral);
  const Eigen::Vector2d offset_xy = Eigen::Rotation2Dd(yaw) * plate_offset.translation().head<2>();
  const Eigen::Isometry3d leader =
      planarPose(plate_xy.x() - offset_xy.x(), plate_xy.y() - offset_xy.y(), yaw);
  view.scene.robots = {{"follower", follower}, {"leader", leader}};
  MarkerPlate front{"leader", plate_offset}, back{"leader", backPlateOffset()};
  front.border = back.border = border;
  view.scene.plates = {front, back};
  view.marker_in_camera = view.camera_in_map.inverse() * leader * plate_offset;
  return view;
}

// Rotation of the marker about the camera's vertical axis (optical -y), rad.
inline double markerYaw(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d normal = rotation.col(2);
  return std::atan2(normal.x(), -normal.z());
}

inline PinholeCamera vga() {
  return PinholeCamera::fromHorizontalFov(640, 480, world::waffle::kCameraHfov);
}

}  // namespace test
}  // namespace vision
}  // namespace leader_follower
