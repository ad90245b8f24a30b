#pragma once

#include <vector>

#include "leader_follower/nav/costmap.hpp"

namespace leader_follower {
namespace nav {

// The baseline: A* on the 8-connected grid of cells whose centre is at least `clearance`
// from every obstacle (the same validity as the OMPL planner), minimising path length.
// The benchmark compares against it and the tests use it as the reachability oracle.
class GridPlanner {
 public:
  // static_only: the static map's obstacles alone (laser obstacles ignored).
  GridPlanner(const Costmap& costmap, double clearance, bool static_only = false);

  // Cell-centre path from start to goal; empty when either is invalid or there is no path.
  Path plan(const Point2D& start, const Point2D& goal) const;
  bool valid(int cx, int cy) const;
  // Labels of the connected components of valid cells (8-connected); -1 for invalid cells.
  std::vector<int> componentLabels() const;

 private:
  const Costmap& costmap_;
  double clearance_;
  bool static_only_;
};

}  // namespace nav
}  // namespace leader_follower
