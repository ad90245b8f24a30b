#include <gtest/gtest.h>

#include "leader_follower/vision/detector.hpp"

namespace leader_follower {
namespace vision {
namespace {

TEST(FiducialParams, IgnoreListTakesIdsAndRanges) {
  EXPECT_EQ(parseIgnoreFiducials("1,4,8-10"), (std::set<int>{1, 4, 8, 9, 10}));
  EXPECT_EQ(parseIgnoreFiducials(" 2 , 5 - 6 "), (std::set<int>{2, 5, 6}));
  EXPECT_TRUE(parseIgnoreFiducials("").empty());
}

TEST(FiducialParams, LengthOverrideTakesIdOrRangeThenLength) {
  const auto lengths = parseFiducialLenOverride("1-3: 0.05, 12: 0.2");
  EXPECT_EQ(lengths.size(), 4u);
  EXPECT_DOUBLE_EQ(lengths.at(2), 0.05);
  EXPECT_DOUBLE_EQ(lengths.at(12), 0.2);
  EXPECT_TRUE(parseFiducialLenOverride(" ").empty());
}

TEST(FiducialParams, MalformedTextNamesTheElement) {
  try {
    parseIgnoreFiducials("1,x7");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ignore_fiducials: 'x7'"), std::string::npos);
  }
  EXPECT_THROW(parseIgnoreFiducials("9-3"), std::invalid_argument);
  EXPECT_THROW(parseFiducialLenOverride("4 0.1"), std::invalid_argument);
  EXPECT_THROW(parseFiducialLenOverride("4: -0.1"), std::invalid_argument);
  EXPECT_THROW(parseFiducialLenOverride("4: big"), std::invalid_argument);
}

TEST(FiducialParams, AreaIsTheQuadrilateralsArea) {
  const std::array<cv::Point2f, 4> square = {{{10, 10}, {30, 10}, {30, 30}, {10, 30}}};
  EXPECT_NEAR(fiducialArea(square), 400.0, 1e-3);
  const std::array<cv::Point2f, 4> kite = {{{0, 0}, {4, 0}, {4, 2}, {0, 6}}};
  EXPECT_NEAR(fiducialArea(kite), 16.0, 1e-3);
}

TEST(Detector, RejectsBadConfiguration) {
  DetectorConfig config;
  config.dictionary = 99;
  EXPECT_THROW(FiducialDetector{config}, std::invalid_argument);
  config.dictionary = 0;
  config.fiducial_len = 0.0;
  EXPECT_THROW(FiducialDetector{config}, std::invalid_argument);
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
