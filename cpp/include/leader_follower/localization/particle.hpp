#pragma once

#include <vector>

#include "leader_follower/core/geometry.hpp"

namespace leader_follower {
namespace localization {

struct Particle {
  Pose2D pose;
  double weight = 0.0;
};

using ParticleSet = std::vector<Particle>;

}  // namespace localization
}  // namespace leader_follower
