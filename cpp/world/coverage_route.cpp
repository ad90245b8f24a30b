#include <cmath>
#include <deque>
#include <set>
#include <utility>

#include "leader_follower/world/map_builder.hpp"
#include "leader_follower/world/static_geometry.hpp"
#include "leader_follower/world/waffle.hpp"

namespace leader_follower {
namespace world {
namespace {

// True when every cell within half a cell of the segment a-b is passable.
bool segmentFree(const OccupancyMap& map, bool unknown_is_solid, const Pose2D& a, const Pose2D& b) {
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  const int samples = std::max(1, static_cast<int>(std::ceil(2.0 * length / map.resolution)));
  for (int i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) / samples;
    int cx = 0, cy = 0;
    if (!map.worldToCell(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), &cx, &cy)) return false;
    if (isSolidCell(map, cx, cy, unknown_is_solid)) return false;
  }
  return true;
}

}  // namespace

std::vector<Pose2D> coverageRoute(World* world, size_t robot, double spacing) {
  const Pose2D start = world->pose(robot);
  const OccupancyMap& map = world->map();
  const bool unknown_is_solid = world->config().unknown_is_solid;
  auto at = [&](int i, int j) { return Pose2D{start.x + i * spacing, start.y + j * spacing, 0.0}; };
  std::vector<Pose2D> route;
  std::set<std::pair<int, int>> seen{{0, 0}};
  std::deque<std::pair<int, int>> queue{{0, 0}};
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    route.push_back(at(i, j));
    for (const auto& [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const std::pair<int, int> next{i + di, j + dj};
      if (seen.count(next)) continue;
      const Pose2D pose = at(next.first, next.second);
      if (!segmentFree(map, unknown_is_solid, at(i, j), pose)) continue;
      if (!world->setRobotPose(robot, pose).empty()) continue;
      seen.insert(next);
      queue.push_back(next);
    }
  }
  world->setRobotPose(robot, start);
  return route;
}

std::vector<Pose2D> densifyRoute(const std::vector<Pose2D>& waypoints, double step) {
  std::vector<Pose2D> poses;
  for (size_t k = 0; k + 1 < waypoints.size(); ++k) {
    const Pose2D& a = waypoints[k];
    const Pose2D& b = waypoints[k + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const double yaw = std::atan2(b.y - a.y, b.x - a.x);
    for (double s = 0.0; s < length; s += step)
      poses.push_back({a.x + s / length * (b.x - a.x), a.y + s / length * (b.y - a.y), yaw});
  }
  if (!waypoints.empty()) poses.push_back(waypoints.back());
  return poses;
}

size_t buildMap(World* world, size_t robot, const std::vector<Pose2D>& route, MapBuilder* builder) {
  const Pose2D start = world->pose(robot);
  size_t scans = 0;
  for (const Pose2D& pose : route) {
    if (!world->setRobotPose(robot, pose).empty()) continue;
    builder->integrate(composePose(world->pose(robot), {kLaserOffsetX, kLaserOffsetY, 0.0}),
                       world->scan(robot, false));
    ++scans;
  }
  world->setRobotPose(robot, start);
  return scans;
}

}  // namespace world
}  // namespace leader_follower
