#include "leader_follower/world/diff_drive.hpp"

#include <algorithm>
#include <cmath>

namespace leader_follower {
namespace world {
namespace {

double clampAbs(double value, double limit) {
  if (!std::isfinite(value)) return std::isnan(value) ? 0.0 : std::copysign(limit, value);
  return std::clamp(value, -limit, limit);
}

double approach(double from, double to, double max_change) {
  if (max_change <= 0.0) return to;
  return from + std::clamp(to - from, -max_change, max_change);
}

}  // namespace

void DiffDrive::wheelSpeeds(Twist2D twist, double* left, double* right) const {
  *left = twist.v - twist.w * wheel_separation_ / 2.0;
  *right = twist.v + twist.w * wheel_separation_ / 2.0;
}

Twist2D DiffDrive::clamp(Twist2D command) const {
  Twist2D out{clampAbs(command.v, limits_.max_linear_speed),
              clampAbs(command.w, limits_.max_angular_speed)};
  if (limits_.max_wheel_speed > 0.0) {
    double left = 0.0, right = 0.0;
    wheelSpeeds(out, &left, &right);
    left = clampAbs(left, limits_.max_wheel_speed);
    right = clampAbs(right, limits_.max_wheel_speed);
    out.v = (left + right) / 2.0;
    out.w = (right - left) / wheel_separation_;
  }
  return out;
}

Twist2D DiffDrive::step(Twist2D target, double dt) {
  const double dv =
      limits_.max_linear_acceleration > 0.0 ? limits_.max_linear_acceleration * dt : 0.0;
  const double dw =
      limits_.max_angular_acceleration > 0.0 ? limits_.max_angular_acceleration * dt : 0.0;
  current_.v = approach(current_.v, target.v, dv);
  current_.w = approach(current_.w, target.w, dw);
  return current_;
}

}  // namespace world
}  // namespace leader_follower
