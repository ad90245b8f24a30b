#pragma once

#include <memory>
#include <string>
#include <vector>

#include "leader_follower/nav/costmap.hpp"
#include "leader_follower/nav/global_planner.hpp"
#include "leader_follower/nav/roadmap.hpp"

namespace leader_follower {
namespace nav {

struct PlannerParams {
  double plan_clearance = 0.0;      // m, centre to obstacles; <= 0: circumscribed + 1.41 cells
  double roadmap_build_time = 2.0;  // s at most, once, to build the PRM roadmap of the static map
  int roadmap_milestones = 1000;    // roadmap size (0: no roadmap, RRT-Connect only)
  double max_planning_time = 0.2;   // s, per PRM query and per RRT-Connect attempt
  int planning_attempts = 4;        // RRT-Connect runs when the roadmap's path is blocked
  double default_tolerance = 0.5;   // m, how far a start/goal may be from a cell with clearance
  double path_resolution = 0.05;    // m between the points of the returned plan
  double cost_weight = 0.5;         // m of extra length one metre at cost 252 is worth
};

// Global planning with OMPL in R^2 (a differential drive turns in place, so the heading is
// not planned); states are valid where the centre keeps plan_clearance from the costmap's
// obstacles. A PRM roadmap of the static map, built once, answers each request; when its
// path is blocked by laser obstacles, RRT-Connect plans on the live costmap instead. Then
// shortcutting and B-spline smoothing. See docs/nav.md.
class OmplPlanner : public GlobalPlanner {
 public:
  OmplPlanner(const Costmap& costmap, const PlannerParams& params);
  ~OmplPlanner() override;

  PlanResult plan(const Point2D& start, const Point2D& goal) override;
  // True while every point of the path from index `from` on keeps the centre collision-free
  // and no laser obstacle has come closer to it than plan_clearance.
  bool pathClear(const Path& path, size_t from) const override;
  std::string describe() const override;
  double clearance() const { return clearance_; }
  const PlannerParams& params() const { return params_; }
  const Roadmap& roadmap() const { return roadmap_; }

 private:
  struct Ompl;
  // The nearest cell to p, within `radius`, that has clearance and a straight collision-free
  // segment to p; false when there is none.
  // own_footprint: p is the robot's own position, so laser obstacles within its
  // circumscribed radius are its own footprint's cells (move_base never counts the robot's
  // cells as obstacles for the start); only the static map counts there.
  bool connector(const Point2D& p, double radius, Point2D* out, bool own_footprint = false) const;
  bool segmentFree(const Point2D& a, const Point2D& b, double min_distance,
                   bool own_footprint = false) const;
  // Connected components of the static map alone (labelled once).
  const std::vector<int>& staticComponents();
  const std::vector<int>& components();
  double pathCost(const Path& path) const;
  void buildRoadmap();
  bool roadmapPath(const Point2D& start, const Point2D& goal, Path* out);
  bool rrtPath(const Point2D& start, const Point2D& goal, Path* out);
  Path simplify(const Path& path);
  // String pulling: from each kept point straight on to the farthest point (of the path at
  // path_resolution, within 4 m along it) that a segment with plan_clearance reaches.
  Path pullString(const Path& path) const;

  const Costmap& costmap_;
  PlannerParams params_;
  double clearance_;
  std::unique_ptr<Ompl> ompl_;
  Roadmap roadmap_;
  std::vector<int> labels_;
  std::vector<int> static_labels_;
  uint64_t labels_version_ = ~0ull;
};

// Points every `step` metres along the polyline, keeping its end points.
Path resamplePath(const Path& path, double step);

}  // namespace nav
}  // namespace leader_follower
