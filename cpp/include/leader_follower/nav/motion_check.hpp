#pragma once

#include <string>

#include "leader_follower/nav/costmap.hpp"

namespace leader_follower {
namespace nav {

// Rolls a constant twist out over a horizon, the way DWA scores its samples, and checks the
// footprint swept on the way against the costmap (static map, laser obstacles) and the
// latest scan's points. A robot that already stands within a padding of an obstacle may
// still move as long as the footprint itself touches nothing, so that it can get away.
class MotionCheck {
 public:
  explicit MotionCheck(const Costmap& costmap) : costmap_(costmap) {}

  bool rolloutFree(const Pose2D& start, const Twist& cmd, double horizon) const;
  // The footprint swept by a turn on the spot through `angle` (signed, rad) is clear.
  bool turnFree(const Pose2D& start, double angle) const;

  // A velocity request from outside move_base: the request itself when its motion over
  // `horizon` is clear, else the largest of 50 %, 25 %, 10 % of it that is; zero when none
  // is. *reason says what was done when the request was not forwarded unchanged.
  Twist filter(const Pose2D& pose, const Twist& request, double horizon, std::string* reason) const;

 private:
  const Costmap& costmap_;
};

}  // namespace nav
}  // namespace leader_follower
