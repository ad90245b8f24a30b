#pragma once

#include "leader_follower/nav/costmap.hpp"
#include "leader_follower/nav/global_planner.hpp"

namespace leader_follower {
namespace nav {

// move_base's make_plan: the plan to the goal; when there is none and tolerance > 0, the plan
// to the nearest free point within tolerance of the goal that has one (points searched
// outwards in steps of the costmap's resolution, at most max_attempts plans tried).
PlanResult planWithinTolerance(GlobalPlanner& planner, const Costmap& costmap, const Point2D& start,
                               const Point2D& goal, double tolerance, int max_attempts = 8);

}  // namespace nav
}  // namespace leader_follower
