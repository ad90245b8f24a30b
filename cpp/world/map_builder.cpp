#include "leader_follower/world/map_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace leader_follower {
namespace world {

MapBuilder::MapBuilder(const OccupancyMap& geometry, const MapBuilderParams& params)
    : grid_(geometry), params_(params) {
  grid_.data.clear();
  log_odds_.assign(static_cast<size_t>(grid_.width) * grid_.height, 0.0f);
}

void MapBuilder::add(int cx, int cy, double delta) {
  float& cell = log_odds_[static_cast<size_t>(cy) * grid_.width + cx];
  cell = static_cast<float>(std::clamp(cell + delta, -params_.clamp, params_.clamp));
}

// Visits every cell the segment crosses (Amanatides & Woo), in grid-local coordinates.
void MapBuilder::trace(double x0, double y0, double x1, double y1, bool hit) {
  const double res = grid_.resolution;
  int cx = static_cast<int>(std::floor(x0 / res)), cy = static_cast<int>(std::floor(y0 / res));
  const int ex = static_cast<int>(std::floor(x1 / res)),
            ey = static_cast<int>(std::floor(y1 / res));
  const double dx = x1 - x0, dy = y1 - y0;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double step_x = dx != 0 ? std::fabs(res / dx) : inf;
  const double step_y = dy != 0 ? std::fabs(res / dy) : inf;
  double next_x = dx != 0 ? ((cx + (sx > 0 ? 1 : 0)) * res - x0) / dx : inf;
  double next_y = dy != 0 ? ((cy + (sy > 0 ? 1 : 0)) * res - y0) / dy : inf;
  while (cx != ex || cy != ey) {
    if (grid_.inBounds(cx, cy)) add(cx, cy, params_.miss_log_odds);
    if (next_x < next_y) {
      if (next_x > 1.0) break;
      next_x += step_x;
      cx += sx;
    } else {
      if (next_y > 1.0) break;
      next_y += step_y;
      cy += sy;
    }
  }
  if (grid_.inBounds(ex, ey)) add(ex, ey, hit ? params_.hit_log_odds : params_.miss_log_odds);
}

void MapBuilder::integrate(const Pose2D& laser_pose, const LaserScan& scan) {
  const double c = std::cos(grid_.origin_yaw), s = std::sin(grid_.origin_yaw);
  auto local = [&](double x, double y, double* lx, double* ly) {
    const double dx = x - grid_.origin_x, dy = y - grid_.origin_y;
    *lx = c * dx + s * dy;
    *ly = -s * dx + c * dy;
  };
  double ox = 0, oy = 0;
  local(laser_pose.x, laser_pose.y, &ox, &oy);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double range = scan.ranges[i];
    if (std::isnan(range) || range < 0.0) continue;
    const bool hit = std::isfinite(range);
    // A return lies on the obstacle's surface: a quarter cell further lands inside its cell.
    const double length = hit ? range + 0.25 * grid_.resolution : scan.range_max;
    const double angle = laser_pose.theta + scan.angle_min + i * scan.angle_increment;
    double ex = 0, ey = 0;
    local(laser_pose.x + length * std::cos(angle), laser_pose.y + length * std::sin(angle), &ex,
          &ey);
    trace(ox, oy, ex, ey, hit);
  }
  ++scans_;
}

OccupancyMap MapBuilder::result() const {
  OccupancyMap out = grid_;
  const double occupied = std::log(params_.occupied_thresh / (1.0 - params_.occupied_thresh));
  const double free = std::log(params_.free_thresh / (1.0 - params_.free_thresh));
  out.data.resize(log_odds_.size());
  for (size_t i = 0; i < log_odds_.size(); ++i) {
    const float l = log_odds_[i];
    out.data[i] = l > occupied ? OccupancyMap::kOccupied
                  : l < free   ? OccupancyMap::kFree
                               : OccupancyMap::kUnknown;
  }
  return out;
}

}  // namespace world
}  // namespace leader_follower
