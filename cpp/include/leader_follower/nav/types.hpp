#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace nav {

struct Point2D {
  double x = 0.0;
  double y = 0.0;
};

// A velocity command in the robot frame: m/s forward, rad/s counter-clockwise.
struct Twist {
  double v = 0.0;
  double w = 0.0;
};

// A global plan: positions in the map frame, the last one at the goal.
using Path = std::vector<Point2D>;

inline double pathLength(const Path& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
    length += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return length;
}

// A footprint polygon in the robot's base frame (x forward, y left), metres.
using Footprint = std::vector<Point2D>;

// The TurtleBot3 Waffle's footprint, from the robot model (world/waffle.hpp).
inline Footprint waffleFootprint() {
  Footprint footprint;
  for (const auto& p : world::waffle::kFootprint) footprint.push_back({p[0], p[1]});
  return footprint;
}

// Smallest distance from the origin to an edge (costmap_2d's inscribed radius).
double inscribedRadius(const Footprint& footprint);
// Largest distance from the origin to a vertex (costmap_2d's circumscribed radius).
double circumscribedRadius(const Footprint& footprint);

}  // namespace nav
}  // namespace leader_follower
