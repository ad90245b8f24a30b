#include <gtest/gtest.h>

#include <cmath>

#include "box_map.hpp"
#include "leader_follower/nav/controller.hpp"
#include "leader_follower/nav/motion_check.hpp"
#include "leader_follower/nav/unicycle.hpp"

namespace leader_follower {
namespace nav {
namespace {

using test::boxMap;

constexpr double kWall = 0.05;   // inner face of the west wall
constexpr double kRear = 0.205;  // the footprint's rear edge behind the centre

TEST(MotionCheck, TurnOnTheSpotNeedsTheWholeSweepClear) {
  const Costmap costmap(boxMap(), {});
  const MotionCheck check(costmap);
  // The rear 0.1 m from the wall: the rear corners (0.251 m from the centre) pass it.
  const Pose2D clear{kWall + 0.1 + kRear, 2.0, 0.0};
  EXPECT_TRUE(check.turnFree(clear, M_PI));
  EXPECT_TRUE(check.turnFree(clear, -M_PI));
  // The rear 0.02 m from it: a few degrees either way and a rear corner is in the wall.
  const Pose2D tight{kWall + 0.02 + kRear, 2.0, 0.0};
  EXPECT_FALSE(costmap.footprintCollides(tight));
  EXPECT_FALSE(check.turnFree(tight, M_PI / 2));
  EXPECT_FALSE(check.turnFree(tight, -M_PI / 2));
}

TEST(MotionCheck, RequestsAreScaledOrRefusedBeforeAWall) {
  const Costmap costmap(boxMap(), {});
  const MotionCheck check(costmap);
  std::string reason;
  const Twist far = check.filter({2.0, 2.0, 0.0}, {0.2, 0.5}, 1.0, &reason);
  EXPECT_DOUBLE_EQ(far.v, 0.2);
  EXPECT_DOUBLE_EQ(far.w, 0.5);
  EXPECT_EQ(reason, "");
  // The front 0.1 m from the east wall: 0.2 m/s for 1 s would hit it, 0.05 m/s would not.
  const Pose2D near{3.95 - 0.1 - 0.077, 2.0, 0.0};
  const Twist scaled = check.filter(near, {0.2, 0.0}, 1.0, &reason);
  EXPECT_GT(scaled.v, 0.0);
  EXPECT_LE(scaled.v * 1.0, 0.1 + 1e-9);  // no farther than the wall within the horizon
  EXPECT_NE(reason.find("scaled"), std::string::npos) << reason;
  // Touching distance: refused, with the reason.
  const Pose2D touching{3.95 - 0.003 - 0.077, 2.0, 0.0};
  const Twist refused = check.filter(touching, {0.2, 0.0}, 1.0, &reason);
  EXPECT_EQ(refused.v, 0.0);
  EXPECT_NE(reason.find("refused"), std::string::npos) << reason;
  // Backing away from it is fine.
  EXPECT_LT(check.filter(touching, {-0.1, 0.0}, 1.0, &reason).v, 0.0);
}

TEST(MotionCheck, TheLatestScanIsAnObstacleAndRecoveryClearingForgetsIt) {
  Costmap costmap(boxMap(), {});
  const MotionCheck check(costmap);
  const Pose2D robot{2.0, 2.0, 0.0};
  // A return 0.1 m ahead of the front edge, close to nothing the map has.
  costmap.updateLaser({1.936, 2.0}, {{{2.0 + 0.077 + 0.1, 2.0}, true}});
  EXPECT_EQ(costmap.scanPoints().size(), 1u);
  std::string reason;
  EXPECT_LT(check.filter(robot, {0.2, 0.0}, 1.0, &reason).v, 0.2);
  costmap.clearLaserObstacles();
  EXPECT_TRUE(costmap.scanPoints().empty());
  EXPECT_DOUBLE_EQ(check.filter(robot, {0.2, 0.0}, 1.0, &reason).v, 0.2);
}

TEST(MotionCheck, WithinTheScanPaddingTheRobotKeepsWhatItHasLeft) {
  Costmap costmap(boxMap(), {});
  const MotionCheck check(costmap);
  // A return 0.015 m ahead of the front edge (in the next cell): inside scan_padding
  // (0.02 m), clear of the bare footprint. The robot may back away but not creep the last
  // 0.015 m to it.
  const Pose2D robot{2.101 - 0.015 - 0.077, 2.0, 0.0};
  costmap.updateLaser({robot.x - 0.064, 2.0}, {{{2.101, 2.0}, true}});
  ASSERT_TRUE(costmap.footprintCollides(robot, true));
  ASSERT_FALSE(costmap.footprintCollides(robot, false));
  EXPECT_FALSE(check.rolloutFree(robot, {0.01, 0.0}, 1.0));  // 0.01 m nearer
  EXPECT_TRUE(check.rolloutFree(robot, {-0.05, 0.0}, 1.0));
}

TEST(Controller, BlockedTurnOnTheSpotArcsOutInstead) {
  const Costmap costmap(boxMap(), {});
  Controller controller(costmap, {});
  // The rear 0.04 m from the west wall, the goal to the north: the plan starts with a
  // 90 degree turn, which the rear overhang cannot sweep there.
  Pose2D pose{kWall + 0.04 + kRear, 1.0, 0.0};
  Path path;
  for (int i = 0; i <= 36; ++i) path.push_back({pose.x, 1.0 + 0.05 * i});
  controller.setPlan(path, M_PI / 2);
  const ControlOutput first = controller.compute(pose, 0.1);
  EXPECT_GT(std::abs(first.cmd.v), 0.0) << "a turn on the spot was started";
  bool reached = false;
  for (int k = 0; k < 400 && !reached; ++k) {
    const ControlOutput out = controller.compute(pose, 0.1);
    reached = out.status == ControlStatus::kReached;
    pose = integrateUnicycle(pose, out.cmd, 0.1);
    ASSERT_FALSE(costmap.footprintCollides(pose, false)) << "at step " << k;
  }
  EXPECT_TRUE(reached);
}

TEST(Costmap, UnknownCellsFollowTrackUnknownSpace) {
  OccupancyMap map = boxMap();
  for (int cy = 30; cy < 50; ++cy)
    for (int cx = 30; cx < 50; ++cx) map.data[cy * 80 + cx] = OccupancyMap::kUnknown;
  const Costmap tracked(map, {});
  EXPECT_EQ(tracked.costAt(2.0, 2.0), Costmap::kNoInformation);
  EXPECT_TRUE(tracked.footprintCollides({2.0, 2.0, 0.0}));
  CostmapParams untracked_params;
  untracked_params.track_unknown_space = false;
  const Costmap untracked(map, untracked_params);
  EXPECT_EQ(untracked.costAt(2.0, 2.0), 0);
  EXPECT_FALSE(untracked.footprintCollides({2.0, 2.0, 0.0}));
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
