#include "leader_follower/localization/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace leader_follower {
namespace localization {
namespace {

// The size of a rotation as a source of noise: turning by nearly pi is a small turn
// driven backwards (amcl's treatment of reversing).
double rotationNoise(double rotation) {
  return std::min(std::fabs(normalizeAngle(rotation)), std::fabs(normalizeAngle(rotation - M_PI)));
}

}  // namespace

void sampleMotionOdometry(const OdomModelParams& params, const Pose2D& odom_old,
                          const Pose2D& odom_new, Rng* rng, ParticleSet* particles) {
  const double dx = odom_new.x - odom_old.x, dy = odom_new.y - odom_old.y;
  const double trans = std::hypot(dx, dy);
  const double rot1 = trans < 0.01 ? 0.0 : normalizeAngle(std::atan2(dy, dx) - odom_old.theta);
  const double rot2 = normalizeAngle(odom_new.theta - odom_old.theta - rot1);
  const double rot1_noise = rotationNoise(rot1), rot2_noise = rotationNoise(rot2);
  const double sd_rot1 =
      std::sqrt(params.alpha1 * rot1_noise * rot1_noise + params.alpha2 * trans * trans);
  const double sd_rot2 =
      std::sqrt(params.alpha1 * rot2_noise * rot2_noise + params.alpha2 * trans * trans);
  const double sd_trans =
      std::sqrt(params.alpha3 * trans * trans + params.alpha4 * rot1_noise * rot1_noise +
                params.alpha4 * rot2_noise * rot2_noise);
  for (Particle& p : *particles) {
    const double rot1_hat = rot1 - rng->gaussian(sd_rot1);
    const double trans_hat = trans - rng->gaussian(sd_trans);
    const double rot2_hat = rot2 - rng->gaussian(sd_rot2);
    p.pose.x += trans_hat * std::cos(p.pose.theta + rot1_hat);
    p.pose.y += trans_hat * std::sin(p.pose.theta + rot1_hat);
    p.pose.theta = normalizeAngle(p.pose.theta + rot1_hat + rot2_hat);
  }
}

}  // namespace localization
}  // namespace leader_follower
