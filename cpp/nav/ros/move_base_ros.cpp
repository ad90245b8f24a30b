#include "move_base_ros.hpp"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <tf2/utils.h>

#include <algorithm>
#include <cmath>

#include "leader_follower/nav/goal_check.hpp"
#include "leader_follower/nav/make_plan.hpp"
#include "leader_follower/nav/motion_check.hpp"
#include "leader_follower/nav/plugins.hpp"
#include "leader_follower/nav/unicycle.hpp"

namespace leader_follower {
namespace nav {
namespace {

std::string stripSlash(std::string frame) {
  while (!frame.empty() && frame.front() == '/') frame.erase(0, 1);
  return frame;
}

geometry_msgs::Quaternion yawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(yaw / 2.0);
  q.w = std::cos(yaw / 2.0);
  return q;
}

OccupancyMap toOccupancyMap(const nav_msgs::OccupancyGrid& msg) {
  OccupancyMap map;
  map.width = static_cast<int>(msg.info.width);
  map.height = static_cast<int>(msg.info.height);
  map.resolution = msg.info.resolution;
  map.origin_x = msg.info.origin.position.x;
  map.origin_y = msg.info.origin.position.y;
  map.origin_yaw = tf2::getYaw(msg.info.origin.orientation);
  map.data = msg.data;
  return map;
}

}  // namespace

MoveBaseRos::MoveBaseRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), params_(readMoveBaseParams(nh, pnh)), tf_listener_(tf_buffer_) {
  for (const std::string& warning : params_.warnings) ROS_WARN("move_base: %s", warning.c_str());
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  plan_pub_ = pnh_.advertise<nav_msgs::Path>(pluginNamespace(params_.base_global_planner) + "/plan",
                                             1, true);
  local_plan_pub_ = pnh_.advertise<nav_msgs::Path>(
      pluginNamespace(params_.base_local_planner) + "/local_plan", 1);
  costmap_pub_ = std::make_unique<CostmapPublisher>(pnh_, "global_costmap");
  local_costmap_pub_ = std::make_unique<CostmapPublisher>(pnh_, "local_costmap");
  goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  current_goal_pub_ = pnh_.advertise<geometry_msgs::PoseStamped>("current_goal", 1, true);
  // As move_base: the action server starts (advertises) once the map and the costmap exist.
  server_ = std::make_unique<Server>(nh_, "move_base", false);
  server_->registerGoalCallback([this] { onGoal(); });
  server_->registerPreemptCallback([this] { onPreempt(); });
  map_sub_ = nh_.subscribe(params_.map_topic, 1, &MoveBaseRos::onMap, this);
  for (const std::string& topic : params_.scan_topics)
    scan_subs_.push_back(nh_.subscribe(topic, 1, &MoveBaseRos::onScan, this));
  odom_sub_ = nh_.subscribe("odom", 1, &MoveBaseRos::onOdom, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &MoveBaseRos::onSimpleGoal, this);
  request_sub_ = nh_.subscribe("cmd_vel_request", 10, &MoveBaseRos::onVelocityRequest, this);
  clear_costmaps_srv_ =
      pnh_.advertiseService("clear_costmaps", &MoveBaseRos::onClearCostmaps, this);
  service_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &service_queue_);
  service_spinner_->start();
  control_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.controller_frequency),
                                   &MoveBaseRos::onControl, this);
  costmap_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.global_publish_frequency),
                                   &MoveBaseRos::onPublishCostmap, this);
  if (params_.local_publish_frequency > 0.0)
    local_costmap_timer_ = nh_.createTimer(ros::Duration(1.0 / params_.local_publish_frequency),
                                           &MoveBaseRos::onPublishLocalCostmap, this);
  lockstep_ = std::make_unique<LockstepParticipant>(nh_, pnh_.getNamespace(), scan_subs_);
  lockstep_->consumeCounted(request_sub_.getTopic());  // each request relayed before acked
  ROS_INFO("move_base: %s and %s, robot frame %s in %s, max_vel_x %.2f m/s; waiting for %s",
           params_.base_global_planner.c_str(), params_.base_local_planner.c_str(),
           params_.robot_base_frame.c_str(), params_.global_frame.c_str(),
           params_.controller.max_vel_x, params_.map_topic.c_str());
}

