#include "leader_follower/nav/roadmap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

namespace leader_follower {
namespace nav {
namespace {

double distance(const Point2D& a, const Point2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

int Roadmap::addMilestone(const Point2D& p) {
  points_.push_back(p);
  edges_.emplace_back();
  return static_cast<int>(points_.size()) - 1;
}

void Roadmap::addEdge(int a, int b) {
  const double length = distance(points_[a], points_[b]);
  edges_[a].push_back({b, length});
  edges_[b].push_back({a, length});
  ++edge_count_;
}

std::vector<int> Roadmap::connect(const Point2D& p, const SegmentFree& free, int k) const {
  std::vector<std::pair<double, int>> order;
  order.reserve(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) order.push_back({distance(p, points_[i]), i});
  const size_t tries = std::min(order.size(), static_cast<size_t>(4 * k));
  std::partial_sort(order.begin(), order.begin() + tries, order.end());
  std::vector<int> out;
  for (size_t i = 0; i < tries && static_cast<int>(out.size()) < k; ++i)
    if (free(p, points_[order[i].second])) out.push_back(order[i].second);
  return out;
}

bool Roadmap::query(const Point2D& start, const Point2D& goal, const SegmentFree& free, int k,
                    Path* out) const {
  const std::vector<int> from = connect(start, free, k), to = connect(goal, free, k);
  if (from.empty() || to.empty()) return false;
  const int n = static_cast<int>(points_.size());
  const int goal_node = n;  // a virtual node for the goal itself
  std::vector<double> g(n + 1, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n + 1, -1);
  std::vector<double> to_goal(n, -1.0);
  for (int m : to) to_goal[m] = distance(points_[m], goal);
  using Entry = std::pair<double, int>;
  // Lazy A*: edges are checked against the live costmap when they are relaxed.
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int m : from) {
    g[m] = distance(start, points_[m]);
    parent[m] = -2;  // reached from the start
    open.push({g[m] + distance(points_[m], goal), m});
  }
  std::vector<uint8_t> closed(n + 1, 0);
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (closed[c]) continue;
    closed[c] = 1;
    if (c == goal_node) break;
    if (to_goal[c] >= 0.0 && g[c] + to_goal[c] < g[goal_node]) {
      g[goal_node] = g[c] + to_goal[c];
      parent[goal_node] = c;
      open.push({g[goal_node], goal_node});
    }
    for (const Edge& e : edges_[c]) {
      if (closed[e.to] || g[c] + e.length >= g[e.to]) continue;
      if (!free(points_[c], points_[e.to])) continue;
      g[e.to] = g[c] + e.length;
      parent[e.to] = c;
      open.push({g[e.to] + distance(points_[e.to], goal), e.to});
    }
  }
  if (!closed[goal_node]) return false;
  Path path{goal};
  for (int c = parent[goal_node]; c >= 0; c = parent[c]) path.push_back(points_[c]);
  path.push_back(start);
  std::reverse(path.begin(), path.end());
  *out = std::move(path);
  return true;
}

}  // namespace nav
}  // namespace leader_follower
