#pragma once

#include <array>
#include <vector>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/localization/particle.hpp"
#include "leader_follower/localization/random.hpp"

namespace leader_follower {
namespace localization {

// amcl's filter parameters (same names, same defaults).
struct FilterParams {
  int min_particles = 100;
  int max_particles = 5000;
  double kld_err = 0.01;
  double kld_z = 0.99;
  double recovery_alpha_slow = 0.0;  // 0 (with alpha_fast 0): no random particles
  double recovery_alpha_fast = 0.0;
};

// Checks the parameters; throws std::invalid_argument naming the first one out of range.
void checkFilterParams(const FilterParams& params);

// The pose estimate: the weighted mean of the heaviest cluster of particles and its
// covariance over x, y, yaw (row-major 3 x 3).
struct PoseEstimate {
  Pose2D mean;
  std::array<double, 9> covariance{};
  double weight = 0.0;  // the cluster's share of the total weight
  int clusters = 0;
};

// Histogram bin of a pose as amcl's kd-tree uses it for KLD-sampling and clustering:
// 0.5 m x 0.5 m x 10 degrees.
struct PoseBin {
  int x, y, yaw;
  bool operator==(const PoseBin& o) const { return x == o.x && y == o.y && yaw == o.yaw; }
};
PoseBin binOf(const Pose2D& pose);

// Number of particles KLD-sampling asks for when k bins are occupied (Fox 2003;
// Probabilistic Robotics table 8.4), before clamping to [min_particles, max_particles].
// kld_z is, as in amcl, the standard normal quantile itself (amcl's 0.99, not a probability).
int kldSampleCount(int k, double kld_err, double kld_z);

// Augmented MCL with KLD-sampling (Probabilistic Robotics tables 8.3 and 8.4), resampling
// with the low-variance sampler (table 4.4).
class ParticleFilter {
 public:
  // free_map: the map whose free cells are where random particles are drawn.
  ParticleFilter(const FilterParams& params, const OccupancyMap& free_map, uint64_t seed);

  const FilterParams& params() const { return params_; }
  const ParticleSet& particles() const { return particles_; }
  ParticleSet* mutableParticles() { return &particles_; }
  Rng* rng() { return &rng_; }

  // max_particles drawn from a Gaussian (covariance over x, y, yaw, row-major).
  void initGaussian(const Pose2D& mean, const std::array<double, 9>& covariance);
  // max_particles drawn uniformly over the free cells, yaw uniform.
  void initUniform();
  // Normalises the weights after a measurement update whose weight sum is total, and
  // updates the long- and short-term averages of the measurement likelihood.
  void normalize(double total);
  // Draws the next particle set: low-variance draws from the current weights, kept in
  // random order until KLD-sampling's count for the bins filled so far is reached; each one
  // is replaced by a random pose with probability max(0, 1 - w_fast / w_slow).
  void resample();
  // 1 / sum of the squared weights (weights normalised): the particle count a set of equal
  // weights would need to carry as much information.
  double effectiveSampleSize() const;
  PoseEstimate estimate() const;

 private:
  Pose2D randomFreePose();

  FilterParams params_;
  Rng rng_;
  std::vector<std::array<double, 2>> free_cells_;  // centres of free cells
  double cell_size_ = 0.0;
  ParticleSet particles_;
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
};

}  // namespace localization
}  // namespace leader_follower
