#include <gtest/gtest.h>

#include <vector>

#include "leader_follower/nav/grid_update.hpp"

namespace leader_follower {
namespace nav {
namespace {

TEST(GridUpdate, EqualGridsHaveNoChange) {
  const std::vector<int8_t> grid(12, 0);
  EXPECT_TRUE(changedCells(grid, grid, 4).empty());
}

TEST(GridUpdate, TheBoxHoldsEveryChangedCellAndNoMoreRows) {
  std::vector<int8_t> before(5 * 4, 0), after = before;  // 5 wide, 4 high
  after[1 * 5 + 3] = 100;                                // (3, 1)
  after[2 * 5 + 1] = -1;                                 // (1, 2)
  const CellBox box = changedCells(before, after, 5);
  EXPECT_EQ(box.x, 1);
  EXPECT_EQ(box.y, 1);
  EXPECT_EQ(box.width, 3);
  EXPECT_EQ(box.height, 2);
  const std::vector<int8_t> cells = cropCells(after, 5, box);
  EXPECT_EQ(cells, (std::vector<int8_t>{0, 0, 100, -1, 0, 0}));
  // Writing the cells back into the old grid gives the new one.
  for (int y = 0; y < box.height; ++y)
    for (int x = 0; x < box.width; ++x)
      before[(box.y + y) * 5 + box.x + x] = cells[y * box.width + x];
  EXPECT_EQ(before, after);
}

TEST(GridUpdate, GridsOfDifferentSizesAreRefused) {
  EXPECT_THROW(changedCells(std::vector<int8_t>(6), std::vector<int8_t>(8), 2),
               std::invalid_argument);
}

}  // namespace
}  // namespace nav
}  // namespace leader_follower