MoveBaseRos::~MoveBaseRos() {
  service_spinner_->stop();
  if (serving_) stopRobot();
}

void MoveBaseRos::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  std::unique_ptr<Costmap> costmap;
  std::unique_ptr<Navigator> navigator;
  try {
    costmap = std::make_unique<Costmap>(toOccupancyMap(*msg), params_.costmap);
    navigator = std::make_unique<Navigator>(
        costmap.get(), makeGlobalPlanner(params_.base_global_planner, *costmap, params_.planner),
        makeLocalPlanner(params_.base_local_planner, *costmap, params_.controller),
        params_.navigator);
  } catch (const std::exception& e) {
    ROS_ERROR("move_base: cannot use the map on %s: %s", params_.map_topic.c_str(), e.what());
    return;
  }
  const std::string planner = navigator->planner().describe();
  bool was_serving = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    navigator_ = std::move(navigator);
    costmap_ = std::move(costmap);
    was_serving = serving_;
    serving_ = false;
    published_costmap_version_ = ~0ull;
  }
  ROS_INFO("move_base: map %dx%d at %.3f m; %s", msg->info.width, msg->info.height,
           msg->info.resolution, planner.c_str());
  if (!server_started_) {
    server_started_ = true;
    ros::NodeHandle service_nh(pnh_);
    service_nh.setCallbackQueue(&service_queue_);
    make_plan_srv_ = service_nh.advertiseService("make_plan", &MoveBaseRos::onMakePlan, this);
    server_->start();
    ROS_INFO("move_base: the action server and make_plan are up");
  }
  if (was_serving) {
    stopRobot();
    server_->setAborted(move_base_msgs::MoveBaseResult(), "the map changed while moving");
  }
}

void MoveBaseRos::onOdom(const nav_msgs::Odometry::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  odom_twist_ = {msg->twist.twist.linear.x, msg->twist.twist.angular.z};
}

void MoveBaseRos::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  LockstepParticipant::Scope ack(lockstep_.get(), msg->header.stamp);
  geometry_msgs::TransformStamped t;
  try {
    t = tf_buffer_.lookupTransform(params_.global_frame, msg->header.frame_id, msg->header.stamp);
  } catch (const tf2::TransformException&) {
    try {
      t = tf_buffer_.lookupTransform(params_.global_frame, msg->header.frame_id, ros::Time(0));
    } catch (const tf2::TransformException& e) {
      ROS_WARN_THROTTLE(5.0, "move_base: scan ignored: %s", e.what());
      return;
    }
  }
  const Point2D origin{t.transform.translation.x, t.transform.translation.y};
  const double yaw = tf2::getYaw(t.transform.rotation);
  std::vector<Costmap::Beam> beams;
  beams.reserve(msg->ranges.size());
  for (size_t i = 0; i < msg->ranges.size(); ++i) {
    const float r = msg->ranges[i];
    if (std::isnan(r) || r < msg->range_min) continue;  // -inf: closer than range_min
    const bool hit = std::isfinite(r) && r < msg->range_max;
    const double length = hit ? r : params_.costmap.raytrace_range;
    const double a = yaw + msg->angle_min + i * msg->angle_increment;
    beams.push_back({{origin.x + length * std::cos(a), origin.y + length * std::sin(a)}, hit});
  }
  Pose2D robot;
  std::string error;
  const bool have_robot = robotPose(&robot, &error);
  std::lock_guard<std::mutex> lock(mutex_);
  if (!costmap_) return;
  if (have_robot)
    costmap_->updateLaser(robot, origin, beams);
  else
    costmap_->updateLaser(origin, beams);
}

