#pragma once

#include <string>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"

namespace leader_follower {
namespace world {

// A built map against its source, cell by cell (same size, resolution and origin).
struct MapComparison {
  size_t built_free = 0;            // cells the built map calls free
  size_t built_free_wrong = 0;      // ... of which the source calls occupied or unknown
  size_t built_occupied = 0;        // cells the built map calls occupied
  size_t built_occupied_wrong = 0;  // ... with no solid source cell within one cell
  size_t source_free = 0;           // source free cells connected to the start cell
  size_t source_free_found = 0;     // ... that the built map calls free
  size_t source_walls = 0;          // source occupied cells bordering that free region
  size_t source_walls_found = 0;    // ... with a built occupied cell within one cell

  double freeRecall() const { return ratio(source_free_found, source_free); }
  double wallRecall() const { return ratio(source_walls_found, source_walls); }
  double freePrecision() const { return 1.0 - ratio(built_free_wrong, built_free); }
  double occupiedPrecision() const { return 1.0 - ratio(built_occupied_wrong, built_occupied); }
  std::string summary() const;

 private:
  static double ratio(size_t a, size_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / b; }
};

// Throws std::invalid_argument when the grids differ in size, resolution or origin.
MapComparison compareMaps(const OccupancyMap& built, const OccupancyMap& source,
                          const Pose2D& start, bool unknown_is_solid);

}  // namespace world
}  // namespace leader_follower
