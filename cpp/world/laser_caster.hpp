#pragma once

#include <box2d/box2d.h>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/world/noise.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

// Casts one sweep of `laser` from `origin` (the base_scan pose in the map) against every
// fixture of `scene` except those of `self` (and of every body but `walls` when `walls` is
// set); Gaussian range noise from `rng` when enabled.
LaserScan castLaser(const b2World& scene, const b2Body* self, const b2Body* walls,
                    const Pose2D& origin, const LaserConfig& laser, Rng* rng);

}  // namespace world
}  // namespace leader_follower