bool MoveBaseRos::robotPose(Pose2D* pose, std::string* error, bool* fresh) const {
  try {
    const geometry_msgs::TransformStamped t =
        tf_buffer_.lookupTransform(params_.global_frame, params_.robot_base_frame, ros::Time(0));
    const ros::Time now = ros::Time::now();
    const bool is_fresh =
        now.isZero() || (now - t.header.stamp).toSec() <= params_.transform_tolerance;
    if (fresh) *fresh = is_fresh;
    if (!is_fresh)
      *error = "the robot pose (" + params_.global_frame + " -> " + params_.robot_base_frame +
               ") is older than transform_tolerance";
    *pose = {t.transform.translation.x, t.transform.translation.y,
             tf2::getYaw(t.transform.rotation)};
    return true;
  } catch (const tf2::TransformException& e) {
    *error = std::string("no robot pose: ") + e.what();
    if (fresh) *fresh = false;
    return false;
  }
}

std::string MoveBaseRos::toGlobal(const geometry_msgs::PoseStamped& in, Pose2D* out) const {
  const geometry_msgs::Pose& p = in.pose;
  Pose2D local;
  const std::string error =
      checkGoalPose(p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                    p.orientation.z, p.orientation.w, &local);
  if (!error.empty()) return error;
  const std::string frame = stripSlash(in.header.frame_id);
  if (frame.empty()) return "unknown frame '': the goal has no frame_id";
  if (frame == stripSlash(params_.global_frame)) {
    *out = local;
    return "";
  }
  try {
    const geometry_msgs::TransformStamped t =
        tf_buffer_.lookupTransform(params_.global_frame, frame, ros::Time(0));
    const Pose2D frame_pose{t.transform.translation.x, t.transform.translation.y,
                            tf2::getYaw(t.transform.rotation)};
    *out = composePose(frame_pose, local);
    return "";
  } catch (const tf2::TransformException& e) {
    return "unknown frame '" + frame + "': " + e.what();
  }
}

void MoveBaseRos::stopRobot() {
  cmd_pub_.publish(geometry_msgs::Twist());
  if (lockstep_) lockstep_->sent(cmd_pub_.getTopic());
}

void MoveBaseRos::onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  // As move_base does: the rviz goal becomes a goal of our own action server.
  move_base_msgs::MoveBaseActionGoal goal;
  goal.header.stamp = ros::Time::now();
  goal.goal.target_pose = *msg;
  goal_pub_.publish(goal);
}

void MoveBaseRos::onVelocityRequest(const geometry_msgs::Twist::ConstPtr& msg) {
  LockstepParticipant::TookScope took(lockstep_.get(), request_sub_.getTopic());
  const Twist request{msg->linear.x, msg->angular.z};
  std::string reason;
  Twist cmd;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (serving_) {
      ROS_WARN_THROTTLE(2.0, "move_base: cmd_vel_request ignored while a goal is active");
      return;
    }
    Pose2D robot;
    bool fresh = false;
    if (!std::isfinite(request.v) || !std::isfinite(request.w))
      reason = "refused: the request is not finite";
    else if (!costmap_)
      reason = "refused: no map received on " + params_.map_topic + " yet";
    else if (robotPose(&robot, &reason, &fresh) && fresh)
      cmd = MotionCheck(*costmap_).filter(robot, request, params_.controller.sim_time, &reason);
    else
      reason = "refused: " + reason;
  }
  if (!reason.empty())
    ROS_WARN_THROTTLE(1.0, "move_base: cmd_vel_request (%.2f m/s, %.2f rad/s) %s", request.v,
                      request.w, reason.c_str());
  geometry_msgs::Twist out;
  out.linear.x = cmd.v;
  out.angular.z = cmd.w;
  cmd_pub_.publish(out);
  if (lockstep_) lockstep_->sent(cmd_pub_.getTopic());
}

