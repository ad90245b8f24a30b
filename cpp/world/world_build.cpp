#include <cmath>
#include <sstream>

#include "leader_follower/core/config_error.hpp"
#include "leader_follower/world/static_geometry.hpp"
#include "leader_follower/world/waffle.hpp"
#include "world_impl.hpp"

namespace leader_follower {
namespace world {
namespace {

b2PolygonShape footprintShape() {
  b2Vec2 points[4];
  for (size_t i = 0; i < waffle::kFootprint.size(); ++i)
    points[i].Set(static_cast<float>(waffle::kFootprint[i][0]),
                  static_cast<float>(waffle::kFootprint[i][1]));
  b2PolygonShape shape;
  shape.Set(points, 4);
  return shape;
}

b2Transform transformOf(const Pose2D& pose) {
  return b2Transform(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)),
                     b2Rot(static_cast<float>(pose.theta)));
}

class OverlapQuery : public b2QueryCallback {
 public:
  OverlapQuery(const b2PolygonShape& shape, const b2Transform& xf, const b2Body* self)
      : shape_(shape), xf_(xf), self_(self) {}
  bool ReportFixture(b2Fixture* fixture) override {
    if (fixture->GetBody() == self_) return true;
    if (!b2TestOverlap(fixture->GetShape(), 0, &shape_, 0, fixture->GetBody()->GetTransform(), xf_))
      return true;
    hit_ = fixture->GetBody();
    return false;
  }
  b2Body* hit() const { return hit_; }

 private:
  const b2PolygonShape& shape_;
  b2Transform xf_;
  const b2Body* self_;
  b2Body* hit_ = nullptr;
};

std::string poseText(const Pose2D& pose) {
  std::ostringstream out;
  out << "{x: " << pose.x << ", y: " << pose.y << ", yaw: " << pose.theta << "}";
  return out.str();
}

}  // namespace

Pose2D bodyPose(const b2Body* body) {
  const b2Vec2& p = body->GetPosition();
  return {p.x, p.y, normalizeAngle(body->GetAngle())};
}

World::Impl::Impl(const WorldConfig& config_in, const OccupancyMap& map_in, uint64_t seed_in)
    : config(config_in), map(map_in), seed(seed_in) {
  timeout_ticks = static_cast<uint64_t>(std::llround(config.cmd_vel_timeout * config.physics_rate));
  std::vector<std::string> names;
  for (const RobotConfig& robot : config.robots) names.push_back(robot.name);
  plates = PlateRegistry(names);
  const auto debounce =
      static_cast<uint64_t>(std::llround(config.contact_debounce * config.physics_rate));
  contacts = std::make_unique<ContactTracker>(names, debounce, &tick);
  scene.SetContactListener(contacts.get());
  buildWalls();
  for (size_t i = 0; i < config.robots.size(); ++i) addRobot(config.robots[i], i);
}

void World::Impl::buildWalls() {
  b2BodyDef def;
  def.type = b2_staticBody;
  def.userData.pointer = kWallBodyId;
  walls = scene.CreateBody(&def);
  std::vector<CellRect> rects = mergeSolidCells(map, config.unknown_is_solid);
  // A frame one cell thick around the grid, so nothing leaves the map where its edge is free.
  rects.push_back({-1, -1, map.width + 2, 1});
  rects.push_back({-1, map.height, map.width + 2, 1});
  rects.push_back({-1, 0, 1, map.height});
  rects.push_back({map.width, 0, 1, map.height});
  const double c = std::cos(map.origin_yaw), s = std::sin(map.origin_yaw);
  for (const CellRect& rect : rects) {
    const double lx = (rect.cx + rect.width / 2.0) * map.resolution;
    const double ly = (rect.cy + rect.height / 2.0) * map.resolution;
    const b2Vec2 centre(static_cast<float>(map.origin_x + c * lx - s * ly),
                        static_cast<float>(map.origin_y + s * lx + c * ly));
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(rect.width * map.resolution / 2.0),
                 static_cast<float>(rect.height * map.resolution / 2.0), centre,
                 static_cast<float>(map.origin_yaw));
    b2FixtureDef fixture;
    fixture.shape = &box;
    fixture.friction = 0.3f;
    walls->CreateFixture(&fixture);
  }
  rectangle_count = rects.size();
}

std::string World::Impl::placementError(const Pose2D& pose, const b2Body* self) const {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta))
    return "pose must be finite";
  const b2Transform xf = transformOf(pose);
  for (const auto& corner : waffle::kFootprint) {
    const b2Vec2 p =
        b2Mul(xf, b2Vec2(static_cast<float>(corner[0]), static_cast<float>(corner[1])));
    int cx = 0, cy = 0;
    if (!map.worldToCell(p.x, p.y, &cx, &cy)) return "the robot is outside the map";
  }
  const b2PolygonShape shape = footprintShape();
  b2AABB box;
  shape.ComputeAABB(&box, xf, 0);
  OverlapQuery query(shape, xf, self);
  scene.QueryAABB(&query, box);
  if (!query.hit()) return "";
  const uintptr_t id = query.hit()->GetUserData().pointer;
  if (id == kWallBodyId) return "the robot's footprint is inside a wall (or unknown space)";
  return "the robot's footprint overlaps robot '" + robots[id - 1].config.name + "'";
}

void World::Impl::addRobot(const RobotConfig& config_robot, size_t index) {
  const std::string error = placementError(config_robot.start, nullptr);
  if (!error.empty())
    throw ConfigError(config.file, "robots[" + std::to_string(index) + "].pose",
                      poseText(config_robot.start), error);
  RobotSim robot(config_robot);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.allowSleep = false;
  def.position.Set(static_cast<float>(config_robot.start.x),
                   static_cast<float>(config_robot.start.y));
  def.angle = static_cast<float>(config_robot.start.theta);
  def.userData.pointer = index + 1;
  robot.body = scene.CreateBody(&def);
  const b2PolygonShape shape = footprintShape();
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(waffle::kMass / waffle::kFootprintArea);
  fixture.friction = 0.3f;
  robot.body->CreateFixture(&fixture);
  // A differential drive turns about its wheel axle (base_footprint), not the footprint's
  // centroid: put the centre of mass there. GetMassData's inertia is about the body origin.
  b2MassData mass;
  robot.body->GetMassData(&mass);
  mass.center.SetZero();
  robot.body->SetMassData(&mass);
  robot.scan_period_ticks =
      static_cast<uint64_t>(std::llround(config.physics_rate / config_robot.laser.rate));
  robot.odom_rng = Rng(seed * 1000003ULL + 2 * index + 1);
  robot.laser_rng = Rng(seed * 1000003ULL + 2 * index + 2);
  robot.odom_translation_scale =
      1.0 + robot.odom_rng.gaussian(config_robot.odometry_noise.translation);
  robot.odom_rotation_scale = 1.0 + robot.odom_rng.gaussian(config_robot.odometry_noise.rotation);
  robots.push_back(std::move(robot));
  resetRobot(&robots.back());
}

void World::Impl::resetRobot(RobotSim* robot) {
  const Pose2D& start = robot->config.start;
  robot->body->SetTransform(b2Vec2(static_cast<float>(start.x), static_cast<float>(start.y)),
                            static_cast<float>(start.theta));
  robot->body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  robot->body->SetAngularVelocity(0.0f);
  robot->drive.reset();
  robot->command = Twist2D();
  robot->has_command = false;
  robot->last_pose = bodyPose(robot->body);
  robot->odom = Pose2D();
}

}  // namespace world
}  // namespace leader_follower
