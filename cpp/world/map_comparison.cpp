#include "leader_follower/world/map_comparison.hpp"

#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "leader_follower/world/static_geometry.hpp"

namespace leader_follower {
namespace world {
namespace {

bool anyWithinOneCell(const OccupancyMap& map, int cx, int cy, bool (*test)(int8_t, bool),
                      bool unknown_is_solid) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (map.inBounds(cx + dx, cy + dy) && test(map.at(cx + dx, cy + dy), unknown_is_solid))
        return true;
  return false;
}

bool solid(int8_t value, bool unknown_is_solid) {
  return value == OccupancyMap::kUnknown ? unknown_is_solid : value >= OccupancyMap::kOccupied;
}

bool occupied(int8_t value, bool) { return value == OccupancyMap::kOccupied; }

// Source free cells 4-connected to the start cell.
std::vector<char> freeRegion(const OccupancyMap& source, int sx, int sy) {
  std::vector<char> region(source.data.size(), 0);
  if (!source.inBounds(sx, sy) || source.at(sx, sy) != OccupancyMap::kFree) return region;
  std::deque<std::pair<int, int>> queue{{sx, sy}};
  region[static_cast<size_t>(sy) * source.width + sx] = 1;
  while (!queue.empty()) {
    const auto [cx, cy] = queue.front();
    queue.pop_front();
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int nx = cx + dx, ny = cy + dy;
      if (!source.inBounds(nx, ny) || source.at(nx, ny) != OccupancyMap::kFree) continue;
      char& mark = region[static_cast<size_t>(ny) * source.width + nx];
      if (mark) continue;
      mark = 1;
      queue.push_back({nx, ny});
    }
  }
  return region;
}

}  // namespace

std::string MapComparison::summary() const {
  std::ostringstream out;
  out.precision(4);
  out << "free cells found " << source_free_found << "/" << source_free << " ("
      << 100.0 * freeRecall() << " %), walls found " << source_walls_found << "/" << source_walls
      << " (" << 100.0 * wallRecall() << " %), built free wrong " << built_free_wrong << "/"
      << built_free << ", built occupied wrong " << built_occupied_wrong << "/" << built_occupied;
  return out.str();
}

MapComparison compareMaps(const OccupancyMap& built, const OccupancyMap& source,
                          const Pose2D& start, bool unknown_is_solid) {
  if (built.width != source.width || built.height != source.height ||
      std::fabs(built.resolution - source.resolution) > 1e-9 ||
      std::fabs(built.origin_x - source.origin_x) > 1e-9 ||
      std::fabs(built.origin_y - source.origin_y) > 1e-9)
    throw std::invalid_argument("compareMaps: the maps differ in size, resolution or origin");
  MapComparison result;
  int sx = 0, sy = 0;
  source.worldToCell(start.x, start.y, &sx, &sy);
  const std::vector<char> region = freeRegion(source, sx, sy);
  for (int cy = 0; cy < source.height; ++cy) {
    for (int cx = 0; cx < source.width; ++cx) {
      const size_t i = static_cast<size_t>(cy) * source.width + cx;
      const int8_t b = built.data[i], s = source.data[i];
      if (b == OccupancyMap::kFree) {
        ++result.built_free;
        if (s != OccupancyMap::kFree) ++result.built_free_wrong;
      } else if (b == OccupancyMap::kOccupied) {
        ++result.built_occupied;
        if (!anyWithinOneCell(source, cx, cy, solid, unknown_is_solid))
          ++result.built_occupied_wrong;
      }
      if (region[i]) {
        ++result.source_free;
        if (b == OccupancyMap::kFree) ++result.source_free_found;
      } else if (s == OccupancyMap::kOccupied) {
        bool borders = false;
        for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const int nx = cx + dx, ny = cy + dy;
          borders = borders || (source.inBounds(nx, ny) &&
                                region[static_cast<size_t>(ny) * source.width + nx]);
        }
        if (!borders) continue;
        ++result.source_walls;
        if (anyWithinOneCell(built, cx, cy, occupied, false)) ++result.source_walls_found;
      }
    }
  }
  return result;
}

}  // namespace world
}  // namespace leader_follower
