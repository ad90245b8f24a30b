#pragma once

#include <vector>

#include "leader_follower/core/occupancy_map.hpp"

namespace leader_follower {
namespace localization {

// Distance from every cell of a map to the nearest obstacle surface, capped at max_distance
// (Probabilistic Robotics, table 6.3: the likelihood field's precomputed distances). A surface
// is an occupied cell beside one that is not occupied: for walls a few cells thick that is
// every occupied cell, as amcl has it; inside a solid block the distance grows again, so that
// a beam end point deep inside one is no hit (a map whose blocks are filled would otherwise
// let the estimate slide towards every wall, its beams' ends sinking into it unpenalised).
// Unknown cells are obstacles when unknown_is_obstacle is true (a world whose laser stops at
// them), free space otherwise (amcl's likelihood field).
class DistanceField {
 public:
  DistanceField(const OccupancyMap& map, double max_distance, bool unknown_is_obstacle = false);

  int width() const { return width_; }
  int height() const { return height_; }
  double maxDistance() const { return max_distance_; }
  // Distance in m at a cell (no bounds check) and at a map-frame point (max_distance
  // outside the grid).
  float atCell(int cx, int cy) const { return distance_[static_cast<size_t>(cy) * width_ + cx]; }
  double at(double x, double y) const;
  const std::vector<float>& data() const { return distance_; }

 private:
  int width_ = 0;
  int height_ = 0;
  double max_distance_ = 0.0;
  OccupancyMap frame_;  // the map's geometry (data left empty)
  std::vector<float> distance_;
};

}  // namespace localization
}  // namespace leader_follower
