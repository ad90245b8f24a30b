#pragma once

#include <ros/ros.h>

#include <string>

#include "leader_follower/localization/amcl.hpp"

namespace leader_follower {
namespace localization {

// Every parameter of the amcl node (config/amcl.yaml documents each one).
struct AmclNodeParams {
  AmclParams filter;
  std::string global_frame_id = "map";
  std::string odom_frame_id = "odom";
  std::string base_frame_id = "base_link";
  bool tf_broadcast = true;
  double transform_tolerance = 0.1;  // s the published map -> odom is post-dated by
  int seed = 0;
  // Where the initial pose comes from when initial_pose_x/_y/_a are not set: the start pose
  // of robot `world_robot` (default: the namespace's name) in this world file.
  std::string world_file;
  std::string world_robot;
};

// Reads the private parameters with amcl's names; throws std::invalid_argument naming the
// parameter and its value when one is of the wrong type or out of range.
AmclNodeParams readAmclParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

}  // namespace localization
}  // namespace leader_follower
