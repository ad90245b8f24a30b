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
struct OdomModelParams {
  double alpha1 = 0.2;
  double alpha2 = 0.2;
  double alpha3 = 0.2;
  double alpha4 = 0.2;
};

// Moves every particle by the odometry motion from odom_old to odom_new (both in the odom
// frame), each with its own sampled noise.
void sampleMotionOdometry(const OdomModelParams& params, const Pose2D& odom_old,
                          const Pose2D& odom_new, Rng* rng, ParticleSet* particles);

}  // namespace localization
}  // namespace leader_follower
