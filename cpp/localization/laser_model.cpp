#include "leader_follower/localization/laser_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace leader_follower {
namespace localization {
namespace {

// A pose in the grid's own frame (origin at cell (0, 0)'s corner, axes along the grid).
Pose2D toGridFrame(const OccupancyMap& map, const Pose2D& pose) {
  return relativePose({map.origin_x, map.origin_y, map.origin_yaw}, pose);
}

// Depth into an obstacle, in cells, that a max-range beam's point at max range may lie at
// without contradicting the return (the map's cells, the laser's noise).
constexpr double kSurfaceCells = 1.5;

}  // namespace

LaserModelType laserModelTypeFromName(const std::string& name) {
  if (name == "likelihood_field") return LaserModelType::kLikelihoodField;
  if (name == "beam") return LaserModelType::kBeam;
  throw std::invalid_argument("laser_model_type = '" + name +
                              "': must be likelihood_field or beam");
}

LaserModel::LaserModel(const OccupancyMap& map, const LaserModelParams& params)
    : params_(params),
      map_(map),
      field_(map, params.likelihood_max_dist, params.unknown_is_obstacle) {
  const double denominator = 2.0 * params.sigma_hit * params.sigma_hit;
  hit_likelihood_.resize(field_.data().size());
  for (size_t i = 0; i < hit_likelihood_.size(); ++i) {
    const double d = field_.data()[i];
    hit_likelihood_[i] = static_cast<float>(params.z_hit * std::exp(-d * d / denominator));
  }
  const double d = params.likelihood_max_dist;
  hit_likelihood_outside_ = params.z_hit * std::exp(-d * d / denominator);
  if (!params.max_range_free) return;
  // A max-range beam's point at max range inside an obstacle, deeper than its surface's
  // cells: the beam went through it and its return fell short, by more than that depth
  // (which is the shortfall times the sine of the beam's angle to the surface): a miss. Free
  // cells, unknown ones that are no obstacle and an obstacle's outer cells: no penalty.
  inside_obstacle_.assign(hit_likelihood_.size(), 0);
  for (int cy = 0; cy < map.height; ++cy)
    for (int cx = 0; cx < map.width; ++cx) {
      const int8_t cell = map.at(cx, cy);
      const size_t i = static_cast<size_t>(cy) * map.width + cx;
      if ((cell > 50 || (params.unknown_is_obstacle && cell < 0)) &&
          field_.data()[i] > kSurfaceCells * map.resolution)
        inside_obstacle_[i] = 1;
    }
}

std::vector<LaserModel::Beam> LaserModel::selectBeams(const LaserScan& scan,
                                                      double* max_range) const {
  *max_range = params_.max_range > 0.0 ? params_.max_range : scan.range_max;
  const double min_range = std::max(params_.min_range, static_cast<double>(scan.range_min));
  std::vector<Beam> beams;
  const int count = static_cast<int>(scan.ranges.size());
  if (count == 0 || params_.max_beams < 1) return beams;
  const int step =
      params_.max_beams < 2 ? count : std::max(1, (count - 1) / (params_.max_beams - 1));
  for (int i = 0; i < count; i += step) {
    double range = scan.ranges[i];
    if (std::isnan(range)) continue;
    const bool free_to_max = range >= *max_range;
    if (range <= min_range) range = *max_range;  // amcl reads too-short returns as max range
    beams.push_back(
        {std::min(range, *max_range), scan.angle_min + i * scan.angle_increment, free_to_max});
  }
  return beams;
}

double LaserModel::weigh(const LaserScan& scan, const Pose2D& laser_pose,
                         ParticleSet* particles) const {
  double max_range = 0.0;
  const std::vector<Beam> beams = selectBeams(scan, &max_range);
  if (params_.type == LaserModelType::kBeam)
    return weighBeam(beams, max_range, laser_pose, particles);
  return weighLikelihoodField(beams, max_range, laser_pose, particles);
}

double LaserModel::weighLikelihoodField(const std::vector<Beam>& beams, double max_range,
                                        const Pose2D& laser_pose, ParticleSet* particles) const {
  // Beam end points in the laser frame; returns at max range carry no end point, only (with
  // max_range_free) the point at max range along them.
  std::vector<double> bx, by, fx, fy;
  for (const Beam& beam : beams) {
    if (beam.range < max_range) {
      bx.push_back(beam.range * std::cos(beam.angle));
      by.push_back(beam.range * std::sin(beam.angle));
    } else if (params_.max_range_free && beam.free_to_max) {
      fx.push_back(max_range * std::cos(beam.angle));
      fy.push_back(max_range * std::sin(beam.angle));
    }
  }
  const size_t n = bx.size(), nf = fx.size();
  const double random_term = params_.z_rand / max_range;
  const double inv_res = 1.0 / map_.resolution;
  const int width = map_.width, height = map_.height;
  const float* hit = hit_likelihood_.data();
  const uint8_t* inside = inside_obstacle_.data();
  const double outside = hit_likelihood_outside_ + random_term;
  const double free_pz = params_.z_hit + random_term;
  const double miss_penalty = free_pz * free_pz * free_pz - random_term * random_term * random_term;
  double total = 0.0;
  for (Particle& particle : *particles) {
    const Pose2D laser = toGridFrame(map_, composePose(particle.pose, laser_pose));
    const double c = std::cos(laser.theta), s = std::sin(laser.theta);
    double p = 1.0;
    for (size_t i = 0; i < n; ++i) {
      const double gx = (laser.x + c * bx[i] - s * by[i]) * inv_res;
      const double gy = (laser.y + s * bx[i] + c * by[i]) * inv_res;
      const int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
      const double pz = (cx >= 0 && cy >= 0 && cx < width && cy < height)
                            ? hit[static_cast<size_t>(cy) * width + cx] + random_term
                            : outside;
      p += pz * pz * pz;
    }
    // A max-range beam whose point at max range lies inside an obstacle (or off the map,
    // which is taken as solid) went through it: a miss, counted as its shortfall from a free
    // beam's likelihood (a term that every particle consistent with the scan shares would
    // only dilute the end points' differences in amcl's sum).
    int misses = 0;
    for (size_t i = 0; i < nf; ++i) {
      const double gx = (laser.x + c * fx[i] - s * fy[i]) * inv_res;
      const double gy = (laser.y + s * fx[i] + c * fy[i]) * inv_res;
      const int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
      misses += (cx >= 0 && cy >= 0 && cx < width && cy < height)
                    ? inside[static_cast<size_t>(cy) * width + cx]
                    : 1;
    }
    const double penalty = misses * miss_penalty;
    particle.weight *= std::max(1.0, p - penalty);
    total += particle.weight;
  }
  return total;
}

double LaserModel::castRay(double x, double y, double angle, double max_range) const {
  // x, y in the grid frame; steps of a fraction of a cell until an obstacle, the grid's
  // edge or max_range.
  const double step = 0.5 * map_.resolution;
  const double c = std::cos(angle), s = std::sin(angle);
  for (double r = 0.0; r < max_range; r += step) {
    const int cx = static_cast<int>(std::floor((x + r * c) / map_.resolution));
    const int cy = static_cast<int>(std::floor((y + r * s) / map_.resolution));
    if (!map_.inBounds(cx, cy)) return max_range;
    const int8_t cell = map_.at(cx, cy);
    if (cell > 50 || (params_.unknown_is_obstacle && cell < 0)) return r;
  }
  return max_range;
}

double LaserModel::weighBeam(const std::vector<Beam>& beams, double max_range,
                             const Pose2D& laser_pose, ParticleSet* particles) const {
  const double denominator = 2.0 * params_.sigma_hit * params_.sigma_hit;
  double total = 0.0;
  for (Particle& particle : *particles) {
    const Pose2D laser = toGridFrame(map_, composePose(particle.pose, laser_pose));
    double p = 1.0;
    for (const Beam& beam : beams) {
      const double expected = castRay(laser.x, laser.y, laser.theta + beam.angle, max_range);
      const double z = beam.range - expected;
      double pz = params_.z_hit * std::exp(-z * z / denominator);
      if (z < 0.0)
        pz += params_.z_short * params_.lambda_short * std::exp(-params_.lambda_short * beam.range);
      if (beam.range >= max_range)
        pz += params_.z_max;
      else
        pz += params_.z_rand / max_range;
      p += pz * pz * pz;
    }
    particle.weight *= p;
    total += particle.weight;
  }
  return total;
}

}  // namespace localization
}  // namespace leader_follower
