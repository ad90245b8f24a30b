#include "leader_follower/nav/ompl_planner.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include "leader_follower/nav/grid_planner.hpp"

namespace leader_follower {
namespace nav {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct OmplPlanner::Ompl {
  ob::SpaceInformationPtr si;         // the live costmap: static and laser obstacles
  ob::SpaceInformationPtr si_static;  // the static map only, for the roadmap
  std::shared_ptr<og::RRTConnect> rrt;
  std::unique_ptr<og::PathSimplifier> simplifier;
};

namespace {

constexpr int kRoadmapNeighbours = 10;
constexpr double kDetour = 2.0;     // a roadmap way this many times the straight line: try A*
constexpr double kPullReach = 4.0;  // m along the path that one pulled segment may span

Point2D toPoint(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

}  // namespace

OmplPlanner::OmplPlanner(const Costmap& costmap, const PlannerParams& params)
    : costmap_(costmap), params_(params), ompl_(std::make_unique<Ompl>()) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // A centre anywhere in a cell whose centre keeps this distance from every obstacle cell's
  // centre keeps the footprint, at any heading, out of every obstacle cell.
  clearance_ = params_.plan_clearance > 0.0
                   ? params_.plan_clearance
                   : costmap_.circumscribedRadius() + std::sqrt(2.0) * costmap_.resolution();
  // Sample only where the robot can be: the bounding box of the cells with clearance.
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (int cy = 0; cy < costmap_.height(); ++cy)
    for (int cx = 0; cx < costmap_.width(); ++cx) {
      if (costmap_.distance(cx, cy) < clearance_) continue;
      double x = 0, y = 0;
      costmap_.cellToWorld(cx, cy, &x, &y);
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
  if (!(max_x > min_x && max_y > min_y)) {
    costmap_.cellToWorld(0, 0, &min_x, &min_y);
    costmap_.cellToWorld(costmap_.width() - 1, costmap_.height() - 1, &max_x, &max_y);
  }
  const double margin = costmap_.resolution();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, min_x - margin), bounds.setHigh(0, max_x + margin);
  bounds.setLow(1, min_y - margin), bounds.setHigh(1, max_y + margin);
  space->setBounds(bounds);
  const double resolution = 0.5 * costmap_.resolution() / space->getMaximumExtent();
  ompl_->si = std::make_shared<ob::SpaceInformation>(space);
  ompl_->si->setStateValidityChecker([this](const ob::State* state) {
    const Point2D p = toPoint(state);
    return costmap_.distanceAt(p.x, p.y) >= clearance_;
  });
  ompl_->si->setStateValidityCheckingResolution(resolution);
  ompl_->si->setup();
  ompl_->si_static = std::make_shared<ob::SpaceInformation>(space);
  ompl_->si_static->setStateValidityChecker([this](const ob::State* state) {
    const Point2D p = toPoint(state);
    return costmap_.staticDistanceAt(p.x, p.y) >= clearance_;
  });
  ompl_->si_static->setStateValidityCheckingResolution(resolution);
  ompl_->si_static->setup();
  ompl_->rrt = std::make_shared<og::RRTConnect>(ompl_->si);
  ompl_->simplifier = std::make_unique<og::PathSimplifier>(ompl_->si);
  if (params_.roadmap_build_time > 0.0 && params_.roadmap_milestones > 0) {
    buildRoadmap();
  }
}

void OmplPlanner::buildRoadmap() {
  og::PRM prm(ompl_->si_static);
  // PRM completes its setup only with a problem definition (for its path-length objective).
  prm.setProblemDefinition(std::make_shared<ob::ProblemDefinition>(ompl_->si_static));
  prm.setup();
  const unsigned long milestones = static_cast<unsigned long>(params_.roadmap_milestones);
  prm.constructRoadmap(ob::plannerOrTerminationCondition(
      ob::timedPlannerTerminationCondition(params_.roadmap_build_time),
      ob::PlannerTerminationCondition(
          [&prm, milestones] { return prm.milestoneCount() >= milestones; })));
  const og::PRM::Graph& graph = prm.getRoadmap();
  const auto states = boost::get(og::PRM::vertex_state_t(), graph);
  std::map<og::PRM::Vertex, int> ids;
  for (auto [v, end] = boost::vertices(graph); v != end; ++v)
    ids[*v] = roadmap_.addMilestone(toPoint(states[*v]));
  for (auto [e, end] = boost::edges(graph); e != end; ++e)
    roadmap_.addEdge(ids[boost::source(*e, graph)], ids[boost::target(*e, graph)]);
}

OmplPlanner::~OmplPlanner() = default;

std::string OmplPlanner::describe() const {
  return "OMPL PRM roadmap of " + std::to_string(roadmap_.milestoneCount()) +
         " milestones, RRT-Connect around laser obstacles";
}

bool OmplPlanner::segmentFree(const Point2D& a, const Point2D& b, double min_distance,
                              bool own_footprint) const {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int n = std::max(1, static_cast<int>(std::ceil(length / (0.5 * costmap_.resolution()))));
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const Point2D p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const bool on_robot = own_footprint && t * length <= costmap_.circumscribedRadius();
    const double d = on_robot ? costmap_.staticDistanceAt(p.x, p.y) : costmap_.distanceAt(p.x, p.y);
    if (d <= min_distance) return false;
  }
  return true;
}

const std::vector<int>& OmplPlanner::staticComponents() {
  if (static_labels_.empty())
    static_labels_ = GridPlanner(costmap_, clearance_, true).componentLabels();
  return static_labels_;
}

bool OmplPlanner::connector(const Point2D& p, double radius, Point2D* out,
                            bool own_footprint) const {
  if (costmap_.distanceAt(p.x, p.y) >= clearance_) {
    *out = p;
    return true;
  }
  int px = 0, py = 0;
  if (!costmap_.worldToCell(p.x, p.y, &px, &py)) return false;
  const int r = static_cast<int>(std::ceil(radius / costmap_.resolution()));
  std::vector<std::pair<double, Point2D>> candidates;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int cx = px + dx, cy = py + dy;
      if (cx < 0 || cy < 0 || cx >= costmap_.width() || cy >= costmap_.height()) continue;
      if (costmap_.distance(cx, cy) < clearance_) continue;
      Point2D c;
      costmap_.cellToWorld(cx, cy, &c.x, &c.y);
      const double d = std::hypot(c.x - p.x, c.y - p.y);
      if (d <= radius) candidates.push_back({d, c});
    }
  std::sort(candidates.begin(), candidates.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& candidate : candidates)
    if (segmentFree(p, candidate.second, costmap_.inscribedRadius(), own_footprint)) {
      *out = candidate.second;
      return true;
    }
  return false;
}

