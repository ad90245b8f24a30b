#include "leader_follower/localization/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace leader_follower {
namespace localization {
namespace {

struct BinHash {
  size_t operator()(const PoseBin& b) const {
    return (static_cast<size_t>(b.x) * 73856093u) ^ (static_cast<size_t>(b.y) * 19349663u) ^
           (static_cast<size_t>(b.yaw) * 83492791u);
  }
};

constexpr double kBinXY = 0.5;
constexpr double kBinYaw = 10.0 * M_PI / 180.0;
constexpr int kYawBins = 36;

void fail(const std::string& key, double value, const std::string& rule) {
  throw std::invalid_argument(key + " = " + std::to_string(value) + ": " + rule);
}

// Lower Cholesky factor of a symmetric positive semi-definite 3 x 3 matrix.
std::array<double, 9> cholesky(const std::array<double, 9>& a) {
  std::array<double, 9> l{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = a[i * 3 + j];
      for (int k = 0; k < j; ++k) sum -= l[i * 3 + k] * l[j * 3 + k];
      if (i == j)
        l[i * 3 + i] = sum > 0.0 ? std::sqrt(sum) : 0.0;
      else
        l[i * 3 + j] = l[j * 3 + j] > 0.0 ? sum / l[j * 3 + j] : 0.0;
    }
  return l;
}

}  // namespace

void checkFilterParams(const FilterParams& p) {
  if (p.min_particles < 1) fail("min_particles", p.min_particles, "must be >= 1");
  if (p.max_particles < p.min_particles)
    fail("max_particles", p.max_particles, "must be >= min_particles");
  if (!(p.kld_err > 0.0 && p.kld_err < 1.0)) fail("kld_err", p.kld_err, "must be in (0, 1)");
  if (!(p.kld_z > 0.0 && p.kld_z < 10.0)) fail("kld_z", p.kld_z, "must be in (0, 10)");
  if (!(p.recovery_alpha_slow >= 0.0 && p.recovery_alpha_slow <= 1.0))
    fail("recovery_alpha_slow", p.recovery_alpha_slow, "must be in [0, 1]");
  if (!(p.recovery_alpha_fast >= 0.0 && p.recovery_alpha_fast <= 1.0))
    fail("recovery_alpha_fast", p.recovery_alpha_fast, "must be in [0, 1]");
}

PoseBin binOf(const Pose2D& pose) {
  const int yaw = static_cast<int>(std::floor((normalizeAngle(pose.theta) + M_PI) / kBinYaw));
  return {static_cast<int>(std::floor(pose.x / kBinXY)),
          static_cast<int>(std::floor(pose.y / kBinXY)), std::min(yaw, kYawBins - 1)};
}

int kldSampleCount(int k, double kld_err, double kld_z) {
  if (k <= 1) return 1;
  const double a = 2.0 / (9.0 * (k - 1));
  const double b = 1.0 - a + std::sqrt(a) * kld_z;
  return static_cast<int>(std::ceil((k - 1) / (2.0 * kld_err) * b * b * b));
}

ParticleFilter::ParticleFilter(const FilterParams& params, const OccupancyMap& free_map,
                               uint64_t seed)
    : params_(params), rng_(seed), cell_size_(free_map.resolution) {
  checkFilterParams(params_);
  for (int cy = 0; cy < free_map.height; ++cy)
    for (int cx = 0; cx < free_map.width; ++cx)
      if (free_map.at(cx, cy) == OccupancyMap::kFree) {
        double x = 0.0, y = 0.0;
        free_map.cellToWorld(cx, cy, &x, &y);
        free_cells_.push_back({x, y});
      }
  if (free_cells_.empty()) throw std::invalid_argument("map: no free cell to place particles in");
}

Pose2D ParticleFilter::randomFreePose() {
  const size_t index =
      std::min(free_cells_.size() - 1, static_cast<size_t>(rng_.uniform() * free_cells_.size()));
  return {free_cells_[index][0], free_cells_[index][1],
          normalizeAngle(2.0 * M_PI * rng_.uniform())};
}

void ParticleFilter::initGaussian(const Pose2D& mean, const std::array<double, 9>& covariance) {
  const std::array<double, 9> l = cholesky(covariance);
  particles_.assign(params_.max_particles, Particle{});
  const double weight = 1.0 / particles_.size();
  for (Particle& p : particles_) {
    const double n0 = rng_.gaussian(1.0), n1 = rng_.gaussian(1.0), n2 = rng_.gaussian(1.0);
    p.pose.x = mean.x + l[0] * n0;
    p.pose.y = mean.y + l[3] * n0 + l[4] * n1;
    p.pose.theta = normalizeAngle(mean.theta + l[6] * n0 + l[7] * n1 + l[8] * n2);
    p.weight = weight;
  }
  w_slow_ = w_fast_ = 0.0;
}

void ParticleFilter::initUniform() {
  particles_.assign(params_.max_particles, Particle{});
  const double weight = 1.0 / particles_.size();
  for (Particle& p : particles_) p = {randomFreePose(), weight};
  w_slow_ = w_fast_ = 0.0;
}

void ParticleFilter::normalize(double total) {
  if (!(total > 0.0) || !std::isfinite(total)) {
    const double weight = 1.0 / particles_.size();
    for (Particle& p : particles_) p.weight = weight;
    return;
  }
  for (Particle& p : particles_) p.weight /= total;
  const double w_avg = total / particles_.size();
  if (w_slow_ == 0.0)
    w_slow_ = w_avg;
  else
    w_slow_ += params_.recovery_alpha_slow * (w_avg - w_slow_);
  if (w_fast_ == 0.0)
    w_fast_ = w_avg;
  else
    w_fast_ += params_.recovery_alpha_fast * (w_avg - w_fast_);
}

void ParticleFilter::resample() {
  const double w_diff = (params_.recovery_alpha_slow > 0.0 && w_slow_ > 0.0)
                            ? std::max(0.0, 1.0 - w_fast_ / w_slow_)
                            : 0.0;
  // Low-variance draws of max_particles (table 4.4), then taken in random order so that
  // stopping early at KLD's count keeps the draws unbiased.
  const int m = params_.max_particles;
  std::vector<int> drawn(m);
  double cumulative = particles_.front().weight;
  const double r = rng_.uniform() / m;
  size_t i = 0;
  for (int k = 0; k < m; ++k) {
    const double u = r + static_cast<double>(k) / m;
    while (u > cumulative && i + 1 < particles_.size()) cumulative += particles_[++i].weight;
    drawn[k] = static_cast<int>(i);
  }
  for (int k = m - 1; k > 0; --k) {
    const int j = std::min(k, static_cast<int>(rng_.uniform() * (k + 1)));
    std::swap(drawn[k], drawn[j]);
  }
  ParticleSet next;
  next.reserve(m);
  std::unordered_map<PoseBin, int, BinHash> bins;
  int needed = params_.min_particles;
  for (int k = 0; k < m; ++k) {
    Particle particle = particles_[drawn[k]];
    if (w_diff > 0.0 && rng_.uniform() < w_diff) particle.pose = randomFreePose();
    next.push_back(particle);
    if (bins.emplace(binOf(particle.pose), 0).second)
      needed =
          std::clamp(kldSampleCount(static_cast<int>(bins.size()), params_.kld_err, params_.kld_z),
                     params_.min_particles, params_.max_particles);
    if (static_cast<int>(next.size()) >= needed) break;
  }
  const double weight = 1.0 / next.size();
  for (Particle& p : next) p.weight = weight;
  particles_.swap(next);
  if (w_diff > 0.0) w_slow_ = w_fast_ = 0.0;  // as amcl: start the averages again
}

double ParticleFilter::effectiveSampleSize() const {
  double sum = 0.0, sum_sq = 0.0;
  for (const Particle& p : particles_) {
    sum += p.weight;
    sum_sq += p.weight * p.weight;
  }
  return sum_sq > 0.0 ? sum * sum / sum_sq : 0.0;
}

PoseEstimate ParticleFilter::estimate() const {
  // Clusters: connected groups of occupied bins (26-neighbourhood, yaw wrapping).
  std::unordered_map<PoseBin, int, BinHash> bin_index;
  std::vector<int> particle_bin(particles_.size());
  std::vector<PoseBin> bin_list;
  for (size_t i = 0; i < particles_.size(); ++i) {
    const PoseBin b = binOf(particles_[i].pose);
    auto it = bin_index.emplace(b, static_cast<int>(bin_list.size())).first;
    if (it->second == static_cast<int>(bin_list.size())) bin_list.push_back(b);
    particle_bin[i] = it->second;
  }
  std::vector<int> parent(bin_list.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t b = 0; b < bin_list.size(); ++b)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dyaw = -1; dyaw <= 1; ++dyaw) {
          const PoseBin n{bin_list[b].x + dx, bin_list[b].y + dy,
                          (bin_list[b].yaw + dyaw + kYawBins) % kYawBins};
          auto it = bin_index.find(n);
          if (it != bin_index.end()) parent[find(static_cast<int>(b))] = find(it->second);
        }
  std::unordered_map<int, double> cluster_weight;
  double total = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    cluster_weight[find(particle_bin[i])] += particles_[i].weight;
    total += particles_[i].weight;
  }
  int best = -1;
  for (const auto& [root, w] : cluster_weight)
    if (best < 0 || w > cluster_weight[best] || (w == cluster_weight[best] && root < best))
      best = root;
  PoseEstimate estimate;
  estimate.clusters = static_cast<int>(cluster_weight.size());
  if (best < 0) return estimate;
  double w_sum = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    if (find(particle_bin[i]) != best) continue;
    const Particle& p = particles_[i];
    w_sum += p.weight;
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    sc += p.weight * std::cos(p.pose.theta);
    ss += p.weight * std::sin(p.pose.theta);
  }
  estimate.mean = {sx / w_sum, sy / w_sum, std::atan2(ss, sc)};
  std::array<double, 9>& cov = estimate.covariance;
  for (size_t i = 0; i < particles_.size(); ++i) {
    if (find(particle_bin[i]) != best) continue;
    const Particle& p = particles_[i];
    const double d[3] = {p.pose.x - estimate.mean.x, p.pose.y - estimate.mean.y,
                         normalizeAngle(p.pose.theta - estimate.mean.theta)};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) cov[r * 3 + c] += p.weight * d[r] * d[c] / w_sum;
  }
  estimate.weight = total > 0.0 ? w_sum / total : 0.0;
  return estimate;
}

}  // namespace localization
}  // namespace leader_follower
