#pragma once

#include <string>
#include <vector>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace world {

// A laser scanner in the robot's base_scan frame; LDS-01 values by default.
struct LaserConfig {
  bool enabled = true;
  int samples = 360;
  double angle_min = 0.0;          // rad
  double angle_max = 6.265732014;  // rad (2 pi - one increment)
  double range_min = 0.12;         // m
  double range_max = 3.5;          // m
  double rate = 5.0;               // Hz
  double noise_sd = 0.01;          // m, Gaussian range noise (0 = off); the LDS-01's, see
                                   // config/worlds/README.md
};

// Information for the camera component; the simulator only validates it.
struct CameraConfig {
  bool enabled = false;
  double hfov = waffle::kCameraHfov;  // rad
  int width = waffle::kCameraWidth;
  int height = waffle::kCameraHeight;
  double rate = waffle::kCameraRate;  // Hz
};

struct RobotLimits {
  double max_linear_speed = waffle::kMaxLinearSpeed;    // m/s
  double max_angular_speed = waffle::kMaxAngularSpeed;  // rad/s
  double max_linear_acceleration = 2.5;                 // m/s^2, 0 = unlimited
  double max_angular_acceleration = 3.2;                // rad/s^2, 0 = unlimited
  double max_wheel_speed = 0.0;                         // m/s per wheel, 0 = no wheel clamp
};

// Odometry drift: each robot's odometry scales its translation and rotation by 1 + e, e
// drawn once per robot from a Gaussian of these standard deviations (0 = exact odometry).
// The defaults are a Waffle's systematic errors (config/worlds/README.md gives the source).
struct OdometryNoise {
  double translation = 0.01;  // sd of the translation scale error (fraction)
  double rotation = 0.02;     // sd of the rotation scale error (fraction)
};

struct RobotConfig {
  std::string name;
  std::string model = "waffle";
  Pose2D start;
  RobotLimits limits;
  LaserConfig laser;
  CameraConfig camera;
  OdometryNoise odometry_noise;
};

struct WorldConfig {
  std::string file;      // the world file itself
  std::string map_yaml;  // resolved absolute path of the map_server YAML
  bool unknown_is_solid = true;
  int physics_rate = 100;         // Hz, fixed tick
  double cmd_vel_timeout = 0.5;   // s sim time without a command stops the robot
  double contact_debounce = 0.1;  // s a pair must be apart before a new contact counts
  std::vector<RobotConfig> robots;
};

// Reads a world file strictly. Throws ConfigError naming the file, key path and value for
// unknown keys, wrong types, missing files and impossible values. Geometric checks that need
// the map (robot inside a wall, robots overlapping) are made when the World is built.
WorldConfig parseWorldFile(const std::string& path);

}  // namespace world
}  // namespace leader_follower
