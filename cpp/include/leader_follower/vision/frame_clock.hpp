#pragma once

namespace leader_follower {
namespace vision {

// Picks the world states that become camera frames: the first one, then each state whose
// stamp reaches the next due time (due times one period apart, so the average rate is the
// configured one even when states come at another rate). A stamp going back (a reset) starts
// over. Stamps in seconds of sim time.
class FrameClock {
 public:
  explicit FrameClock(double rate) : period_(1.0 / rate) {}

  bool due(double stamp) {
    if (started_ && stamp < last_) started_ = false;
    last_ = stamp;
    if (started_ && stamp + 1e-6 < next_) return false;
    next_ = started_ ? next_ + period_ : stamp + period_;
    if (next_ <= stamp) next_ = stamp + period_;
    started_ = true;
    return true;
  }

 private:
  double period_;
  double next_ = 0.0;
  double last_ = 0.0;
  bool started_ = false;
};

}  // namespace vision
}  // namespace leader_follower
