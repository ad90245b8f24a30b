#include <gtest/gtest.h>

#include <cmath>

#include "leader_follower/localization/laser_model.hpp"
#include "leader_follower/localization/likelihood_field.hpp"
#include "test_maps.hpp"

namespace loc = leader_follower::localization;
using leader_follower::OccupancyMap;
using leader_follower::Pose2D;

namespace {

// A free grid of width x height cells, with the cells [cx0, cx1) x [cy0, cy1) set to value.
OccupancyMap gridWithBlock(int width, int height, double resolution, int cx0, int cx1, int cy0,
                           int cy1, int8_t value) {
  OccupancyMap map;
  map.width = width;
  map.height = height;
  map.resolution = resolution;
  map.data.assign(static_cast<size_t>(width) * height, OccupancyMap::kFree);
  for (int cy = cy0; cy < cy1; ++cy)
    for (int cx = cx0; cx < cx1; ++cx) map.data[static_cast<size_t>(cy) * width + cx] = value;
  return map;
}

// Sets to value every cell of map whose centre (x, y) satisfies inside(x, y).
template <typename Inside>
void fillWhere(OccupancyMap* map, Inside inside, int8_t value) {
  for (int cy = 0; cy < map->height; ++cy)
    for (int cx = 0; cx < map->width; ++cx) {
      double x = 0.0, y = 0.0;
      map->cellToWorld(cx, cy, &x, &y);
      if (inside(x, y)) map->data[static_cast<size_t>(cy) * map->width + cx] = value;
    }
}

// The likelihood-field and beam models' parameters of the tests below.
loc::LaserModelParams testModel(loc::LaserModelType type, bool unknown_is_obstacle = false) {
  loc::LaserModelParams params;
  params.type = type;
  params.max_beams = 60;
  params.sigma_hit = 0.05;
  params.z_hit = 0.5;
  params.z_rand = 0.5;
  params.unknown_is_obstacle = unknown_is_obstacle;
  return params;
}

}  // namespace

TEST(DistanceField, EuclideanDistanceToTheNearestOccupiedCellCapped) {
  OccupancyMap map;
  map.width = 40;
  map.height = 30;
  map.resolution = 0.1;
  map.data.assign(40 * 30, OccupancyMap::kFree);
  map.data[10 * 40 + 5] = OccupancyMap::kOccupied;
  map.data[25 * 40 + 30] = OccupancyMap::kOccupied;
  map.data[0] = OccupancyMap::kUnknown;  // unknown is not an obstacle by default
  const loc::DistanceField field(map, 1.5);
  for (int cy = 0; cy < 30; ++cy)
    for (int cx = 0; cx < 40; ++cx) {
      const double d = std::min(std::hypot(cx - 5, cy - 10), std::hypot(cx - 30, cy - 25)) * 0.1;
      ASSERT_NEAR(field.atCell(cx, cy), std::min(d, 1.5), 1e-5) << cx << "," << cy;
    }
  EXPECT_DOUBLE_EQ(field.at(-5.0, 0.0), 1.5);  // off the grid
  EXPECT_NEAR(field.at(0.55, 1.05), 0.0, 1e-9);
}

TEST(DistanceField, MapWithoutObstaclesIsMaxDistanceEverywhere) {
  const OccupancyMap map = gridWithBlock(7, 5, 0.05, 0, 0, 0, 0, OccupancyMap::kOccupied);
  const loc::DistanceField field(map, 2.0);
  for (float d : field.data()) EXPECT_FLOAT_EQ(d, 2.0f);
}

