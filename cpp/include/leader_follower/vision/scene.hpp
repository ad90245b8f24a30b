#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "leader_follower/world/course_marker.hpp"

namespace leader_follower {
namespace vision {

struct RobotBody {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // base_footprint in map
};

// A marker plate fixed to a robot. Plate frame as OpenCV's marker frame: z out of the face,
// y towards the marker's top edge, x to its right (msg/MarkerPlate.msg).
struct MarkerPlate {
  std::string robot;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // plate in base_footprint
  int dictionary = world::course_marker::kDictionary;
  int marker_id = world::course_marker::kMarkerId;
  double size = world::course_marker::kSize;      // m, side of the black square
  double border = world::course_marker::kBorder;  // m, white border around it
};

struct Scene {
  std::vector<RobotBody> robots;
  std::vector<MarkerPlate> plates;
};

// Splits a parent frame "<robot>_tf/base_footprint" or "<robot>_tf/base_link" (leading slash
// allowed) into the robot name and the frame's height above base_footprint. False otherwise.
bool robotOfFrame(const std::string& frame, std::string* robot, double* z_offset);

// The Waffle's static base_footprint -> camera_rgb_optical_frame (world/waffle.hpp).
Eigen::Isometry3d waffleCameraMount();

// A plate pose in its parent as the architecture describes a face: centre (x, y, z), looking
// along (cos yaw, sin yaw, 0), upright: rotation Rz(yaw) * [[0,0,1],[1,0,0],[0,1,0]].
Eigen::Isometry3d uprightPlateOffset(double x, double y, double z, double yaw);

}  // namespace vision
}  // namespace leader_follower
