#pragma once

#include "../../core/test/walled_map.hpp"

namespace leader_follower {
namespace nav {
namespace test {

// 4 m x 4 m, 0.05 m cells, walls one cell thick on the border, origin at the lower-left
// corner: free space is [0.05, 3.95]^2 (the walls' inner faces at 0.05 and 3.95 m).
inline OccupancyMap boxMap() { return leader_follower::test::walledMap(80, 80, 0.05); }

}  // namespace test
}  // namespace nav
}  // namespace leader_follower
