#include "leader_follower/nav/grid_update.hpp"

#include <algorithm>
#include <stdexcept>

namespace leader_follower {
namespace nav {

CellBox changedCells(const std::vector<int8_t>& before, const std::vector<int8_t>& after,
                     int width) {
  if (before.size() != after.size() || width <= 0 || after.size() % width != 0)
    throw std::invalid_argument("changedCells: the grids differ in size");
  const int height = static_cast<int>(after.size() / width);
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y) {
    const size_t row = static_cast<size_t>(y) * width;
    if (std::equal(before.begin() + row, before.begin() + row + width, after.begin() + row))
      continue;
    y0 = std::min(y0, y), y1 = y;
    for (int x = 0; x < width; ++x)
      if (before[row + x] != after[row + x]) x0 = std::min(x0, x), x1 = std::max(x1, x);
  }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

std::vector<int8_t> cropCells(const std::vector<int8_t>& data, int width, const CellBox& box) {
  std::vector<int8_t> out;
  out.reserve(static_cast<size_t>(std::max(0, box.width)) * std::max(0, box.height));
  for (int y = box.y; y < box.y + box.height; ++y) {
    const auto row = data.begin() + static_cast<size_t>(y) * width + box.x;
    out.insert(out.end(), row, row + box.width);
  }
  return out;
}

}  // namespace nav
}  // namespace leader_follower
