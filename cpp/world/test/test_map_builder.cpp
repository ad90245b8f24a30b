#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "leader_follower/world/map_builder.hpp"
#include "leader_follower/world/map_comparison.hpp"

namespace lf = leader_follower;
namespace lfw = leader_follower::world;

namespace {

const std::string kWorlds = std::string(LF_SOURCE_DIR) + "/config/worlds/";

lfw::MapComparison buildAndCompare(const std::string& world_file, double spacing) {
  auto world = lfw::World::fromFile(kWorlds + world_file, 0);
  const lf::Pose2D start = world->pose(0);
  lfw::MapBuilder builder(world->map());
  const size_t scans =
      lfw::buildMap(world.get(), 0, lfw::coverageRoute(world.get(), 0, spacing), &builder);
  EXPECT_GT(scans, 10u);
  EXPECT_DOUBLE_EQ(world->pose(0).x, start.x);  // the robot is put back
  return lfw::compareMaps(builder.result(), world->map(), start, world->config().unknown_is_solid);
}

TEST(MapBuilder, OneScanClearsTheRayAndMarksTheHit) {
  lf::OccupancyMap geometry;
  geometry.width = 40;
  geometry.height = 10;
  geometry.resolution = 0.1;
  lfw::MapBuilder builder(geometry);
  lfw::LaserScan scan;
  scan.range_max = 3.5;
  scan.ranges = {2.0f};
  for (int i = 0; i < 4; ++i) builder.integrate({0.55, 0.55, 0.0}, scan);
  const lf::OccupancyMap map = builder.result();
  EXPECT_EQ(map.at(5, 5), lf::OccupancyMap::kFree);
  EXPECT_EQ(map.at(20, 5), lf::OccupancyMap::kFree);
  EXPECT_EQ(map.at(25, 5), lf::OccupancyMap::kOccupied);  // 0.55 + 2.0 = 2.55 m
  EXPECT_EQ(map.at(26, 5), lf::OccupancyMap::kUnknown);
  EXPECT_EQ(map.at(10, 6), lf::OccupancyMap::kUnknown);
}

// The shipped maps rebuilt from their worlds, compared cell by cell with the source.
TEST(MapBuilder, QuickTestWorldRebuildsItsMap) {
  const lfw::MapComparison c = buildAndCompare("quick_test.yaml", 0.5);
  SCOPED_TRACE(c.summary());
  EXPECT_GT(c.freeRecall(), 0.97);
  EXPECT_GT(c.wallRecall(), 0.97);
  EXPECT_EQ(c.built_free_wrong, 0u);
  EXPECT_EQ(c.built_occupied_wrong, 0u);
}

TEST(MapBuilder, SmallHouseWorldRebuildsItsMap) {
  const lfw::MapComparison c = buildAndCompare("small_house.yaml", 0.5);
  SCOPED_TRACE(c.summary());
  EXPECT_GT(c.freeRecall(), 0.90);
  EXPECT_GT(c.wallRecall(), 0.90);
  EXPECT_GT(c.freePrecision(), 0.999);
  EXPECT_GT(c.occupiedPrecision(), 0.999);
}

}  // namespace