void MoveBaseRos::onGoal() {
  const auto goal = server_->acceptNewGoal();  // a running goal becomes PREEMPTED
  Pose2D target, robot;
  std::string error = toGlobal(goal->target_pose, &target);
  std::string stale;  // planning from a slightly old pose is fine; controlling is not
  if (error.empty() && !robotPose(&robot, &stale)) error = stale;
  bool was_serving = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    was_serving = serving_;
    if (error.empty() && !navigator_) error = "no map received on " + params_.map_topic + " yet";
    if (error.empty()) {
      if (!serving_) navigator_->controller().resetVelocity(odom_twist_);
      error = navigator_->start(robot, target, ros::Time::now().toSec());
    }
    serving_ = error.empty();
    if (serving_) {
      stale_since_ = -1.0;
      publishPlan(navigator_->plan(), ros::Time::now());
      geometry_msgs::PoseStamped current;
      current.header.frame_id = params_.global_frame;
      current.header.stamp = ros::Time::now();
      current.pose.position.x = target.x;
      current.pose.position.y = target.y;
      current.pose.orientation = yawQuaternion(target.theta);
      current_goal_pub_.publish(current);
    }
  }
  if (error.empty()) {
    last_state_ = NavState::kIdle;
    return;
  }
  ROS_WARN("move_base: goal (%.2f, %.2f) in '%s' aborted: %s", goal->target_pose.pose.position.x,
           goal->target_pose.pose.position.y, goal->target_pose.header.frame_id.c_str(),
           error.c_str());
  if (was_serving) stopRobot();
  server_->setAborted(move_base_msgs::MoveBaseResult(), error);
}

void MoveBaseRos::onPreempt() {
  if (server_->isNewGoalAvailable()) return;  // onGoal replaces it without stopping the robot
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (navigator_) navigator_->cancel();
    serving_ = false;
  }
  stopRobot();
  server_->setPreempted(move_base_msgs::MoveBaseResult(), "cancelled");
}

void MoveBaseRos::onControl(const ros::TimerEvent& event) {
  LockstepParticipant::TickScope ack(
      lockstep_.get(), event.current_expected,
      event.current_expected + ros::Duration(1.0 / params_.controller_frequency));
  const double now = ros::Time::now().toSec();
  const double period = 1.0 / params_.controller_frequency;
  const double dt =
      last_control_ < 0.0 ? period : std::clamp(now - last_control_, 1e-3, 2 * period);
  last_control_ = now;
  NavStep step;
  Pose2D robot;
  std::string pose_error;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!serving_) return;
    bool fresh = false;
    robotPose(&robot, &pose_error, &fresh);
    if (!fresh) {
      // Skip the cycle (the simulator stops a robot without commands); give up only when the
      // pose stays missing or old for controller_patience.
      if (stale_since_ < 0.0) stale_since_ = now;
      if (now - stale_since_ <= params_.navigator.controller_patience) return;
      pose_error += " for controller_patience";
      navigator_->cancel();
      serving_ = false;
    } else {
      pose_error.clear();
      stale_since_ = -1.0;
      const uint64_t version = navigator_->planVersion();
      step = navigator_->update(robot, now, dt);
      if (navigator_->planVersion() != version) publishPlan(navigator_->plan(), ros::Time::now());
      serving_ = navigator_->active();
    }
  }
  if (!pose_error.empty()) {
    stopRobot();
    server_->setAborted(move_base_msgs::MoveBaseResult(), pose_error);
    return;
  }
  if (step.state != last_state_ && step.state != NavState::kSucceeded &&
      step.state != NavState::kAborted)
    ROS_INFO("move_base: %s", navStateName(step.state));
  last_state_ = step.state;
  if (!step.text.empty() && step.state != NavState::kAborted)
    ROS_WARN("move_base: %s", step.text.c_str());
  if (step.state == NavState::kSucceeded) {
    stopRobot();
    server_->setSucceeded(move_base_msgs::MoveBaseResult(), "goal reached");
    return;
  }
  if (step.state == NavState::kAborted) {
    ROS_WARN("move_base: goal aborted: %s", step.text.c_str());
    stopRobot();
    server_->setAborted(move_base_msgs::MoveBaseResult(), step.text);
    return;
  }
  geometry_msgs::Twist cmd;
  cmd.linear.x = step.cmd.v;
  cmd.angular.z = step.cmd.w;
  cmd_pub_.publish(cmd);
  if (lockstep_) lockstep_->sent(cmd_pub_.getTopic());
  publishLocalPlan(robot, step.cmd, params_.controller.sim_time);
  move_base_msgs::MoveBaseFeedback feedback;
  feedback.base_position.header.stamp = ros::Time::now();
  feedback.base_position.header.frame_id = params_.global_frame;
  feedback.base_position.pose.position.x = robot.x;
  feedback.base_position.pose.position.y = robot.y;
  feedback.base_position.pose.orientation = yawQuaternion(robot.theta);
  server_->publishFeedback(feedback);
}

