#pragma once

#include <vector>

#include "leader_follower/core/geometry.hpp"

namespace leader_follower {
namespace localization {

struct Particle {
  Pose2D pose;
  double weight = 0.0;
  // The particle's guess of the robot's true motion per unit of odometry motion, translation
  // and rotation (1: the odometry is exact; see OdomModelParams::scale_sd_*).
  double trans_scale = 1.0;
  double rot_scale = 1.0;
};

using ParticleSet = std::vector<Particle>;

}  // namespace localization
}  // namespace leader_follower
