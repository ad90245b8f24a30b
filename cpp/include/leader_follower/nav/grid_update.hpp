#pragma once

#include <cstdint>
#include <vector>

namespace leader_follower {
namespace nav {

// A rectangle of grid cells: columns x .. x + width - 1, rows y .. y + height - 1.
struct CellBox {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
};

// The smallest box holding every cell in which two row-major grids of the same size and
// `width` differ (costmap_2d's bounds of an update); empty when they are equal.
CellBox changedCells(const std::vector<int8_t>& before, const std::vector<int8_t>& after,
                     int width);

// The cells of `box` of a row-major grid of `width`, row-major.
std::vector<int8_t> cropCells(const std::vector<int8_t>& data, int width, const CellBox& box);

}  // namespace nav
}  // namespace leader_follower
