#pragma once

#include <string>

#include "leader_follower/nav/types.hpp"

namespace leader_follower {
namespace nav {

struct PlanResult {
  bool ok = false;
  std::string error;          // why no plan, for the user
  Path path;                  // start ... goal, evenly spaced
  double time = 0.0;          // s of wall-clock planning time
  double length = 0.0;        // m
  bool from_roadmap = false;  // the roadmap's path was clear (else RRT-Connect planned)
  // No path, but the static map alone has one: laser obstacles (another robot) block the way,
  // which may clear again.
  bool blocked_by_laser = false;
};

// What move_base asks of a global planner (nav_core's BaseGlobalPlanner): a plan on the
// costmap from a start to a goal, and whether a plan it made is still clear.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual PlanResult plan(const Point2D& start, const Point2D& goal) = 0;
  // True while the path from index `from` on is still clear of the costmap's obstacles.
  virtual bool pathClear(const Path& path, size_t from) const = 0;
  // One line for the log: what the planner is and what it prepared.
  virtual std::string describe() const = 0;
};

}  // namespace nav
}  // namespace leader_follower