TEST(DistanceField, InsideASolidBlockTheDistanceIsToItsSurface) {
  OccupancyMap map = gridWithBlock(30, 30, 0.1, 5, 25, 5, 25, OccupancyMap::kOccupied);
  const loc::DistanceField field(map, 2.0);
  EXPECT_FLOAT_EQ(field.atCell(5, 15), 0.0f);    // the block's edge
  EXPECT_NEAR(field.atCell(3, 15), 0.2, 1e-5);   // outside, 2 cells off the edge
  EXPECT_NEAR(field.atCell(8, 15), 0.3, 1e-5);   // inside, 3 cells from the edge
  EXPECT_NEAR(field.atCell(15, 15), 0.9, 1e-5);  // 9 cells from the edge at cx = 24
  // A block filling the whole grid has no surface.
  map.data.assign(30 * 30, OccupancyMap::kOccupied);
  const loc::DistanceField solid(map, 2.0);
  for (float d : solid.data()) EXPECT_FLOAT_EQ(d, 2.0f);
}

// A pose moved towards a wall that is solid behind it (a map whose outside is filled) puts
// the beams' ends inside the wall: they must count as misses, not as hits.
TEST(LaserModel, EndPointsSunkIntoASolidWallAreMisses) {
  OccupancyMap map = loc::test::roomMap();
  fillWhere(
      &map, [](double x, double y) { return x < 0.0 || x > 6.0 || y < -1.0 || y > 3.0; },
      OccupancyMap::kOccupied);
  const loc::LaserModel model(map, testModel(loc::LaserModelType::kLikelihoodField));
  const Pose2D truth{1.0, 1.0, 0.0};
  const loc::LaserScan scan = loc::test::castScan(map, truth, 360);
  loc::ParticleSet particles = {{truth, 1.0}, {{0.8, 1.0, 0.0}, 1.0}, {{1.0, 1.2, 0.0}, 1.0}};
  model.weigh(scan, Pose2D(), &particles);
  EXPECT_GT(particles[0].weight, 1.5 * particles[1].weight);  // ~1.75; 1 or less if hits
  EXPECT_GT(particles[0].weight, 2.0 * particles[2].weight);
}

TEST(DistanceField, UnknownCellsAreObstaclesOnlyWhenAskedTo) {
  const OccupancyMap map = gridWithBlock(30, 20, 0.1, 10, 14, 8, 12, OccupancyMap::kUnknown);
  const loc::DistanceField free_space(map, 1.0, false);
  for (float d : free_space.data()) EXPECT_FLOAT_EQ(d, 1.0f);
  const loc::DistanceField obstacle(map, 1.0, true);
  EXPECT_FLOAT_EQ(obstacle.atCell(10, 9), 0.0f);   // the block's edge
  EXPECT_NEAR(obstacle.atCell(7, 9), 0.3, 1e-5);   // 3 cells off it
  EXPECT_NEAR(obstacle.atCell(11, 9), 0.1, 1e-5);  // inside: 1 cell from the edge
}

// Furniture drawn as unknown cells in a world whose laser stops at them (unknown_is_solid):
// with unknown_is_obstacle the beams that hit it are hits, the true pose is the best one and
// outweighs itself under a model that takes those cells for free space.
TEST(LaserModel, UnknownFurnitureCountsWhenUnknownIsAnObstacle) {
  OccupancyMap map = loc::test::roomMap();
  fillWhere(
      &map,
      [](double x, double y) {
        return (x > 1.5 && x < 2.5 && y > -0.5 && y < 2.5) || (x > 0.0 && x < 0.6 && y > 2.0);
      },
      OccupancyMap::kUnknown);
  const Pose2D truth{1.0, 1.0, 0.2};
  const loc::LaserScan scan = loc::test::castScan(map, truth, 360, 3.5, true);
  for (loc::LaserModelType type :
       {loc::LaserModelType::kLikelihoodField, loc::LaserModelType::kBeam}) {
    double truth_weight[2] = {0.0, 0.0};
    for (bool unknown_is_obstacle : {false, true}) {
      const loc::LaserModel model(map, testModel(type, unknown_is_obstacle));
      loc::ParticleSet particles = {
          {truth, 1.0}, {{1.15, 1.0, 0.2}, 1.0}, {{1.0, 0.85, 0.2}, 1.0}, {{1.0, 1.0, 0.3}, 1.0}};
      model.weigh(scan, Pose2D(), &particles);
      truth_weight[unknown_is_obstacle] = particles[0].weight;
      if (!unknown_is_obstacle) continue;
      for (size_t i = 1; i < particles.size(); ++i)
        EXPECT_GT(particles[0].weight, 1.2 * particles[i].weight) << "particle " << i;
    }
    EXPECT_GT(truth_weight[1], 1.5 * truth_weight[0]) << static_cast<int>(type);
  }
}

