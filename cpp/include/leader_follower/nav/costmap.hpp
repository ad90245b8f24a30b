#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/nav/types.hpp"

namespace leader_follower {
namespace nav {

struct CostmapParams {
  double inflation_radius = 1.0;     // m, costs fall to zero beyond this distance
  double cost_scaling_factor = 3.0;  // 1/m, exponential decay rate of the inflation cost
  // costmap_2d's names. Map cells of value unknown_cost_value are unknown; tracked, they
  // stay unknown (cost 255, published -1) and are never traversed, as the simulator's
  // unknown_is_solid: true treats them as walls; untracked they are free space.
  bool track_unknown_space = true;
  int unknown_cost_value = -1;
  double obstacle_range = 3.0;  // m, laser hits farther than this are not marked
  double raytrace_range = 3.5;  // m, laser rays clear cells up to this distance
  // costmap_2d's observation source flags: laser hits mark obstacles, laser rays clear them.
  bool marking = true;
  bool clearing = true;
  // costmap_2d's obstacle_layer/footprint_clearing_enabled: the cells under the robot's
  // footprint are never laser obstacles (the robot stands there), cleared on every scan.
  bool footprint_clearing_enabled = true;
  Footprint footprint = waffleFootprint();
  // Margin kept from laser obstacles by footprintCollides: a hit marks the cell it falls in,
  // so the surface may lie anywhere in that cell (costmap_2d's name). Default 0.075 m.
  double footprint_padding = 0.075;
  // Margin kept from the points of the latest scan themselves (exact positions, so only
  // the range noise matters). Default 0.02 m.
  double scan_padding = 0.02;
};

// A 2-D costmap on the navigation map's grid with costmap_2d's cost values: a static layer
// from the map, a laser obstacle layer (marked by hits, cleared by the rays through them)
// and an inflation layer computed from the distance to the nearest obstacle of either.
class Costmap {
 public:
  static constexpr uint8_t kLethal = 254;
  static constexpr uint8_t kInscribed = 253;
  static constexpr uint8_t kNoInformation = 255;
  static constexpr float kFar = std::numeric_limits<float>::infinity();

  Costmap(const OccupancyMap& map, const CostmapParams& params);

  const OccupancyMap& map() const { return map_; }
  const CostmapParams& params() const { return params_; }
  double inscribedRadius() const { return inscribed_radius_; }
  double circumscribedRadius() const { return circumscribed_radius_; }
  int width() const { return map_.width; }
  int height() const { return map_.height; }
  double resolution() const { return map_.resolution; }

  bool worldToCell(double x, double y, int* cx, int* cy) const {
    return map_.worldToCell(x, y, cx, cy);
  }
  void cellToWorld(int cx, int cy, double* x, double* y) const { map_.cellToWorld(cx, cy, x, y); }

  // Distance (m) from a cell's centre to the nearest obstacle cell's centre; 0 in obstacles.
  float distance(int cx, int cy) const {
    const size_t i = index(cx, cy);
    return std::min(static_distance_[i], laser_distance_[i]);
  }
  // The same for the static map alone (laser obstacles ignored).
  float staticDistance(int cx, int cy) const { return static_distance_[index(cx, cy)]; }
  // Distance at a world point; 0 outside the map.
  float distanceAt(double x, double y) const;
  // The same for the static map alone (laser obstacles ignored).
  float staticDistanceAt(double x, double y) const;
  // The costmap_2d cost of a cell (0..254; 255 for unknown space when tracked).
  uint8_t cost(int cx, int cy) const;
  uint8_t costAt(double x, double y) const;
  bool isUnknown(int cx, int cy) const { return map_.at(cx, cy) == params_.unknown_cost_value; }
  bool isStaticObstacle(int cx, int cy) const { return static_distance_[index(cx, cy)] == 0.0f; }
  bool isLaserObstacle(int cx, int cy) const { return laser_marked_[index(cx, cy)] != 0; }
  size_t laserObstacleCount() const { return laser_cells_.size(); }
  // Changes whenever the obstacles change, so that users can cache what they derive.
  uint64_t version() const { return version_; }

  // One laser scan in the map frame. Every ray clears the laser obstacles it passes before
  // its end (up to raytrace_range); a beam with a return (hit) marks its end cell when it is
  // within obstacle_range. Beams without a return end at raytrace_range and only clear.
  struct Beam {
    Point2D end;
    bool hit = false;
  };
  void updateLaser(const Point2D& origin, const std::vector<Beam>& beams);
  // The same from a robot at `robot` (its base): with footprint_clearing_enabled, the laser
  // obstacles under its footprint are cleared afterwards.
  void updateLaser(const Pose2D& robot, const Point2D& origin, const std::vector<Beam>& beams);
  // Clears the laser obstacles in every cell the footprint at this pose covers.
  void clearFootprint(const Pose2D& pose);
  // Removes every laser obstacle (and scan point) farther than keep_radius from center
  // (move_base's clear-costmap recovery keeps the ones close to the robot); 0 removes all.
  void clearLaserObstacles(const Point2D& center = {}, double keep_radius = 0.0);

  // True when the footprint at this pose touches a static obstacle cell, comes within
  // footprint_padding of a laser obstacle cell or within scan_padding of a point of the
  // latest scan, or leaves the map.
  bool footprintCollides(const Pose2D& pose) const { return footprintCollides(pose, true); }
  // padded false: touching itself only (no footprint_padding, no scan_padding).
  bool footprintCollides(const Pose2D& pose, bool padded) const {
    return footprintCollides(pose, padded ? 1.0 : 0.0);
  }
  // Both paddings times padding_scale (0..1).
  bool footprintCollides(const Pose2D& pose, double padding_scale) const;
  // The returns of the latest scan (map frame), as updateLaser received them.
  const std::vector<Point2D>& scanPoints() const { return scan_points_; }

  // The whole grid as nav_msgs/OccupancyGrid values (0..100, -1 unknown), row-major.
  std::vector<int8_t> toOccupancyData() const;

 private:
  size_t index(int cx, int cy) const { return static_cast<size_t>(cy) * map_.width + cx; }
  uint8_t costFromDistance(float d) const;
  void computeStaticDistance();
  void recomputeLaserDistance();

  OccupancyMap map_;
  CostmapParams params_;
  double inscribed_radius_ = 0.0;
  double circumscribed_radius_ = 0.0;
  std::vector<float> static_distance_;
  std::vector<float> laser_distance_;
  std::vector<uint8_t> laser_marked_;
  std::vector<int> laser_cells_;            // indices of marked cells
  std::vector<int> laser_dirty_;            // cells whose laser distance is finite
  std::vector<Point2D> footprint_samples_;  // points covering the footprint, base frame
  std::vector<Point2D> scan_points_;        // returns of the latest scan, map frame
  uint64_t version_ = 0;
};

}  // namespace nav
}  // namespace leader_follower
