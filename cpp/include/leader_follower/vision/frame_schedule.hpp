#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

namespace leader_follower {
namespace vision {

// When a camera captures and delivers its frames. Times in seconds of sim time.
struct FrameTiming {
  double rate = 30.0;       // Hz, mean frame rate
  double jitter_sd = 0.0;   // s, standard deviation of each frame interval around 1/rate
  double drop_rate = 0.0;   // fraction of frames lost between sensor and driver, 0..1
  double latency = 0.0;     // s, mean capture-to-publish delay
  double latency_sd = 0.0;  // s, its standard deviation
  unsigned seed = 1;
};

// Decides, from the world states arriving (each with its stamp), which instants become
// frames, and holds each rendered frame until its publish time. A capture instant falls
// between two states (the caller renders the scene moved to it); an interval longer than a
// period between states captures at the state itself. A stamp going back (a simulator
// reset) starts over and forgets the frames held. Not thread-safe.
template <class Frame>
class FrameSchedule {
 public:
  explicit FrameSchedule(const FrameTiming& timing)
      : timing_(timing), period_(1.0 / timing.rate), rng_(timing.seed) {}

  // A state stamped `stamp` arrived. True when a frame is captured at *capture (<= stamp).
  bool capture(double stamp, double* capture) {
    if (started_ && stamp < last_stamp_) restart();
    last_stamp_ = stamp;
    if (!started_) {
      started_ = true;
      next_ = stamp;
    }
    if (stamp + 1e-9 < next_) return false;
    double t = next_;
    if (stamp - t > period_) t = stamp;
    next_ = t + interval();
    if (timing_.drop_rate > 0 && uniform_(rng_) < timing_.drop_rate) {
      ++dropped_;
      return false;
    }
    *capture = t;
    return true;
  }

  // Holds a frame captured at `capture` until capture + latency (never before the frame
  // held last: a driver delivers in order). Returns the publish time.
  double hold(double capture, Frame frame) {
    double delay = timing_.latency;
    if (timing_.latency_sd > 0) delay += timing_.latency_sd * normal_(rng_);
    const double publish = std::max({capture + std::max(0.0, delay), last_publish_, capture});
    last_publish_ = publish;
    held_.emplace_back(publish, std::move(frame));
    ++captured_;
    return publish;
  }

  // The frames whose publish time has come at `now`, in capture order.
  std::vector<Frame> release(double now) {
    std::vector<Frame> due;
    while (!held_.empty() && held_.front().first <= now + 1e-9) {
      due.push_back(std::move(held_.front().second));
      held_.pop_front();
    }
    return due;
  }

  bool holding() const { return !held_.empty(); }
  double nextRelease() const { return held_.empty() ? 0.0 : held_.front().first; }
  uint64_t captured() const { return captured_; }
  uint64_t dropped() const { return dropped_; }

 private:
  double interval() {
    if (timing_.jitter_sd <= 0) return period_;
    const double dt = period_ + timing_.jitter_sd * normal_(rng_);
    return std::clamp(dt, 0.5 * period_, 1.5 * period_);
  }

  void restart() {
    started_ = false;
    held_.clear();
    last_publish_ = -1e300;
  }

  FrameTiming timing_;
  double period_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  bool started_ = false;
  double next_ = 0.0, last_stamp_ = 0.0, last_publish_ = -1e300;
  std::deque<std::pair<double, Frame>> held_;
  uint64_t captured_ = 0, dropped_ = 0;
};

}  // namespace vision
}  // namespace leader_follower
