#pragma once

#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <string>
#include <vector>

#include "leader_follower/nav/navigator.hpp"

namespace leader_follower {
namespace nav {

// Every parameter of the move_base node, under move_base's own names and namespaces
// (config/navigation.yaml documents each one): ~ for move_base itself, ~global_costmap/ and
// ~local_costmap/ (with their layers' namespaces) for costmap_2d, ~<planner>/ for the chosen
// global and local planners (NavfnROS/, DWAPlannerROS/, ...).
struct MoveBaseParams {
  std::string base_global_planner = "navfn/NavfnROS";
  std::string base_local_planner = "base_local_planner/TrajectoryPlannerROS";
  std::string global_frame = "map";
  std::string robot_base_frame;  // default: <namespace>_tf/base_footprint
  std::string map_topic = "/map";
  std::vector<std::string> scan_topics;   // the LaserScan observation sources
  double controller_frequency = 10.0;     // Hz of sim time
  double global_publish_frequency = 1.0;  // Hz of sim time
  double local_publish_frequency = 1.0;   // Hz of sim time; 0: not published
  double local_width = 3.0;               // m, the published local window
  double local_height = 3.0;              // m
  double transform_tolerance = 0.5;       // s a robot pose may be old before the goal aborts
  CostmapParams costmap;
  PlannerParams planner;
  ControllerParams controller;
  NavigatorParams navigator;
  // For the log: unknown names (one line each), names accepted without effect here.
  std::vector<std::string> warnings;
};

// Reads the private parameters; throws std::invalid_argument naming the parameter and its
// value when one is of the wrong type or out of range, or a plugin type is unknown.
MoveBaseParams readMoveBaseParams(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
// The same from the tree of ~'s parameters (the struct the parameter server returns for ~;
// an invalid value is none): `ns` names ~ in the messages, robot_base_frame is the default.
MoveBaseParams readMoveBaseParams(const XmlRpc::XmlRpcValue& tree, const std::string& ns,
                                  const std::string& robot_base_frame);

}  // namespace nav
}  // namespace leader_follower
