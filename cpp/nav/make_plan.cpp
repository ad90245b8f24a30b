#include "leader_follower/nav/make_plan.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace leader_follower {
namespace nav {

PlanResult planWithinTolerance(GlobalPlanner& planner, const Costmap& costmap, const Point2D& start,
                               const Point2D& goal, double tolerance, int max_attempts) {
  PlanResult exact = planner.plan(start, goal);
  if (exact.ok || !(tolerance > 0.0)) return exact;
  const double step = costmap.resolution();
  const int n = static_cast<int>(std::floor(tolerance / step));
  std::vector<std::pair<double, Point2D>> candidates;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const Point2D p{goal.x + i * step, goal.y + j * step};
      const double d = std::hypot(i * step, j * step);
      int cx = 0, cy = 0;
      if (d == 0.0 || d > tolerance + 1e-9 || !costmap.worldToCell(p.x, p.y, &cx, &cy)) continue;
      if (costmap.distance(cx, cy) <= costmap.inscribedRadius() || costmap.isUnknown(cx, cy))
        continue;
      candidates.push_back({d, p});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  int attempts = 0;
  for (const auto& candidate : candidates) {
    if (attempts++ >= max_attempts) break;
    PlanResult result = planner.plan(start, candidate.second);
    if (result.ok) return result;
  }
  exact.error += " (nor to any point within the tolerance of " + std::to_string(tolerance) + " m)";
  return exact;
}

}  // namespace nav
}  // namespace leader_follower
