#pragma once

#include <array>
#include <cmath>
#include <string>

namespace leader_follower {
namespace world {

// TurtleBot3 Waffle facts (docs/architecture.md, "Robot facts").
namespace waffle {
constexpr double kWheelSeparation = 0.287;  // m
constexpr double kWheelRadius = 0.033;      // m
constexpr double kMaxLinearSpeed = 0.26;    // m/s
constexpr double kMaxAngularSpeed = 1.82;   // rad/s
constexpr double kMass = 1.8;               // kg
// Footprint polygon in base_link (== base_footprint in the plane), counter-clockwise.
constexpr std::array<std::array<double, 2>, 4> kFootprint = {
    {{-0.205, -0.145}, {0.077, -0.145}, {0.077, 0.145}, {-0.205, 0.145}}};
}  // namespace waffle

// A fixed transform between two robot frames: translation (m) and roll-pitch-yaw (rad).
struct StaticFrame {
  std::string parent;
  std::string child;
  double x, y, z, roll, pitch, yaw;
};

// The Waffle's static frames below base_footprint (URDF offsets).
inline std::array<StaticFrame, 4> waffleStaticFrames() {
  return {
      {{"base_footprint", "base_link", 0.0, 0.0, 0.010, 0.0, 0.0, 0.0},
       {"base_link", "base_scan", -0.064, 0.0, 0.122, 0.0, 0.0, 0.0},
       {"base_link", "camera_rgb_frame", 0.069, -0.047, 0.107, 0.0, 0.0, 0.0},
       {"camera_rgb_frame", "camera_rgb_optical_frame", 0.0, 0.0, 0.0, -M_PI / 2, 0.0, -M_PI / 2}}};
}

// The laser's position in base_footprint (x, y) as seen from above.
constexpr double kLaserOffsetX = -0.064;
constexpr double kLaserOffsetY = 0.0;

// "<robot>_tf/<frame>", the course's tf_prefix style.
inline std::string robotFrame(const std::string& robot, const std::string& frame) {
  return robot + "_tf/" + frame;
}

}  // namespace world
}  // namespace leader_follower
