#pragma once

#include "leader_follower/world/world_config.hpp"

namespace leader_follower {
namespace world {

// Forward speed (m/s) and turn rate (rad/s) in the robot's base frame.
struct Twist2D {
  double v = 0.0;
  double w = 0.0;
};

// The base controller of a differential-drive robot: a cmd_vel is clamped to the speed
// limits, split into wheel speeds (each clamped when max_wheel_speed > 0), and reached
// within the acceleration limits, one tick at a time.
class DiffDrive {
 public:
  DiffDrive(const RobotLimits& limits, double wheel_separation)
      : limits_(limits), wheel_separation_(wheel_separation) {}

  // The command the base will try to reach: NaN becomes 0, speeds and wheels clamped.
  Twist2D clamp(Twist2D command) const;
  // Moves the current twist towards `target` (already clamped) within one tick of dt.
  Twist2D step(Twist2D target, double dt);
  Twist2D current() const { return current_; }
  void reset() { current_ = Twist2D(); }

  // Left and right wheel rim speeds (m/s) for a twist.
  void wheelSpeeds(Twist2D twist, double* left, double* right) const;

 private:
  RobotLimits limits_;
  double wheel_separation_;
  Twist2D current_;
};

}  // namespace world
}  // namespace leader_follower