const std::vector<int>& OmplPlanner::components() {
  if (labels_version_ != costmap_.version()) {
    labels_ = GridPlanner(costmap_, clearance_).componentLabels();
    labels_version_ = costmap_.version();
  }
  return labels_;
}

double OmplPlanner::pathCost(const Path& path) const {
  double cost = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double length = std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    const double c =
        costmap_.costAt(0.5 * (path[i].x + path[i - 1].x), 0.5 * (path[i].y + path[i - 1].y));
    cost += length * (1.0 + params_.cost_weight * std::min<double>(c, Costmap::kLethal - 2) /
                                (Costmap::kLethal - 2));
  }
  return cost;
}

bool OmplPlanner::pathClear(const Path& path, size_t from) const {
  for (size_t i = from; i < path.size(); ++i) {
    const double d = costmap_.distanceAt(path[i].x, path[i].y);
    if (d <= costmap_.inscribedRadius()) return false;
    // A laser obstacle (not the map) came closer than the plan keeps: plan around it again.
    if (d < clearance_ - 1e-6 &&
        d < costmap_.staticDistanceAt(path[i].x, path[i].y) - costmap_.resolution())
      return false;
  }
  return true;
}

PlanResult OmplPlanner::plan(const Point2D& start, const Point2D& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  auto finish = [&](const std::string& error) {
    result.ok = error.empty();
    result.error = error;
    if (!result.ok) result.path.clear();
    result.length = pathLength(result.path);
    result.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  };
  int cx = 0, cy = 0;
  if (!costmap_.worldToCell(goal.x, goal.y, &cx, &cy)) return finish("goal is outside the map");
  if (costmap_.distance(cx, cy) <= costmap_.inscribedRadius())
    return finish(costmap_.isUnknown(cx, cy) && costmap_.params().track_unknown_space
                      ? "goal is in unknown space"
                      : "goal is in an obstacle");
  if (!costmap_.worldToCell(start.x, start.y, &cx, &cy)) return finish("start is outside the map");
  // Laser obstacles at the start are the robot's own cells (marks left by whatever stood
  // there before it): only the static map can put the start in an obstacle.
  if (costmap_.staticDistance(cx, cy) <= costmap_.inscribedRadius())
    return finish("start is in an obstacle");
  // A hop within default_tolerance whose straight line keeps the circumscribed radius (the
  // footprint touches nothing on it, however turned) is the plan: through cells with
  // plan_clearance it would detour by up to twice default_tolerance.
  if (std::hypot(goal.x - start.x, goal.y - start.y) <= params_.default_tolerance &&
      segmentFree(start, goal, costmap_.circumscribedRadius(), true)) {
    result.path = resamplePath({start, goal}, params_.path_resolution);
    return finish("");
  }
  Point2D start_c, goal_c;
  if (!connector(goal, params_.default_tolerance, &goal_c))
    return finish("no path: the goal is closer than " + std::to_string(clearance_) +
                  " m to obstacles and no clear cell is within default_tolerance");
  if (!connector(start, std::max(params_.default_tolerance, 1.0), &start_c, true))
    return finish("no path: the robot is boxed in (no clear cell within 1 m)");
  int sx = 0, sy = 0, gx = 0, gy = 0;
  costmap_.worldToCell(start_c.x, start_c.y, &sx, &sy);
  costmap_.worldToCell(goal_c.x, goal_c.y, &gx, &gy);
  const int start_index = sy * costmap_.width() + sx, goal_index = gy * costmap_.width() + gx;
  // The static map's components are labelled once; the live ones (laser obstacles included)
  // only when the roadmap finds no way, since every scan may change them.
  const std::vector<int>& fixed = staticComponents();
  if (fixed[start_index] != fixed[goal_index])
    return finish("no path: the goal is not reachable from the robot");

  Path best;
  if (segmentFree(start_c, goal_c, clearance_ - 1e-6)) {
    best = {start_c, goal_c};
  } else if (roadmapPath(start_c, goal_c, &best)) {
    result.from_roadmap = true;
    // A roadmap with no milestone in a narrow aisle goes round the shelves, and so does
    // RRT-Connect (where valid states are a cell or two wide, samples seldom land): on a
    // way much longer than the straight line, A* on the grid tries too, and the cheaper
    // way is kept.
    if (pathLength(best) > kDetour * std::hypot(goal_c.x - start_c.x, goal_c.y - start_c.y)) {
      const Path cells = GridPlanner(costmap_, clearance_).plan(start_c, goal_c);
      if (cells.size() >= 2) {
        Path other{start_c};
        other.insert(other.end(), cells.begin() + 1, cells.end() - 1);
        other.push_back(goal_c);
        other = simplify(other);
        if (pathCost(other) < pathCost(best)) {
          best = std::move(other);
          result.from_roadmap = false;
        }
      }
    }
  } else {
    const std::vector<int>& live = components();
    result.blocked_by_laser = live[start_index] != live[goal_index];
    if (result.blocked_by_laser)
      return finish("no path: laser obstacles (another robot?) block every way to the goal");
    if (!rrtPath(start_c, goal_c, &best)) {
      result.blocked_by_laser = costmap_.laserObstacleCount() > 0;
      return finish("no path found within max_planning_time");
    }
  }
  Path full;
  if (std::hypot(start_c.x - start.x, start_c.y - start.y) > 1e-9) full.push_back(start);
  full.insert(full.end(), best.begin(), best.end());
  if (std::hypot(goal_c.x - goal.x, goal_c.y - goal.y) > 1e-9) full.push_back(goal);
  result.path = resamplePath(full, params_.path_resolution);
  return finish("");
}

