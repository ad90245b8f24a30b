#pragma once

#include <memory>
#include <optional>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/localization/laser_model.hpp"
#include "leader_follower/localization/motion_model.hpp"
#include "leader_follower/localization/particle_filter.hpp"

namespace leader_follower {
namespace localization {

// Every parameter of amcl that the ROS-free filter reads (amcl's names and defaults).
struct AmclParams {
  FilterParams filter;
  LaserModelParams laser;
  OdomModelParams odom;
  double update_min_d = 0.2;         // m of odometry translation (along x or y) between updates
  double update_min_a = M_PI / 6.0;  // rad of odometry rotation between updates
  int resample_interval = 2;         // filter updates between resamplings
  // amcl's selective_resampling: resample only when the effective particle count
  // 1 / sum w^2 is below half the particles (else the weights carry on to the next update).
  bool selective_resampling = false;
  Pose2D initial_pose;
  std::array<double, 9> initial_cov{0.25, 0, 0, 0, 0.25, 0, 0, 0, (M_PI / 12) * (M_PI / 12)};
};

// Checks every parameter; throws std::invalid_argument naming the first one out of range.
void checkAmclParams(const AmclParams& params);

// amcl's laser-driven cycle: each scan arrives with the odometry pose at its time; the
// filter moves and weighs its particles when the odometry moved by update_min_d or
// update_min_a since the last update (or on the first scan, after a new initial pose or a
// no-motion request), and resamples every resample_interval updates (with
// selective_resampling, only those where the weights have become uneven).
class Amcl {
 public:
  Amcl(const AmclParams& params, const OccupancyMap& map, uint64_t seed = 0);

  const AmclParams& params() const { return params_; }
  const ParticleFilter& filter() const { return filter_; }

  // Particles around a pose (the initialpose topic; amcl's initial_pose_* at start).
  void setInitialPose(const Pose2D& pose, const std::array<double, 9>& covariance);
  // Particles over all free space (the global_localization service).
  void globalLocalization();
  // The next scan updates the filter even without motion (request_nomotion_update).
  void requestNoMotionUpdate() { force_update_ = true; }

  // Returns true when the filter was updated (a new estimate is available).
  bool processScan(const LaserScan& scan, const Pose2D& odom, const Pose2D& laser_pose);
  PoseEstimate estimate() const { return estimate_; }
  // map -> odom from the estimate and the odometry pose of the last update.
  Pose2D mapToOdom() const;
  bool hasEstimate() const { return has_estimate_; }

 private:
  AmclParams params_;
  ParticleFilter filter_;
  LaserModel laser_model_;
  std::optional<Pose2D> last_odom_;
  bool force_update_ = true;
  int resample_count_ = 0;
  PoseEstimate estimate_;
  Pose2D estimate_odom_;
  bool has_estimate_ = false;
};

}  // namespace localization
}  // namespace leader_follower
