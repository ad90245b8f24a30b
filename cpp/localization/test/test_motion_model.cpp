#include <gtest/gtest.h>

#include <cmath>

#include "leader_follower/localization/motion_model.hpp"

namespace loc = leader_follower::localization;
using leader_follower::composePose;
using leader_follower::normalizeAngle;
using leader_follower::Pose2D;
using leader_follower::relativePose;

TEST(MotionModel, NoiselessMotionIsTheOdometryIncrementInEachParticlesFrame) {
  const loc::OdomModelParams exact{0.0, 0.0, 0.0, 0.0};
  loc::Rng rng(1);
  const Pose2D odom_old{1.0, 2.0, 0.5}, odom_new{1.4, 2.3, 0.9};
  loc::ParticleSet particles = {{{0.0, 0.0, 0.0}, 1.0}, {{-3.0, 1.0, 2.5}, 1.0}};
  const loc::ParticleSet before = particles;
  loc::sampleMotionOdometry(exact, odom_old, odom_new, &rng, &particles);
  const Pose2D step = relativePose(odom_old, odom_new);
  for (size_t i = 0; i < particles.size(); ++i) {
    const Pose2D expected = composePose(before[i].pose, step);
    EXPECT_NEAR(particles[i].pose.x, expected.x, 1e-9);
    EXPECT_NEAR(particles[i].pose.y, expected.y, 1e-9);
    EXPECT_NEAR(normalizeAngle(particles[i].pose.theta - expected.theta), 0.0, 1e-9);
  }
}

TEST(MotionModel, ReversingIsAShortTranslationNotAHalfTurn) {
  const loc::OdomModelParams exact{0.0, 0.0, 0.0, 0.0};
  loc::Rng rng(1);
  loc::ParticleSet particles = {{{0.0, 0.0, 0.0}, 1.0}};
  loc::sampleMotionOdometry(exact, {0, 0, 0}, {-0.3, 0, 0}, &rng, &particles);
  EXPECT_NEAR(particles[0].pose.x, -0.3, 1e-9);
  EXPECT_NEAR(particles[0].pose.theta, 0.0, 1e-9);
  // With noise, a straight reverse spreads heading by alpha2 * trans^2 only (the half turn
  // counts as no rotation).
  const loc::OdomModelParams rotation_only{1.0, 0.0, 0.0, 0.0};
  particles.assign(2000, {{0.0, 0.0, 0.0}, 1.0});
  loc::sampleMotionOdometry(rotation_only, {0, 0, 0}, {-0.3, 0, 0}, &rng, &particles);
  for (const auto& p : particles) ASSERT_NEAR(p.pose.theta, 0.0, 1e-9);
}

TEST(MotionModel, SpreadGrowsWithAlphaAndMeanStaysOnTheMotion) {
  loc::Rng rng(7);
  double previous_sd = 0.0;
  for (double alpha : {0.01, 0.1, 0.4}) {
    loc::ParticleSet particles(4000, {{0.0, 0.0, 0.0}, 1.0});
    loc::sampleMotionOdometry({alpha, alpha, alpha, alpha}, {0, 0, 0}, {1.0, 0.0, 0.0}, &rng,
                              &particles);
    double mx = 0.0, my = 0.0;
    for (const auto& p : particles) {
      mx += p.pose.x / particles.size();
      my += p.pose.y / particles.size();
    }
    double var = 0.0;
    for (const auto& p : particles) var += (p.pose.x - mx) * (p.pose.x - mx) / particles.size();
    // Translation sd is sqrt(alpha3) * 1 m; the mean is shortened a little by heading noise.
    EXPECT_NEAR(std::sqrt(var), std::sqrt(alpha), 0.1 * std::sqrt(alpha) + 0.01);
    EXPECT_NEAR(mx, 1.0, 0.05 + alpha * 0.6);
    EXPECT_NEAR(my, 0.0, 0.05);
    EXPECT_GT(std::sqrt(var), previous_sd);
    previous_sd = std::sqrt(var);
  }
}

TEST(MotionModel, AParticlesScaleFactorsScaleItsTranslationAndTurn) {
  const loc::OdomModelParams exact{0.0, 0.0, 0.0, 0.0};
  loc::Rng rng(3);
  loc::ParticleSet particles = {{{0.0, 0.0, 0.0}, 1.0, 1.1, 0.9}};
  loc::sampleMotionOdometry(exact, {0, 0, 0}, {1.0, 0, 0}, &rng, &particles);
  EXPECT_NEAR(particles[0].pose.x, 1.1, 1e-9);
  particles[0].pose = {0.0, 0.0, 0.0};
  loc::sampleMotionOdometry(exact, {0, 0, 0}, {0, 0, 1.0}, &rng, &particles);
  EXPECT_NEAR(particles[0].pose.theta, 0.9, 1e-9);
  // Reversing: rot1 of pi is no turn, so nothing to scale but the translation.
  particles[0].pose = {0.0, 0.0, 0.0};
  loc::sampleMotionOdometry(exact, {0, 0, 0}, {-0.5, 0, 0}, &rng, &particles);
  EXPECT_NEAR(particles[0].pose.x, -0.55, 1e-9);
  EXPECT_NEAR(particles[0].pose.theta, 0.0, 1e-9);
}

TEST(MotionModel, ScaleFactorsAreDrawnFromTheirPrior) {
  loc::Rng rng(5);
  loc::ParticleSet particles(4000, {{0.0, 0.0, 0.0}, 1.0});
  loc::OdomModelParams params{0.0, 0.0, 0.0, 0.0};
  loc::drawOdometryScales(params, &rng, &particles);
  for (const auto& p : particles) ASSERT_EQ(p.trans_scale, 1.0);
  params.scale_sd_trans = 0.01;
  params.scale_sd_rot = 0.02;
  loc::drawOdometryScales(params, &rng, &particles);
  double mean = 0.0, var_t = 0.0, var_r = 0.0;
  for (const auto& p : particles) mean += p.trans_scale / particles.size();
  for (const auto& p : particles) {
    var_t += (p.trans_scale - 1.0) * (p.trans_scale - 1.0) / particles.size();
    var_r += (p.rot_scale - 1.0) * (p.rot_scale - 1.0) / particles.size();
  }
  EXPECT_NEAR(mean, 1.0, 0.001);
  EXPECT_NEAR(std::sqrt(var_t), 0.01, 0.001);
  EXPECT_NEAR(std::sqrt(var_r), 0.02, 0.002);
}
