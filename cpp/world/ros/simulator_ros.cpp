#include "simulator_ros.hpp"

#include <leader_follower/ContactEvent.h>
#include <leader_follower/WorldState.h>
#include <rosgraph_msgs/Clock.h>

#include <chrono>
#include <stdexcept>

#include "leader_follower/world/waffle.hpp"
#include "ros_conversions.hpp"

namespace leader_follower {
namespace world {
namespace {

double nonNegativeParam(const ros::NodeHandle& pnh, const std::string& key, double fallback) {
  double value = fallback;
  pnh.param(key, value, fallback);
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument("parameter " + pnh.resolveName(key) + " = " +
                                std::to_string(value) + ": must be a finite number >= 0");
  return value;
}

}  // namespace

SimulatorRos::SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
  std::string world_file;
  if (!pnh.getParam("world_file", world_file) || world_file.empty())
    throw std::invalid_argument("parameter " + pnh.resolveName("world_file") +
                                " is required: the world YAML (config/worlds/*.yaml)");
  int seed = 0;
  pnh.param("seed", seed, 0);
  if (seed < 0)
    throw std::invalid_argument("parameter " + pnh.resolveName("seed") + " = " +
                                std::to_string(seed) + ": must be >= 0");
  real_time_factor_ = nonNegativeParam(pnh, "real_time_factor", 1.0);
  const double publish_rate = nonNegativeParam(pnh, "publish_rate", 50.0);
  localization_noise_xy_ = nonNegativeParam(pnh, "localization_noise_xy", 0.0);
  localization_noise_yaw_ = nonNegativeParam(pnh, "localization_noise_yaw", 0.0);
  pnh.param("publish_map_to_odom", publish_map_to_odom_, true);
  bool start_paused = false;
  pnh.param("paused", start_paused, false);
  paused_ = start_paused;

  world_ = World::fromFile(world_file, static_cast<uint64_t>(seed));
  localization_rng_ = Rng(static_cast<uint64_t>(seed) * 7919ULL + 17ULL);
  const int rate = world_->config().physics_rate;
  if (publish_rate <= 0.0 || publish_rate > rate)
    throw std::invalid_argument("parameter " + pnh.resolveName("publish_rate") + " = " +
                                std::to_string(publish_rate) + ": must be in (0, " +
                                std::to_string(rate) + "] Hz (the physics rate)");
  publish_period_ticks_ = std::max(1, static_cast<int>(std::lround(rate / publish_rate)));

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  contacts_pub_ = nh_.advertise<leader_follower::ContactEvent>("/world/contacts", 100);
  state_pub_ = nh_.advertise<leader_follower::WorldState>("/world/state", 10);
  robots_.resize(world_->robotCount());
  for (size_t i = 0; i < world_->robotCount(); ++i) {
    const std::string ns = "/" + world_->robotName(i) + "/";
    robots_[i].odom = nh_.advertise<nav_msgs::Odometry>(ns + "odom", 10);
    robots_[i].ground_truth = nh_.advertise<nav_msgs::Odometry>(ns + "ground_truth", 10);
    if (world_->config().robots[i].laser.enabled)
      robots_[i].scan = nh_.advertise<sensor_msgs::LaserScan>(ns + "scan", 10);
    robots_[i].cmd_vel = nh_.subscribe<geometry_msgs::Twist>(
        ns + "cmd_vel", 10,
        [this, i](const geometry_msgs::Twist::ConstPtr& msg) { onCommand(i, msg); });
  }
  services_.push_back(nh_.advertiseService("/world/attach_object", &SimulatorRos::onAttach, this));
  services_.push_back(nh_.advertiseService("/world/detach_object", &SimulatorRos::onDetach, this));
  services_.push_back(
      nh_.advertiseService("/world/set_robot_pose", &SimulatorRos::onSetPose, this));
  services_.push_back(nh_.advertiseService("/world/step", &SimulatorRos::onStep, this));
  services_.push_back(nh_.advertiseService("/world/pause", &SimulatorRos::onPause, this));
  services_.push_back(nh_.advertiseService("/world/unpause", &SimulatorRos::onUnpause, this));
  services_.push_back(nh_.advertiseService("/world/reset", &SimulatorRos::onReset, this));
  publishStatic();
  ROS_INFO(
      "world_simulator: %s, %zu robots, %zu wall rectangles, %d Hz physics, "
      "real-time factor %g%s",
      world_file.c_str(), world_->robotCount(), world_->staticRectangleCount(), rate,
      real_time_factor_, real_time_factor_ == 0.0 ? " (as fast as possible)" : "");
}

SimulatorRos::~SimulatorRos() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void SimulatorRos::start() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishTick();
  }
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

std::unique_lock<std::mutex> SimulatorRos::lockForCallback() {
  ++waiting_;
  std::unique_lock<std::mutex> lock(mutex_);
  --waiting_;
  return lock;
}

