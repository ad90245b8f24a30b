#include <gtest/gtest.h>

#include <vector>

#include "leader_follower/vision/frame_clock.hpp"

namespace leader_follower {
namespace vision {
namespace {

// Frame times picked from states arriving every `tick` s for `seconds` s, starting at `start`.
std::vector<double> frames(double rate, double tick, double seconds, double start = 0.0) {
  FrameClock clock(rate);
  std::vector<double> picked;
  for (int i = 0; i * tick <= seconds + 1e-9; ++i)
    if (clock.due(start + i * tick)) picked.push_back(start + i * tick);
  return picked;
}

TEST(FrameClock, ThirtyHertzFromFiftyHertzStates) {
  const auto picked = frames(30.0, 0.02, 10.0, 5.0);
  EXPECT_NEAR(static_cast<double>(picked.size()), 301.0, 1.0);
  for (size_t i = 1; i < picked.size(); ++i) {
    EXPECT_GE(picked[i] - picked[i - 1], 0.02 - 1e-9);
    EXPECT_LE(picked[i] - picked[i - 1], 0.04 + 1e-9);
  }
}

TEST(FrameClock, ThirtyHertzFromHundredHertzStates) {
  const auto picked = frames(30.0, 0.01, 10.0);
  EXPECT_NEAR(static_cast<double>(picked.size()), 301.0, 1.0);
}

TEST(FrameClock, SlowStatesGiveEveryState) { EXPECT_EQ(frames(30.0, 0.1, 2.0).size(), 21u); }

TEST(FrameClock, StartsOverWhenTimeGoesBack) {
  FrameClock clock(10.0);
  EXPECT_TRUE(clock.due(100.0));
  EXPECT_FALSE(clock.due(100.05));
  EXPECT_TRUE(clock.due(0.0));
  EXPECT_FALSE(clock.due(0.05));
  EXPECT_TRUE(clock.due(0.1));
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
