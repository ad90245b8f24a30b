#pragma once

#include <array>
#include <cmath>
#include <string>

namespace leader_follower {
namespace world {

// The TurtleBot3 Waffle, defined once for the simulator, the camera, navigation and the
// mission (Python reads it from leader_follower._core.waffle); docs/architecture.md,
// "Robot facts".
namespace waffle {
constexpr double kWheelSeparation = 0.287;  // m
constexpr double kWheelRadius = 0.033;      // m
constexpr double kMaxLinearSpeed = 0.26;    // m/s
constexpr double kMaxAngularSpeed = 1.82;   // rad/s
constexpr double kMass = 1.8;               // kg
// The footprint is a box in base_link (== base_footprint in the plane).
constexpr double kRearX = -0.205;     // m, rear edge behind the wheel axle
constexpr double kFrontX = 0.077;     // m, front edge ahead of it
constexpr double kHalfWidth = 0.145;  // m
// Footprint polygon, counter-clockwise.
constexpr std::array<std::array<double, 2>, 4> kFootprint = {
    {{kRearX, -kHalfWidth}, {kFrontX, -kHalfWidth}, {kFrontX, kHalfWidth}, {kRearX, kHalfWidth}}};
constexpr double kFootprintArea = (kFrontX - kRearX) * 2.0 * kHalfWidth;  // m^2
// Sensor mountings (URDF offsets): base_link above base_footprint, base_scan and
// camera_rgb_frame in base_link.
constexpr double kBaseLinkZ = 0.010;                                     // m
constexpr double kLaserX = -0.064, kLaserY = 0.0, kLaserZ = 0.122;       // m
constexpr double kCameraX = 0.069, kCameraY = -0.047, kCameraZ = 0.107;  // m
constexpr double kCameraHfov = 1.3439;                  // rad, R200 RGB horizontal field of view
constexpr int kCameraWidth = 640, kCameraHeight = 480;  // px, the default resolution
constexpr double kCameraRate = 30.0;                    // Hz, the default rate
}  // namespace waffle

// A fixed transform between two robot frames: translation (m) and roll-pitch-yaw (rad).
struct StaticFrame {
  std::string parent;
  std::string child;
  double x, y, z, roll, pitch, yaw;
};

// The Waffle's static frames below base_footprint.
inline std::array<StaticFrame, 4> waffleStaticFrames() {
  using namespace waffle;
  return {
      {{"base_footprint", "base_link", 0.0, 0.0, kBaseLinkZ, 0.0, 0.0, 0.0},
       {"base_link", "base_scan", kLaserX, kLaserY, kLaserZ, 0.0, 0.0, 0.0},
       {"base_link", "camera_rgb_frame", kCameraX, kCameraY, kCameraZ, 0.0, 0.0, 0.0},
       {"camera_rgb_frame", "camera_rgb_optical_frame", 0.0, 0.0, 0.0, -M_PI / 2, 0.0, -M_PI / 2}}};
}

// The laser's position in base_footprint (x, y) as seen from above.
constexpr double kLaserOffsetX = waffle::kLaserX;
constexpr double kLaserOffsetY = waffle::kLaserY;

// "<robot>_tf/<frame>", the course's tf_prefix style.
inline std::string robotFrame(const std::string& robot, const std::string& frame) {
  return robot + "_tf/" + frame;
}

}  // namespace world
}  // namespace leader_follower
