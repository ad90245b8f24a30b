#include "leader_follower/nav/navigator.hpp"

#include <algorithm>
#include <cmath>

namespace leader_follower {
namespace nav {

Navigator::Navigator(Costmap* costmap, const PlannerParams& planner,
                     const ControllerParams& controller, const NavigatorParams& params)
    : costmap_(costmap),
      planner_(*costmap, planner),
      controller_(*costmap, controller),
      params_(params) {}

std::string Navigator::start(const Pose2D& robot, const Pose2D& goal, double now) {
  const PlanResult result = planner_.plan({robot.x, robot.y}, {goal.x, goal.y});
  if (!result.ok && !result.blocked_by_laser) {
    if (active()) cancel();
    state_ = NavState::kAborted;
    return result.error;
  }
  // Blocked by laser obstacles only: keep the goal, stand still and replan until
  // planner_patience, then recover (clear, rotate) and abort, as move_base does.
  goal_ = goal;
  plan_ = result.path;
  ++plan_version_;
  controller_.setPlan(plan_, goal.theta);
  state_ = NavState::kFollowing;
  recovery_index_ = 0;
  best_goal_dist_ = std::hypot(goal.x - robot.x, goal.y - robot.y);
  resetWatchdogs(robot, now);
  last_plan_check_ = now;
  if (!result.ok) {
    plan_failing_since_ = now;
    plan_error_ = result.error;
  }
  return "";
}

void Navigator::cancel() {
  state_ = NavState::kIdle;
  controller_.resetVelocity();
}

void Navigator::resetWatchdogs(const Pose2D& robot, double now) {
  blocked_since_ = -1.0;
  plan_failing_since_ = -1.0;
  progress_pose_ = robot;
  progress_time_ = now;
  best_yaw_error_ = M_PI + kYawProgress;
}

bool Navigator::replan(const Pose2D& robot, std::string* error) {
  const PlanResult result = planner_.plan({robot.x, robot.y}, {goal_.x, goal_.y});
  if (!result.ok) {
    *error = result.error;
    return false;
  }
  plan_ = result.path;
  ++plan_version_;
  controller_.setPlan(plan_, goal_.theta);
  return true;
}

NavStep Navigator::finish(NavState state, const std::string& text) {
  state_ = state;
  controller_.resetVelocity();
  NavStep step;
  step.state = state;
  step.text = text;
  return step;
}

NavStep Navigator::recover(const Pose2D& robot, double now, const std::string& why) {
  if (!params_.recovery_behavior_enabled) return finish(NavState::kAborted, "stuck: " + why);
  std::string error, done;
  if (recovery_index_ == 0) {
    recovery_index_ = 1;
    costmap_->clearLaserObstacles({robot.x, robot.y}, params_.conservative_reset_dist);
    done = "recovery: cleared the laser obstacles beyond " +
           std::to_string(params_.conservative_reset_dist) + " m";
    if (replan(robot, &error)) {
      resetWatchdogs(robot, now);
      NavStep step;
      step.state = state_;
      step.text = done + " (" + why + ")";
      return step;
    }
    done += ", still no plan; ";
  }
  if (recovery_index_ == 1 && params_.clearing_rotation_allowed) {
    recovery_index_ = 2;
    recovery_reason_ = why;
    state_ = NavState::kRotatingRecovery;
    rotated_ = 0.0;
    last_yaw_ = robot.theta;
    NavStep step;
    step.state = state_;
    step.text = (done.empty() ? "recovery: " : done) + "rotating in place (" + why + ")";
    return step;
  }
  return finish(NavState::kAborted, "stuck after recovery: " + why);
}

NavStep Navigator::update(const Pose2D& robot, double now, double dt) {
  NavStep step;
  step.state = state_;
  if (!active()) return step;

  if (state_ == NavState::kRotatingRecovery) {
    rotated_ += std::abs(normalizeAngle(robot.theta - last_yaw_));
    last_yaw_ = robot.theta;
    const double w = std::min(1.0, controller_.params().max_vel_theta);
    step.cmd = controller_.rotate(robot, w, dt);
    const bool rotation_blocked = step.cmd.w == 0.0;
    if (rotated_ < 2.0 * M_PI && !rotation_blocked) return step;
    costmap_->clearLaserObstacles({robot.x, robot.y}, params_.conservative_reset_dist);
    std::string error;
    if (!replan(robot, &error))
      return finish(NavState::kAborted,
                    "stuck after recovery: " + recovery_reason_ +
                        (recovery_reason_.find(error) == std::string::npos ? "; " + error : ""));
    state_ = NavState::kFollowing;
    resetWatchdogs(robot, now);
    step.state = state_;
    return step;
  }

  if (plan_.empty()) {
    // No plan yet (laser obstacles block the way): wait for one, stopping meanwhile.
    step.cmd = controller_.stop(dt);
    const double period = params_.planner_frequency > 0.0 ? 1.0 / params_.planner_frequency : 1.0;
    if (now - last_plan_check_ >= period) {
      last_plan_check_ = now;
      if (replan(robot, &plan_error_)) {
        plan_failing_since_ = -1.0;
        resetWatchdogs(robot, now);
      }
    }
    if (plan_.empty() && now - plan_failing_since_ > params_.planner_patience)
      return recover(robot, now, "no valid plan: " + plan_error_);
    return step;
  }
  const ControlOutput out = controller_.compute(robot, dt);
  if (out.status == ControlStatus::kReached) return finish(NavState::kSucceeded, "");
  const bool blocked = out.status == ControlStatus::kBlocked;
  const double period = params_.planner_frequency > 0.0 ? 1.0 / params_.planner_frequency : 1.0;
  const bool check_due = params_.planner_frequency > 0.0 || blocked;
  if (check_due && now - last_plan_check_ >= period) {
    last_plan_check_ = now;
    if (!blocked && planner_.pathClear(plan_, controller_.progress())) {
      plan_failing_since_ = -1.0;
    } else if (replan(robot, &plan_error_)) {
      plan_failing_since_ = -1.0;
    } else if (plan_failing_since_ < 0.0) {
      plan_failing_since_ = now;
    }
    if (plan_failing_since_ >= 0.0 && now - plan_failing_since_ > params_.planner_patience)
      return recover(robot, now, "no valid plan: " + plan_error_);
  }
  if (!blocked) {
    blocked_since_ = -1.0;
  } else if (blocked_since_ < 0.0) {
    blocked_since_ = now;
  } else if (now - blocked_since_ > params_.controller_patience) {
    return recover(robot, now, "blocked by an obstacle");
  }
  // Recovery starts over only after real progress towards the goal, so that an unreachable
  // goal ends in bounded time even when the robot keeps trying other ways round.
  const double goal_dist = std::hypot(goal_.x - robot.x, goal_.y - robot.y);
  if (goal_dist < best_goal_dist_ - params_.oscillation_distance) {
    best_goal_dist_ = goal_dist;
    recovery_index_ = 0;
  }
  // Turning to the goal's heading is progress only while the heading error shrinks: a turn
  // blocked one way and then the other must not keep the watchdog quiet for ever.
  bool turned_closer = false;
  if (out.status == ControlStatus::kRotatingToGoal) {
    const double yaw_error = std::abs(normalizeAngle(goal_.theta - robot.theta));
    turned_closer = yaw_error < best_yaw_error_ - kYawProgress;
    if (turned_closer) best_yaw_error_ = yaw_error;
  }
  if (std::hypot(robot.x - progress_pose_.x, robot.y - progress_pose_.y) >
          params_.oscillation_distance ||
      turned_closer) {
    progress_pose_ = robot;
    progress_time_ = now;
  } else if (params_.oscillation_timeout > 0.0 &&
             now - progress_time_ > params_.oscillation_timeout) {
    return recover(robot, now, "no progress for oscillation_timeout");
  }
  step.cmd = out.cmd;
  step.state = state_;
  step.tracking_error = out.tracking_error;
  return step;
}

}  // namespace nav
}  // namespace leader_follower