TEST(LaserModel, TrueScanWeighsMoreThanOffsetPoses) {
  const OccupancyMap map = loc::test::roomMap();
  for (loc::LaserModelType type :
       {loc::LaserModelType::kLikelihoodField, loc::LaserModelType::kBeam}) {
    loc::LaserModelParams params;
    params.type = type;
    params.max_beams = 60;
    const loc::LaserModel model(map, params);
    const Pose2D truth{1.0, 0.5, 0.3};
    const loc::LaserScan scan = loc::test::castScan(map, truth, 360);
    loc::ParticleSet particles = {
        {truth, 1.0}, {{1.2, 0.5, 0.3}, 1.0}, {{1.0, 0.5, 0.5}, 1.0}, {{4.0, -1.0, 0.3}, 1.0}};
    const double total = model.weigh(scan, Pose2D(), &particles);
    EXPECT_NEAR(
        total,
        particles[0].weight + particles[1].weight + particles[2].weight + particles[3].weight,
        1e-9);
    for (size_t i = 1; i < particles.size(); ++i)
      EXPECT_GT(particles[0].weight, particles[i].weight) << "particle " << i;
    // amcl's combination: 1 + sum pz^3, at most 1 + beams * (z_hit + z_rand / max_range)^3.
    EXPECT_GT(particles[0].weight, 1.0);
    EXPECT_LT(particles[0].weight, 1.0 + 61.0);
  }
}

TEST(LaserModel, ModelTypeNames) {
  EXPECT_EQ(loc::laserModelTypeFromName("likelihood_field"), loc::LaserModelType::kLikelihoodField);
  EXPECT_EQ(loc::laserModelTypeFromName("beam"), loc::LaserModelType::kBeam);
  EXPECT_THROW(loc::laserModelTypeFromName("likelihood_field_prob"), std::invalid_argument);
}

// A corridor 1.8 m wide ending in a solid block 3.6 m ahead of the robot, just out of the
// laser's range: the beams along the corridor return max range. amcl's likelihood field
// takes an estimate 0.3 m ahead for as good as the truth (its end points all lie on the
// side walls); with max_range_free those beams' points at max range lie 0.2 m inside the
// block for it, and weigh it down.
TEST(LaserModel, MaxRangeReturnsPenaliseASolidBlockTheBeamWentInto) {
  OccupancyMap map = gridWithBlock(400, 40, 0.05, 0, 0, 0, 0, OccupancyMap::kOccupied);
  fillWhere(
      &map, [](double x, double y) { return y < 0.1 || y > 1.9 || x < 0.1 || x > 12.0; },
      OccupancyMap::kOccupied);
  const Pose2D truth{8.4, 1.0, 0.0};
  const loc::LaserScan scan = loc::test::castScan(map, truth, 360);
  for (bool max_range_free : {false, true}) {
    loc::LaserModelParams params = testModel(loc::LaserModelType::kLikelihoodField);
    params.max_range_free = max_range_free;
    const loc::LaserModel model(map, params);
    loc::ParticleSet particles = {{truth, 1.0}, {{8.7, 1.0, 0.0}, 1.0}};
    model.weigh(scan, Pose2D(), &particles);
    if (max_range_free)
      EXPECT_GT(particles[0].weight, 1.01 * particles[1].weight);
    else
      EXPECT_NEAR(particles[1].weight, particles[0].weight, 1e-6 * particles[0].weight);
  }
}
