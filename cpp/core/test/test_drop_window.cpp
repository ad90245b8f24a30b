#include <gtest/gtest.h>

#include <cmath>

#include "leader_follower/core/drop_window.hpp"

namespace lf = leader_follower;

TEST(DropWindow, DropsOnlyInsideTheWindowAndBelowTheFraction) {
  lf::DropWindow window;
  EXPECT_FALSE(window.drop(0.0, 0.0));
  EXPECT_EQ(window.open(10.0, 0.3, 20.0), "");
  EXPECT_FALSE(window.drop(9.9, 0.0));
  EXPECT_TRUE(window.drop(10.0, 0.29));
  EXPECT_FALSE(window.drop(10.0, 0.3));
  EXPECT_TRUE(window.drop(29.9, 0.1));
  EXPECT_FALSE(window.drop(30.0, 0.1));
  EXPECT_FALSE(window.active(30.0));
}

TEST(DropWindow, AStallDropsEverythingAndZeroDurationEndsIt) {
  lf::DropWindow window;
  ASSERT_EQ(window.open(5.0, 1.0, 5.0), "");
  EXPECT_TRUE(window.drop(7.0, 0.999));
  ASSERT_EQ(window.open(7.0, 1.0, 0.0), "");
  EXPECT_FALSE(window.drop(7.0, 0.0));
}

TEST(DropWindow, BadValuesAreRefusedAndNamed) {
  lf::DropWindow window;
  EXPECT_NE(window.open(0.0, 1.5, 1.0).find("fraction"), std::string::npos);
  EXPECT_NE(window.open(0.0, -0.1, 1.0).find("fraction"), std::string::npos);
  EXPECT_NE(window.open(0.0, std::nan(""), 1.0).find("fraction"), std::string::npos);
  EXPECT_NE(window.open(0.0, 0.5, -1.0).find("duration"), std::string::npos);
  EXPECT_NE(window.open(0.0, 0.5, INFINITY).find("duration"), std::string::npos);
  EXPECT_FALSE(window.active(0.5));
}
