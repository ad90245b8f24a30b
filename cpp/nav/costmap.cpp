#include "leader_follower/nav/costmap.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace leader_follower {
namespace nav {
namespace {

constexpr int8_t kOccupiedThreshold = 65;

double pointSegmentDistance(const Point2D& p, const Point2D& a, const Point2D& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

bool insidePolygon(const Footprint& poly, double x, double y) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2D& a = poly[i];
    const Point2D& b = poly[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

}  // namespace

double inscribedRadius(const Footprint& footprint) {
  double r = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < footprint.size(); ++i)
    r = std::min(
        r, pointSegmentDistance({0.0, 0.0}, footprint[i], footprint[(i + 1) % footprint.size()]));
  return r;
}

double circumscribedRadius(const Footprint& footprint) {
  double r = 0.0;
  for (const Point2D& p : footprint) r = std::max(r, std::hypot(p.x, p.y));
  return r;
}

Costmap::Costmap(const OccupancyMap& map, const CostmapParams& params)
    : map_(map), params_(params) {
  if (map_.width <= 0 || map_.height <= 0 || map_.resolution <= 0.0 ||
      map_.data.size() != static_cast<size_t>(map_.width) * map_.height)
    throw std::invalid_argument("costmap: the map is empty or its size does not match its data");
  if (params_.footprint.size() < 3)
    throw std::invalid_argument("costmap: footprint needs at least 3 points");
  if (!(params_.scan_padding >= 0.0))
    throw std::invalid_argument("costmap: scan_padding must be >= 0");
  if (!(params_.footprint_padding >= 0.0) || params_.footprint_padding > params_.inflation_radius)
    throw std::invalid_argument("costmap: footprint_padding must be in [0, inflation_radius]");
  if (!(params_.inflation_radius >= 0.0) || !(params_.cost_scaling_factor > 0.0))
    throw std::invalid_argument("costmap: inflation_radius must be >= 0, cost_scaling_factor > 0");
  inscribed_radius_ = nav::inscribedRadius(params_.footprint);
  circumscribed_radius_ = nav::circumscribedRadius(params_.footprint);
  laser_distance_.assign(map_.data.size(), kFar);
  laser_marked_.assign(map_.data.size(), 0);
  computeStaticDistance();

  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;
  for (const Point2D& p : params_.footprint) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  const double step = map_.resolution / 2.0;
  for (double x = min_x; x <= max_x + 1e-9; x += step)
    for (double y = min_y; y <= max_y + 1e-9; y += step)
      if (insidePolygon(params_.footprint, x, y)) footprint_samples_.push_back({x, y});
  for (size_t i = 0; i < params_.footprint.size(); ++i) {
    const Point2D& a = params_.footprint[i];
    const Point2D& b = params_.footprint[(i + 1) % params_.footprint.size()];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / step)));
    for (int k = 0; k < n; ++k)
      footprint_samples_.push_back({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n});
  }
}

void Costmap::computeStaticDistance() {
  cv::Mat free_mask(map_.height, map_.width, CV_8UC1);
  for (int cy = 0; cy < map_.height; ++cy)
    for (int cx = 0; cx < map_.width; ++cx) {
      const int8_t v = map_.at(cx, cy);
      const bool obstacle =
          v == params_.unknown_cost_value ? params_.track_unknown_space : v >= kOccupiedThreshold;
      free_mask.at<uint8_t>(cy, cx) = obstacle ? 0 : 255;
    }
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  static_distance_.resize(map_.data.size());
  const float res = static_cast<float>(map_.resolution);
  for (int cy = 0; cy < map_.height; ++cy)
    for (int cx = 0; cx < map_.width; ++cx)
      static_distance_[index(cx, cy)] = dist.at<float>(cy, cx) * res;
}

float Costmap::distanceAt(double x, double y) const {
  int cx = 0, cy = 0;
  if (!worldToCell(x, y, &cx, &cy)) return 0.0f;
  return distance(cx, cy);
}

float Costmap::staticDistanceAt(double x, double y) const {
  int cx = 0, cy = 0;
  if (!worldToCell(x, y, &cx, &cy)) return 0.0f;
  return static_distance_[index(cx, cy)];
}

uint8_t Costmap::costFromDistance(float d) const {
  if (d <= 0.0f) return kLethal;
  if (d <= inscribed_radius_) return kInscribed;
  if (d > params_.inflation_radius) return 0;
  const double c =
      (kInscribed - 1) * std::exp(-params_.cost_scaling_factor * (d - inscribed_radius_));
  return static_cast<uint8_t>(c);
}

uint8_t Costmap::cost(int cx, int cy) const {
  if (params_.track_unknown_space && isUnknown(cx, cy) && !isLaserObstacle(cx, cy))
    return kNoInformation;
  return costFromDistance(distance(cx, cy));
}

uint8_t Costmap::costAt(double x, double y) const {
  int cx = 0, cy = 0;
  if (!worldToCell(x, y, &cx, &cy)) return kLethal;
  return cost(cx, cy);
}

void Costmap::updateLaser(const Pose2D& robot, const Point2D& origin,
                          const std::vector<Beam>& beams) {
  updateLaser(origin, beams);
  if (params_.footprint_clearing_enabled) clearFootprint(robot);
}

void Costmap::clearFootprint(const Pose2D& pose) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  bool changed = false;
  for (const Point2D& p : footprint_samples_) {
    int cx = 0, cy = 0;
    if (!worldToCell(pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y, &cx, &cy)) continue;
    uint8_t& marked = laser_marked_[index(cx, cy)];
    changed = changed || marked;
    marked = 0;
  }
  if (changed) recomputeLaserDistance();
}

