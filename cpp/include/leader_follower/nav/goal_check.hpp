#pragma once

#include <string>

#include "leader_follower/core/geometry.hpp"

namespace leader_follower {
namespace nav {

// A goal pose as it arrives (geometry_msgs/Pose fields), checked the way course code needs:
// a quaternion that is not normalised (z = 1, w = 1) is normalised; a zero or NaN
// quaternion and a NaN or infinite position are refused. Returns "" and sets *out, or the
// reason the goal is refused.
std::string checkGoalPose(double x, double y, double z, double qx, double qy, double qz, double qw,
                          Pose2D* out);

}  // namespace nav
}  // namespace leader_follower
