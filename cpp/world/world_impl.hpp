#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <string>
#include <vector>

#include "contact_tracker.hpp"
#include "leader_follower/world/noise.hpp"
#include "leader_follower/world/waffle.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

struct RobotSim {
  explicit RobotSim(const RobotConfig& robot)
      : config(robot), drive(robot.limits, waffle::kWheelSeparation) {}

  RobotConfig config;
  b2Body* body = nullptr;
  DiffDrive drive;
  Twist2D command;
  bool has_command = false;
  uint64_t command_tick = 0;
  Pose2D last_pose;
  Pose2D odom;
  double odom_translation_scale = 1.0;  // wheel-calibration error of the drift model
  double odom_rotation_scale = 1.0;
  Rng odom_rng;
  Rng laser_rng;
  uint64_t scan_period_ticks = 1;
};

struct World::Impl {
  Impl(const WorldConfig& config, const OccupancyMap& map, uint64_t seed);

  WorldConfig config;
  OccupancyMap map;
  uint64_t seed;
  uint64_t tick = 0;
  uint64_t timeout_ticks = 50;
  b2World scene{b2Vec2(0.0f, 0.0f)};
  b2Body* walls = nullptr;
  size_t rectangle_count = 0;
  std::vector<RobotSim> robots;
  std::unique_ptr<ContactTracker> contacts;
  PlateRegistry plates{{}};

  void buildWalls();
  void addRobot(const RobotConfig& robot, size_t index);
  // "" when the footprint at pose fits in the map and touches no wall or other robot.
  std::string placementError(const Pose2D& pose, const b2Body* self) const;
  void resetRobot(RobotSim* robot);
  void driveRobots();
  void updateOdometry();
};

Pose2D bodyPose(const b2Body* body);

}  // namespace world
}  // namespace leader_follower
