#include "simulator_ros.hpp"

#include <leader_follower/ContactEvent.h>
#include <leader_follower/WorldState.h>
#include <rosgraph_msgs/Clock.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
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

// A list parameter given as a YAML list or as one string of names separated by spaces.
std::vector<std::string> nameList(const ros::NodeHandle& pnh, const std::string& key) {
  std::vector<std::string> names;
  if (pnh.getParam(key, names)) return names;
  std::string text;
  if (pnh.getParam(key, text)) {
    std::istringstream words(text);
    for (std::string word; words >> word;) names.push_back(word);
    return names;
  }
  if (pnh.hasParam(key))
    throw std::invalid_argument("parameter " + pnh.resolveName(key) +
                                ": must be a list of names or one string of names");
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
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
  const double clock_rate = nonNegativeParam(pnh, "clock_rate", 10.0);
  localization_noise_xy_ = nonNegativeParam(pnh, "localization_noise_xy", 0.0);
  localization_noise_yaw_ = nonNegativeParam(pnh, "localization_noise_yaw", 0.0);
  pnh.param("publish_map_to_odom", publish_map_to_odom_, true);
  pnh.param("lockstep", lockstep_, true);
  lockstep_timeout_ = nonNegativeParam(pnh, "lockstep_timeout", 5.0);
  lockstep_startup_timeout_ = nonNegativeParam(pnh, "lockstep_startup_timeout", 60.0);
  if (lockstep_timeout_ <= 0.0)
    throw std::invalid_argument("parameter " + pnh.resolveName("lockstep_timeout") +
                                " = 0: must be > 0 s (wall time)");
  lockstep_expect_ = nameList(pnh, "lockstep_expect");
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
  if (clock_rate <= 0.0 || clock_rate > rate)
    throw std::invalid_argument("parameter " + pnh.resolveName("clock_rate") + " = " +
                                std::to_string(clock_rate) + ": must be in (0, " +
                                std::to_string(rate) + "] Hz (the physics rate)");
  clock_period_ticks_ = std::max(1, static_cast<int>(std::lround(rate / clock_rate)));

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  contacts_pub_ = nh_.advertise<leader_follower::ContactEvent>("/world/contacts", 100);
  state_pub_ = nh_.advertise<leader_follower::WorldState>("/world/state", 10);
  ros::NodeHandle step_nh(nh_);
  step_nh.setCallbackQueue(&step_queue_);
  robots_.resize(world_->robotCount());
  for (size_t i = 0; i < world_->robotCount(); ++i) {
    const std::string ns = "/" + world_->robotName(i) + "/";
    robots_[i].odom = nh_.advertise<nav_msgs::Odometry>(ns + "odom", 10);
    robots_[i].ground_truth = nh_.advertise<nav_msgs::Odometry>(ns + "ground_truth", 10);
    if (world_->config().robots[i].laser.enabled)
      robots_[i].scan = nh_.advertise<sensor_msgs::LaserScan>(ns + "scan", 10);
    using CommandEvent = ros::MessageEvent<geometry_msgs::Twist const>;
    robots_[i].cmd_vel = step_nh.subscribe<geometry_msgs::Twist, const CommandEvent&>(
        ns + "cmd_vel", 10,
        [this, i](const CommandEvent& event) {
          ++commands_received_[robots_[i].cmd_vel.getTopic() + "@" + event.getPublisherName()];
          onCommand(i, event.getConstMessage());
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  }
  if (lockstep_)
    ack_sub_ = step_nh.subscribe("/world/lockstep", 1000, &SimulatorRos::onAck, this,
                                 ros::TransportHints().tcpNoDelay());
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
      "real-time factor %g%s, lockstep %s",
      world_file.c_str(), world_->robotCount(), world_->staticRectangleCount(), rate,
      real_time_factor_, real_time_factor_ == 0.0 ? " (as fast as possible)" : "",
      lockstep_ ? ("on, expecting [" + joined(lockstep_expect_) + "]").c_str() : "off");
}

SimulatorRos::~SimulatorRos() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void SimulatorRos::start() {
  if (!lockstep_) {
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
  if (lockstep_) holdForExpected();
  while (running_ && ros::ok()) {
    step_queue_.callAvailable();
    while (waiting_ > 0) std::this_thread::yield();
    if (paused_) {
      if (lockstep_) settlePause();
      step_queue_.callAvailable(ros::WallDuration(0.005));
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
        const std::chrono::duration<double> wait =
            std::min<Clock::duration>(due - now, std::chrono::milliseconds(20));
        step_queue_.callAvailable(ros::WallDuration(wait.count()));
        if (Clock::now() < due) continue;
      } else if (now - due > std::chrono::milliseconds(250)) {
        resync_ = true;  // far behind (machine busy): do not burst to catch up
      }
    }
    if (lockstep_) {
      lockstepTick();
      continue;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (!paused_) stepAndPublish(1);
  }
  if (lockstep_) reportLockstep();
}

void SimulatorRos::stepAndPublish(int ticks) {
  for (int i = 0; i < ticks; ++i) {
    world_->step(1);
    publishSensors(nullptr);
    if (world_->tick() % clock_period_ticks_ == 0 || i + 1 == ticks) publishClock();
  }
}

void SimulatorRos::publishTick() {
  publishSensors(nullptr);
  publishClock();
}

bool SimulatorRos::sensorsDue() const {
  if (world_->tick() % publish_period_ticks_ == 0) return true;
  for (size_t i = 0; i < world_->robotCount(); ++i)
    if (world_->scanDue(i)) return true;
  return false;
}

void SimulatorRos::publishClock() {
  rosgraph_msgs::Clock clock;
  clock.clock = tickTime(world_->tick(), world_->config().physics_rate);
  clock_pub_.publish(clock);
  clock_tick_ = world_->tick();
  ++clock_count_;
}

void SimulatorRos::lockstepTick() {
  if (reset_gate_.exchange(false)) {
    gate_ = LockstepGate();
    commands_expected_ = commands_received_;
  }
  using Clock = std::chrono::steady_clock;
  bool sensors = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (paused_) return;
    const auto began = Clock::now();
    world_->step(1);
    sensors = sensorsDue();
    physics_wall_ += std::chrono::duration<double>(Clock::now() - began).count();
  }
  // the consumers of the last sensor data are done before the next goes out
  if (sensors) waitFor([this] { return gate_.publishBlockers(); }, "the last sensor data");
  SimNs now = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto began = Clock::now();
    publishSensors(&gate_);
    now = static_cast<SimNs>(tickTime(world_->tick(), world_->config().physics_rate).toNSec());
    publish_wall_ += std::chrono::duration<double>(Clock::now() - began).count();
  }
  // no /clock between the stated rate's ticks unless a participant is due
  if (world_->tick() % clock_period_ticks_ != 0 && !gate_.dueAt(now)) return;
  lockstepClock(now);
}