bool MoveBaseRos::onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  res.plan.header.frame_id = params_.global_frame;
  res.plan.header.stamp = ros::Time::now();
  Pose2D start, goal;
  std::string error = toGlobal(req.goal, &goal);
  if (error.empty()) {
    std::string stale;
    if (stripSlash(req.start.header.frame_id).empty()) {
      if (!robotPose(&start, &stale)) error = stale;
    } else {
      error = toGlobal(req.start, &start);
    }
  }
  PlanResult result;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error.empty() && !navigator_) error = "no map received yet";
    if (error.empty())
      result =
          planWithinTolerance(navigator_->planner(), *costmap_, {start.x, start.y},
                              {goal.x, goal.y}, std::isfinite(req.tolerance) ? req.tolerance : 0.0);
  }
  if (error.empty() && !result.ok) error = result.error;
  if (!error.empty()) {
    ROS_WARN("move_base: make_plan: %s", error.c_str());
    return true;  // an empty plan, as move_base answers when there is none
  }
  for (size_t i = 0; i < result.path.size(); ++i) {
    geometry_msgs::PoseStamped pose;
    pose.header = res.plan.header;
    pose.pose.position.x = result.path[i].x;
    pose.pose.position.y = result.path[i].y;
    const Point2D& a = result.path[i == 0 ? 0 : i - 1];
    const Point2D& b = result.path[i == 0 ? std::min<size_t>(1, result.path.size() - 1) : i];
    pose.pose.orientation = i + 1 == result.path.size()
                                ? yawQuaternion(goal.theta)
                                : yawQuaternion(std::atan2(b.y - a.y, b.x - a.x));
    res.plan.poses.push_back(pose);
  }
  return true;
}

void MoveBaseRos::publishPlan(const Path& path, const ros::Time& stamp) {
  nav_msgs::Path msg;
  msg.header.frame_id = params_.global_frame;
  msg.header.stamp = stamp;
  for (size_t i = 0; i < path.size(); ++i) {
    geometry_msgs::PoseStamped pose;
    pose.header = msg.header;
    pose.pose.position.x = path[i].x;
    pose.pose.position.y = path[i].y;
    const Point2D& a = path[i + 1 < path.size() ? i : i - 1];
    const Point2D& b = path[i + 1 < path.size() ? i + 1 : i];
    pose.pose.orientation = yawQuaternion(std::atan2(b.y - a.y, b.x - a.x));
    msg.poses.push_back(pose);
  }
  plan_pub_.publish(msg);
}

bool MoveBaseRos::onClearCostmaps(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (costmap_) costmap_->clearLaserObstacles();
  return true;
}

