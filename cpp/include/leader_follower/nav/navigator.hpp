#pragma once

#include <memory>
#include <string>
#include <vector>

#include "leader_follower/nav/controller.hpp"
#include "leader_follower/nav/global_planner.hpp"
#include "leader_follower/nav/local_planner.hpp"
#include "leader_follower/nav/ompl_planner.hpp"
#include "leader_follower/nav/plugins.hpp"
#include "leader_follower/nav/recovery.hpp"

namespace leader_follower {
namespace nav {

// move_base's names.
struct NavigatorParams {
  double planner_frequency = 1.0;     // Hz the plan is checked and replanned if blocked; 0: never
  double controller_patience = 5.0;   // s the controller may fail before recovery
  double planner_patience = 5.0;      // s planning may fail before recovery
  int max_planning_retries = -1;      // failed plans before recovery; -1: planner_patience only
  double oscillation_timeout = 10.0;  // s without moving oscillation_distance before recovery
  double oscillation_distance = 0.2;  // m
  double conservative_reset_dist = 1.0;  // m; conservative_reset keeps laser obstacles this near
  bool recovery_behavior_enabled = true;
  bool clearing_rotation_allowed = true;
  // recovery_behaviors; empty: move_base's default list (see defaultRecoveries).
  std::vector<RecoverySpec> recovery_behaviors;
};

// move_base's states (PLANNING, CONTROLLING, CLEARING) and the ends of a goal.
enum class NavState { kIdle, kPlanning, kControlling, kClearing, kSucceeded, kAborted };

struct NavStep {
  Twist cmd;
  NavState state = NavState::kIdle;
  std::string text;  // the reason when aborted, the recovery being started otherwise
  double tracking_error = 0.0;
};

// move_base's execution without ROS, cycle by cycle with time as input: PLANNING until a
// plan is found (stopped meanwhile; after planner_patience or max_planning_retries failed
// plans: CLEARING), CONTROLLING along the plan (checked at planner_frequency and replanned
// when blocked; a controller failing for controller_patience, no progress of
// oscillation_distance for oscillation_timeout or a replan failing for planner_patience:
// CLEARING), CLEARING runs the next recovery behaviour and goes back to PLANNING; when none
// is left the goal is aborted with the reason.
class Navigator {
 public:
  Navigator(Costmap* costmap, std::unique_ptr<GlobalPlanner> planner,
            std::unique_ptr<LocalPlanner> controller, const NavigatorParams& params);
  // The OMPL planner and the controller.
  Navigator(Costmap* costmap, const PlannerParams& planner, const ControllerParams& controller,
            const NavigatorParams& params);

  // Serves a new goal from the robot's pose, replacing any current one without resetting
  // the robot's velocity. Returns "" or why the goal is refused at once (a goal off the map).
  // A goal without a plan now is kept: PLANNING goes on until planner_patience.
  std::string start(const Pose2D& robot, const Pose2D& goal, double now);
  // Stops serving; the caller sends the zero twist.
  void cancel();
  // One control cycle.
  NavStep update(const Pose2D& robot, double now, double dt);

  bool active() const {
    return state_ == NavState::kPlanning || state_ == NavState::kControlling ||
           state_ == NavState::kClearing;
  }
  NavState state() const { return state_; }
  const Path& plan() const { return plan_; }
  // Changes whenever plan() does.
  uint64_t planVersion() const { return plan_version_; }
  const Pose2D& goal() const { return goal_; }
  GlobalPlanner& planner() { return *planner_; }
  LocalPlanner& controller() { return *controller_; }
  const Costmap& costmap() const { return *costmap_; }
  const Recoveries& recoveries() const { return recoveries_; }

 private:
  enum class Trigger { kPlanning, kControlling, kOscillation };

  bool replan(const Pose2D& robot, std::string* error);
  void enterPlanning(double now);
  NavStep clearing(Trigger trigger, const std::string& why, const Pose2D& robot, double now,
                   double dt);
  NavStep stepPlanning(const Pose2D& robot, double now, double dt);
  NavStep stepControlling(const Pose2D& robot, double now, double dt);
  NavStep stepClearing(const Pose2D& robot, double now, double dt);
  NavStep finish(NavState state, const std::string& text);
  std::string abortText() const;
  double planPeriod() const;

  Costmap* costmap_;
  std::unique_ptr<GlobalPlanner> planner_;
  std::unique_ptr<LocalPlanner> controller_;
  NavigatorParams params_;
  Recoveries recoveries_;
  NavState state_ = NavState::kIdle;
  Pose2D goal_;
  Path plan_;
  uint64_t plan_version_ = 0;
  size_t recovery_index_ = 0;
  bool recovery_running_ = false;
  Trigger trigger_ = Trigger::kPlanning;
  std::string trigger_reason_;
  std::string plan_error_;
  int planning_retries_ = 0;
  double last_valid_plan_ = 0.0;
  double last_valid_control_ = 0.0;
  double next_plan_time_ = 0.0;
  double last_plan_check_ = 0.0;
  Pose2D oscillation_pose_;
  double last_oscillation_reset_ = 0.0;
};

const char* navStateName(NavState state);

}  // namespace nav
}  // namespace leader_follower
