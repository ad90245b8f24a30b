#pragma once

#include <ros/ros.h>

#include <string>

#include "leader_follower/nav/navigator.hpp"

namespace leader_follower {
namespace nav {

// Every parameter of the move_base node (config/navigation.yaml documents each one).
struct MoveBaseParams {
  std::string global_frame = "map";
  std::string robot_base_frame;  // default: <namespace>_tf/base_footprint
  std::string map_topic = "/map";
  double controller_frequency = 10.0;      // Hz of sim time
  double costmap_publish_frequency = 1.0;  // Hz of sim time
  double transform_tolerance = 0.5;        // s a robot pose may be old before the goal aborts
  CostmapParams costmap;
  PlannerParams planner;
  ControllerParams controller;
  NavigatorParams navigator;
};

// Reads the private parameters; throws std::invalid_argument naming the parameter and its
// value when one is unknown, of the wrong type or out of range.
MoveBaseParams readMoveBaseParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);

}  // namespace nav
}  // namespace leader_follower
