#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "leader_follower/localization/particle_filter.hpp"
#include "test_maps.hpp"

namespace loc = leader_follower::localization;
using leader_follower::OccupancyMap;
using leader_follower::Pose2D;

TEST(Kld, SampleCountGrowsWithBinsAndShrinksWithError) {
  EXPECT_EQ(loc::kldSampleCount(1, 0.01, 0.99), 1);
  // Fox's bound for k = 2: (k - 1) / (2 err) * (1 - 2/9 + sqrt(2/9) z)^3.
  const double b = 1.0 - 2.0 / 9.0 + std::sqrt(2.0 / 9.0) * 0.99;
  EXPECT_EQ(loc::kldSampleCount(2, 0.01, 0.99), static_cast<int>(std::ceil(50.0 * b * b * b)));
  int previous = 0;
  for (int k = 2; k < 500; k += 37) {
    const int n = loc::kldSampleCount(k, 0.01, 0.99);
    EXPECT_GT(n, previous);
    EXPECT_GT(loc::kldSampleCount(k, 0.005, 0.99), n);
    previous = n;
  }
}

TEST(ParticleFilter, ResamplingAConcentratedSetKeepsMinParticles) {
  const OccupancyMap map = loc::test::roomMap();
  loc::FilterParams params;
  params.min_particles = 200;
  params.max_particles = 3000;
  loc::ParticleFilter filter(params, map, 3);
  filter.initGaussian({1.2, 0.2, 0.2}, {0.0001, 0, 0, 0, 0.0001, 0, 0, 0, 0.0001});
  filter.resample();
  EXPECT_EQ(filter.particles().size(), 200u);
  filter.initUniform();
  EXPECT_EQ(filter.particles().size(), 3000u);
  filter.resample();  // spread over the room: KLD asks for all of them
  EXPECT_EQ(filter.particles().size(), 3000u);
  for (const auto& p : filter.particles()) {
    int cx = 0, cy = 0;
    ASSERT_TRUE(map.worldToCell(p.pose.x, p.pose.y, &cx, &cy));
    ASSERT_EQ(map.at(cx, cy), OccupancyMap::kFree);
  }
}

TEST(ParticleFilter, LowVarianceResamplingFollowsTheWeights) {
  const OccupancyMap map = loc::test::roomMap();
  loc::FilterParams params;
  params.min_particles = 1000;
  params.max_particles = 1000;
  loc::ParticleFilter filter(params, map, 5);
  filter.initGaussian({0, 0, 0}, {0, 0, 0, 0, 0, 0, 0, 0, 0});
  loc::ParticleSet& set = *filter.mutableParticles();
  set.resize(4);
  const double weights[4] = {0.1, 0.0, 0.6, 0.3};
  for (int i = 0; i < 4; ++i) set[i] = {{static_cast<double>(i), 0.0, 0.0}, weights[i]};
  EXPECT_NEAR(filter.effectiveSampleSize(), 1.0 / (0.01 + 0.36 + 0.09), 1e-9);
  filter.resample();
  EXPECT_NEAR(filter.effectiveSampleSize(), 1000.0, 1e-6);
  int counts[4] = {0, 0, 0, 0};
  for (const auto& p : filter.particles()) ++counts[static_cast<int>(std::lround(p.pose.x))];
  // The low-variance sampler gives each particle floor or ceil of weight * M copies.
  EXPECT_NEAR(counts[0], 100, 1);
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[2], 600, 1);
  EXPECT_NEAR(counts[3], 300, 1);
}

TEST(ParticleFilter, EstimateIsTheHeaviestClusterMeanAndCovariance) {
  const OccupancyMap map = loc::test::roomMap();
  loc::FilterParams params;
  params.min_particles = 10;
  params.max_particles = 10;
  loc::ParticleFilter filter(params, map, 5);
  loc::ParticleSet& set = *filter.mutableParticles();
  set = {{{1.0, 1.0, 3.1}, 0.2},
         {{1.1, 1.0, -3.1}, 0.2},
         {{1.2, 1.0, 3.1}, 0.2},
         {{5.0, 0.0, 0.0}, 0.3},
         {{5.05, 0.0, 0.0}, 0.1}};
  const loc::PoseEstimate e = filter.estimate();
  EXPECT_EQ(e.clusters, 2);
  EXPECT_NEAR(e.weight, 0.6, 1e-9);
  EXPECT_NEAR(e.mean.x, 1.1, 1e-9);
  EXPECT_NEAR(e.mean.y, 1.0, 1e-9);
  EXPECT_NEAR(std::fabs(e.mean.theta), 3.1 + (M_PI - 3.1) / 3.0 * 2.0 - 0.0, 0.05);  // wraps
  EXPECT_NEAR(e.covariance[0], 2.0 * 0.01 / 3.0, 1e-9);
  EXPECT_NEAR(e.covariance[4], 0.0, 1e-12);
}

TEST(ParticleFilter, BadParametersNameTheParameter) {
  const OccupancyMap map = loc::test::roomMap();
  loc::FilterParams params;
  params.max_particles = 50;
  try {
    loc::ParticleFilter filter(params, map, 0);
    FAIL() << "accepted max_particles < min_particles";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_particles"), std::string::npos) << e.what();
  }
  OccupancyMap solid = map;
  solid.data.assign(solid.data.size(), OccupancyMap::kOccupied);
  EXPECT_THROW(loc::ParticleFilter(loc::FilterParams(), solid, 0), std::invalid_argument);
}
