#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "leader_follower/vision/frame_schedule.hpp"

namespace leader_follower {
namespace vision {
namespace {

// Capture times from states arriving every `tick` s for `seconds` s, starting at `start`.
std::vector<double> captures(const FrameTiming& timing, double tick, double seconds,
                             double start = 0.0) {
  FrameSchedule<int> schedule(timing);
  std::vector<double> picked;
  for (int i = 0; i * tick <= seconds + 1e-9; ++i) {
    double t = 0;
    if (schedule.capture(start + i * tick, &t)) {
      EXPECT_LE(t, start + i * tick + 1e-9);
      EXPECT_GT(t, start + (i - 1) * tick - 1e-9);
      picked.push_back(t);
    }
  }
  return picked;
}

FrameTiming at(double rate) {
  FrameTiming timing;
  timing.rate = rate;
  return timing;
}

TEST(FrameSchedule, ThirtyHertzFromFiftyHertzStatesOnTheCamerasClock) {
  const auto picked = captures(at(30.0), 0.02, 10.0, 5.0);
  EXPECT_NEAR(static_cast<double>(picked.size()), 301.0, 1.0);
  for (size_t i = 1; i < picked.size(); ++i) EXPECT_NEAR(picked[i] - picked[i - 1], 1 / 30.0, 1e-9);
}

TEST(FrameSchedule, ThirtyHertzFromHundredHertzStates) {
  EXPECT_NEAR(static_cast<double>(captures(at(30.0), 0.01, 10.0).size()), 301.0, 1.0);
}

TEST(FrameSchedule, SlowStatesGiveEveryState) {
  const auto picked = captures(at(30.0), 0.1, 2.0);
  ASSERT_EQ(picked.size(), 21u);
  EXPECT_DOUBLE_EQ(picked[3], 0.3);
}

TEST(FrameSchedule, JitterHasTheStatedSpreadAroundThePeriod) {
  FrameTiming timing = at(30.0);
  timing.jitter_sd = 0.002;
  const auto picked = captures(timing, 0.001, 60.0);
  double sum = 0, sum2 = 0;
  for (size_t i = 1; i < picked.size(); ++i) {
    const double dt = picked[i] - picked[i - 1];
    sum += dt;
    sum2 += dt * dt;
  }
  const double n = picked.size() - 1, mean = sum / n;
  EXPECT_NEAR(mean, 1 / 30.0, 2e-4);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 0.002, 2e-4);  // 1 ms state grid adds 0.3 ms
}

TEST(FrameSchedule, DropsTheStatedShareOfFrames) {
  FrameTiming timing = at(30.0);
  timing.drop_rate = 0.05;
  FrameSchedule<int> schedule(timing);
  int kept = 0;
  double t = 0;
  for (int i = 0; i <= 60000; ++i) kept += schedule.capture(i * 0.01, &t);
  const double total = kept + static_cast<double>(schedule.dropped());
  EXPECT_NEAR(total, 18001.0, 2.0);
  EXPECT_NEAR(schedule.dropped() / total, 0.05, 0.005);
}

TEST(FrameSchedule, HoldsEachFrameForTheLatencyInOrder) {
  FrameTiming timing = at(30.0);
  timing.latency = 0.045;
  timing.latency_sd = 0.02;  // large enough that an unordered delivery would show
  FrameSchedule<int> schedule(timing);
  std::vector<int> delivered;
  double last_publish = 0;
  for (int i = 0; i < 3000; ++i) {
    const double now = i * 0.01;
    double capture = 0;
    if (schedule.capture(now, &capture)) {
      const double publish = schedule.hold(capture, i);
      EXPECT_GE(publish, capture);
      EXPECT_GE(publish, last_publish);
      last_publish = publish;
    }
    for (int frame : schedule.release(now)) delivered.push_back(frame);
  }
  ASSERT_GT(delivered.size(), 890u);  // 30 s at 30 Hz, less the frames still held
  for (size_t i = 1; i < delivered.size(); ++i) EXPECT_LT(delivered[i - 1], delivered[i]);
}

TEST(FrameSchedule, LatencyHasTheStatedMean) {
  FrameTiming timing = at(30.0);
  timing.latency = 0.045;
  timing.latency_sd = 0.005;
  FrameSchedule<int> schedule(timing);
  double sum = 0;
  int n = 0;
  for (int i = 0; i < 3000; ++i) {
    double capture = 0;
    if (schedule.capture(i * 0.01, &capture)) {
      sum += schedule.hold(capture, i) - capture;
      ++n;
    }
    schedule.release(i * 0.01);
  }
  EXPECT_NEAR(sum / n, 0.045, 0.001);
}

TEST(FrameSchedule, SameSeedSameFramesOtherSeedOthers) {
  FrameTiming timing = at(30.0);
  timing.jitter_sd = 0.003;
  timing.drop_rate = 0.1;
  const auto a = captures(timing, 0.001, 5.0), b = captures(timing, 0.001, 5.0);
  timing.seed = 7;
  const auto c = captures(timing, 0.001, 5.0);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(FrameSchedule, StartsOverAndForgetsHeldFramesWhenTimeGoesBack) {
  FrameTiming timing = at(10.0);
  timing.latency = 0.5;
  FrameSchedule<int> schedule(timing);
  double t = 0;
  EXPECT_TRUE(schedule.capture(100.0, &t));
  schedule.hold(t, 1);
  EXPECT_FALSE(schedule.capture(100.05, &t));
  EXPECT_TRUE(schedule.capture(0.0, &t));
  EXPECT_FALSE(schedule.holding());
  EXPECT_FALSE(schedule.capture(0.05, &t));
  EXPECT_TRUE(schedule.capture(0.1, &t));
  EXPECT_TRUE(schedule.release(1000.0).empty());
}

}  // namespace
}  // namespace vision
}  // namespace leader_follower