void MoveBaseRos::publishLocalPlan(const Pose2D& robot, const Twist& cmd, double sim_time) {
  if (local_plan_pub_.getNumSubscribers() == 0) return;
  nav_msgs::Path msg;
  msg.header.frame_id = params_.global_frame;
  msg.header.stamp = ros::Time::now();
  constexpr int kSteps = 10;
  for (int i = 0; i <= kSteps; ++i) {
    const Pose2D p = integrateUnicycle(robot, cmd, sim_time * i / kSteps);
    geometry_msgs::PoseStamped pose;
    pose.header = msg.header;
    pose.pose.position.x = p.x;
    pose.pose.position.y = p.y;
    pose.pose.orientation = yawQuaternion(p.theta);
    msg.poses.push_back(pose);
  }
  local_plan_pub_.publish(msg);
}

void MoveBaseRos::onPublishLocalCostmap(const ros::TimerEvent&) {
  if (local_costmap_pub_->unheard()) {
    local_costmap_pub_->reset();
    return;
  }
  Pose2D robot;
  std::string error;
  if (!robotPose(&robot, &error)) return;
  nav_msgs::OccupancyGrid msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!costmap_) return;
    // The window of the whole costmap around the robot (costmap_2d's rolling window),
    // axis-aligned in the map's grid.
    const OccupancyMap& map = costmap_->map();
    const double r = map.resolution;
    const int w = std::max(1, static_cast<int>(std::lround(params_.local_width / r)));
    const int h = std::max(1, static_cast<int>(std::lround(params_.local_height / r)));
    int cx = 0, cy = 0;
    map.worldToCell(robot.x, robot.y, &cx, &cy);
    const int x0 = cx - w / 2, y0 = cy - h / 2;
    const std::vector<int8_t> all = costmap_->toOccupancyData();
    msg.info.width = w;
    msg.info.height = h;
    msg.info.resolution = r;
    double ox = 0.0, oy = 0.0;
    map.cellToWorld(x0, y0, &ox, &oy);
    msg.info.origin.position.x =
        ox - 0.5 * r * std::cos(map.origin_yaw) + 0.5 * r * std::sin(map.origin_yaw);
    msg.info.origin.position.y =
        oy - 0.5 * r * std::sin(map.origin_yaw) - 0.5 * r * std::cos(map.origin_yaw);
    msg.info.origin.orientation = yawQuaternion(map.origin_yaw);
    msg.data.assign(static_cast<size_t>(w) * h, -1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int mx = x0 + x, my = y0 + y;
        if (mx < 0 || my < 0 || mx >= map.width || my >= map.height) continue;
        msg.data[static_cast<size_t>(y) * w + x] = all[static_cast<size_t>(my) * map.width + mx];
      }
  }
  msg.header.frame_id = params_.global_frame;
  msg.header.stamp = ros::Time::now();
  msg.info.map_load_time = msg.header.stamp;
  local_costmap_pub_->publish(msg);
}

void MoveBaseRos::onPublishCostmap(const ros::TimerEvent&) {
  nav_msgs::OccupancyGrid msg;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Built only when someone listens; a new listener gets the whole grid.
    if (costmap_pub_->unheard()) {
      costmap_pub_->reset();
      published_costmap_version_ = ~0ull;
      return;
    }
    if (!costmap_ || costmap_->version() == published_costmap_version_) return;
    published_costmap_version_ = costmap_->version();
    const OccupancyMap& map = costmap_->map();
    msg.info.width = map.width;
    msg.info.height = map.height;
    msg.info.resolution = map.resolution;
    msg.info.origin.position.x = map.origin_x;
    msg.info.origin.position.y = map.origin_y;
    msg.info.origin.orientation = yawQuaternion(map.origin_yaw);
    msg.data = costmap_->toOccupancyData();
  }
  msg.header.frame_id = params_.global_frame;
  msg.header.stamp = ros::Time::now();
  msg.info.map_load_time = msg.header.stamp;
  costmap_pub_->publish(msg);
}

}  // namespace nav
}  // namespace leader_follower
