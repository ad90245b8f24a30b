#include "leader_follower/core/drop_window.hpp"

#include <cmath>

namespace leader_follower {

std::string DropWindow::open(double now, double fraction, double duration) {
  if (!(std::isfinite(fraction) && fraction >= 0.0 && fraction <= 1.0))
    return "fraction = " + std::to_string(fraction) + ": must be in [0, 1]";
  if (!(std::isfinite(duration) && duration >= 0.0))
    return "duration = " + std::to_string(duration) + ": must be >= 0 s";
  fraction_ = fraction;
  start_ = now;
  end_ = now + duration;
  return "";
}

bool DropWindow::active(double now) const { return now >= start_ && now < end_; }

bool DropWindow::drop(double now, double draw) const { return active(now) && draw < fraction_; }

}  // namespace leader_follower
