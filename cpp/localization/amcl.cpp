#include "leader_follower/localization/amcl.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace leader_follower {
namespace localization {
namespace {

void require(bool ok, const std::string& key, double value, const std::string& rule) {
  if (!ok) throw std::invalid_argument(key + " = " + std::to_string(value) + ": " + rule);
}

}  // namespace

void checkAmclParams(const AmclParams& p) {
  checkFilterParams(p.filter);
  const LaserModelParams& l = p.laser;
  require(l.max_beams >= 2, "laser_max_beams", l.max_beams, "must be >= 2");
  for (const auto& [key, value] : {std::pair<const char*, double>{"laser_z_hit", l.z_hit},
                                   {"laser_z_short", l.z_short},
                                   {"laser_z_max", l.z_max},
                                   {"laser_z_rand", l.z_rand}})
    require(value >= 0.0 && value <= 1.0, key, value, "must be in [0, 1]");
  require(l.z_hit + l.z_rand > 0.0, "laser_z_hit", l.z_hit,
          "laser_z_hit + laser_z_rand must be > 0");
  require(l.sigma_hit > 0.0, "laser_sigma_hit", l.sigma_hit, "must be > 0");
  require(l.lambda_short > 0.0, "laser_lambda_short", l.lambda_short, "must be > 0");
  require(l.likelihood_max_dist > 0.0, "laser_likelihood_max_dist", l.likelihood_max_dist,
          "must be > 0");
  for (const auto& [key, value] : {std::pair<const char*, double>{"odom_alpha1", p.odom.alpha1},
                                   {"odom_alpha2", p.odom.alpha2},
                                   {"odom_alpha3", p.odom.alpha3},
                                   {"odom_alpha4", p.odom.alpha4}})
    require(value >= 0.0 && std::isfinite(value), key, value, "must be a finite number >= 0");
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"odom_scale_sd_trans", p.odom.scale_sd_trans},
        {"odom_scale_sd_rot", p.odom.scale_sd_rot}})
    require(value >= 0.0 && value <= 0.5, key, value, "must be in [0, 0.5]");
  require(p.update_min_d >= 0.0, "update_min_d", p.update_min_d, "must be >= 0");
  require(p.update_min_a >= 0.0, "update_min_a", p.update_min_a, "must be >= 0");
  require(p.resample_interval >= 1, "resample_interval", p.resample_interval, "must be >= 1");
  const char* cov_keys[3] = {"initial_cov_xx", "initial_cov_yy", "initial_cov_aa"};
  for (int i = 0; i < 3; ++i)
    require(p.initial_cov[i * 4] >= 0.0, cov_keys[i], p.initial_cov[i * 4], "must be >= 0");
}

Amcl::Amcl(const AmclParams& params, const OccupancyMap& map, uint64_t seed)
    : params_(params), filter_(params.filter, map, seed), laser_model_(map, params.laser) {
  checkAmclParams(params_);
  setInitialPose(params_.initial_pose, params_.initial_cov);
}

void Amcl::setInitialPose(const Pose2D& pose, const std::array<double, 9>& covariance) {
  filter_.initGaussian(pose, covariance);
  drawOdometryScales(params_.odom, filter_.rng(), filter_.mutableParticles());
  last_odom_.reset();
  force_update_ = true;
  resample_count_ = 0;
}

void Amcl::globalLocalization() {
  filter_.initUniform();
  drawOdometryScales(params_.odom, filter_.rng(), filter_.mutableParticles());
  last_odom_.reset();
  force_update_ = true;
  resample_count_ = 0;
}

bool Amcl::processScan(const LaserScan& scan, const Pose2D& odom, const Pose2D& laser_pose) {
  bool update = force_update_;
  if (last_odom_) {
    const double dx = odom.x - last_odom_->x, dy = odom.y - last_odom_->y;
    const double da = normalizeAngle(odom.theta - last_odom_->theta);
    update = update || std::fabs(dx) > params_.update_min_d ||
             std::fabs(dy) > params_.update_min_d || std::fabs(da) > params_.update_min_a;
    if (!update) return false;
    sampleMotionOdometry(params_.odom, *last_odom_, odom, filter_.rng(),
                         filter_.mutableParticles());
  }
  last_odom_ = odom;
  force_update_ = false;
  filter_.normalize(laser_model_.weigh(scan, laser_pose, filter_.mutableParticles()));
  if (++resample_count_ % params_.resample_interval == 0 &&
      (!params_.selective_resampling ||
       filter_.effectiveSampleSize() < 0.5 * filter_.particles().size()))
    filter_.resample();
  estimate_ = filter_.estimate();
  estimate_odom_ = odom;
  has_estimate_ = true;
  return true;
}

Pose2D Amcl::mapToOdom() const {
  return composePose(estimate_.mean, relativePose(estimate_odom_, Pose2D()));
}

}  // namespace localization
}  // namespace leader_follower