Path OmplPlanner::simplify(const Path& path) {
  og::PathGeometric geometric(ompl_->si);
  ob::ScopedState<ob::RealVectorStateSpace> state(ompl_->si);
  for (const Point2D& p : path) {
    state[0] = p.x, state[1] = p.y;
    geometric.append(state.get());
  }
  ompl_->simplifier->reduceVertices(geometric);
  ompl_->simplifier->shortcutPath(geometric);
  ompl_->simplifier->reduceVertices(geometric);
  Path pulled;
  for (const ob::State* s : geometric.getStates()) pulled.push_back(toPoint(s));
  pulled = pullString(pulled);
  geometric.clear();
  for (const Point2D& p : pulled) {
    state[0] = p.x, state[1] = p.y;
    geometric.append(state.get());
  }
  ompl_->simplifier->smoothBSpline(geometric, 3);
  Path out;
  for (const ob::State* s : geometric.getStates()) out.push_back(toPoint(s));
  return out;
}

Path OmplPlanner::pullString(const Path& path) const {
  // shortcutPath joins random points at most a third of the path apart: a roadmap path
  // that leaves the start the wrong way round a milestone can keep the loop
  const Path dense = resamplePath(path, params_.path_resolution);
  const size_t window = static_cast<size_t>(kPullReach / params_.path_resolution);
  Path out{dense.front()};
  for (size_t i = 0; i + 1 < dense.size();) {
    size_t j = std::min(dense.size() - 1, i + window);
    while (j > i + 1 && !segmentFree(dense[i], dense[j], clearance_ - 1e-6)) --j;
    out.push_back(dense[j]);
    i = j;
  }
  return out;
}

