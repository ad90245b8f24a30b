#pragma once

#include <cmath>

#include "leader_follower/nav/types.hpp"

namespace leader_follower {
namespace nav {

// A differential-drive robot integrated exactly for a constant twist over dt: the stand-in
// for the world simulator in tests and in the benchmark.
inline Pose2D integrateUnicycle(const Pose2D& pose, const Twist& cmd, double dt) {
  if (std::abs(cmd.w) < 1e-9)
    return {pose.x + cmd.v * std::cos(pose.theta) * dt, pose.y + cmd.v * std::sin(pose.theta) * dt,
            pose.theta};
  const double theta = pose.theta + cmd.w * dt;
  const double r = cmd.v / cmd.w;
  return {pose.x + r * (std::sin(theta) - std::sin(pose.theta)),
          pose.y - r * (std::cos(theta) - std::cos(pose.theta)), normalizeAngle(theta)};
}

}  // namespace nav
}  // namespace leader_follower
