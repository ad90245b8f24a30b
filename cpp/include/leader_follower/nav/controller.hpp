#pragma once

#include "leader_follower/nav/costmap.hpp"
#include "leader_follower/nav/local_planner.hpp"
#include "leader_follower/nav/motion_check.hpp"
#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace nav {

// Names as in dwa_local_planner (DWAPlannerROS/...) where one exists.
struct ControllerParams {
  double max_vel_x = world::waffle::kMaxLinearSpeed;  // m/s
  double min_vel_x = -0.1;                            // m/s, < 0: backing out at up to this speed
  double max_vel_theta = world::waffle::kMaxAngularSpeed;  // rad/s
  double min_in_place_vel_theta = 0.3;                     // rad/s, slowest useful turn on the spot
  double acc_lim_x = 2.5;                                  // m/s^2
  double acc_lim_theta = 3.2;                              // rad/s^2
  double xy_goal_tolerance = 0.10;                         // m
  double yaw_goal_tolerance = 0.17;                        // rad
  bool latch_xy_goal_tolerance = true;   // once within xy_goal_tolerance, only turn
  double lookahead_time = 1.5;           // s, lookahead distance = speed * lookahead_time ...
  double min_lookahead_dist = 0.25;      // m ... clamped to these bounds
  double max_lookahead_dist = 0.6;       // m
  double rotate_to_heading_angle = 0.8;  // rad, larger heading errors turn on the spot
  double slowdown_distance = 0.4;        // m beyond the inscribed radius where slowing starts
  double min_speed_scale = 0.3;          // fraction of max_vel_x kept right next to obstacles
  double sim_time = 1.0;                 // s the command is simulated ahead for collisions
  int vx_samples = 5;                    // speeds sampled when the plan's command is blocked
  int vth_samples = 9;                   // turn rates sampled when it is blocked
};

// Regulated pure pursuit on the global plan: turns on the spot towards the plan when the
// heading error is large, slows with curvature, near obstacles and at the goal, keeps the
// velocity and acceleration limits, and only sends a command whose footprint stays clear of
// the costmap's obstacles (static and laser) and of the latest scan for sim_time. A turn on
// the spot starts only when the footprint swept through the whole turn is clear (one way
// round or the other); when it is not, or the plan's command is blocked, DWA-style samples
// of arcs and backing-out motions are rolled out and the clear one that brings the robot
// closest to the plan's lookahead point, facing it, is sent.
class Controller : public LocalPlanner {
 public:
  Controller(const Costmap& costmap, const ControllerParams& params);

  void setPlan(const Path& path, double goal_yaw) override;
  void resetVelocity(const Twist& current = {}) override { last_ = current; }
  ControlOutput compute(const Pose2D& pose, double dt) override;
  Twist stop(double dt) override {
    last_ = limit({0.0, 0.0}, dt);
    return last_;
  }
  Twist rotate(const Pose2D& pose, double w, double dt) override;
  size_t progress() const override { return progress_; }
  const Twist& lastCommand() const override { return last_; }
  double maxRotationalVelocity() const override { return params_.max_vel_theta; }
  double simTime() const override { return params_.sim_time; }
  const ControllerParams& params() const { return params_; }

 private:
  double updateProgress(const Pose2D& pose);
  Twist limit(Twist target, double dt) const;
  double turnRate(double error) const;
  bool canStop(const Pose2D& pose, const Twist& cmd, double dt) const;
  Twist safe(const Pose2D& pose, const Twist& cmd, double dt) const;
  // A turn on the spot through `angle` (signed), or the long way round; zero when neither
  // sweeps clear.
  Twist turn(const Pose2D& pose, double angle, double dt) const;
  // The best clear sampled arc or backing-out motion towards `target`; zero when none.
  Twist escape(const Pose2D& pose, const Point2D& target, double dt) const;

  const Costmap& costmap_;
  MotionCheck check_;
  ControllerParams params_;
  Path path_;
  double goal_yaw_ = 0.0;
  size_t progress_ = 0;
  bool xy_reached_ = false;
  Twist last_;
};

}  // namespace nav
}  // namespace leader_follower
