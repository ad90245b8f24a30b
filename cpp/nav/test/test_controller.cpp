#include <gtest/gtest.h>

#include <cmath>

#include "box_map.hpp"
#include "leader_follower/nav/controller.hpp"
#include "leader_follower/nav/motion_check.hpp"
#include "leader_follower/nav/ompl_planner.hpp"
#include "leader_follower/nav/unicycle.hpp"

namespace leader_follower {
namespace nav {
namespace {

const std::string kHouse = std::string(LF_SOURCE_DIR) + "/maps/small_house.yaml";

struct DriveResult {
  Pose2D pose;
  bool reached = false;
  double max_v = 0.0, max_w = 0.0, max_dv = 0.0, max_tracking = 0.0;
  bool collided = false;
};

DriveResult drive(const Costmap& costmap, const ControllerParams& params, const Path& path,
                  Pose2D pose, double goal_yaw, double seconds) {
  Controller controller(costmap, params);
  controller.setPlan(path, goal_yaw);
  const double dt = 0.1;
  DriveResult run;
  Twist last;
  for (double t = 0.0; t < seconds; t += dt) {
    const ControlOutput out = controller.compute(pose, dt);
    if (out.status == ControlStatus::kReached) {
      run.reached = true;
      break;
    }
    run.max_v = std::max(run.max_v, std::abs(out.cmd.v));
    run.max_w = std::max(run.max_w, std::abs(out.cmd.w));
    run.max_dv = std::max(run.max_dv, std::abs(out.cmd.v - last.v) / dt);
    run.max_tracking = std::max(run.max_tracking, out.tracking_error);
    last = out.cmd;
    pose = integrateUnicycle(pose, out.cmd, dt);
    run.collided = run.collided || costmap.footprintCollides(pose);
  }
  run.pose = pose;
  return run;
}

TEST(Controller, BringsAUnicycleToTheGoalWithinToleranceAndLimits) {
  const Costmap costmap(loadOccupancyMap(kHouse), {});
  OmplPlanner planner(costmap, {});
  ControllerParams params;
  params.max_vel_x = 0.2;  // a slow leader
  const Pose2D start{2.0, 2.5, M_PI};
  const Point2D goal{-3.0, 1.0};
  const PlanResult plan = planner.plan({start.x, start.y}, goal);
  ASSERT_TRUE(plan.ok) << plan.error;
  const DriveResult run = drive(costmap, params, plan.path, start, M_PI / 2, 120.0);
  ASSERT_TRUE(run.reached);
  EXPECT_LE(std::hypot(run.pose.x - goal.x, run.pose.y - goal.y), params.xy_goal_tolerance);
  EXPECT_LE(std::abs(normalizeAngle(run.pose.theta - M_PI / 2)), params.yaw_goal_tolerance);
  EXPECT_LE(run.max_v, 0.2 + 1e-9);
  EXPECT_LE(run.max_w, params.max_vel_theta + 1e-9);
  EXPECT_LE(run.max_dv, params.acc_lim_x + 1e-6);
  EXPECT_LT(run.max_tracking, 0.25);
  EXPECT_FALSE(run.collided);
}

TEST(Controller, StopsBeforeALaserObstacleOnThePath) {
  Costmap costmap(loadOccupancyMap(kHouse), {});
  const Path path = resamplePath({{0.0, 0.0}, {2.0, 0.0}}, 0.05);
  // A wall of laser hits across the path at x = 1.0 (another robot standing there).
  std::vector<Costmap::Beam> beams;
  for (double y = -0.3; y <= 0.3; y += 0.02) beams.push_back({{1.0, y}, true});
  costmap.updateLaser({-0.5, 0.0}, beams);
  const DriveResult run = drive(costmap, ControllerParams(), path, {0.0, 0.0, 0.0}, 0.0, 20.0);
  EXPECT_FALSE(run.reached);
  EXPECT_FALSE(run.collided);
  EXPECT_LT(run.pose.x + 0.077, 1.0);  // the front edge stays short of the obstacle
  EXPECT_GT(run.pose.x, 0.6);          // but it got reasonably close
}

TEST(Controller, SlowsNearObstacles) {
  const Costmap costmap(loadOccupancyMap(kHouse), {});
  ControllerParams params;
  Controller open_space(costmap, params), near_wall(costmap, params);
  // A point with much clearance and one with little, both heading along +x.
  Pose2D far{0.0, 0.0, 0.0};
  ASSERT_GT(costmap.distanceAt(far.x, far.y), 0.7);
  Pose2D close = far;
  while (costmap.distanceAt(close.x, close.y) > 0.3) close.y += 0.01;
  for (auto* c : {&open_space, &near_wall}) c->resetVelocity({0.26, 0.0});
  open_space.setPlan(resamplePath({{far.x, far.y}, {far.x + 0.5, far.y}}, 0.05), 0.0);
  near_wall.setPlan(resamplePath({{close.x, close.y}, {close.x + 0.5, close.y}}, 0.05), 0.0);
  const double v_open = open_space.compute(far, 1.0).cmd.v;
  const double v_near = near_wall.compute(close, 1.0).cmd.v;
  EXPECT_GT(v_open, 0.2);
  EXPECT_LT(v_near, 0.8 * v_open);
}

TEST(Controller, EveryArcLeavesRoomToStopTurning) {
  // Along the west wall, the plan turning sharply east: the rear corner swings towards the
  // wall, and a stop anywhere on the arc still turns through w^2 / (2 acc_lim_theta).
  const Costmap costmap(test::boxMap(), {});
  const MotionCheck check(costmap);
  ControllerParams params;
  const double dt = 0.1;
  int arcs = 0;
  for (double x = 0.24; x <= 0.36; x += 0.02) {
    for (double leg : {0.1, 0.3, 0.6}) {
      Controller controller(costmap, params);
      controller.setPlan(resamplePath({{x, 1.0}, {x, 1.0 + leg}, {2.0, 1.0 + leg}}, 0.05), 0.0);
      Pose2D pose{x, 1.0, M_PI / 2};
      if (costmap.footprintCollides(pose, false)) continue;
      for (double t = 0.0; t < 30.0; t += dt) {
        const ControlOutput out = controller.compute(pose, dt);
        if (out.status == ControlStatus::kReached) break;
        const double brake = out.cmd.w * out.cmd.w / (2.0 * params.acc_lim_theta);
        if (out.cmd.v != 0.0 && brake > 0.02) {
          ++arcs;
          EXPECT_TRUE(check.turnFree(pose, std::copysign(brake, out.cmd.w)))
              << "x " << x << " leg " << leg << " t " << t;
        }
        pose = integrateUnicycle(pose, out.cmd, dt);
        ASSERT_FALSE(costmap.footprintCollides(pose, false)) << "x " << x << " t " << t;
      }
    }
  }
  EXPECT_GT(arcs, 10);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
