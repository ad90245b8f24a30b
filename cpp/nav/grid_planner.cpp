#include "leader_follower/nav/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace leader_follower {
namespace nav {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

double octile(int dx, int dy) {
  dx = std::abs(dx), dy = std::abs(dy);
  return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
}

}  // namespace

GridPlanner::GridPlanner(const Costmap& costmap, double clearance, bool static_only)
    : costmap_(costmap), clearance_(clearance), static_only_(static_only) {}

bool GridPlanner::valid(int cx, int cy) const {
  return cx >= 0 && cy >= 0 && cx < costmap_.width() && cy < costmap_.height() &&
         (static_only_ ? costmap_.staticDistance(cx, cy) : costmap_.distance(cx, cy)) >= clearance_;
}

Path GridPlanner::plan(const Point2D& start, const Point2D& goal) const {
  int sx = 0, sy = 0, gx = 0, gy = 0;
  if (!costmap_.worldToCell(start.x, start.y, &sx, &sy) ||
      !costmap_.worldToCell(goal.x, goal.y, &gx, &gy) || !valid(sx, sy) || !valid(gx, gy))
    return {};
  const int w = costmap_.width();
  const size_t n = static_cast<size_t>(w) * costmap_.height();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  const int s = sy * w + sx, goal_index = gy * w + gx;
  g[s] = 0.0;
  open.push({octile(gx - sx, gy - sy), s});
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (closed[c]) continue;
    closed[c] = 1;
    if (c == goal_index) break;
    const int cx = c % w, cy = c / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!valid(nx, ny)) continue;
      // No corner cutting: a diagonal step needs both side cells valid.
      if (k >= 4 && (!valid(cx + kDx[k], cy) || !valid(cx, cy + kDy[k]))) continue;
      const int m = ny * w + nx;
      const double cand = g[c] + (k < 4 ? 1.0 : std::sqrt(2.0));
      if (cand < g[m]) {
        g[m] = cand;
        parent[m] = c;
        open.push({cand + octile(gx - nx, gy - ny), m});
      }
    }
  }
  if (!closed[goal_index]) return {};
  Path path;
  for (int c = goal_index; c != -1; c = parent[c]) {
    Point2D p;
    costmap_.cellToWorld(c % w, c / w, &p.x, &p.y);
    path.push_back(p);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<int> GridPlanner::componentLabels() const {
  const int w = costmap_.width(), h = costmap_.height();
  std::vector<int> label(static_cast<size_t>(w) * h, -1);
  std::vector<int> stack;
  int next = 0;
  for (int i = 0; i < w * h; ++i) {
    if (label[i] != -1 || !valid(i % w, i / w)) continue;
    label[i] = next;
    stack.push_back(i);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % w, cy = c / w;
      for (int k = 0; k < 8; ++k) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (!valid(nx, ny) || label[ny * w + nx] != -1) continue;
        if (k >= 4 && (!valid(cx + kDx[k], cy) || !valid(cx, cy + kDy[k]))) continue;
        label[ny * w + nx] = next;
        stack.push_back(ny * w + nx);
      }
    }
    ++next;
  }
  return label;
}

}  // namespace nav
}  // namespace leader_follower
