#include "leader_follower/vision/scene.hpp"

#include <cmath>

#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace vision {

bool robotOfFrame(const std::string& frame, std::string* robot, double* z_offset) {
  std::string name = frame;
  if (!name.empty() && name[0] == '/') name.erase(0, 1);
  const size_t slash = name.find("_tf/");
  if (slash == std::string::npos || slash == 0) return false;
  const std::string child = name.substr(slash + 4);
  if (child == "base_footprint") {
    *z_offset = 0.0;
  } else if (child == "base_link") {
    *z_offset = world::waffle::kBaseLinkZ;
  } else {
    return false;
  }
  *robot = name.substr(0, slash);
  return true;
}

Eigen::Isometry3d waffleCameraMount() {
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  using namespace world::waffle;
  mount.translation() = Eigen::Vector3d(kCameraX, kCameraY, kBaseLinkZ + kCameraZ);
  mount.linear() = (Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  return mount;
}

Eigen::Isometry3d uprightPlateOffset(double x, double y, double z, double yaw) {
  Eigen::Matrix3d face;
  face << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  offset.translation() = Eigen::Vector3d(x, y, z);
  offset.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * face;
  return offset;
}

}  // namespace vision
}  // namespace leader_follower
