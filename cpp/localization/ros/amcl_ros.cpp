#include "amcl_ros.hpp"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <tf2/utils.h>

#include <cmath>

namespace leader_follower {
namespace localization {
namespace {

constexpr double kTransformWaitWall = 1.0;  // s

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

AmclRos::AmclRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), params_(readAmclParams(nh, pnh)), tf_listener_(tf_buffer_) {
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("amcl_pose", 2, true);
  cloud_pub_ = nh_.advertise<geometry_msgs::PoseArray>("particlecloud", 2, true);
  map_sub_ = nh_.subscribe("map", 1, &AmclRos::onMap, this);
  scan_sub_ = nh_.subscribe("scan", 1, &AmclRos::onScan, this);
  initial_pose_sub_ = nh_.subscribe("initialpose", 2, &AmclRos::onInitialPose, this);
  global_srv_ = nh_.advertiseService("global_localization", &AmclRos::onGlobalLocalization, this);
  nomotion_srv_ = nh_.advertiseService("request_nomotion_update", &AmclRos::onNoMotionUpdate, this);
  lockstep_ = std::make_unique<LockstepParticipant>(nh_, pnh_.getNamespace(),
                                                    std::vector<ros::Subscriber>{scan_sub_});
  ROS_INFO(
      "amcl: %s -> %s -> %s, %d-%d particles, initial pose (%.3f, %.3f, %.3f)%s, "
      "unknown cells are %s",
      params_.global_frame_id.c_str(), params_.odom_frame_id.c_str(), params_.base_frame_id.c_str(),
      params_.filter.filter.min_particles, params_.filter.filter.max_particles,
      params_.filter.initial_pose.x, params_.filter.initial_pose.y,
      params_.filter.initial_pose.theta,
      params_.world_file.empty() ? "" : (" from " + params_.world_file).c_str(),
      params_.filter.laser.unknown_is_obstacle ? "obstacles" : "free space");
}

void AmclRos::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  AmclParams params = params_.filter;
  if (amcl_ && amcl_->hasEstimate()) {  // a new map keeps the current estimate
    const PoseEstimate e = amcl_->estimate();
    params.initial_pose = e.mean;
    params.initial_cov = e.covariance;
  }
  try {
    amcl_ = std::make_unique<Amcl>(params, toOccupancyMap(*msg),
                                   static_cast<uint64_t>(params_.seed) + map_count_++);
  } catch (const std::exception& e) {
    ROS_ERROR("amcl: map on %s not usable: %s", map_sub_.getTopic().c_str(), e.what());
    amcl_.reset();
    return;
  }
  ROS_INFO("amcl: map %ux%u at %.3f m", msg->info.width, msg->info.height, msg->info.resolution);
}

bool AmclRos::lookupPose(const std::string& target, const std::string& source,
                         const ros::Time& stamp, Pose2D* pose) {
  // Up to 0.2 s of sim time, as amcl waits; in lockstep sim time stands still while this node
  // holds the scan (the simulator sends the scan's tf right after it), so also up to
  // kTransformWaitWall of wall time.
  const ros::Time sim_start = ros::Time::now();
  const ros::WallTime wall_until = ros::WallTime::now() + ros::WallDuration(kTransformWaitWall);
  while (!tf_buffer_.canTransform(target, source, stamp) && ros::ok() &&
         ros::Time::now() - sim_start < ros::Duration(0.2) && ros::WallTime::now() < wall_until)
    ros::WallDuration(0.0005).sleep();
  try {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(target, source, stamp);
    pose->x = t.transform.translation.x;
    pose->y = t.transform.translation.y;
    pose->theta = tf2::getYaw(t.transform.rotation);
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "amcl: no transform %s -> %s at %.3f: %s", target.c_str(),
                      source.c_str(), stamp.toSec(), e.what());
    return false;
  }
}

