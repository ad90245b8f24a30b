#include <gtest/gtest.h>

#include <cmath>

#include "leader_follower/nav/navigator.hpp"
#include "leader_follower/nav/unicycle.hpp"

namespace leader_follower {
namespace nav {
namespace {

const std::string kHouse = std::string(LF_SOURCE_DIR) + "/maps/small_house.yaml";

class NavigatorTest : public ::testing::Test {
 protected:
  NavigatorTest()
      : costmap_(loadOccupancyMap(kHouse), {}),
        navigator_(&costmap_, PlannerParams(), ControllerParams(), NavigatorParams()) {}

  // Runs control cycles until the navigator stops serving or `seconds` pass.
  NavStep runFor(double seconds) {
    NavStep step;
    for (double end = now_ + seconds; now_ < end; now_ += 0.1) {
      step = navigator_.update(pose_, now_, 0.1);
      if (!navigator_.active()) return step;
      pose_ = integrateUnicycle(pose_, step.cmd, 0.1);
    }
    return step;
  }

  Costmap costmap_;
  Navigator navigator_;
  Pose2D pose_{2.0, 2.5, 0.0};
  double now_ = 0.0;
};

TEST_F(NavigatorTest, ReachesTheGoal) {
  ASSERT_EQ(navigator_.start(pose_, {-1.0, 1.0, -M_PI / 2}, now_), "");
  const NavStep step = runFor(120.0);
  EXPECT_EQ(step.state, NavState::kSucceeded);
  EXPECT_LT(std::hypot(pose_.x + 1.0, pose_.y - 1.0), 0.1);
  EXPECT_EQ(step.cmd.v, 0.0);
}

TEST_F(NavigatorTest, ANewGoalWhileMovingKeepsTheRobotMoving) {
  ASSERT_EQ(navigator_.start(pose_, {-1.0, 1.0, 0.0}, now_), "");
  runFor(6.0);
  ASSERT_TRUE(navigator_.active());
  const double v_before = navigator_.controller().lastCommand().v;
  ASSERT_GT(v_before, 0.1);
  // The follower re-sends a goal a little farther along: planning again must not stop it.
  ASSERT_EQ(navigator_.start(pose_, {-1.2, 1.0, 0.0}, now_), "");
  const NavStep step = navigator_.update(pose_, now_, 0.1);
  EXPECT_GT(step.cmd.v, 0.5 * v_before);
  EXPECT_EQ(runFor(120.0).state, NavState::kSucceeded);
}

TEST_F(NavigatorTest, RefusedGoalsGiveTheReason) {
  EXPECT_EQ(navigator_.start(pose_, {40.0, 0.0, 0.0}, now_), "goal is outside the map");
  EXPECT_FALSE(navigator_.active());
}

TEST_F(NavigatorTest, BlockedRobotRecoversThenAborts) {
  NavigatorParams params;
  params.controller_patience = 1.0;
  params.planner_patience = 1.0;
  Navigator navigator(&costmap_, PlannerParams(), ControllerParams(), params);
  ASSERT_EQ(navigator.start(pose_, {3.5, 2.5, 0.0}, now_), "");
  // Laser obstacles all around the robot, re-seen every cycle (it cannot escape).
  std::vector<Costmap::Beam> ring;
  for (double a = 0.0; a < 2 * M_PI; a += 0.05)
    ring.push_back({{pose_.x + 0.35 * std::cos(a), pose_.y + 0.35 * std::sin(a)}, true});
  bool cleared = false, rotated = false;
  NavStep step;
  for (int i = 0; i < 600 && navigator.active(); ++i, now_ += 0.1) {
    costmap_.updateLaser({pose_.x, pose_.y}, ring);
    step = navigator.update(pose_, now_, 0.1);
    cleared = cleared || step.text.find("cleared") != std::string::npos;
    rotated = rotated || step.state == NavState::kRotatingRecovery;
    pose_ = integrateUnicycle(pose_, step.cmd, 0.1);
  }
  EXPECT_TRUE(cleared);
  EXPECT_TRUE(rotated);
  EXPECT_EQ(step.state, NavState::kAborted);
  EXPECT_NE(step.text.find("stuck after recovery"), std::string::npos) << step.text;
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
