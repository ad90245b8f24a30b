#pragma once

#include <vector>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

// Log-odds occupancy mapping with known poses, as gmapping's grid update without the SLAM:
// every ray clears the cells it crosses and marks the cell it ends in.
struct MapBuilderParams {
  double hit_log_odds = 0.85;     // added to the cell a return ends in (p = 0.70)
  double miss_log_odds = -0.4;    // added to each cell a ray crosses (p = 0.40)
  double clamp = 5.0;             // |log odds| limit
  double occupied_thresh = 0.65;  // p above which a cell is saved occupied (map_saver's)
  double free_thresh = 0.196;     // p below which a cell is saved free
};

class MapBuilder {
 public:
  // The output grid takes `geometry`'s size, resolution and origin (its data is ignored).
  MapBuilder(const OccupancyMap& geometry, const MapBuilderParams& params = MapBuilderParams());

  // One scan from the laser's pose in the map frame (base_scan, not base_footprint).
  void integrate(const Pose2D& laser_pose, const LaserScan& scan);
  // Trinary grid: 100 occupied, 0 free, -1 never seen well enough.
  OccupancyMap result() const;
  size_t scanCount() const { return scans_; }

 private:
  void trace(double x0, double y0, double x1, double y1, bool hit);
  void add(int cx, int cy, double delta);

  OccupancyMap grid_;
  MapBuilderParams params_;
  std::vector<float> log_odds_;
  size_t scans_ = 0;
};

// Laser poses for mapping with `robot`: a lattice of `spacing` m over the free space the robot
// can reach from where it stands (each pose a legal placement), in breadth-first order.
std::vector<Pose2D> coverageRoute(World* world, size_t robot, double spacing);

// Poses every `step` m along a polyline of waypoints, yaw along each segment.
std::vector<Pose2D> densifyRoute(const std::vector<Pose2D>& waypoints, double step);

// Moves `robot` through `route` (teleporting; poses it cannot take are skipped) and integrates
// one scan at each, seeing walls only (other robots are not mapped). Returns the number of scans
// integrated.
size_t buildMap(World* world, size_t robot, const std::vector<Pose2D>& route, MapBuilder* builder);

}  // namespace world
}  // namespace leader_follower
