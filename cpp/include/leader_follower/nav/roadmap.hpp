#pragma once

#include <functional>
#include <vector>

#include "leader_follower/nav/types.hpp"

namespace leader_follower {
namespace nav {

// A multi-query roadmap (milestones and collision-free edges, built once by OMPL's PRM on
// the static map) searched with A*. Edges are checked again, lazily, against the live
// costmap: an edge that a laser obstacle blocks is skipped for that query only.
class Roadmap {
 public:
  using SegmentFree = std::function<bool(const Point2D&, const Point2D&)>;

  int addMilestone(const Point2D& p);
  void addEdge(int a, int b);
  size_t milestoneCount() const { return points_.size(); }
  size_t edgeCount() const { return edge_count_; }

  // Shortest roadmap path start -> milestones -> goal, connecting start and goal to up to
  // `k` visible milestones; false when there is none.
  bool query(const Point2D& start, const Point2D& goal, const SegmentFree& free, int k,
             Path* out) const;

 private:
  struct Edge {
    int to;
    double length;
  };
  std::vector<int> connect(const Point2D& p, const SegmentFree& free, int k) const;

  std::vector<Point2D> points_;
  std::vector<std::vector<Edge>> edges_;
  size_t edge_count_ = 0;
};

}  // namespace nav
}  // namespace leader_follower
