#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace leader_follower {
namespace world {

// A seeded random source whose output is the same on every platform: mt19937_64 is fully
// specified by the standard, and the Gaussian is drawn with our own Box-Muller transform
// (std::normal_distribution differs between standard libraries).
class Rng {
 public:
  explicit Rng(uint64_t seed = 0) : engine_(seed) {}

  double uniform() { return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53; }

  double gaussian(double sd) {
    if (sd <= 0.0) return 0.0;
    if (has_spare_) {
      has_spare_ = false;
      return spare_ * sd;
    }
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double phi = 2.0 * M_PI * uniform();
    spare_ = r * std::sin(phi);
    has_spare_ = true;
    return r * std::cos(phi) * sd;
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace world
}  // namespace leader_follower
