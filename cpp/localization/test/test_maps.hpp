#pragma once

#include <cmath>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/localization/laser_model.hpp"

namespace leader_follower {
namespace localization {
namespace test {

// An 8 m x 6 m room at 0.05 m with walls one cell thick, an L-shaped block and a pillar,
// so that no two poses see the same walls.
inline OccupancyMap roomMap() {
  OccupancyMap map;
  map.width = 160;
  map.height = 120;
  map.resolution = 0.05;
  map.origin_x = -1.0;
  map.origin_y = -2.0;
  map.data.assign(static_cast<size_t>(map.width) * map.height, OccupancyMap::kFree);
  auto fill = [&](double x0, double y0, double x1, double y1) {
    for (int cy = 0; cy < map.height; ++cy)
      for (int cx = 0; cx < map.width; ++cx) {
        double x = 0.0, y = 0.0;
        map.cellToWorld(cx, cy, &x, &y);
        if (x >= x0 && x <= x1 && y >= y0 && y <= y1)
          map.data[static_cast<size_t>(cy) * map.width + cx] = OccupancyMap::kOccupied;
      }
  };
  fill(-1.0, -2.0, 7.0, -1.95);
  fill(-1.0, 3.95, 7.0, 4.0);
  fill(-1.0, -2.0, -0.95, 4.0);
  fill(6.95, -2.0, 7.0, 4.0);
  fill(4.0, 1.0, 5.5, 1.5);
  fill(5.0, 1.5, 5.5, 2.8);
  fill(5.0, -1.0, 5.3, -0.7);
  return map;
}

// A scan of `beams` beams over the full circle from a laser at pose, ranges cast in the map
// (steps of 1 cm) to the first occupied cell (or unknown one, with unknown_is_solid),
// max_range where nothing is hit.
inline LaserScan castScan(const OccupancyMap& map, const Pose2D& laser, int beams,
                          double max_range = 3.5, bool unknown_is_solid = false) {
  LaserScan scan;
  scan.angle_min = 0.0;
  scan.angle_increment = 2.0 * M_PI / beams;
  scan.range_min = 0.12;
  scan.range_max = max_range;
  for (int i = 0; i < beams; ++i) {
    const double a = laser.theta + scan.angle_min + i * scan.angle_increment;
    double range = max_range;
    for (double r = 0.0; r < max_range; r += 0.01) {
      int cx = 0, cy = 0;
      if (!map.worldToCell(laser.x + r * std::cos(a), laser.y + r * std::sin(a), &cx, &cy)) break;
      const int8_t cell = map.at(cx, cy);
      if (cell == OccupancyMap::kOccupied || (unknown_is_solid && cell == OccupancyMap::kUnknown)) {
        range = r;
        break;
      }
    }
    scan.ranges.push_back(static_cast<float>(range));
  }
  return scan;
}

}  // namespace test
}  // namespace localization
}  // namespace leader_follower
