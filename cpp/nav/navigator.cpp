#include "leader_follower/nav/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace leader_follower {
namespace nav {
namespace {

std::string seconds(double s) {
  std::ostringstream text;
  text << s << " s";
  return text.str();
}

}  // namespace

const char* navStateName(NavState state) {
  switch (state) {
    case NavState::kIdle:
      return "idle";
    case NavState::kPlanning:
      return "planning";
    case NavState::kControlling:
      return "controlling";
    case NavState::kClearing:
      return "clearing";
    case NavState::kSucceeded:
      return "succeeded";
    case NavState::kAborted:
      return "aborted";
  }
  return "unknown";
}

Navigator::Navigator(Costmap* costmap, std::unique_ptr<GlobalPlanner> planner,
                     std::unique_ptr<LocalPlanner> controller, const NavigatorParams& params)
    : costmap_(costmap),
      planner_(std::move(planner)),
      controller_(std::move(controller)),
      params_(params) {
  const std::vector<RecoverySpec> specs =
      params_.recovery_behaviors.empty()
          ? defaultRecoveries(params_.conservative_reset_dist, costmap_->circumscribedRadius(),
                              params_.clearing_rotation_allowed)
          : params_.recovery_behaviors;
  for (const RecoverySpec& spec : specs)
    recoveries_.push_back(makeRecovery(spec, costmap_, controller_.get()));
}

Navigator::Navigator(Costmap* costmap, const PlannerParams& planner,
                     const ControllerParams& controller, const NavigatorParams& params)
    : Navigator(costmap, std::make_unique<OmplPlanner>(*costmap, planner),
                std::make_unique<Controller>(*costmap, controller), params) {}

double Navigator::planPeriod() const {
  return params_.planner_frequency > 0.0 ? 1.0 / params_.planner_frequency : 0.0;
}

std::string Navigator::start(const Pose2D& robot, const Pose2D& goal, double now) {
  int cx = 0, cy = 0;
  if (!costmap_->worldToCell(goal.x, goal.y, &cx, &cy)) {
    if (active()) cancel();
    state_ = NavState::kAborted;
    return "goal is outside the map";
  }
  goal_ = goal;
  recovery_index_ = 0;
  recovery_running_ = false;
  trigger_ = Trigger::kPlanning;
  trigger_reason_.clear();
  last_valid_control_ = now;
  last_plan_check_ = now;
  oscillation_pose_ = robot;
  last_oscillation_reset_ = now;
  enterPlanning(now);
  if (replan(robot, &plan_error_)) {
    state_ = NavState::kControlling;
    return "";
  }
  // No plan now: keep the goal and plan again until planner_patience, as move_base does.
  plan_.clear();
  ++plan_version_;
  planning_retries_ = 1;
  next_plan_time_ = now + planPeriod();
  return "";
}

void Navigator::enterPlanning(double now) {
  state_ = NavState::kPlanning;
  last_valid_plan_ = now;
  planning_retries_ = 0;
  next_plan_time_ = now;
}

void Navigator::cancel() {
  state_ = NavState::kIdle;
  recovery_running_ = false;
  controller_->resetVelocity();
}

bool Navigator::replan(const Pose2D& robot, std::string* error) {
  const PlanResult result = planner_->plan({robot.x, robot.y}, {goal_.x, goal_.y});
  if (!result.ok) {
    *error = result.error;
    return false;
  }
  plan_ = result.path;
  ++plan_version_;
  controller_->setPlan(plan_, goal_.theta);
  return true;
}

NavStep Navigator::finish(NavState state, const std::string& text) {
  state_ = state;
  recovery_running_ = false;
  controller_->resetVelocity();
  NavStep step;
  step.state = state;
  step.text = text;
  return step;
}

std::string Navigator::abortText() const {
  std::string after;
  if (!params_.recovery_behavior_enabled || recoveries_.empty()) {
    after = " (recovery behaviours disabled)";
  } else {
    std::string names;
    for (const auto& r : recoveries_) names += (names.empty() ? "" : ", ") + r->name();
    after = ", even after the recovery behaviours (" + names + ")";
  }
  switch (trigger_) {
    case Trigger::kPlanning:
      return "no valid plan for planner_patience (" + seconds(params_.planner_patience) + ")" +
             after + ": " + trigger_reason_;
    case Trigger::kControlling:
      return "no valid control for controller_patience (" + seconds(params_.controller_patience) +
             ")" + after + ": " + trigger_reason_;
    case Trigger::kOscillation:
      return "oscillating: less than oscillation_distance in oscillation_timeout (" +
             seconds(params_.oscillation_timeout) + ")" + after;
  }
  return trigger_reason_;
}

NavStep Navigator::clearing(Trigger trigger, const std::string& why, const Pose2D& robot,
                            double now, double dt) {
  trigger_ = trigger;
  trigger_reason_ = why;
  state_ = NavState::kClearing;
  recovery_running_ = false;
  return stepClearing(robot, now, dt);
}

NavStep Navigator::stepClearing(const Pose2D& robot, double now, double dt) {
  NavStep step;
  if (!recovery_running_) {
    if (!params_.recovery_behavior_enabled || recovery_index_ >= recoveries_.size())
      return finish(NavState::kAborted, abortText());
    recoveries_[recovery_index_]->begin(robot);
    recovery_running_ = true;
    step.text = "recovery: " + recoveries_[recovery_index_]->name() + " (" +
                (trigger_ == Trigger::kOscillation ? "oscillating" : trigger_reason_) + ")";
  }
  Twist cmd;
  if (recoveries_[recovery_index_]->step(robot, dt, &cmd)) {
    recovery_running_ = false;
    ++recovery_index_;
    enterPlanning(now);
    oscillation_pose_ = robot;
    last_oscillation_reset_ = now;
  }
  step.cmd = cmd;
  step.state = NavState::kClearing;  // this cycle's state, even when the behaviour is done
  return step;
}

NavStep Navigator::stepPlanning(const Pose2D& robot, double now, double dt) {
  NavStep step;
  step.state = state_;
  step.cmd = controller_->stop(dt);
  if (now + 1e-9 < next_plan_time_) return step;
  next_plan_time_ = now + planPeriod();
  if (replan(robot, &plan_error_)) {
    if (trigger_ == Trigger::kPlanning) recovery_index_ = 0;  // as move_base
    state_ = NavState::kControlling;
    last_valid_plan_ = now;
    last_valid_control_ = now;
    last_plan_check_ = now;
    return stepControlling(robot, now, dt);
  }
  ++planning_retries_;
  const bool out_of_patience = now - last_valid_plan_ > params_.planner_patience;
  const bool out_of_retries =
      params_.max_planning_retries >= 0 && planning_retries_ > params_.max_planning_retries;
  if (out_of_patience || out_of_retries) {
    controller_->resetVelocity();
    return clearing(Trigger::kPlanning, plan_error_, robot, now, dt);
  }
  return step;
}

NavStep Navigator::stepControlling(const Pose2D& robot, double now, double dt) {
  if (params_.oscillation_timeout > 0.0 &&
      now - last_oscillation_reset_ > params_.oscillation_timeout) {
    controller_->resetVelocity();
    return clearing(Trigger::kOscillation, "", robot, now, dt);
  }
  const ControlOutput out = controller_->compute(robot, dt);
  if (out.status == ControlStatus::kReached) return finish(NavState::kSucceeded, "");
  const bool blocked = out.status == ControlStatus::kBlocked;
  // A blocked controller asks for a new plan at least once a second.
  const bool check_due = params_.planner_frequency > 0.0 || blocked;
  const double period = params_.planner_frequency > 0.0 ? planPeriod() : 1.0;
  if (check_due && now - last_plan_check_ >= period) {
    last_plan_check_ = now;
    if ((!blocked && planner_->pathClear(plan_, controller_->progress())) ||
        replan(robot, &plan_error_)) {
      last_valid_plan_ = now;
    } else if (now - last_valid_plan_ > params_.planner_patience) {
      controller_->resetVelocity();
      return clearing(Trigger::kPlanning, plan_error_, robot, now, dt);
    }
  }
  if (!blocked) {
    last_valid_control_ = now;
  } else if (now - last_valid_control_ > params_.controller_patience) {
    controller_->resetVelocity();
    return clearing(Trigger::kControlling, "blocked by an obstacle: no safe command", robot, now,
                    dt);
  }
  NavStep step;
  step.cmd = out.cmd;
  step.state = state_;
  step.tracking_error = out.tracking_error;
  return step;
}

NavStep Navigator::update(const Pose2D& robot, double now, double dt) {
  if (!active()) {
    NavStep step;
    step.state = state_;
    return step;
  }
  if (std::hypot(robot.x - oscillation_pose_.x, robot.y - oscillation_pose_.y) >=
      params_.oscillation_distance) {
    oscillation_pose_ = robot;
    last_oscillation_reset_ = now;
    if (trigger_ == Trigger::kOscillation) recovery_index_ = 0;
  }
  switch (state_) {
    case NavState::kPlanning:
      return stepPlanning(robot, now, dt);
    case NavState::kControlling:
      return stepControlling(robot, now, dt);
    default:
      return stepClearing(robot, now, dt);
  }
}

}  // namespace nav
}  // namespace leader_follower
