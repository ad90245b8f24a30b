#include "leader_follower/nav/recovery.hpp"

#include <algorithm>
#include <cmath>

namespace leader_follower {
namespace nav {

void ClearCostmapRecovery::begin(const Pose2D& robot) {
  costmap_->clearLaserObstacles({robot.x, robot.y}, reset_distance_);
}

bool ClearCostmapRecovery::step(const Pose2D&, double, Twist* cmd) {
  *cmd = {};
  return true;
}

void RotateRecovery::begin(const Pose2D& robot) {
  rotated_ = 0.0;
  last_yaw_ = robot.theta;
}

bool RotateRecovery::step(const Pose2D& robot, double dt, Twist* cmd) {
  rotated_ += std::abs(normalizeAngle(robot.theta - last_yaw_));
  last_yaw_ = robot.theta;
  if (rotated_ >= 2.0 * M_PI) {
    *cmd = local_->stop(dt);
    return true;
  }
  *cmd = local_->rotate(robot, std::min(max_w_, local_->maxRotationalVelocity()), dt);
  return cmd->w == 0.0;  // the turn would collide: give up on it
}

}  // namespace nav
}  // namespace leader_follower
