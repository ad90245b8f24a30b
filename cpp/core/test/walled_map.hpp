#pragma once

#include <cstddef>

#include "leader_follower/core/occupancy_map.hpp"

namespace leader_follower {
namespace test {

// A free rectangle of width x height cells with walls one cell thick along its edges, its
// lower-left corner at (origin_x, origin_y).
inline OccupancyMap walledMap(int width, int height, double resolution, double origin_x = 0.0,
                              double origin_y = 0.0) {
  OccupancyMap map;
  map.width = width;
  map.height = height;
  map.resolution = resolution;
  map.origin_x = origin_x;
  map.origin_y = origin_y;
  map.data.assign(static_cast<size_t>(width) * height, OccupancyMap::kFree);
  const auto wall = [&](int cx, int cy) {
    map.data[static_cast<size_t>(cy) * width + cx] = OccupancyMap::kOccupied;
  };
  for (int cx = 0; cx < width; ++cx) {
    wall(cx, 0);
    wall(cx, height - 1);
  }
  for (int cy = 0; cy < height; ++cy) {
    wall(0, cy);
    wall(width - 1, cy);
  }
  return map;
}

}  // namespace test
}  // namespace leader_follower
