#include <gtest/gtest.h>

#include <cmath>

#include "leader_follower/localization/amcl.hpp"
#include "test_maps.hpp"

namespace loc = leader_follower::localization;
using leader_follower::composePose;
using leader_follower::normalizeAngle;
using leader_follower::OccupancyMap;
using leader_follower::Pose2D;
using leader_follower::relativePose;

namespace {

loc::AmclParams trackingParams(const Pose2D& start) {
  loc::AmclParams params;
  params.filter.min_particles = 300;
  params.filter.max_particles = 3000;
  params.laser.max_beams = 60;
  params.laser.sigma_hit = 0.05;
  params.laser.z_hit = 0.5;
  params.laser.z_rand = 0.5;
  params.odom = {0.05, 0.05, 0.05, 0.05};
  params.update_min_d = 0.1;
  params.update_min_a = 0.2;
  params.resample_interval = 1;
  params.initial_pose = start;
  params.initial_cov = {0.04, 0, 0, 0, 0.04, 0, 0, 0, 0.01};
  return params;
}

// Drives a loop in the room (laser range 8 m: every wall in sight) with odometry scaled by 1.03
// (translation) and 0.97 (rotation); returns the largest position error after the first update.
double trackLoop(loc::Amcl* amcl, const OccupancyMap& map, Pose2D truth, double* max_yaw_error) {
  Pose2D odom;
  double worst = 0.0;
  *max_yaw_error = 0.0;
  const double v = 0.05, dt = 1.0;  // 5 cm between scans
  for (int step = 0; step < 220; ++step) {
    const double w = (step % 55) >= 45 ? M_PI / 2.0 / 10.0 : 0.0;
    const Pose2D motion{v * dt * (w == 0.0 ? 1.0 : 0.2), 0.0, w * dt};
    truth = composePose(truth, motion);
    odom = composePose(odom, {motion.x * 1.03, 0.0, motion.theta * 0.97});
    amcl->processScan(loc::test::castScan(map, truth, 360, 8.0), odom, Pose2D());
    const Pose2D estimate = composePose(amcl->mapToOdom(), odom);
    worst = std::max(worst, std::hypot(estimate.x - truth.x, estimate.y - truth.y));
    *max_yaw_error =
        std::max(*max_yaw_error, std::fabs(normalizeAngle(estimate.theta - truth.theta)));
  }
  return worst;
}

}  // namespace

TEST(Amcl, TracksALoopDespiteOdometryScaleErrors) {
  const OccupancyMap map = loc::test::roomMap();
  const Pose2D start{0.5, -1.0, 0.0};
  loc::Amcl amcl(trackingParams(start), map, 11);
  double yaw_error = 0.0;
  const double error = trackLoop(&amcl, map, start, &yaw_error);
  EXPECT_LT(error, 0.08);
  EXPECT_LT(yaw_error, 4.0 * M_PI / 180.0);
  EXPECT_LT(amcl.filter().particles().size(), 3000u);  // KLD shrank the converged set
}