void AmclRos::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  LockstepParticipant::Scope ack(lockstep_.get(), msg->header.stamp);
  if (!amcl_) return;
  Pose2D laser_pose, odom;
  if (!lookupPose(params_.base_frame_id, stripSlash(msg->header.frame_id), msg->header.stamp,
                  &laser_pose) ||
      !lookupPose(params_.odom_frame_id, params_.base_frame_id, msg->header.stamp, &odom))
    return;
  LaserScan scan;
  scan.angle_min = msg->angle_min;
  scan.angle_increment = msg->angle_increment;
  scan.range_min = msg->range_min;
  scan.range_max = msg->range_max;
  scan.ranges = msg->ranges;
  if (amcl_->processScan(scan, odom, laser_pose)) publishEstimate(msg->header.stamp);
  if (amcl_->hasEstimate() && publishTransform(msg->header.stamp))
    ack.produced("/tf@" + ros::this_node::getName());  // the stream of this node's /tf
}

void AmclRos::publishEstimate(const ros::Time& stamp) {
  const PoseEstimate e = amcl_->estimate();
  geometry_msgs::PoseWithCovarianceStamped pose;
  pose.header.stamp = stamp;
  pose.header.frame_id = params_.global_frame_id;
  pose.pose.pose.position.x = e.mean.x;
  pose.pose.pose.position.y = e.mean.y;
  pose.pose.pose.orientation = yawQuaternion(e.mean.theta);
  // x, y, yaw of the 3 x 3 estimate into ROS's 6 x 6 (x y z roll pitch yaw).
  const int index[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      pose.pose.covariance[index[r] * 6 + index[c]] = e.covariance[r * 3 + c];
  pose_pub_.publish(pose);

  geometry_msgs::PoseArray cloud;
  cloud.header = pose.header;
  for (const Particle& p : amcl_->filter().particles()) {
    geometry_msgs::Pose q;
    q.position.x = p.pose.x;
    q.position.y = p.pose.y;
    q.orientation = yawQuaternion(p.pose.theta);
    cloud.poses.push_back(q);
  }
  cloud_pub_.publish(cloud);
}

bool AmclRos::publishTransform(const ros::Time& stamp) {
  if (!params_.tf_broadcast) return false;
  const Pose2D map_to_odom = amcl_->mapToOdom();
  geometry_msgs::TransformStamped t;
  // Post-dated, as amcl does, so that lookups up to transform_tolerance past the scan work.
  t.header.stamp = stamp + ros::Duration(params_.transform_tolerance);
  t.header.frame_id = params_.global_frame_id;
  t.child_frame_id = params_.odom_frame_id;
  t.transform.translation.x = map_to_odom.x;
  t.transform.translation.y = map_to_odom.y;
  t.transform.rotation = yawQuaternion(map_to_odom.theta);
  tf_broadcaster_.sendTransform(t);
  return true;
}

void AmclRos::onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  if (!amcl_) {
    ROS_WARN("amcl: initial pose ignored: no map yet");
    return;
  }
  const std::string frame = stripSlash(msg->header.frame_id);
  if (!frame.empty() && frame != params_.global_frame_id) {
    ROS_WARN("amcl: initial pose ignored: frame '%s' is not the global frame '%s'", frame.c_str(),
             params_.global_frame_id.c_str());
    return;
  }
  const auto& p = msg->pose.pose;
  const double n = std::hypot(std::hypot(p.orientation.x, p.orientation.y),
                              std::hypot(p.orientation.z, p.orientation.w));
  if (!std::isfinite(p.position.x) || !std::isfinite(p.position.y) || !(n > 1e-9)) {
    ROS_WARN("amcl: initial pose ignored: NaN position or zero quaternion");
    return;
  }
  const auto& c = msg->pose.covariance;
  const Pose2D pose{p.position.x, p.position.y, tf2::getYaw(p.orientation)};
  amcl_->setInitialPose(pose, {c[0], c[1], c[5], c[6], c[7], c[11], c[30], c[31], c[35]});
  ROS_INFO("amcl: initial pose (%.3f, %.3f, %.3f)", pose.x, pose.y, pose.theta);
}

bool AmclRos::onGlobalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  if (!amcl_) return false;
  amcl_->globalLocalization();
  ROS_INFO("amcl: global localization, %zu particles over the free space",
           amcl_->filter().particles().size());
  return true;
}

bool AmclRos::onNoMotionUpdate(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  if (!amcl_) return false;
  amcl_->requestNoMotionUpdate();
  return true;
}

}  // namespace localization
}  // namespace leader_follower
