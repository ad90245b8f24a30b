#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "leader_follower/world/waffle.hpp"
#include "leader_follower/world/world.hpp"

namespace lfw = leader_follower::world;

namespace {

// The quick-test room with its noise models off: these tests compare with exact values.
const std::string kQuickTest =
    std::string(LF_SOURCE_DIR) + "/test/fixtures/worlds/quick_test_exact.yaml";
constexpr size_t kLeader = 0;
constexpr size_t kFollower = 1;

// Sends the command every tick (as a 100 Hz controller would) for `seconds` of sim time.
void drive(lfw::World* world, size_t robot, double v, double w, double seconds) {
  const int ticks = static_cast<int>(std::lround(seconds / world->dt()));
  for (int i = 0; i < ticks; ++i) {
    world->setCommand(robot, v, w);
    world->step();
  }
}

TEST(WorldMotion, TwoTenthsMetrePerSecondForFiveSecondsIsOneMetre) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  const double x0 = world->pose(kLeader).x;
  drive(world.get(), kLeader, 0.2, 0.0, 5.0);
  drive(world.get(), kLeader, 0.0, 0.0, 1.0);  // the deceleration ramp gives back the start's
  EXPECT_NEAR(world->pose(kLeader).x - x0, 1.00, 0.01);
  EXPECT_NEAR(world->pose(kLeader).y, 1.0, 1e-4);
  EXPECT_NEAR(world->odometry(kLeader).x, world->pose(kLeader).x - x0, 1e-4);
  EXPECT_EQ(world->contactCount(), 0u);
}

TEST(WorldMotion, TurnRateGivesTheHeading) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  drive(world.get(), kLeader, 0.0, 0.5, 2.0);
  drive(world.get(), kLeader, 0.0, 0.0, 1.0);
  EXPECT_NEAR(world->pose(kLeader).theta, 1.0, 0.01);
  EXPECT_NEAR(world->pose(kLeader).x, 2.0, 1e-3);
  drive(world.get(), kLeader, 0.0, -1.0, 3.0);
  drive(world.get(), kLeader, 0.0, 0.0, 1.0);
  EXPECT_NEAR(world->pose(kLeader).theta, -2.0, 0.01);
}

TEST(WorldMotion, CommandsAboveTheLimitsAreClamped) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  drive(world.get(), kLeader, 5.0, 0.0, 1.0);
  EXPECT_NEAR(world->velocity(kLeader).v, lfw::waffle::kMaxLinearSpeed, 1e-4);
  drive(world.get(), kLeader, 0.0, -9.0, 1.0);
  EXPECT_NEAR(world->velocity(kLeader).w, -lfw::waffle::kMaxAngularSpeed, 1e-4);
  drive(world.get(), kLeader, NAN, NAN, 1.0);
  EXPECT_NEAR(world->velocity(kLeader).v, 0.0, 1e-6);
  EXPECT_NEAR(world->velocity(kLeader).w, 0.0, 1e-6);
}

TEST(WorldMotion, NoCommandForHalfASecondStopsTheRobot) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  world->setCommand(kLeader, 0.2, 0.0);
  world->step(40);  // 0.4 s: still driving
  EXPECT_NEAR(world->velocity(kLeader).v, 0.2, 1e-4);
  world->step(20);  // 0.6 s: timed out at 0.5 s, then decelerated
  EXPECT_NEAR(world->velocity(kLeader).v, 0.0, 1e-6);
  const double stopped_at = world->pose(kLeader).x;
  world->step(100);
  EXPECT_DOUBLE_EQ(world->pose(kLeader).x, stopped_at);
  EXPECT_NEAR(stopped_at - 2.0, 0.1, 0.01);
}

TEST(WorldMotion, DrivingIntoAWallStopsTheRobotAndCountsOneContact) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  drive(world.get(), kLeader, 0.26, 0.0, 25.0);  // 6.5 m worth of driving; the wall is at 5.9
  const double front = world->pose(kLeader).x + lfw::waffle::kFrontX;
  EXPECT_NEAR(front, 5.9, 0.02);
  EXPECT_NEAR(world->velocity(kLeader).v, 0.0, 0.01);
  EXPECT_EQ(world->contactCount(), 1u);
  const auto contacts = world->takeContacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].body_a, "wall");
  EXPECT_EQ(contacts[0].body_b, "leader");
  EXPECT_NEAR(contacts[0].x, 5.9, 0.02);
  EXPECT_TRUE(world->takeContacts().empty());
}

TEST(WorldMotion, RobotsBlockEachOtherAndTheContactNamesBoth) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  drive(world.get(), kFollower, 0.2, 0.0, 5.0);  // follower's front at 1.077 m, leader's back 1.795
  const auto contacts = world->takeContacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].body_a, "leader");
  EXPECT_EQ(contacts[0].body_b, "follower");
  EXPECT_LT(world->pose(kFollower).x + lfw::waffle::kFrontX,
            world->pose(kLeader).x + lfw::waffle::kRearX + 0.03);
}

bool sameBits(const leader_follower::Pose2D& a, const leader_follower::Pose2D& b) {
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

TEST(WorldMotion, TwoRunsWithOneSeedAreBitIdentical) {
  const std::string noisy = std::string(LF_SOURCE_DIR) + "/test/fixtures/worlds/valid_noisy.yaml";
  auto a = lfw::World::fromFile(noisy, 42);
  auto b = lfw::World::fromFile(noisy, 42);
  auto other_seed = lfw::World::fromFile(noisy, 43);
  bool all_equal = true;
  bool scans_equal = true;
  for (int tick = 0; tick < 3000; ++tick) {
    const double v = 0.26 * std::sin(tick * 0.003), w = 1.5 * std::cos(tick * 0.011);
    for (lfw::World* world : {a.get(), b.get(), other_seed.get()}) {
      world->setCommand(kLeader, v, w);
      world->setCommand(kFollower, 0.2, -w);
      world->step();
    }
    for (size_t r : {kLeader, kFollower})
      all_equal =
          all_equal && sameBits(a->pose(r), b->pose(r)) && sameBits(a->odometry(r), b->odometry(r));
    if (a->scanDue(kLeader))
      scans_equal = scans_equal && a->scan(kLeader).ranges == b->scan(kLeader).ranges;
  }
  EXPECT_TRUE(all_equal);
  EXPECT_TRUE(scans_equal);
  EXPECT_EQ(a->contactCount(), b->contactCount());
  // The seed drives the noise models: another seed gives other odometry and scans.
  EXPECT_FALSE(sameBits(a->odometry(kLeader), other_seed->odometry(kLeader)));
  EXPECT_NE(a->scan(kFollower).ranges, other_seed->scan(kFollower).ranges);
}

TEST(WorldMotion, ResetReturnsRobotsToTheirStarts) {
  auto world = lfw::World::fromFile(kQuickTest, 0);
  drive(world.get(), kLeader, 0.2, 0.3, 2.0);
  world->reset();
  EXPECT_DOUBLE_EQ(world->pose(kLeader).x, 2.0);
  EXPECT_DOUBLE_EQ(world->pose(kLeader).theta, 0.0);
  EXPECT_DOUBLE_EQ(world->odometry(kLeader).x, 0.0);
  world->step(10);
  EXPECT_DOUBLE_EQ(world->pose(kLeader).x, 2.0);
}

}  // namespace
