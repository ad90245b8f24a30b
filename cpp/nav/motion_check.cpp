#include "leader_follower/nav/motion_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace leader_follower {
namespace nav {

bool MotionCheck::rolloutFree(const Pose2D& start, const Twist& cmd, double horizon) const {
  // A robot that already stands within the paddings of something may move, but keeps the
  // largest part of them it still has (so it gets away without coming any nearer).
  double padding = -1.0;
  for (double scale : {1.0, 0.5, 0.25, 0.0}) {
    if (!costmap_.footprintCollides(start, scale)) {
      padding = scale;
      break;
    }
  }
  if (padding < 0.0) return false;
  // Steps short enough that the footprint never moves more than half a cell between checks.
  const double speed = std::abs(cmd.v) + std::abs(cmd.w) * costmap_.circumscribedRadius();
  if (speed < 1e-6) return true;
  const double step = std::min(0.1, 0.5 * costmap_.resolution() / speed);
  const int steps = static_cast<int>(std::ceil(horizon / step));
  Pose2D pose = start;
  for (int k = 1; k <= steps; ++k) {
    const double dt = std::min(step, horizon - (k - 1) * step);
    pose.x += cmd.v * std::cos(pose.theta + 0.5 * cmd.w * dt) * dt;
    pose.y += cmd.v * std::sin(pose.theta + 0.5 * cmd.w * dt) * dt;
    pose.theta = normalizeAngle(pose.theta + cmd.w * dt);
    if (costmap_.footprintCollides(pose, padding)) return false;
  }
  return true;
}

bool MotionCheck::turnFree(const Pose2D& start, double angle) const {
  const double rate = std::copysign(1.0, angle);
  return rolloutFree(start, {0.0, rate}, std::abs(angle));
}

Twist MotionCheck::filter(const Pose2D& pose, const Twist& request, double horizon,
                          std::string* reason) const {
  reason->clear();
  if (std::abs(request.v) < 1e-9 && std::abs(request.w) < 1e-9) return request;
  for (double scale : {1.0, 0.5, 0.25, 0.1}) {
    const Twist scaled{request.v * scale, request.w * scale};
    if (!rolloutFree(pose, scaled, horizon)) continue;
    if (scale < 1.0) {
      char text[160];
      std::snprintf(text, sizeof(text),
                    "scaled to %.0f %%: at full speed the footprint would hit an obstacle "
                    "within %.1f s",
                    100.0 * scale, horizon);
      *reason = text;
    }
    return scaled;
  }
  char text[200];
  std::snprintf(text, sizeof(text),
                "refused (v %.2f m/s, w %.2f rad/s): the footprint swept over %.1f s is not "
                "clear even at 10 %% of it",
                request.v, request.w, horizon);
  *reason = text;
  return {};
}

}  // namespace nav
}  // namespace leader_follower
