#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <optional>

#include "amcl_params.hpp"
#include "leader_follower/localization/amcl.hpp"
#include "leader_follower/ros/lockstep_participant.hpp"

namespace leader_follower {
namespace localization {

// The amcl node's ROS edge: subscribes scan, initialpose, map; publishes amcl_pose,
// particlecloud and map -> odom on tf; serves global_localization and
// request_nomotion_update. Shared by the node and the nodelet. A lockstep participant: each
// scan is acknowledged once its update is done and map -> odom is out.
class AmclRos {
 public:
  AmclRos(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onInitialPose(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  bool onGlobalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onNoMotionUpdate(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool lookupPose(const std::string& target, const std::string& source, const ros::Time& stamp,
                  Pose2D* pose);
  void publishEstimate(const ros::Time& stamp);
  bool publishTransform(const ros::Time& stamp);  // false: tf_broadcast is off

  ros::NodeHandle nh_, pnh_;
  AmclNodeParams params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber map_sub_, scan_sub_, initial_pose_sub_;
  ros::Publisher pose_pub_, cloud_pub_;
  ros::ServiceServer global_srv_, nomotion_srv_;
  std::unique_ptr<Amcl> amcl_;
  uint64_t map_count_ = 0;
  std::unique_ptr<LockstepParticipant> lockstep_;  // each scan taken in, map -> odom out
};

}  // namespace localization
}  // namespace leader_follower
