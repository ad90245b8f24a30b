#pragma once

#include "leader_follower/nav/types.hpp"

namespace leader_follower {
namespace nav {

enum class ControlStatus { kFollowing, kRotatingToGoal, kReached, kBlocked };

struct ControlOutput {
  Twist cmd;
  ControlStatus status = ControlStatus::kFollowing;
  double tracking_error = 0.0;  // m from the robot to the plan
};

// What move_base asks of a local planner (nav_core's BaseLocalPlanner): follow a global
// plan with safe velocity commands and tell when the goal is reached; plus what the
// recovery behaviours need (a safe turn on the spot, braking).
class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  // A new plan; the last command is kept so that the robot does not stop between goals.
  virtual void setPlan(const Path& path, double goal_yaw) = 0;
  virtual ControlOutput compute(const Pose2D& pose, double dt) = 0;
  // Forgets the last command (the robot is known to be at rest or at `current`).
  virtual void resetVelocity(const Twist& current = {}) = 0;
  // Braking to a stop within the acceleration limits.
  virtual Twist stop(double dt) = 0;
  // A turn on the spot at up to `w` within the limits; zero when it would collide.
  virtual Twist rotate(const Pose2D& pose, double w, double dt) = 0;
  // Index of the plan point the robot has reached.
  virtual size_t progress() const = 0;
  virtual const Twist& lastCommand() const = 0;
  virtual double maxRotationalVelocity() const = 0;
  // s the commands are simulated ahead (the local plan shown for rviz).
  virtual double simTime() const = 0;
};

}  // namespace nav
}  // namespace leader_follower
