#pragma once

#include <cmath>

namespace leader_follower {

struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

// Angle wrapped to (-pi, pi].
inline double normalizeAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

// Yaw of a quaternion (rotation about z of its heading).
inline double yawFromQuaternion(double x, double y, double z, double w) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

// Pose b expressed in the frame of pose a.
inline Pose2D relativePose(const Pose2D& a, const Pose2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {c * dx + s * dy, -s * dx + c * dy, normalizeAngle(b.theta - a.theta)};
}

// Pose b (given in a's frame) composed onto a.
inline Pose2D composePose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.theta + b.theta)};
}

}  // namespace leader_follower
