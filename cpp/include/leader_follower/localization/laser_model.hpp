#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/localization/likelihood_field.hpp"
#include "leader_follower/localization/particle.hpp"

namespace leader_follower {
namespace localization {

enum class LaserModelType { kLikelihoodField, kBeam };

// Parses amcl's laser_model_type; throws std::invalid_argument for other names.
LaserModelType laserModelTypeFromName(const std::string& name);

// amcl's laser_* parameters (same names without the prefix, same defaults).
struct LaserModelParams {
  LaserModelType type = LaserModelType::kLikelihoodField;
  int max_beams = 30;
  double min_range = -1.0;  // m; < 0: the scan's range_min
  double max_range = -1.0;  // m; < 0: the scan's range_max
  double z_hit = 0.95;
  double z_short = 0.1;
  double z_max = 0.05;
  double z_rand = 0.05;
  double sigma_hit = 0.2;            // m
  double lambda_short = 0.1;         // 1/m
  double likelihood_max_dist = 2.0;  // m
  // An addition to amcl: unknown map cells are obstacles, to both models (for a world whose
  // laser stops at them). false: the likelihood field takes them for free space and the beam
  // model passes through them.
  bool unknown_is_obstacle = false;
  // An addition to amcl (false: amcl's likelihood field, which skips max-range returns): a
  // return at max range says that the beam passed through no obstacle, so a particle that
  // puts the beam's point at max range inside one (a solid block, unknown cells that are
  // obstacles, off the map), deeper than its surface's cells, counts it as a miss. Without
  // it a solid block pushes the estimate towards where more beams would miss it (amcl's
  // likelihood field only penalises end points off a surface, never a surface where the
  // laser saw none). One lookup per beam, as for an end point; a thin wall with free space
  // behind goes unseen.
  bool max_range_free = false;
};

// One scan, in the laser's frame: beam i at angle_min + i * angle_increment.
struct LaserScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
};

// Multiplies each particle's weight by the likelihood of a scan (amcl's models: the
// likelihood field of Probabilistic Robotics table 6.3, or the beam model of table 6.1,
// both combining beams as amcl does, p = 1 + sum pz^3) and returns the sum of the new
// weights. laser_pose is the laser in the robot's base frame.
class LaserModel {
 public:
  LaserModel(const OccupancyMap& map, const LaserModelParams& params);

  const LaserModelParams& params() const { return params_; }
  double weigh(const LaserScan& scan, const Pose2D& laser_pose, ParticleSet* particles) const;

 private:
  struct Beam {
    double range;
    double angle;
    bool free_to_max;  // a return at (or beyond) max range, not a too-short one
  };
  std::vector<Beam> selectBeams(const LaserScan& scan, double* max_range) const;
  double weighLikelihoodField(const std::vector<Beam>& beams, double max_range,
                              const Pose2D& laser_pose, ParticleSet* particles) const;
  double weighBeam(const std::vector<Beam>& beams, double max_range, const Pose2D& laser_pose,
                   ParticleSet* particles) const;
  double castRay(double x, double y, double angle, double max_range) const;

  LaserModelParams params_;
  OccupancyMap map_;
  DistanceField field_;
  // z_hit * exp(-d^2 / (2 sigma_hit^2)) per cell of the field, and its value off the map.
  std::vector<float> hit_likelihood_;
  double hit_likelihood_outside_ = 0.0;
  // With max_range_free: 1 per cell inside an obstacle, deeper than its surface's cells,
  // where a max-range beam's point at max range is a miss; else 0.
  std::vector<uint8_t> inside_obstacle_;
};

}  // namespace localization
}  // namespace leader_follower
