#include "laser_caster.hpp"

#include <cmath>
#include <limits>

namespace leader_follower {
namespace world {
namespace {

class ClosestHit : public b2RayCastCallback {
 public:
  ClosestHit(const b2Body* self, const b2Body* only) : self_(self), only_(only) {}

  float ReportFixture(b2Fixture* fixture, const b2Vec2&, const b2Vec2&, float fraction) override {
    if (fixture->GetBody() == self_ || (only_ && fixture->GetBody() != only_)) return -1.0f;
    fraction_ = fraction;
    return fraction;
  }
  float fraction() const { return fraction_; }

 private:
  const b2Body* self_;
  const b2Body* only_;
  float fraction_ = 2.0f;
};

}  // namespace

LaserScan castLaser(const b2World& scene, const b2Body* self, const b2Body* walls,
                    const Pose2D& origin, const LaserConfig& laser, Rng* rng) {
  LaserScan scan;
  scan.angle_min = laser.angle_min;
  scan.angle_increment =
      laser.samples > 1 ? (laser.angle_max - laser.angle_min) / (laser.samples - 1) : 0.0;
  scan.range_min = laser.range_min;
  scan.range_max = laser.range_max;
  scan.ranges.resize(laser.samples);
  const b2Vec2 start(static_cast<float>(origin.x), static_cast<float>(origin.y));
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < laser.samples; ++i) {
    const double angle = origin.theta + laser.angle_min + i * scan.angle_increment;
    const b2Vec2 end(static_cast<float>(origin.x + laser.range_max * std::cos(angle)),
                     static_cast<float>(origin.y + laser.range_max * std::sin(angle)));
    ClosestHit hit(self, walls);
    scene.RayCast(&hit, start, end);
    if (hit.fraction() > 1.0f) {
      scan.ranges[i] = inf;
      continue;
    }
    double range = hit.fraction() * laser.range_max;
    if (laser.noise_sd > 0.0) range += rng->gaussian(laser.noise_sd);
    if (range > laser.range_max)
      scan.ranges[i] = inf;
    else if (range < laser.range_min)
      scan.ranges[i] = -inf;
    else
      scan.ranges[i] = static_cast<float>(range);
  }
  return scan;
}

}  // namespace world
}  // namespace leader_follower