void SimulatorRos::settlePause() {
  if (pause_settled_) return;
  SimNs now = 0;
  bool behind = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    behind = clock_tick_ != world_->tick();
    now = static_cast<SimNs>(tickTime(world_->tick(), world_->config().physics_rate).toNSec());
  }
  if (behind) lockstepClock(now);
  pause_settled_ = true;
}

void SimulatorRos::lockstepClock(SimNs now) {
  waitFor([this, now] { return gate_.streamBlockers(now); }, "messages up to now");
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishClock();
  }
  waitFor([this, now] { return gate_.tickBlockers(now); }, "ticks due now");
  // what those ticks sent to other participants (a velocity request move_base relays) ...
  waitFor([this, now] { return gate_.streamBlockers(now); }, "messages sent at the ticks");
  // ... and the commands sent, before the world steps on
  if (!commandBlockers().empty()) {
    waitFor([this] { return commandBlockers(); }, "commands sent");
    for (const std::string& key : commandBlockers())
      commands_expected_[key] = commands_received_[key];  // timed out: not waited for again
  }
}

void SimulatorRos::holdForExpected() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    world_->step(1);
    publishClock();
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_clock = start;
  std::vector<std::string> missing = gate_.missing(lockstep_expect_);
  while (!missing.empty() && running_ && ros::ok()) {
    step_queue_.callAvailable(ros::WallDuration(0.01));
    missing = gate_.missing(lockstep_expect_);
    const auto now = Clock::now();
    if (now - last_clock > std::chrono::milliseconds(200)) {
      std::lock_guard<std::mutex> lock(mutex_);
      publishClock();  // for nodes that subscribed to /clock after the last one
      last_clock = now;
    }
    if (!missing.empty() &&
        now - start > std::chrono::duration<double>(lockstep_startup_timeout_)) {
      ROS_WARN(
          "world_simulator: lockstep: %s did not join within %.0f s (wall time, "
          "~lockstep_startup_timeout); starting without them",
          joined(missing).c_str(), lockstep_startup_timeout_);
      break;
    }
  }
  if (!lockstep_expect_.empty())
    ROS_INFO("world_simulator: lockstep: %zu participants after %.1f s (wall time): %s",
             gate_.size(), std::chrono::duration<double>(Clock::now() - start).count(),
             joined(gate_.names()).c_str());
  SimNs now = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    publishSensors(&gate_);
    now = static_cast<SimNs>(tickTime(world_->tick(), world_->config().physics_rate).toNSec());
  }
  waitFor([this, now] { return gate_.streamBlockers(now); }, "messages up to now");
  waitFor([this, now] { return gate_.tickBlockers(now); }, "ticks due now");
  step_queue_.callAvailable();
}