// A 12 m corridor 1.8 m wide, walls one cell thick: with a 3.5 m laser its middle 5 m show
// nothing that fixes the position along it. The robot drives its length, back and out again
// with odometry that overstates translation by 3 %; returns the largest position error of the
// third pass through the middle (after two corrections at the ends).
double corridorReturnError(double scale_sd_trans, uint64_t seed) {
  OccupancyMap map;
  map.width = 250;
  map.height = 40;
  map.resolution = 0.05;
  map.data.assign(static_cast<size_t>(map.width) * map.height, OccupancyMap::kFree);
  for (int cx = 0; cx < map.width; ++cx)
    for (int cy : {1, 38}) map.data[static_cast<size_t>(cy) * map.width + cx] = 100;
  for (int cy = 1; cy <= 38; ++cy)
    for (int cx : {2, 242}) map.data[static_cast<size_t>(cy) * map.width + cx] = 100;
  Pose2D truth{1.0, 1.0, 0.0}, odom;
  loc::AmclParams params = trackingParams(truth);
  params.filter.min_particles = 500;
  params.odom = {0.005, 0.005, 0.005, 0.005, scale_sd_trans, 0.0};
  params.initial_cov = {0.0004, 0, 0, 0, 0.0004, 0, 0, 0, 0.0004};
  loc::Amcl amcl(params, map, seed);
  double worst = 0.0;
  int step = 0;
  auto move = [&](const Pose2D& motion) {
    truth = composePose(truth, motion);
    odom = composePose(odom, {motion.x * 1.03, 0.0, motion.theta});
    amcl.processScan(loc::test::castScan(map, truth, 120), odom, Pose2D());
    const Pose2D estimate = composePose(amcl.mapToOdom(), odom);
    if (++step > 220 && truth.x > 4.0 && truth.x < 8.0)
      worst = std::max(worst, std::hypot(estimate.x - truth.x, estimate.y - truth.y));
  };
  for (int i = 0; i < 100; ++i) move({0.1, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) move({0.0, 0.0, M_PI / 10.0});
  for (int i = 0; i < 100; ++i) move({0.1, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) move({0.0, 0.0, M_PI / 10.0});
  for (int i = 0; i < 100; ++i) move({0.1, 0.0, 0.0});
  return worst;
}

TEST(Amcl, LearnsTheOdometryScaleAndDeadReckonsWithIt) {
  // Means over four filter seeds (one pass learns more in some than in others: 0.01-0.14 m
  // with the scale factors, 0.13-0.17 m without, when written).
  double amcl_model = 0.0, with_scales = 0.0;
  for (uint64_t seed = 3; seed < 7; ++seed) {
    amcl_model += corridorReturnError(0.0, seed) / 4.0;
    with_scales += corridorReturnError(0.02, seed) / 4.0;
  }
  EXPECT_GT(amcl_model, 0.1);  // 3 % of the ~4 m since the end wall was last in range
  EXPECT_LT(with_scales, 0.6 * amcl_model);
}

TEST(Amcl, UpdatesOnlyAfterMotionOrANoMotionRequest) {
  const OccupancyMap map = loc::test::roomMap();
  const Pose2D start{0.5, -1.0, 0.0};
  loc::Amcl amcl(trackingParams(start), map, 2);
  const loc::LaserScan scan = loc::test::castScan(map, start, 360);
  EXPECT_TRUE(amcl.processScan(scan, {}, {}));  // the first scan
  EXPECT_FALSE(amcl.processScan(scan, {0.05, 0.0, 0.0}, {}));
  EXPECT_FALSE(amcl.processScan(scan, {0.05, 0.05, 0.1}, {}));
  EXPECT_TRUE(amcl.processScan(scan, {0.11, 0.0, 0.0}, {}));    // update_min_d along x
  EXPECT_TRUE(amcl.processScan(scan, {0.11, 0.0, -0.21}, {}));  // update_min_a
  EXPECT_FALSE(amcl.processScan(scan, {0.11, 0.0, -0.21}, {}));
  amcl.requestNoMotionUpdate();
  EXPECT_TRUE(amcl.processScan(scan, {0.11, 0.0, -0.21}, {}));
}

// A scan of nothing in range weighs every particle alike: selective resampling keeps the set
// (and its weights) as it is, plain resampling redraws it, down to KLD's count.
TEST(Amcl, SelectiveResamplingKeepsASetOfEvenWeights) {
  const OccupancyMap map = loc::test::roomMap();
  const Pose2D start{0.5, -1.0, 0.0};
  loc::LaserScan nothing = loc::test::castScan(map, start, 360);
  for (float& range : nothing.ranges) range = static_cast<float>(nothing.range_max);
  const loc::LaserScan walls = loc::test::castScan(map, start, 360);
  for (bool selective : {false, true}) {
    loc::AmclParams params = trackingParams(start);
    params.selective_resampling = selective;
    loc::Amcl amcl(params, map, 5);
    const loc::ParticleSet before = amcl.filter().particles();
    ASSERT_TRUE(amcl.processScan(nothing, {}, {}));
    if (selective) {
      EXPECT_NEAR(amcl.filter().effectiveSampleSize(), static_cast<double>(before.size()), 1e-6);
      ASSERT_EQ(amcl.filter().particles().size(), before.size());
      for (size_t i = 0; i < before.size(); ++i)
        ASSERT_EQ(amcl.filter().particles()[i].pose.x, before[i].pose.x) << i;
      // Walls in sight make the weights uneven, more so with each scan (they carry on): then
      // it resamples, to fewer particles.
      for (int scan = 0; scan < 5 && amcl.filter().particles().size() == before.size(); ++scan) {
        amcl.requestNoMotionUpdate();
        ASSERT_TRUE(amcl.processScan(walls, {}, {}));
      }
    }
    EXPECT_LT(amcl.filter().particles().size(), before.size()) << selective;
  }
}

// Whether global localization finds the robot within 150 scans, with the filter seeded so.
bool globalLocalizationFinds(uint64_t seed) {
  const OccupancyMap map = loc::test::roomMap();
  loc::AmclParams params = trackingParams({0.5, -1.0, 0.0});
  params.filter.max_particles = 5000;
  params.update_min_d = 0.05;
  params.update_min_a = 0.1;
  params.odom = {0.1, 0.1, 0.1, 0.1};
  loc::Amcl amcl(params, map, seed);
  amcl.globalLocalization();
  EXPECT_EQ(amcl.filter().particles().size(), 5000u);
  // The robot turns on the spot and then drives: updates every 0.1 rad or 5 cm.
  Pose2D truth{1.5, 2.6, -1.0}, odom;
  for (int step = 0; step < 150; ++step) {
    const Pose2D motion = step < 60 ? Pose2D{0.0, 0.0, 0.11} : Pose2D{0.06, 0.0, 0.0};
    if (step >= 60 && step % 10 == 0) truth.theta = normalizeAngle(truth.theta + 0.6);
    truth = composePose(truth, motion);
    odom = composePose(odom, motion);
    amcl.processScan(loc::test::castScan(map, truth, 360, 8.0), odom, {});
    const Pose2D estimate = composePose(amcl.mapToOdom(), odom);
    if (std::hypot(estimate.x - truth.x, estimate.y - truth.y) < 0.1 &&
        std::fabs(normalizeAngle(estimate.theta - truth.theta)) < 0.1)
      return true;
  }
  return false;
}

// Global localization is a random search: most seeds, not every one, find the robot in time
// (4 of these 6 when written).
TEST(Amcl, GlobalLocalizationFindsAKidnappedRobot) {
  int found = 0;
  for (uint64_t seed = 0; seed < 6; ++seed) found += globalLocalizationFinds(seed);
  EXPECT_GE(found, 3);
}

TEST(Amcl, LaserOffsetFromTheBaseIsApplied) {
  const OccupancyMap map = loc::test::roomMap();
  const Pose2D base{1.5, 0.0, 0.4}, laser_in_base{-0.064, 0.0, 0.0};
  loc::Amcl amcl(trackingParams(base), map, 9);
  const loc::LaserScan scan = loc::test::castScan(map, composePose(base, laser_in_base), 360, 8.0);
  for (int i = 0; i < 5; ++i) {
    amcl.requestNoMotionUpdate();
    amcl.processScan(scan, {}, laser_in_base);
  }
  EXPECT_NEAR(amcl.estimate().mean.x, base.x, 0.03);
  EXPECT_NEAR(amcl.estimate().mean.y, base.y, 0.03);
  EXPECT_NEAR(normalizeAngle(amcl.estimate().mean.theta - base.theta), 0.0, 0.03);
}

TEST(Amcl, BadParametersNameTheParameter) {
  const OccupancyMap map = loc::test::roomMap();
  loc::AmclParams params;
  params.laser.sigma_hit = 0.0;
  try {
    loc::Amcl amcl(params, map);
    FAIL() << "accepted laser_sigma_hit 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("laser_sigma_hit"), std::string::npos) << e.what();
  }
  params = loc::AmclParams();
  params.resample_interval = 0;
  EXPECT_THROW(loc::Amcl(params, map), std::invalid_argument);
}
