#include <gtest/gtest.h>

#include "leader_follower/core/geometry.hpp"

namespace lf = leader_follower;

TEST(Geometry, NormalizeAngleWrapsIntoHalfOpenRange) {
  EXPECT_NEAR(lf::normalizeAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(lf::normalizeAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(lf::normalizeAngle(0.5 + 4 * M_PI), 0.5, 1e-12);
  EXPECT_NEAR(lf::normalizeAngle(-0.5 - 2 * M_PI), -0.5, 1e-12);
}

TEST(Geometry, YawFromQuaternion) {
  EXPECT_NEAR(lf::yawFromQuaternion(0, 0, std::sin(0.4), std::cos(0.4)), 0.8, 1e-12);
  EXPECT_NEAR(lf::yawFromQuaternion(0, 0, 1, 0), M_PI, 1e-12);
}

TEST(Geometry, ComposeThenRelativeIsIdentity) {
  const lf::Pose2D a{1.0, -2.0, 2.5};
  const lf::Pose2D b{0.3, 0.7, -1.0};
  const lf::Pose2D c = lf::relativePose(a, lf::composePose(a, b));
  EXPECT_NEAR(c.x, b.x, 1e-12);
  EXPECT_NEAR(c.y, b.y, 1e-12);
  EXPECT_NEAR(c.theta, b.theta, 1e-12);
}