template <typename Blockers>
void SimulatorRos::waitFor(const Blockers& blockers, const char* what) {
  std::vector<std::string> holding = blockers();
  if (holding.empty()) return;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_check = start;
  ++lockstep_waits_;
  while (running_ && ros::ok()) {
    step_queue_.callAvailable(ros::WallDuration(0.002));
    holding = blockers();
    if (holding.empty()) break;
    const auto now = Clock::now();
    if (now - last_check > std::chrono::milliseconds(500)) {
      dropDeparted();
      last_check = now;
    } else if (now - start > std::chrono::duration<double>(lockstep_timeout_)) {
      gate_.noteTimeout(holding);
      ROS_WARN(
          "world_simulator: lockstep: at t = %.3f s waited %.1f s (wall time, "
          "~lockstep_timeout) for %s of %s; going on without waiting for them this time "
          "(%d timeouts so far)",
          world_->time(), lockstep_timeout_, what, joined(holding).c_str(), gate_.timeoutCount());
      ros::param::set("~lockstep_timeouts", gate_.timeoutCount());
      break;
    }
  }
  lockstep_wait_wall_ += std::chrono::duration<double>(Clock::now() - start).count();
}

void SimulatorRos::dropDeparted() {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false)) return;
  std::set<std::string> alive;
  const std::string topic = ack_sub_.getTopic();
  XmlRpc::XmlRpcValue& publishers = payload[0];
  for (int i = 0; i < publishers.size(); ++i) {
    if (static_cast<std::string>(publishers[i][0]) != topic) continue;
    for (int j = 0; j < publishers[i][1].size(); ++j)
      alive.insert(static_cast<std::string>(publishers[i][1][j]));
  }
  for (const std::string& name : gate_.keepNodes(alive))
    ROS_WARN(
        "world_simulator: lockstep: %s left (its node no longer publishes %s); "
        "not waited for any more",
        name.c_str(), topic.c_str());
}