void SimulatorRos::loop() {
  using Clock = std::chrono::steady_clock;
  Clock::time_point anchor_wall;
  uint64_t anchor_tick = 0;
  const double dt = world_->dt();
  while (running_ && ros::ok()) {
    while (waiting_ > 0) std::this_thread::yield();
    if (paused_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      resync_ = true;
      continue;
    }
    if (real_time_factor_ > 0.0) {
      const uint64_t tick = world_->tick();
      if (resync_.exchange(false)) {
        anchor_wall = Clock::now();
        anchor_tick = tick;
      }
      const auto due =
          anchor_wall + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                            (tick + 1 - anchor_tick) * dt / real_time_factor_));
      const auto now = Clock::now();
      if (due > now) {
        std::this_thread::sleep_for(
            std::min<Clock::duration>(due - now, std::chrono::milliseconds(20)));
        if (Clock::now() < due) continue;
      } else if (now - due > std::chrono::milliseconds(250)) {
        resync_ = true;  // far behind (machine busy): do not burst to catch up
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (!paused_) stepAndPublish(1);
  }
}

void SimulatorRos::stepAndPublish(int ticks) {
  for (int i = 0; i < ticks; ++i) {
    world_->step(1);
    publishTick();
  }
}

void SimulatorRos::publishTick() {
  const int rate = world_->config().physics_rate;
  const ros::Time stamp = tickTime(world_->tick(), rate);
  rosgraph_msgs::Clock clock;
  clock.clock = stamp;
  clock_pub_.publish(clock);

  for (const auto& contact : world_->takeContacts()) {
    leader_follower::ContactEvent msg;
    msg.header.stamp = tickTime(contact.tick, rate);
    msg.header.frame_id = "map";
    msg.body_a = contact.body_a;
    msg.body_b = contact.body_b;
    msg.point.x = contact.x;
    msg.point.y = contact.y;
    contacts_pub_.publish(msg);
  }
  for (size_t i = 0; i < world_->robotCount(); ++i) {
    if (!world_->scanDue(i)) continue;
    const std::string& name = world_->robotName(i);
    robots_[i].scan.publish(toScanMsg(world_->scan(i), world_->config().robots[i].laser.rate,
                                      robotFrame(name, "base_scan"), stamp));
  }
  if (world_->tick() % publish_period_ticks_ != 0) return;

  std::vector<geometry_msgs::TransformStamped> transforms;
  for (size_t i = 0; i < world_->robotCount(); ++i) {
    const std::string& name = world_->robotName(i);
    const std::string odom_frame = robotFrame(name, "odom");
    const std::string base_frame = robotFrame(name, "base_footprint");
    if (publish_map_to_odom_) {
      Pose2D map_to_odom = world_->mapToOdom(i);
      map_to_odom.x += localization_rng_.gaussian(localization_noise_xy_);
      map_to_odom.y += localization_rng_.gaussian(localization_noise_xy_);
      map_to_odom.theta += localization_rng_.gaussian(localization_noise_yaw_);
      transforms.push_back(toTransform(map_to_odom, "map", odom_frame, stamp));
    }
    transforms.push_back(toTransform(world_->odometry(i), odom_frame, base_frame, stamp));
    const Twist2D velocity = world_->velocity(i);
    robots_[i].odom.publish(
        toOdometry(world_->odometry(i), velocity, odom_frame, base_frame, stamp));
    robots_[i].ground_truth.publish(
        toOdometry(world_->pose(i), velocity, "map", base_frame, stamp));
  }
  tf_.sendTransform(transforms);
  publishState(stamp);
}

void SimulatorRos::publishState(const ros::Time& stamp) {
  leader_follower::WorldState state;
  state.header.stamp = stamp;
  state.header.frame_id = "map";
  for (size_t i = 0; i < world_->robotCount(); ++i) {
    leader_follower::RobotState robot;
    robot.name = world_->robotName(i);
    const Pose2D pose = world_->pose(i);
    const Twist2D velocity = world_->velocity(i);
    robot.pose = toPoseMsg(pose);
    robot.twist.linear.x = velocity.v * std::cos(pose.theta);
    robot.twist.linear.y = velocity.v * std::sin(pose.theta);
    robot.twist.angular.z = velocity.w;
    state.robots.push_back(robot);
  }
  for (const Plate& plate : world_->plates().plates()) state.plates.push_back(toPlateMsg(plate));
  state_pub_.publish(state);
}

void SimulatorRos::publishStatic() {
  std::vector<geometry_msgs::TransformStamped> transforms;
  for (size_t i = 0; i < world_->robotCount(); ++i)
    for (const StaticFrame& frame : waffleStaticFrames())
      transforms.push_back(toTransform(frame, world_->robotName(i), ros::Time(0)));
  tf_static_.sendTransform(transforms);
}

void SimulatorRos::onCommand(size_t robot, const geometry_msgs::Twist::ConstPtr& msg) {
  auto lock = lockForCallback();
  world_->setCommand(robot, msg->linear.x, msg->angular.z);
}

}  // namespace world
}  // namespace leader_follower
