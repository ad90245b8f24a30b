#pragma once

#include <memory>
#include <string>
#include <vector>

#include "leader_follower/nav/costmap.hpp"
#include "leader_follower/nav/local_planner.hpp"

namespace leader_follower {
namespace nav {

// A recovery behaviour of move_base (nav_core's RecoveryBehavior), run over control cycles:
// begin() once, then step() each cycle until it returns true (done).
class RecoveryBehavior {
 public:
  explicit RecoveryBehavior(std::string name) : name_(std::move(name)) {}
  virtual ~RecoveryBehavior() = default;
  const std::string& name() const { return name_; }
  virtual void begin(const Pose2D& robot) = 0;
  // *cmd is the command of this cycle.
  virtual bool step(const Pose2D& robot, double dt, Twist* cmd) = 0;

 private:
  std::string name_;
};

// clear_costmap_recovery/ClearCostmapRecovery: forgets the laser obstacles farther than
// reset_distance from the robot (0: all of them).
class ClearCostmapRecovery : public RecoveryBehavior {
 public:
  ClearCostmapRecovery(std::string name, Costmap* costmap, double reset_distance)
      : RecoveryBehavior(std::move(name)), costmap_(costmap), reset_distance_(reset_distance) {}
  void begin(const Pose2D& robot) override;
  bool step(const Pose2D& robot, double dt, Twist* cmd) override;

 private:
  Costmap* costmap_;
  double reset_distance_;
};

// rotate_recovery/RotateRecovery: one full turn on the spot, ended early when the turn
// would collide.
class RotateRecovery : public RecoveryBehavior {
 public:
  RotateRecovery(std::string name, LocalPlanner* local, double max_rotational_vel)
      : RecoveryBehavior(std::move(name)), local_(local), max_w_(max_rotational_vel) {}
  void begin(const Pose2D& robot) override;
  bool step(const Pose2D& robot, double dt, Twist* cmd) override;

 private:
  LocalPlanner* local_;
  double max_w_;
  double rotated_ = 0.0;
  double last_yaw_ = 0.0;
};

using Recoveries = std::vector<std::unique_ptr<RecoveryBehavior>>;

}  // namespace nav
}  // namespace leader_follower
