#pragma once

#include "leader_follower/core/occupancy_map.hpp"

namespace leader_follower {
namespace nav {
namespace test {

// 4 m x 4 m, 0.05 m cells, walls one cell thick on the border, origin at the lower-left
// corner: free space is [0.05, 3.95]^2 (the walls' inner faces at 0.05 and 3.95 m).
inline OccupancyMap boxMap() {
  OccupancyMap map;
  map.width = map.height = 80;
  map.resolution = 0.05;
  map.data.assign(80 * 80, OccupancyMap::kFree);
  for (int i = 0; i < 80; ++i) {
    map.data[i] = map.data[79 * 80 + i] = OccupancyMap::kOccupied;
    map.data[i * 80] = map.data[i * 80 + 79] = OccupancyMap::kOccupied;
  }
  return map;
}

}  // namespace test
}  // namespace nav
}  // namespace leader_follower
