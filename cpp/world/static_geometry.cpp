#include "leader_follower/world/static_geometry.hpp"

namespace leader_follower {
namespace world {

bool isSolidCell(const OccupancyMap& map, int cx, int cy, bool unknown_is_solid) {
  const int8_t value = map.at(cx, cy);
  if (value == OccupancyMap::kUnknown) return unknown_is_solid;
  return value >= OccupancyMap::kOccupied;
}

std::vector<CellRect> mergeSolidCells(const OccupancyMap& map, bool unknown_is_solid) {
  std::vector<CellRect> rects;
  std::vector<char> covered(static_cast<size_t>(map.width) * map.height, 0);
  auto free_to_take = [&](int cx, int cy) {
    return !covered[static_cast<size_t>(cy) * map.width + cx] &&
           isSolidCell(map, cx, cy, unknown_is_solid);
  };
  for (int cy = 0; cy < map.height; ++cy) {
    for (int cx = 0; cx < map.width; ++cx) {
      if (!free_to_take(cx, cy)) continue;
      CellRect rect{cx, cy, 1, 1};
      while (rect.cx + rect.width < map.width && free_to_take(rect.cx + rect.width, cy))
        ++rect.width;
      for (bool grow = true; grow && rect.cy + rect.height < map.height;) {
        const int row = rect.cy + rect.height;
        for (int x = rect.cx; x < rect.cx + rect.width && grow; ++x) grow = free_to_take(x, row);
        if (grow) ++rect.height;
      }
      for (int y = rect.cy; y < rect.cy + rect.height; ++y)
        for (int x = rect.cx; x < rect.cx + rect.width; ++x)
          covered[static_cast<size_t>(y) * map.width + x] = 1;
      rects.push_back(rect);
    }
  }
  return rects;
}

}  // namespace world
}  // namespace leader_follower
