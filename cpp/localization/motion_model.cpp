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

void drawOdometryScales(const OdomModelParams& params, Rng* rng, ParticleSet* particles) {
  for (Particle& p : *particles) {
    p.trans_scale =
        1.0 + (params.scale_sd_trans > 0.0 ? rng->gaussian(params.scale_sd_trans) : 0.0);
    p.rot_scale = 1.0 + (params.scale_sd_rot > 0.0 ? rng->gaussian(params.scale_sd_rot) : 0.0);
  }
}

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
  // The odometry's rotation, split between before and after the translation (not rot1 and
  // rot2 themselves: a reverse's rot1 of nearly pi is no turn to scale).
  const double turn = normalizeAngle(odom_new.theta - odom_old.theta);
  const double walk_trans = params.scale_sd_trans * std::sqrt(trans / kScaleWalkTranslation);
  const double walk_rot = params.scale_sd_rot * std::sqrt(std::fabs(turn) / kScaleWalkRotation);
  for (Particle& p : *particles) {
    if (walk_trans > 0.0) p.trans_scale += rng->gaussian(walk_trans);
    if (walk_rot > 0.0) p.rot_scale += rng->gaussian(walk_rot);
    const double extra_turn = 0.5 * (p.rot_scale - 1.0) * turn;
    const double rot1_hat = rot1 + extra_turn - rng->gaussian(sd_rot1);
    const double trans_hat = p.trans_scale * trans - rng->gaussian(sd_trans);
    const double rot2_hat = rot2 + extra_turn - rng->gaussian(sd_rot2);
    p.pose.x += trans_hat * std::cos(p.pose.theta + rot1_hat);
    p.pose.y += trans_hat * std::sin(p.pose.theta + rot1_hat);
    p.pose.theta = normalizeAngle(p.pose.theta + rot1_hat + rot2_hat);
  }
}

}  // namespace localization
}  // namespace leader_follower
