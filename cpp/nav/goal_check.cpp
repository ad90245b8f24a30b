#include "leader_follower/nav/goal_check.hpp"

#include <cmath>

namespace leader_follower {
namespace nav {

std::string checkGoalPose(double x, double y, double z, double qx, double qy, double qz, double qw,
                          Pose2D* out) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    return "goal position is not finite (NaN or infinite)";
  if (!std::isfinite(qx) || !std::isfinite(qy) || !std::isfinite(qz) || !std::isfinite(qw))
    return "goal orientation is not finite (NaN quaternion)";
  const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (norm < 1e-6) return "goal orientation is a zero quaternion and cannot be normalised";
  *out = {x, y, yawFromQuaternion(qx / norm, qy / norm, qz / norm, qw / norm)};
  return "";
}

}  // namespace nav
}  // namespace leader_follower
