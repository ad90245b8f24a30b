#pragma once

#include <string>

#include "leader_follower/nav/controller.hpp"
#include "leader_follower/nav/ompl_planner.hpp"

namespace leader_follower {
namespace nav {

// move_base's names.
struct NavigatorParams {
  double planner_frequency = 1.0;     // Hz the plan is checked and replanned if blocked; 0: never
  double controller_patience = 5.0;   // s the controller may be blocked before recovery
  double planner_patience = 5.0;      // s replanning may fail before recovery
  double oscillation_timeout = 10.0;  // s without moving oscillation_distance before recovery
  double oscillation_distance = 0.2;  // m
  double conservative_reset_dist = 1.0;  // m; recovery clears laser obstacles beyond this
  bool recovery_behavior_enabled = true;
  bool clearing_rotation_allowed = true;
};

enum class NavState { kIdle, kFollowing, kRotatingRecovery, kSucceeded, kAborted };

struct NavStep {
  Twist cmd;
  NavState state = NavState::kIdle;
  std::string text;  // the reason when aborted, the recovery being run otherwise
  double tracking_error = 0.0;
};

// move_base's execution without ROS: plan on a new goal, follow, check the plan and replan
// when it is blocked, and recover (clear the laser obstacles, rotate on the spot, abort).
class Navigator {
 public:
  Navigator(Costmap* costmap, const PlannerParams& planner, const ControllerParams& controller,
            const NavigatorParams& params);

  // Serves a new goal from the robot's pose, replacing any current one without resetting
  // the robot's velocity. Returns "" or why the goal is refused (nothing is served then).
  std::string start(const Pose2D& robot, const Pose2D& goal, double now);
  // Stops serving; the caller sends the zero twist.
  void cancel();
  // One control cycle.
  NavStep update(const Pose2D& robot, double now, double dt);

  bool active() const {
    return state_ == NavState::kFollowing || state_ == NavState::kRotatingRecovery;
  }
  const Path& plan() const { return plan_; }
  // Changes whenever plan() does.
  uint64_t planVersion() const { return plan_version_; }
  const Pose2D& goal() const { return goal_; }
  OmplPlanner& planner() { return planner_; }
  Controller& controller() { return controller_; }
  const Costmap& costmap() const { return *costmap_; }

 private:
  bool replan(const Pose2D& robot, std::string* error);
  NavStep recover(const Pose2D& robot, double now, const std::string& why);
  NavStep finish(NavState state, const std::string& text);
  void resetWatchdogs(const Pose2D& robot, double now);

  Costmap* costmap_;
  OmplPlanner planner_;
  Controller controller_;
  NavigatorParams params_;
  NavState state_ = NavState::kIdle;
  Pose2D goal_;
  Path plan_;
  uint64_t plan_version_ = 0;
  int recovery_index_ = 0;
  double best_goal_dist_ = 0.0;
  double last_plan_check_ = 0.0;
  double blocked_since_ = -1.0;
  double plan_failing_since_ = -1.0;
  Pose2D progress_pose_;
  static constexpr double kYawProgress = 0.05;  // rad of heading error that count as progress
  double best_yaw_error_ = M_PI;
  double progress_time_ = 0.0;
  double rotated_ = 0.0;
  double last_yaw_ = 0.0;
  std::string recovery_reason_;
  std::string plan_error_;
};

}  // namespace nav
}  // namespace leader_follower
