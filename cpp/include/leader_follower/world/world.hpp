#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/world/diff_drive.hpp"
#include "leader_follower/world/plates.hpp"
#include "leader_follower/world/world_config.hpp"

namespace leader_follower {
namespace world {

// One new contact between two bodies ("wall" or a robot name), reported when it begins.
struct ContactEvent {
  uint64_t tick = 0;
  std::string body_a;
  std::string body_b;
  double x = 0.0;  // m, contact point in the map frame
  double y = 0.0;
};

// One laser sweep, angles in the base_scan frame. Ranges: +inf no return within range_max,
// -inf a return closer than range_min (REP 117).
struct LaserScan {
  uint64_t tick = 0;
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
};

// The simulated world: static map geometry and Waffle robots in Box2D, stepped at a fixed
// tick. Deterministic: the same config, seed and command sequence give the same trajectory.
class World {
 public:
  // Throws ConfigError (file, key path, value) for impossible starts: a robot outside the map,
  // inside a wall or overlapping another robot.
  World(const WorldConfig& config, const OccupancyMap& map, uint64_t seed);
  static std::unique_ptr<World> fromFile(const std::string& world_file, uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldConfig& config() const;
  const OccupancyMap& map() const;
  size_t robotCount() const;
  const std::string& robotName(size_t robot) const;
  int robotIndex(const std::string& name) const;  // -1 when unknown

  // A cmd_vel; the robot stops when none came for cmd_vel_timeout of sim time.
  void setCommand(size_t robot, double v, double w);
  void step(int ticks = 1);
  uint64_t tick() const;
  double time() const;  // s of sim time
  double dt() const;    // s per tick

  Pose2D pose(size_t robot) const;        // ground truth in map
  Twist2D velocity(size_t robot) const;   // ground truth in base_footprint
  Pose2D odometry(size_t robot) const;    // in <robot>_tf/odom (identity at the start)
  Pose2D mapToOdom(size_t robot) const;   // exact localization: pose ∘ odometry⁻¹
  Twist2D commanded(size_t robot) const;  // what the base is driving now (after limits)

  // True at the ticks where the robot's laser produces a scan (its rate).
  bool scanDue(size_t robot) const;
  // A sweep from the robot's laser now; with see_robots false only walls return (mapping).
  LaserScan scan(size_t robot, bool see_robots = true);

  // Contacts that began since the last call, and the count since construction or reset.
  std::vector<ContactEvent> takeContacts();
  uint64_t contactCount() const;

  // Teleports a robot (velocities zeroed). Returns "" or the reason it was refused.
  std::string setRobotPose(size_t robot, const Pose2D& pose);
  // Robots back to their starts, commands and odometry cleared; time and plates stay.
  void reset();

  PlateRegistry& plates();
  const PlateRegistry& plates() const;

  // Number of static rectangles the map became (for the benchmark and tests).
  size_t staticRectangleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace world
}  // namespace leader_follower
