#include "leader_follower/world/world.hpp"

#include <cmath>

#include "laser_caster.hpp"
#include "leader_follower/world/waffle.hpp"
#include "world_impl.hpp"

namespace leader_follower {
namespace world {

World::World(const WorldConfig& config, const OccupancyMap& map, uint64_t seed)
    : impl_(std::make_unique<Impl>(config, map, seed)) {}

World::~World() = default;

std::unique_ptr<World> World::fromFile(const std::string& world_file, uint64_t seed) {
  const WorldConfig config = parseWorldFile(world_file);
  return std::make_unique<World>(config, loadOccupancyMap(config.map_yaml), seed);
}

const WorldConfig& World::config() const { return impl_->config; }
const OccupancyMap& World::map() const { return impl_->map; }
size_t World::robotCount() const { return impl_->robots.size(); }
const std::string& World::robotName(size_t robot) const {
  return impl_->robots.at(robot).config.name;
}

int World::robotIndex(const std::string& name) const {
  for (size_t i = 0; i < impl_->robots.size(); ++i)
    if (impl_->robots[i].config.name == name) return static_cast<int>(i);
  return -1;
}

void World::setCommand(size_t robot, double v, double w) {
  RobotSim& sim = impl_->robots.at(robot);
  sim.command = {v, w};
  sim.has_command = true;
  sim.command_tick = impl_->tick;
}

void World::Impl::driveRobots() {
  const double step_dt = 1.0 / config.physics_rate;
  for (RobotSim& robot : robots) {
    if (robot.has_command && tick - robot.command_tick >= timeout_ticks) {
      robot.has_command = false;
      robot.command = Twist2D();
    }
    const Twist2D twist = robot.drive.step(robot.drive.clamp(robot.command), step_dt);
    const float heading = robot.body->GetAngle();
    robot.body->SetLinearVelocity(b2Vec2(static_cast<float>(twist.v) * std::cos(heading),
                                         static_cast<float>(twist.v) * std::sin(heading)));
    robot.body->SetAngularVelocity(static_cast<float>(twist.w));
  }
}

void World::Impl::updateOdometry() {
  for (RobotSim& robot : robots) {
    const Pose2D pose = bodyPose(robot.body);
    Pose2D delta = relativePose(robot.last_pose, pose);
    delta.x *= robot.odom_translation_scale;
    delta.y *= robot.odom_translation_scale;
    delta.theta *= robot.odom_rotation_scale;
    robot.odom = composePose(robot.odom, delta);
    robot.last_pose = pose;
  }
}

void World::step(int ticks) {
  const float step_dt = static_cast<float>(dt());
  for (int i = 0; i < ticks; ++i) {
    impl_->driveRobots();
    ++impl_->tick;
    impl_->scene.Step(step_dt, 8, 3);
    impl_->updateOdometry();
  }
}

uint64_t World::tick() const { return impl_->tick; }
double World::dt() const { return 1.0 / impl_->config.physics_rate; }
double World::time() const { return static_cast<double>(impl_->tick) / impl_->config.physics_rate; }

Pose2D World::pose(size_t robot) const { return bodyPose(impl_->robots.at(robot).body); }

Twist2D World::velocity(size_t robot) const {
  const b2Body* body = impl_->robots.at(robot).body;
  const b2Vec2 v = body->GetLinearVelocity();
  const float heading = body->GetAngle();
  return {v.x * std::cos(heading) + v.y * std::sin(heading), body->GetAngularVelocity()};
}

Pose2D World::odometry(size_t robot) const { return impl_->robots.at(robot).odom; }

Pose2D World::mapToOdom(size_t robot) const {
  const Pose2D odom = impl_->robots.at(robot).odom;
  const Pose2D inverse = relativePose(odom, Pose2D());
  return composePose(pose(robot), inverse);
}

Twist2D World::commanded(size_t robot) const { return impl_->robots.at(robot).drive.current(); }

bool World::scanDue(size_t robot) const {
  const RobotSim& sim = impl_->robots.at(robot);
  return sim.config.laser.enabled && impl_->tick % sim.scan_period_ticks == 0;
}

LaserScan World::scan(size_t robot, bool see_robots) {
  RobotSim& sim = impl_->robots.at(robot);
  const Pose2D origin = composePose(pose(robot), {kLaserOffsetX, kLaserOffsetY, 0.0});
  LaserScan scan = castLaser(impl_->scene, sim.body, see_robots ? nullptr : impl_->walls, origin,
                             sim.config.laser, &sim.laser_rng);
  scan.tick = impl_->tick;
  return scan;
}

std::vector<ContactEvent> World::takeContacts() { return impl_->contacts->take(); }
uint64_t World::contactCount() const { return impl_->contacts->count(); }

std::string World::setRobotPose(size_t robot, const Pose2D& target) {
  if (robot >= impl_->robots.size()) return "unknown robot";
  RobotSim& sim = impl_->robots[robot];
  const std::string error = impl_->placementError(target, sim.body);
  if (!error.empty()) return error;
  sim.body->SetTransform(b2Vec2(static_cast<float>(target.x), static_cast<float>(target.y)),
                         static_cast<float>(target.theta));
  sim.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  sim.body->SetAngularVelocity(0.0f);
  sim.drive.reset();
  sim.last_pose = bodyPose(sim.body);
  return "";
}

void World::reset() {
  for (RobotSim& robot : impl_->robots) impl_->resetRobot(&robot);
  impl_->contacts->take();
  impl_->contacts->resetCount();
}

PlateRegistry& World::plates() { return impl_->plates; }
const PlateRegistry& World::plates() const { return impl_->plates; }
size_t World::staticRectangleCount() const { return impl_->rectangle_count; }

}  // namespace world
}  // namespace leader_follower
