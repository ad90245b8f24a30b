#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "box_map.hpp"
#include "leader_follower/nav/costmap.hpp"
#include "leader_follower/nav/ompl_planner.hpp"

// The costmap_2d obstacle layer's clearing: a robot seen by the laser is marked, and once it
// has moved on the cells it left must become free again, above all the ones another robot
// then drives over (the follower on the leader's trail).

namespace leader_follower {
namespace nav {
namespace {

using test::boxMap;

constexpr double kLaserX = -0.064;  // base_scan in base_footprint (Waffle)
constexpr double kRangeMin = 0.12, kRangeMax = 3.5;
// Where the scans of most cases are taken, and where the robot they see stands first.
constexpr Pose2D kObserver{0.8, 2.0, 0.0};
constexpr Point2D kOther{1.8, 2.0};

// Distance along the ray (o, direction d) to the axis-aligned box [lo, hi], or infinity.
double rayBox(const Point2D& o, const Point2D& d, const Point2D& lo, const Point2D& hi) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  const double os[2] = {o.x, o.y}, ds[2] = {d.x, d.y}, los[2] = {lo.x, lo.y}, his[2] = {hi.x, hi.y};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(ds[a]) < 1e-12) {
      if (os[a] < los[a] || os[a] > his[a]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (los[a] - os[a]) / ds[a], tb = (his[a] - os[a]) / ds[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
  }
  return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
}

// A 360-beam scan, as the node builds it, from a robot at `robot` in the box with another
// robot (a 0.3 m square) centred at `other`.
std::vector<Costmap::Beam> scan(const Pose2D& robot, const Point2D& other, Point2D* origin) {
  *origin = {robot.x + kLaserX * std::cos(robot.theta), robot.y + kLaserX * std::sin(robot.theta)};
  std::vector<Costmap::Beam> beams;
  for (int i = 0; i < 360; ++i) {
    const double a = i * M_PI / 180.0;
    const Point2D d{std::cos(a), std::sin(a)};
    // The walls' inner faces, seen from inside the box.
    const double wall = std::min((d.x > 0 ? 3.95 - origin->x : origin->x - 0.05) / std::abs(d.x),
                                 (d.y > 0 ? 3.95 - origin->y : origin->y - 0.05) / std::abs(d.y));
    const double r = std::min(wall, rayBox(*origin, d, {other.x - 0.15, other.y - 0.15},
                                           {other.x + 0.15, other.y + 0.15}));
    if (r < kRangeMin) continue;
    const bool hit = r < kRangeMax;
    const double length = hit ? r : kRangeMax;
    beams.push_back({{origin->x + length * d.x, origin->y + length * d.y}, hit});
  }
  return beams;
}

// Feeds the costmap the scan of `robot` seeing the other robot at `other`.
void scanFrom(Costmap* costmap, const Pose2D& robot, const Point2D& other) {
  Point2D origin;
  const std::vector<Costmap::Beam> beams = scan(robot, other, &origin);
  costmap->updateLaser(robot, origin, beams);
}

int marksNear(const Costmap& costmap, const Point2D& p, double radius) {
  int n = 0;
  for (int cy = 0; cy < costmap.height(); ++cy)
    for (int cx = 0; cx < costmap.width(); ++cx) {
      double x = 0, y = 0;
      costmap.cellToWorld(cx, cy, &x, &y);
      if (costmap.isLaserObstacle(cx, cy) && std::hypot(x - p.x, y - p.y) <= radius) ++n;
    }
  return n;
}

TEST(CostmapClearing, AMarkedRobotThatMovesAwayIsClearedByLaterScans) {
  Costmap costmap(boxMap(), CostmapParams());
  const Point2D after{3.0, 3.2};
  scanFrom(&costmap, kObserver, kOther);
  ASSERT_GT(marksNear(costmap, kOther, 0.3), 0);
  scanFrom(&costmap, kObserver, after);
  EXPECT_EQ(marksNear(costmap, kOther, 0.3), 0);
  EXPECT_GT(marksNear(costmap, after, 0.3), 0);
  EXPECT_GT(costmap.distanceAt(kOther.x, kOther.y), 0.5);
}

TEST(CostmapClearing, WithoutClearingAMovedRobotStaysMarked) {
  CostmapParams params;
  params.clearing = false;
  Costmap costmap(boxMap(), params);
  scanFrom(&costmap, kObserver, kOther);
  scanFrom(&costmap, kObserver, {3.0, 3.2});
  EXPECT_GT(marksNear(costmap, kOther, 0.3), 0);
}

TEST(CostmapClearing, WithoutMarkingHitsOnlyClear) {
  CostmapParams params;
  params.marking = false;
  Costmap costmap(boxMap(), params);
  scanFrom(&costmap, kObserver, kOther);
  EXPECT_EQ(costmap.laserObstacleCount(), 0u);
}

// Marks the other robot's rear face as seen from (0.8, 2.0) while it stood at (1.8, 2.0),
// then puts the robot where the other one stood, with a scan that raytraces nothing (every
// beam closer than range_min, or none at all): only footprint clearing can free its cells.
TEST(CostmapClearing, FootprintClearingFreesTheCellsUnderTheRobot) {
  for (const bool enabled : {true, false}) {
    CostmapParams params;
    params.footprint_clearing_enabled = enabled;
    Costmap costmap(boxMap(), params);
    scanFrom(&costmap, kObserver, kOther);
    ASSERT_GT(marksNear(costmap, kOther, 0.3), 0);
    const Pose2D on_trail{1.75, 2.0, 0.0};
    ASSERT_TRUE(costmap.footprintCollides(on_trail, false));
    costmap.updateLaser(on_trail, {on_trail.x + kLaserX, on_trail.y}, {});
    EXPECT_EQ(costmap.footprintCollides(on_trail, false), !enabled) << "enabled " << enabled;
  }
}

// The follower drives along the leader's trail, scanning every 5 cm, with the leader 1 m
// ahead: every cell the leader's rear face was marked in is free when the follower gets
// there, so the footprint never stands in an obstacle.
TEST(CostmapClearing, TheFollowerOnTheLeadersTrailNeverStandsInAnObstacle) {
  Costmap costmap(boxMap(), CostmapParams());
  for (double x = 0.6; x <= 2.4; x += 0.05) {
    const Pose2D follower{x, 2.0, 0.0};
    scanFrom(&costmap, follower, {x + 1.0, 2.0});
    ASSERT_FALSE(costmap.footprintCollides(follower, false)) << "at x " << x;
    EXPECT_GT(costmap.distanceAt(x, 2.0), costmap.inscribedRadius()) << "at x " << x;
  }
}

// move_base never treats the robot's own cells as obstacles for the start: marks left under
// the footprint (footprint clearing off) do not stop the planner.
TEST(CostmapClearing, AStartInsideCellsMarkedUnderTheFootprintPlans) {
  ompl::RNG::setSeed(1);
  CostmapParams params;
  params.footprint_clearing_enabled = false;
  Costmap costmap(boxMap(), params);
  scanFrom(&costmap, kObserver, kOther);
  // Marks on both sides of the start, as a scan from a shifted pose estimate would leave.
  costmap.updateLaser({2.0, 2.0}, {{{1.62, 2.0}, true}, {{1.68, 2.06}, true}});
  const Point2D start{1.66, 2.0};
  ASSERT_LE(costmap.distanceAt(start.x, start.y), costmap.inscribedRadius());
  PlannerParams planner_params;
  planner_params.roadmap_milestones = 200;
  OmplPlanner planner(costmap, planner_params);
  const PlanResult result = planner.plan(start, {3.2, 3.2});
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_NEAR(result.path.front().x, start.x, 1e-9);
  EXPECT_NEAR(result.path.back().x, 3.2, 1e-9);
  // A start in the static map's walls is still refused.
  EXPECT_FALSE(planner.plan({0.06, 2.0}, {3.2, 3.2}).ok);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
