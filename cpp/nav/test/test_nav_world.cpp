#include <gtest/gtest.h>

#include <cmath>

#include "leader_follower/nav/navigator.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace nav {
namespace {

const std::string kWorld = std::string(LF_SOURCE_DIR) + "/config/worlds/small_house.yaml";
const std::string kMap = std::string(LF_SOURCE_DIR) + "/maps/small_house.yaml";
constexpr double kLaserX = -0.064;  // base_scan in base_footprint
constexpr double kDt = 0.1;

void feedScan(Costmap* costmap, world::World* w, size_t robot) {
  const Pose2D pose = w->pose(robot);
  const Point2D origin{pose.x + kLaserX * std::cos(pose.theta),
                       pose.y + kLaserX * std::sin(pose.theta)};
  const world::LaserScan scan = w->scan(robot);
  std::vector<Costmap::Beam> beams;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (std::isnan(r) || r < scan.range_min) continue;
    const bool hit = std::isfinite(r) && r < scan.range_max;
    const double length = hit ? r : 3.5;
    const double a = pose.theta + scan.angle_min + i * scan.angle_increment;
    beams.push_back({{origin.x + length * std::cos(a), origin.y + length * std::sin(a)}, hit});
  }
  costmap->updateLaser(origin, beams);
}

// The controller drives a robot of the world simulator, with its own laser feeding the
// costmap, to a goal within tolerance and without touching anything.
TEST(NavigationInTheWorld, ControllerBringsTheSimulatedRobotToTheGoal) {
  auto w = world::World::fromFile(kWorld, 0);
  const size_t leader = static_cast<size_t>(w->robotIndex("leader"));
  Costmap costmap(loadOccupancyMap(kMap), {});
  ControllerParams controller;
  controller.max_vel_x = 0.18;
  Navigator navigator(&costmap, PlannerParams(), controller, NavigatorParams());
  const Pose2D goal{2.0, 2.5, M_PI};
  ASSERT_EQ(navigator.start(w->pose(leader), goal, w->time()), "");
  const int ticks = static_cast<int>(std::lround(kDt / w->dt()));
  NavStep step;
  double max_tracking = 0.0;
  while (navigator.active() && w->time() < 120.0) {
    if (w->scanDue(leader)) feedScan(&costmap, w.get(), leader);
    step = navigator.update(w->pose(leader), w->time(), kDt);
    max_tracking = std::max(max_tracking, step.tracking_error);
    w->setCommand(leader, step.cmd.v, step.cmd.w);
    w->step(ticks);
  }
  ASSERT_EQ(step.state, NavState::kSucceeded) << step.text;
  const Pose2D end = w->pose(leader);
  EXPECT_LE(std::hypot(end.x - goal.x, end.y - goal.y), controller.xy_goal_tolerance + 0.01);
  EXPECT_LE(std::abs(normalizeAngle(end.theta - goal.theta)), controller.yaw_goal_tolerance + 0.02);
  EXPECT_LT(max_tracking, 0.25);
  EXPECT_EQ(w->contactCount(), 0u);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
