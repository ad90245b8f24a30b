#include "leader_follower/nav/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "leader_follower/nav/unicycle.hpp"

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
    : costmap_(costmap), check_(costmap), params_(params) {}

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
  target.v = std::clamp(target.v, std::min(0.0, params_.min_vel_x), params_.max_vel_x);
  target.w = std::clamp(target.w, -params_.max_vel_theta, params_.max_vel_theta);
  return {approach(last_.v, target.v, params_.acc_lim_x * dt),
          approach(last_.w, target.w, params_.acc_lim_theta * dt)};
}

bool Controller::canStop(const Pose2D& pose, const Twist& cmd, double dt) const {
  // Braking, the robot stops driving at once but still turns through w^2 / (2 acc_lim_theta)
  // on the spot: wherever the arc is cut short (a cancelled goal, a blocked next step), that
  // sweep must be clear too. Checked from one period on, as every later command is.
  const double brake = cmd.w * cmd.w / (2.0 * params_.acc_lim_theta);
  if (brake < 0.02) return true;
  const Pose2D next = integrateUnicycle(pose, cmd, dt);
  return check_.turnFree(pose, std::copysign(brake, cmd.w)) &&
         check_.turnFree(next, std::copysign(brake, cmd.w));
}

Twist Controller::safe(const Pose2D& pose, const Twist& cmd, double dt) const {
  for (double scale : {1.0, 0.5, 0.25, 0.1}) {
    const Twist scaled{cmd.v * scale, cmd.w * scale};
    if (check_.rolloutFree(pose, scaled, params_.sim_time) && canStop(pose, scaled, dt))
      return scaled;
  }
  return {0.0, 0.0};
}

Twist Controller::turn(const Pose2D& pose, double angle, double dt) const {
  for (double a : {angle, angle - std::copysign(2.0 * M_PI, angle)}) {
    if (!check_.turnFree(pose, a)) continue;
    const Twist cmd = limit({0.0, turnRate(a)}, dt);
    // Still turning the old way while it brakes: that part must be clear as well.
    if (cmd.w * a >= 0.0 || check_.rolloutFree(pose, cmd, params_.sim_time)) return cmd;
  }
  return {0.0, 0.0};
}

Twist Controller::escape(const Pose2D& pose, const Point2D& target, double dt) const {
  const int nv = std::max(2, params_.vx_samples), nw = std::max(1, params_.vth_samples);
  const double min_v = std::min(0.0, params_.min_vel_x);
  Twist best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < nv; ++i) {
    const double v = min_v + (params_.max_vel_x - min_v) * i / (nv - 1);
    if (std::abs(v) < 0.02) continue;  // turns on the spot are turn()'s, with the whole sweep
    for (int j = 0; j < nw; ++j) {
      const double w =
          nw == 1 ? 0.0 : params_.max_vel_theta * (-1.0 + 2.0 * j / static_cast<double>(nw - 1));
      const Twist candidate = limit({v, w}, dt);
      if (std::abs(candidate.v) < 1e-3 || !check_.rolloutFree(pose, candidate, params_.sim_time) ||
          !canStop(pose, candidate, dt))
        continue;
      const Pose2D end = integrateUnicycle(pose, candidate, params_.sim_time);
      const Pose2D local = relativePose(end, {target.x, target.y, 0.0});
      const double clearance = costmap_.distanceAt(end.x, end.y) - costmap_.inscribedRadius();
      const double cost = std::hypot(local.x, local.y) +
                          0.2 * std::abs(std::atan2(local.y, local.x)) +
                          0.5 * std::max(0.0, params_.slowdown_distance - clearance) +
                          (candidate.v < 0.0 ? 0.05 : 0.0) +
                          // Reversing the last motion costs more, so that the samples do not
                          // dither between forward and back while the robot gets out.
                          (candidate.v * last_.v < 0.0 ? 0.3 : 0.0);
      if (cost < best_cost) best_cost = cost, best = candidate;
    }
  }
  return best;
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
  // Clear at least through the angle it needs to stop, and a margin.
  const double stop = cmd.w * cmd.w / (2.0 * params_.acc_lim_theta) + std::abs(cmd.w) * dt + 0.1;
  if (!check_.turnFree(pose, std::copysign(stop, cmd.w))) cmd = {0.0, 0.0};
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
  if (goal_dist <= params_.xy_goal_tolerance)
    xy_reached_ = true;
  else if (!params_.latch_xy_goal_tolerance)
    xy_reached_ = false;

  Twist target;
  Point2D aim = goal;
  bool in_place = false;  // a turn on the spot through turn_angle
  double turn_angle = 0.0;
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
    in_place = std::abs(err) > 0.5 * params_.yaw_goal_tolerance;
    turn_angle = err;
  } else {
    const double lookahead = std::clamp(last_.v * params_.lookahead_time,
                                        params_.min_lookahead_dist, params_.max_lookahead_dist);
    size_t i = progress_;
    while (i + 1 < path_.size() && std::hypot(path_[i].x - pose.x, path_[i].y - pose.y) < lookahead)
      ++i;
    aim = path_[i];
    const Pose2D local = relativePose(pose, {aim.x, aim.y, 0.0});
    const double alpha = std::atan2(local.y, local.x);
    if (std::abs(alpha) > params_.rotate_to_heading_angle) {
      in_place = true;
      turn_angle = alpha;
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
  Twist cmd;
  if (in_place) {
    cmd = turn(pose, turn_angle, dt);
  } else {
    cmd = safe(pose, limit(target, dt), dt);
  }
  const bool wanted = in_place || target.v != 0.0 || target.w != 0.0;
  // Neither the turn nor the plan's arc is clear: arc or back out instead.
  if (wanted && cmd.v == 0.0 && cmd.w == 0.0 && !xy_reached_) cmd = escape(pose, aim, dt);
  if (wanted && cmd.v == 0.0 && cmd.w == 0.0) out.status = ControlStatus::kBlocked;
  last_ = cmd;
  out.cmd = cmd;
  return out;
}

}  // namespace nav
}  // namespace leader_follower
