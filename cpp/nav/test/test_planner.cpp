#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "leader_follower/nav/grid_planner.hpp"
#include "leader_follower/nav/ompl_planner.hpp"

namespace leader_follower {
namespace nav {
namespace {

const std::string kHouse = std::string(LF_SOURCE_DIR) + "/maps/small_house.yaml";

class SmallHouse : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { costmap_ = new Costmap(loadOccupancyMap(kHouse), {}); }
  static void TearDownTestSuite() { delete costmap_; }
  static Costmap* costmap_;
};
Costmap* SmallHouse::costmap_ = nullptr;

// Every point of the path and every step between points keeps the footprint's
// circumscribed circle clear of obstacles, so no heading of the robot collides.
void expectCollisionFree(const Costmap& costmap, const Path& path) {
  for (size_t i = 0; i + 1 < path.size(); ++i)
    for (int k = 0; k <= 10; ++k) {
      const double t = k / 10.0;
      const double x = path[i].x + t * (path[i + 1].x - path[i].x);
      const double y = path[i].y + t * (path[i + 1].y - path[i].y);
      for (double theta = -M_PI; theta < M_PI; theta += M_PI / 4)
        ASSERT_FALSE(costmap.footprintCollides({x, y, theta})) << "at " << x << ", " << y;
    }
}

TEST_F(SmallHouse, HundredRandomReachablePairsAllGetACollisionFreePath) {
  // OMPL samples at random; a fixed seed makes the roadmap, and so this test, repeatable.
  ompl::RNG::setSeed(1);
  OmplPlanner planner(*costmap_, {});
  GridPlanner grid(*costmap_, planner.clearance());
  const std::vector<int> labels = grid.componentLabels();
  // The largest component is the house; its cells are the reachable ones.
  std::vector<int> sizes;
  for (int l : labels)
    if (l >= 0) {
      if (static_cast<int>(sizes.size()) <= l) sizes.resize(l + 1, 0);
      ++sizes[l];
    }
  const int house = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  std::vector<int> cells;
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == house) cells.push_back(static_cast<int>(i));
  ASSERT_GT(cells.size(), 10000u);
  std::mt19937 rng(42);
  std::uniform_int_distribution<size_t> pick(0, cells.size() - 1);
  const int w = costmap_->width();
  for (int trial = 0; trial < 100; ++trial) {
    Point2D s, g;
    const int gc = cells[pick(rng)], sc = cells[pick(rng)];
    costmap_->cellToWorld(sc % w, sc / w, &s.x, &s.y);
    costmap_->cellToWorld(gc % w, gc / w, &g.x, &g.y);
    const PlanResult result = planner.plan(s, g);
    ASSERT_TRUE(result.ok) << "trial " << trial << ": " << result.error;
    EXPECT_NEAR(result.path.front().x, s.x, 1e-9);
    EXPECT_NEAR(result.path.back().y, g.y, 1e-9);
    expectCollisionFree(*costmap_, result.path);
    const Path optimum = grid.plan(s, g);
    ASSERT_FALSE(optimum.empty());
    // Any-angle shortcuts beat the 8-connected grid; 1.25 leaves room for randomness.
    EXPECT_LE(result.length, 1.25 * pathLength(optimum) + 0.1) << "trial " << trial;
  }
}

TEST_F(SmallHouse, EnclosedGoalAnswersNoPathWithinOneSecond) {
  OccupancyMap map = loadOccupancyMap(kHouse);
  // A closed square wall, 1.5 m wide, around a free point in the living area.
  int cx = 0, cy = 0;
  ASSERT_TRUE(map.worldToCell(0.0, 0.0, &cx, &cy));
  for (int i = -15; i <= 15; ++i) {
    map.data[(cy - 15) * map.width + cx + i] = map.data[(cy + 15) * map.width + cx + i] = 100;
    map.data[(cy + i) * map.width + cx - 15] = map.data[(cy + i) * map.width + cx + 15] = 100;
  }
  const Costmap costmap(map, {});
  OmplPlanner planner(costmap, {});
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult result = planner.plan({2.0, 2.5}, {0.0, 0.0});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("no path"), std::string::npos) << result.error;
  EXPECT_LT(seconds, 1.0);
}

TEST_F(SmallHouse, GoalsThatCannotBeServedSayWhy) {
  OmplPlanner planner(*costmap_, {});
  EXPECT_EQ(planner.plan({0.0, 0.0}, {40.0, 0.0}).error, "goal is outside the map");
  int cx = 0, cy = 0;
  double wx = 0, wy = 0;
  bool found = false;
  for (cy = 0; cy < costmap_->height() && !found; ++cy)
    for (cx = 0; cx < costmap_->width() && !found; ++cx)
      if (costmap_->isStaticObstacle(cx, cy) && !costmap_->isUnknown(cx, cy)) {
        costmap_->cellToWorld(cx, cy, &wx, &wy);
        found = true;
      }
  ASSERT_TRUE(found);
  EXPECT_EQ(planner.plan({0.0, 0.0}, {wx, wy}).error, "goal is in an obstacle");
  EXPECT_EQ(planner.plan({0.0, 0.0}, {-12.0, -12.0}).error, "goal is in unknown space");
}

// A bookstore aisle between shelves, its centre 0.35-0.40 m from them: valid states (0.32 m
// of clearance) are a cell or two wide, where roadmap milestones and RRT samples seldom
// land. Short ways along it, from spots nearer the shelves than plan_clearance, keep to it
// whatever roadmap was drawn: no loop back round a milestone, no way round the shelf.
TEST(BookstoreAisle, ShortWaysKeepToTheAisleWithAnyRoadmap) {
  const Costmap costmap(loadOccupancyMap(std::string(LF_SOURCE_DIR) + "/maps/bookstore.yaml"), {});
  struct Way {
    Point2D start, goal;
    double max_ratio;  // of the plan's length to the straight line's
  };
  const std::vector<Way> ways = {
      {{-5.0, 3.86}, {-5.16, 3.7}, 1.05},   // a hop that keeps the circumscribed radius
      {{1.96, -5.48}, {1.85, -5.13}, 1.9},  // round the shelf's corner, which the line cuts
      {{1.93, -5.56}, {1.84, -5.2}, 1.4},
      {{1.93, -5.56}, {1.87, -4.51}, 1.25}};
  for (unsigned seed = 1; seed <= 10; ++seed) {
    ompl::RNG::setSeed(seed);
    OmplPlanner planner(costmap, {});
    for (const Way& way : ways) {
      const PlanResult r = planner.plan(way.start, way.goal);
      ASSERT_TRUE(r.ok) << r.error;
      const double straight = std::hypot(way.goal.x - way.start.x, way.goal.y - way.start.y);
      EXPECT_LE(r.length, way.max_ratio * straight)
          << "roadmap seed " << seed << ", from " << way.start.x << ", " << way.start.y;
    }
  }
}

TEST(ResamplePath, KeepsEndsAndSpacing) {
  const Path path = resamplePath({{0, 0}, {1, 0}, {1, 0.52}}, 0.1);
  EXPECT_NEAR(pathLength(path), 1.52, 1e-9);
  EXPECT_NEAR(path.back().y, 0.52, 1e-12);
  for (size_t i = 1; i + 1 < path.size(); ++i)
    EXPECT_LE(std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y), 0.1 + 1e-9);
  EXPECT_EQ(path.size(), 17u);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
