#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "leader_follower/nav/goal_check.hpp"

namespace leader_follower {
namespace nav {
namespace {

TEST(GoalCheck, NormalisesTheCourseQuaternion) {
  Pose2D pose;
  ASSERT_EQ(checkGoalPose(1.0, 2.0, 0.0, 0.0, 0.0, 1.0, 1.0, &pose), "");
  EXPECT_NEAR(pose.x, 1.0, 1e-12);
  EXPECT_NEAR(pose.theta, M_PI / 2, 1e-9);
}

TEST(GoalCheck, RefusesZeroAndNaNQuaternionsAndNaNPositions) {
  Pose2D pose;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(checkGoalPose(0, 0, 0, 0, 0, 0, 0, &pose).find("zero quaternion"), std::string::npos);
  EXPECT_NE(checkGoalPose(0, 0, 0, 0, 0, nan, 1, &pose).find("NaN quaternion"), std::string::npos);
  EXPECT_NE(checkGoalPose(nan, 0, 0, 0, 0, 0, 1, &pose).find("not finite"), std::string::npos);
  EXPECT_NE(checkGoalPose(0, INFINITY, 0, 0, 0, 0, 1, &pose).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