void Costmap::updateLaser(const Point2D& origin, const std::vector<Beam>& beams) {
  int ox = 0, oy = 0;
  if (!worldToCell(origin.x, origin.y, &ox, &oy)) return;
  bool changed = false;
  const double res = map_.resolution;
  scan_points_.clear();
  for (const Beam& beam : beams)
    if (beam.hit) scan_points_.push_back(beam.end);
  for (const Beam& beam : beams) {
    double dx = beam.end.x - origin.x, dy = beam.end.y - origin.y;
    const double length = std::hypot(dx, dy);
    if (!std::isfinite(length)) continue;
    const double clear_length = params_.clearing ? std::min(length, params_.raytrace_range) : 0.0;
    const int steps = static_cast<int>(clear_length / (res * 0.5));
    for (int k = 0; k < steps; ++k) {
      const double t = k * res * 0.5 / std::max(length, 1e-9);
      int cx = 0, cy = 0;
      if (!worldToCell(origin.x + t * dx, origin.y + t * dy, &cx, &cy)) break;
      const size_t i = index(cx, cy);
      if (laser_marked_[i]) {
        int ex = 0, ey = 0;
        if (worldToCell(beam.end.x, beam.end.y, &ex, &ey) && ex == cx && ey == cy) break;
        laser_marked_[i] = 0;
        changed = true;
      }
    }
    if (!params_.marking || !beam.hit || length > params_.obstacle_range) continue;
    int ex = 0, ey = 0;
    if (!worldToCell(beam.end.x, beam.end.y, &ex, &ey)) continue;
    const size_t i = index(ex, ey);
    // Hits on the mapped walls add nothing: the static layer has them already.
    if (static_distance_[i] <= 1.5 * res || laser_marked_[i]) continue;
    laser_marked_[i] = 1;
    changed = true;
  }
  if (changed) recomputeLaserDistance();
}

void Costmap::clearLaserObstacles(const Point2D& center, double keep_radius) {
  for (int c : laser_cells_) {
    double x = 0, y = 0;
    cellToWorld(c % map_.width, c / map_.width, &x, &y);
    if (keep_radius <= 0.0 || std::hypot(x - center.x, y - center.y) > keep_radius)
      laser_marked_[c] = 0;
  }
  auto far = [&](const Point2D& p) {
    return keep_radius <= 0.0 || std::hypot(p.x - center.x, p.y - center.y) > keep_radius;
  };
  scan_points_.erase(std::remove_if(scan_points_.begin(), scan_points_.end(), far),
                     scan_points_.end());
  recomputeLaserDistance();
}

void Costmap::recomputeLaserDistance() {
  ++version_;
  for (int i : laser_dirty_) laser_distance_[i] = kFar;
  laser_dirty_.clear();
  laser_cells_.clear();
  for (size_t i = 0; i < laser_marked_.size(); ++i)
    if (laser_marked_[i]) laser_cells_.push_back(static_cast<int>(i));
  const double res = map_.resolution;
  const int r = static_cast<int>(std::ceil(params_.inflation_radius / res));
  for (int c : laser_cells_) {
    const int cx = c % map_.width, cy = c / map_.width;
    for (int dy = -r; dy <= r; ++dy) {
      const int y = cy + dy;
      if (y < 0 || y >= map_.height) continue;
      for (int dx = -r; dx <= r; ++dx) {
        const int x = cx + dx;
        if (x < 0 || x >= map_.width) continue;
        const float d = static_cast<float>(std::hypot(dx, dy) * res);
        if (d > params_.inflation_radius) continue;
        float& slot = laser_distance_[index(x, y)];
        if (slot == kFar) laser_dirty_.push_back(static_cast<int>(index(x, y)));
        slot = std::min(slot, d);
      }
    }
  }
}

bool Costmap::footprintCollides(const Pose2D& pose, double padding_scale) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double scan_padding = padding_scale * params_.scan_padding;
  const double reach = circumscribed_radius_ + scan_padding;
  for (const Point2D& p : scan_points_) {
    const double dx = p.x - pose.x, dy = p.y - pose.y;
    if (dx * dx + dy * dy > reach * reach) continue;
    // The point in the robot frame, against the footprint grown by scan_padding.
    const Point2D local{c * dx + s * dy, -s * dx + c * dy};
    if (insidePolygon(params_.footprint, local.x, local.y)) return true;
    for (size_t i = 0; i < params_.footprint.size(); ++i)
      if (pointSegmentDistance(local, params_.footprint[i],
                               params_.footprint[(i + 1) % params_.footprint.size()]) <=
          scan_padding)
        return true;
  }
  const float padding = static_cast<float>(padding_scale * params_.footprint_padding);
  const float d = distanceAt(pose.x, pose.y);
  if (d >= circumscribed_radius_ + padding + map_.resolution) return false;
  for (const Point2D& p : footprint_samples_) {
    int cx = 0, cy = 0;
    if (!worldToCell(pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y, &cx, &cy)) return true;
    const size_t i = index(cx, cy);
    if (static_distance_[i] <= 0.0f || laser_distance_[i] <= padding) return true;
  }
  return false;
}

std::vector<int8_t> Costmap::toOccupancyData() const {
  std::vector<int8_t> out(map_.data.size());
  for (int cy = 0; cy < map_.height; ++cy)
    for (int cx = 0; cx < map_.width; ++cx) {
      const uint8_t c = cost(cx, cy);
      int8_t v = 0;
      if (c == kNoInformation)
        v = -1;
      else if (c == kLethal)
        v = 100;
      else if (c == kInscribed)
        v = 99;
      else if (c > 0)
        v = static_cast<int8_t>(1 + (97 * (c - 1)) / 251);
      out[index(cx, cy)] = v;
    }
  return out;
}

}  // namespace nav
}  // namespace leader_follower
