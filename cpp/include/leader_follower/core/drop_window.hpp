#pragma once

#include <string>

namespace leader_follower {

// A fault window: from `now` for `duration` s, a share `fraction` of the messages is
// dropped. Times are seconds of sim time; the random draw is an input (uniform in [0, 1)).
class DropWindow {
 public:
  // Opens the window (or ends it, duration 0); "" or the reason the values are refused.
  std::string open(double now, double fraction, double duration);
  // Whether the message at `now` is dropped, given a uniform draw in [0, 1).
  bool drop(double now, double draw) const;
  // Whether the window is open at `now`.
  bool active(double now) const;

 private:
  double fraction_ = 0.0;
  double start_ = 0.0;
  double end_ = 0.0;
};

}  // namespace leader_follower
