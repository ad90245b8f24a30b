#include "leader_follower/localization/likelihood_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leader_follower {
namespace localization {
namespace {

// One-dimensional squared Euclidean distance transform of the sampled function f
// (Felzenszwalb and Huttenlocher 2012), in place. v and z are scratch of n and n + 1.
void transform1d(std::vector<double>* f, std::vector<int>* v, std::vector<double>* z,
                 std::vector<double>* out) {
  const std::vector<double>& g = *f;
  const int n = static_cast<int>(g.size());
  const double inf = std::numeric_limits<double>::infinity();
  auto intersection = [&](int q, int p) {
    return ((g[q] + 1.0 * q * q) - (g[p] + 1.0 * p * p)) / (2.0 * q - 2.0 * p);
  };
  int k = 0;
  (*v)[0] = 0;
  (*z)[0] = -inf;
  (*z)[1] = inf;
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, (*v)[k]);
    while (s <= (*z)[k]) {
      --k;
      s = intersection(q, (*v)[k]);
    }
    ++k;
    (*v)[k] = q;
    (*z)[k] = s;
    (*z)[k + 1] = inf;
  }
  out->resize(n);
  k = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[k + 1] < q) ++k;
    const int p = (*v)[k];
    (*out)[q] = 1.0 * (q - p) * (q - p) + g[p];
  }
  f->swap(*out);
}

bool occupied(const OccupancyMap& map, int cx, int cy, bool unknown_is_obstacle) {
  const int8_t cell = map.data[static_cast<size_t>(cy) * map.width + cx];
  return cell > 50 || (unknown_is_obstacle && cell < 0);
}

// An occupied cell next to (8-neighbourhood) a cell that is not occupied: where a beam can
// end. Cells off the grid count as occupied, so a solid region's edge at the map's border is
// no surface.
bool isSurface(const OccupancyMap& map, int cx, int cy, bool unknown_is_obstacle) {
  if (!occupied(map, cx, cy, unknown_is_obstacle)) return false;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = cx + dx, ny = cy + dy;
      if (nx >= 0 && ny >= 0 && nx < map.width && ny < map.height &&
          !occupied(map, nx, ny, unknown_is_obstacle))
        return true;
    }
  return false;
}

}  // namespace

DistanceField::DistanceField(const OccupancyMap& map, double max_distance, bool unknown_is_obstacle)
    : width_(map.width), height_(map.height), max_distance_(max_distance), frame_(map) {
  frame_.data.clear();
  // Beyond any squared distance on the grid and beyond max_distance (in cells), small enough
  // to keep the integers exact.
  const double cap = max_distance / map.resolution + 1.0;
  const double far = 4.0 * (1.0 * width_ * width_ + 1.0 * height_ * height_ + cap * cap) + 1.0;
  std::vector<double> grid(static_cast<size_t>(width_) * height_, far);
  for (int cy = 0; cy < height_; ++cy)
    for (int cx = 0; cx < width_; ++cx)
      if (isSurface(map, cx, cy, unknown_is_obstacle))
        grid[static_cast<size_t>(cy) * width_ + cx] = 0.0;
  const int longest = std::max(width_, height_);
  std::vector<double> line, out;
  std::vector<double> z(longest + 1);
  std::vector<int> v(longest);
  for (int x = 0; x < width_; ++x) {
    line.resize(height_);
    for (int y = 0; y < height_; ++y) line[y] = grid[static_cast<size_t>(y) * width_ + x];
    transform1d(&line, &v, &z, &out);
    for (int y = 0; y < height_; ++y) grid[static_cast<size_t>(y) * width_ + x] = line[y];
  }
  for (int y = 0; y < height_; ++y) {
    const auto row = grid.begin() + static_cast<long>(y) * width_;
    line.assign(row, row + width_);
    transform1d(&line, &v, &z, &out);
    std::copy(line.begin(), line.end(), row);
  }
  distance_.resize(grid.size());
  for (size_t i = 0; i < grid.size(); ++i)
    distance_[i] = static_cast<float>(std::min(std::sqrt(grid[i]) * map.resolution, max_distance));
}

double DistanceField::at(double x, double y) const {
  int cx = 0, cy = 0;
  if (!frame_.worldToCell(x, y, &cx, &cy)) return max_distance_;
  return atCell(cx, cy);
}

}  // namespace localization
}  // namespace leader_follower
