#pragma once

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/localization/particle.hpp"
#include "leader_follower/localization/random.hpp"

namespace leader_follower {
namespace localization {

// amcl's odom_model_type "diff": sample_motion_model_odometry (Probabilistic Robotics,
// table 5.6) with amcl's reading of the alphas: alpha1 rotation noise from rotation,
// alpha2 rotation noise from translation, alpha3 translation noise from translation,
// alpha4 translation noise from rotation.
//
// An addition to amcl's model: wheel odometry errs mostly systematically, by scale factors
// of its translation and rotation (a wheel diameter, the wheelbase) that stay the same for a
// whole run, while amcl's alphas are independent from update to update. With scale_sd_trans
// or scale_sd_rot > 0 every particle carries its own scale factors, drawn around 1 with those
// standard deviations and slowly random-walking; resampling keeps the ones that explain the
// scans, so the filter learns the robot's odometry and dead-reckons well where the laser sees
// nothing to correct against (a long corridor, an open hall). 0 and 0: amcl's model.
struct OdomModelParams {
  double alpha1 = 0.2;
  double alpha2 = 0.2;
  double alpha3 = 0.2;
  double alpha4 = 0.2;
  double scale_sd_trans = 0.0;  // fraction
  double scale_sd_rot = 0.0;    // fraction
};

// Odometry travel (m of translation, rad of rotation) over which a particle's scale factors
// random-walk by scale_sd_*: slow enough to keep what the scans taught, fast enough to keep
// the particles' factors apart after resampling.
constexpr double kScaleWalkTranslation = 20.0;
constexpr double kScaleWalkRotation = 20.0;

// Draws every particle's scale factors from their prior, N(1, scale_sd_*^2) (1 when 0).
void drawOdometryScales(const OdomModelParams& params, Rng* rng, ParticleSet* particles);

// Moves every particle by the odometry motion from odom_old to odom_new (both in the odom
// frame), scaled by its own factors, each with its own sampled noise.
void sampleMotionOdometry(const OdomModelParams& params, const Pose2D& odom_old,
                          const Pose2D& odom_new, Rng* rng, ParticleSet* particles);

}  // namespace localization
}  // namespace leader_follower
