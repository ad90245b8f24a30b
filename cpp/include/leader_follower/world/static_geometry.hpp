#pragma once

#include <vector>

#include "leader_follower/core/occupancy_map.hpp"

namespace leader_follower {
namespace world {

// A block of solid cells: columns [cx, cx + width), rows [cy, cy + height).
struct CellRect {
  int cx = 0;
  int cy = 0;
  int width = 0;
  int height = 0;
};

// Whether a cell stops robots and lasers: occupied, or unknown when unknown_is_solid.
bool isSolidCell(const OccupancyMap& map, int cx, int cy, bool unknown_is_solid);

// Covers every solid cell exactly once with few axis-aligned rectangles (greedy: each
// rectangle grows right as far as it can, then up while the whole row below it stays solid).
std::vector<CellRect> mergeSolidCells(const OccupancyMap& map, bool unknown_is_solid);

}  // namespace world
}  // namespace leader_follower
