#include "leader_follower/nav/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leader_follower {
namespace nav {
namespace {

double segmentDistance(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

double approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

Controller::Controller(const Costmap& costmap, const ControllerParams& params)
    : costmap_(costmap), params_(params) {}

void Controller::setPlan(const Path& path, double goal_yaw) {
  path_ = path;
  goal_yaw_ = goal_yaw;
  progress_ = 0;
  xy_reached_ = false;
}

double Controller::updateProgress(const Pose2D& pose) {
  const Point2D p{pose.x, pose.y};
  double best = std::numeric_limits<double>::infinity();
  size_t best_index = progress_;
  // Search forward from the last progress, within a window, so that a path passing near
  // itself does not make the robot skip ahead.
  double travelled = 0.0;
  for (size_t i = progress_; i < path_.size() && travelled < 1.0; ++i) {
    const double d = i + 1 < path_.size() ? segmentDistance(p, path_[i], path_[i + 1])
                                          : std::hypot(p.x - path_[i].x, p.y - path_[i].y);
    if (d < best) best = d, best_index = i;
    if (i + 1 < path_.size())
      travelled += std::hypot(path_[i + 1].x - path_[i].x, path_[i + 1].y - path_[i].y);
  }
  progress_ = best_index;
  return best;
}

Twist Controller::limit(Twist target, double dt) const {
  target.v = std::clamp(target.v, 0.0, params_.max_vel_x);
  target.w = std::clamp(target.w, -params_.max_vel_theta, params_.max_vel_theta);
  return {approach(last_.v, target.v, params_.acc_lim_x * dt),
          approach(last_.w, target.w, params_.acc_lim_theta * dt)};
}

bool Controller::trajectoryFree(const Pose2D& start, const Twist& cmd, double dt) const {
  // Driving is checked sim_time ahead; a turn on the spot only for as long as it takes to
  // stop turning (one cycle, then braking), so that turning close to walls does not crawl.
  const double horizon = std::abs(cmd.v) > 1e-6
                             ? params_.sim_time
                             : dt + std::abs(cmd.w) / (2.0 * params_.acc_lim_theta) + 0.1;
  // Steps short enough that the footprint never moves more than half a cell between checks.
  const double speed = std::abs(cmd.v) + std::abs(cmd.w) * costmap_.circumscribedRadius();
  if (speed < 1e-6) return !costmap_.footprintCollides(start);
  const double step = std::min(0.1, 0.5 * costmap_.resolution() / speed);
  Pose2D pose = start;
  for (double t = 0.0; t <= horizon + 1e-9; t += step) {
    if (costmap_.footprintCollides(pose)) return false;
    pose.x += cmd.v * std::cos(pose.theta) * step;
    pose.y += cmd.v * std::sin(pose.theta) * step;
    pose.theta = normalizeAngle(pose.theta + cmd.w * step);
  }
  return true;
}

Twist Controller::safe(const Pose2D& pose, const Twist& cmd, double dt) const {
  for (double scale : {1.0, 0.5, 0.25, 0.1}) {
    const Twist scaled{cmd.v * scale, cmd.w * scale};
    if (trajectoryFree(pose, scaled, dt)) return scaled;
  }
  return {0.0, 0.0};
}

double Controller::turnRate(double error) const {
  // Proportional, so the turn slows down smoothly (time constant 1 / kTurnGain) and stops
  // without overshoot; never slower than min_in_place_vel_theta.
  constexpr double kTurnGain = 1.5;  // 1/s
  const double rate = std::clamp(kTurnGain * std::abs(error), params_.min_in_place_vel_theta,
                                 params_.max_vel_theta);
  return std::copysign(rate, error);
}

Twist Controller::rotate(const Pose2D& pose, double w, double dt) {
  Twist cmd = limit({0.0, w}, dt);
  if (!trajectoryFree(pose, {0.0, cmd.w}, dt)) cmd = limit({0.0, 0.0}, dt);
  last_ = cmd;
  return cmd;
}

ControlOutput Controller::compute(const Pose2D& pose, double dt) {
  ControlOutput out;
  if (path_.empty()) {
    out.status = ControlStatus::kReached;
    last_ = {};
    return out;
  }
  out.tracking_error = updateProgress(pose);
  const Point2D& goal = path_.back();
  const double goal_dist = std::hypot(goal.x - pose.x, goal.y - pose.y);
  if (goal_dist <= params_.xy_goal_tolerance) xy_reached_ = true;

  Twist target;
  if (xy_reached_) {
    const double err = normalizeAngle(goal_yaw_ - pose.theta);
    if (std::abs(err) <= params_.yaw_goal_tolerance && std::abs(last_.v) < 1e-3 &&
        std::abs(last_.w) <= params_.acc_lim_theta * dt + 1e-6) {
      out.status = ControlStatus::kReached;
      last_ = {};
      return out;
    }
    out.status = ControlStatus::kRotatingToGoal;
    // Aim at half the tolerance, so that the robot's lag ends inside it, not beyond.
    target.w = std::abs(err) <= 0.5 * params_.yaw_goal_tolerance ? 0.0 : turnRate(err);
  } else {
    const double lookahead = std::clamp(last_.v * params_.lookahead_time,
                                        params_.min_lookahead_dist, params_.max_lookahead_dist);
    size_t i = progress_;
    while (i + 1 < path_.size() && std::hypot(path_[i].x - pose.x, path_[i].y - pose.y) < lookahead)
      ++i;
    const Pose2D local = relativePose(pose, {path_[i].x, path_[i].y, 0.0});
    const double alpha = std::atan2(local.y, local.x);
    if (std::abs(alpha) > params_.rotate_to_heading_angle) {
      target.w = turnRate(alpha);
    } else {
      const double l2 = std::max(local.x * local.x + local.y * local.y, 1e-6);
      const double curvature = 2.0 * local.y / l2;
      const double clearance = costmap_.distanceAt(pose.x, pose.y) - costmap_.inscribedRadius();
      const double obstacle_scale =
          std::clamp(clearance / params_.slowdown_distance, params_.min_speed_scale, 1.0);
      double v = params_.max_vel_x * obstacle_scale;
      v = std::min(v, std::max(0.05, goal_dist));
      if (std::abs(curvature) * v > params_.max_vel_theta)
        v = params_.max_vel_theta / std::abs(curvature);
      target = {v, v * curvature};
    }
  }
  Twist cmd = safe(pose, limit(target, dt), dt);
  // A turn on the spot that is blocked one way may be free the other way round.
  if (cmd.v == 0.0 && cmd.w == 0.0 && target.v == 0.0 && target.w != 0.0)
    cmd = safe(pose, limit({0.0, -target.w}, dt), dt);
  if (cmd.v == 0.0 && cmd.w == 0.0 && (target.v != 0.0 || target.w != 0.0))
    out.status = ControlStatus::kBlocked;
  last_ = cmd;
  out.cmd = cmd;
  return out;
}

}  // namespace nav
}  // namespace leader_follower
