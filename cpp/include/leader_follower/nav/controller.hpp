#pragma once

#include "leader_follower/nav/costmap.hpp"

namespace leader_follower {
namespace nav {

// Names as in the TurtleBot3 DWA configuration where one exists.
struct ControllerParams {
  double max_vel_x = 0.26;               // m/s
  double max_vel_theta = 1.82;           // rad/s
  double min_in_place_vel_theta = 0.3;   // rad/s, slowest useful turn on the spot
  double acc_lim_x = 2.5;                // m/s^2
  double acc_lim_theta = 3.2;            // rad/s^2
  double xy_goal_tolerance = 0.10;       // m
  double yaw_goal_tolerance = 0.17;      // rad
  double lookahead_time = 1.5;           // s, lookahead distance = speed * lookahead_time ...
  double min_lookahead_dist = 0.25;      // m ... clamped to these bounds
  double max_lookahead_dist = 0.6;       // m
  double rotate_to_heading_angle = 0.8;  // rad, larger heading errors turn on the spot
  double slowdown_distance = 0.4;        // m beyond the inscribed radius where slowing starts
  double min_speed_scale = 0.3;          // fraction of max_vel_x kept right next to obstacles
  double sim_time = 1.0;                 // s the command is simulated ahead for collisions
};

enum class ControlStatus { kFollowing, kRotatingToGoal, kReached, kBlocked };

struct ControlOutput {
  Twist cmd;
  ControlStatus status = ControlStatus::kFollowing;
  double tracking_error = 0.0;  // m from the robot to the plan
};

// Regulated pure pursuit on the global plan: turns on the spot towards the plan when the
// heading error is large, slows with curvature, near obstacles and at the goal, keeps the
// velocity and acceleration limits, and only sends a command whose footprint stays clear of
// the costmap's obstacles (static and laser) for sim_time.
class Controller {
 public:
  Controller(const Costmap& costmap, const ControllerParams& params);

  // A new plan; the last command is kept so that the robot does not stop between goals.
  void setPlan(const Path& path, double goal_yaw);
  // Forgets the last command (the robot is known to be at rest or at `v`).
  void resetVelocity(const Twist& current = {}) { last_ = current; }
  ControlOutput compute(const Pose2D& pose, double dt);
  // A turn on the spot at up to `w` within the limits; zero when it would collide.
  Twist rotate(const Pose2D& pose, double w, double dt);
  size_t progress() const { return progress_; }
  const ControllerParams& params() const { return params_; }
  const Twist& lastCommand() const { return last_; }

 private:
  double updateProgress(const Pose2D& pose);
  Twist limit(Twist target, double dt) const;
  double turnRate(double error) const;
  bool trajectoryFree(const Pose2D& pose, const Twist& cmd, double dt) const;
  Twist safe(const Pose2D& pose, const Twist& cmd, double dt) const;

  const Costmap& costmap_;
  ControllerParams params_;
  Path path_;
  double goal_yaw_ = 0.0;
  size_t progress_ = 0;
  bool xy_reached_ = false;
  Twist last_;
};

}  // namespace nav
}  // namespace leader_follower