bool OmplPlanner::roadmapPath(const Point2D& start, const Point2D& goal, Path* out) {
  if (roadmap_.milestoneCount() == 0) return false;
  Path path;
  const auto free = [this](const Point2D& a, const Point2D& b) {
    return segmentFree(a, b, clearance_ - 1e-6);
  };
  if (!roadmap_.query(start, goal, free, kRoadmapNeighbours, &path)) return false;
  *out = simplify(path);
  return true;
}

bool OmplPlanner::rrtPath(const Point2D& start, const Point2D& goal, Path* out) {
  double best_cost = std::numeric_limits<double>::infinity();
  for (int attempt = 0; attempt < params_.planning_attempts; ++attempt) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(ompl_->si);
    ob::ScopedState<ob::RealVectorStateSpace> s(ompl_->si), g(ompl_->si);
    s[0] = start.x, s[1] = start.y, g[0] = goal.x, g[1] = goal.y;
    pdef->setStartAndGoalStates(s, g);
    ompl_->rrt->clear();
    ompl_->rrt->setProblemDefinition(pdef);
    const ob::PlannerStatus status =
        ompl_->rrt->solve(ob::timedPlannerTerminationCondition(params_.max_planning_time));
    if (status != ob::PlannerStatus::EXACT_SOLUTION) continue;
    Path path;
    for (const ob::State* state : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
      path.push_back(toPoint(state));
    Path candidate = simplify(path);
    const double cost = pathCost(candidate);
    if (cost < best_cost) best_cost = cost, *out = std::move(candidate);
  }
  return best_cost < std::numeric_limits<double>::infinity();
}

Path resamplePath(const Path& path, double step) {
  if (path.size() < 2 || step <= 0.0) return path;
  Path out{path.front()};
  double carried = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Point2D a = path[i - 1], b = path[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double s = step - carried;
    for (; s < length; s += step) {
      const double t = s / length;
      out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
    carried = length - (s - step);
  }
  const Point2D& last = out.back();
  if (std::hypot(last.x - path.back().x, last.y - path.back().y) > 1e-6) out.push_back(path.back());
  return out;
}

}  // namespace nav
}  // namespace leader_follower