std::vector<std::string> SimulatorRos::commandBlockers() const {
  std::vector<std::string> out;
  for (const auto& [key, count] : commands_expected_) {
    const auto it = commands_received_.find(key);
    if (it == commands_received_.end() || it->second < count) out.push_back(key);
  }
  return out;
}

void SimulatorRos::onAck(const ros::MessageEvent<LockstepAck const>& event) {
  const LockstepAck& msg = *event.getConstMessage();
  ParticipantAck ack;
  ack.participant = msg.participant;
  ack.node = event.getPublisherName();
  ack.stamp = static_cast<SimNs>(msg.stamp.toNSec());
  ack.stream = msg.stream;
  ack.next_due = msg.next_due.isZero() ? kNotDue : static_cast<SimNs>(msg.next_due.toNSec());
  ack.consumes = msg.consumes;
  ack.produced = msg.produced;
  ack.leaving = msg.leaving;
  ack.counted = msg.counted;
  for (const std::string& topic : msg.produced)
    for (const RobotIo& robot : robots_)
      if (topic == robot.cmd_vel.getTopic()) ++commands_expected_[topic + "@" + ack.node];
  if (gate_.acknowledge(ack))
    ROS_INFO("world_simulator: lockstep: %s joined (node %s, takes in [%s]%s)",
             ack.participant.c_str(), ack.node.c_str(), joined(ack.consumes).c_str(),
             ack.next_due == kNotDue ? "" : ", ticks");
  else if (ack.leaving)
    ROS_INFO("world_simulator: lockstep: %s left", ack.participant.c_str());
}

void SimulatorRos::reportLockstep() const {
  std::string per;
  for (const auto& [name, count] : gate_.timeouts())
    per += (per.empty() ? "" : ", ") + name + " " + std::to_string(count);
  // printf: at shutdown rosconsole may no longer print
  std::printf(
      "world_simulator: lockstep: t = %.2f s, %llu /clock messages; wall s: physics %.2f, "
      "sensor data %.2f (scans, tf, state; rendered and sent), waiting %.2f in %llu waits; "
      "%d timeouts%s\n",
      world_->time(), static_cast<unsigned long long>(clock_count_), physics_wall_, publish_wall_,
      lockstep_wait_wall_, static_cast<unsigned long long>(lockstep_waits_), gate_.timeoutCount(),
      per.empty() ? "" : (" (" + per + ")").c_str());
  std::fflush(stdout);
}

bool SimulatorRos::publishSensors(LockstepGate* gate) {
  const int rate = world_->config().physics_rate;
  const ros::Time stamp = tickTime(world_->tick(), rate);
  const SimNs ns = static_cast<SimNs>(stamp.toNSec());
  bool sensors = false;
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
    if (gate) gate->produced(robots_[i].scan.getTopic(), ns);
    sensors = true;
  }
  if (world_->tick() % publish_period_ticks_ != 0) return sensors;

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
    if (gate) {
      gate->produced(robots_[i].odom.getTopic(), ns);
      gate->produced(robots_[i].ground_truth.getTopic(), ns);
    }
  }
  tf_.sendTransform(transforms);
  // in before /clock reaches its stamp (rule 2), for a lockstep TransformListener
  if (gate) gate->relayed("/tf@" + ros::this_node::getName(), ns);
  publishState(stamp);
  if (gate) gate->produced(state_pub_.getTopic(), ns);
  return true;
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
  if (!std::isfinite(msg->linear.x) || !std::isfinite(msg->angular.z)) {
    ROS_WARN_THROTTLE(5.0,
                      "world_simulator: %s dropped: linear.x = %g, angular.z = %g "
                      "must be finite (the robot keeps its last command)",
                      robots_[robot].cmd_vel.getTopic().c_str(), msg->linear.x, msg->angular.z);
    return;
  }
  auto lock = lockForCallback();
  world_->setCommand(robot, msg->linear.x, msg->angular.z);
}

}  // namespace world
}  // namespace leader_follower
