#include <gtest/gtest.h>

#include <cmath>

#include "box_map.hpp"
#include "leader_follower/nav/costmap.hpp"

namespace leader_follower {
namespace nav {
namespace {

using test::boxMap;

TEST(Costmap, RadiiComeFromTheWaffleFootprint) {
  EXPECT_NEAR(inscribedRadius(waffleFootprint()), 0.077, 1e-9);
  EXPECT_NEAR(circumscribedRadius(waffleFootprint()), std::hypot(0.205, 0.145), 1e-9);
}

TEST(Costmap, InflationFollowsCostmap2dFormula) {
  CostmapParams params;
  params.inflation_radius = 0.6;
  params.cost_scaling_factor = 3.0;
  const Costmap costmap(boxMap(), params);
  EXPECT_EQ(costmap.cost(0, 40), Costmap::kLethal);
  EXPECT_EQ(costmap.cost(1, 40), Costmap::kInscribed);  // 0.05 m < inscribed 0.077 m
  const double d = 6 * 0.05;
  const int expected = static_cast<int>(252 * std::exp(-3.0 * (d - costmap.inscribedRadius())));
  EXPECT_NEAR(costmap.cost(6, 40), expected, 1);
  EXPECT_EQ(costmap.cost(40, 40), 0);  // 1.95 m from every wall, beyond inflation_radius
  for (int cx = 2; cx < 13; ++cx) EXPECT_GE(costmap.cost(cx, 40), costmap.cost(cx + 1, 40));
}

TEST(Costmap, LaserObstaclesAreMarkedInflatedAndClearedAgain) {
  Costmap costmap(boxMap(), CostmapParams());
  const Point2D origin{1.0, 2.0};
  costmap.updateLaser(origin, {{{3.0, 2.0}, true}});
  int cx = 0, cy = 0;
  costmap.worldToCell(3.0, 2.0, &cx, &cy);
  EXPECT_TRUE(costmap.isLaserObstacle(cx, cy));
  EXPECT_EQ(costmap.costAt(3.0, 2.0), Costmap::kLethal);
  EXPECT_GT(costmap.costAt(2.8, 2.0), 100);
  EXPECT_TRUE(costmap.footprintCollides({2.95, 2.0, 0.0}));
  // The obstacle moved away: a ray through its cell to a farther hit clears it.
  costmap.updateLaser(origin, {{{3.5, 2.0}, true}});
  EXPECT_FALSE(costmap.isLaserObstacle(cx, cy));
  EXPECT_LT(costmap.costAt(3.0, 2.0), 100);  // now 0.5 m from the obstacle at 3.5 m
  EXPECT_LT(costmap.costAt(2.8, 2.0), 100);
  costmap.clearLaserObstacles();
  EXPECT_EQ(costmap.laserObstacleCount(), 0u);
  EXPECT_EQ(costmap.costAt(2.0, 2.0), 0);
}

TEST(Costmap, RecoveryClearingKeepsObstaclesNearTheRobot) {
  Costmap costmap(boxMap(), CostmapParams());
  costmap.updateLaser({1.0, 2.0}, {{{1.5, 2.0}, true}, {{1.0, 3.5}, true}});
  ASSERT_EQ(costmap.laserObstacleCount(), 2u);
  costmap.clearLaserObstacles({1.0, 2.0}, 1.0);
  EXPECT_EQ(costmap.laserObstacleCount(), 1u);
  EXPECT_EQ(costmap.costAt(1.5, 2.0), Costmap::kLethal);
  EXPECT_LT(costmap.costAt(1.0, 3.5), Costmap::kLethal);
}

TEST(Costmap, HitsBeyondObstacleRangeOnlyClear) {
  CostmapParams params;
  params.obstacle_range = 1.0;
  Costmap costmap(boxMap(), params);
  costmap.updateLaser({0.5, 2.0}, {{{2.0, 2.0}, true}});
  EXPECT_EQ(costmap.laserObstacleCount(), 0u);
}

TEST(Costmap, FootprintCollidesNearWallsOnlyWhenItTouches) {
  const Costmap costmap(boxMap(), CostmapParams());
  // Rear edge 0.205 m behind the centre; the wall's cell ends at x = 0.05.
  EXPECT_TRUE(costmap.footprintCollides({0.2, 2.0, 0.0}));
  EXPECT_FALSE(costmap.footprintCollides({0.32, 2.0, 0.0}));
  EXPECT_FALSE(costmap.footprintCollides({0.2, 2.0, M_PI}));  // front edge only 0.077 m
}

TEST(Costmap, OccupancyDataUsesTheCostmap2dTranslation) {
  const Costmap costmap(boxMap(), CostmapParams());
  const std::vector<int8_t> data = costmap.toOccupancyData();
  EXPECT_EQ(data[40 * 80 + 0], 100);
  EXPECT_EQ(data[40 * 80 + 1], 99);
  EXPECT_EQ(data[40 * 80 + 40], 0);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
