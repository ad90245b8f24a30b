#pragma once

#include <cstdint>

#include "leader_follower/world/noise.hpp"

namespace leader_follower {
namespace localization {

// The simulator's platform-independent generator, so that a seed gives the same filter
// run everywhere.
using Rng = world::Rng;

}  // namespace localization
}  // namespace leader_follower
