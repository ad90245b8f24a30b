#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>
#include <leader_follower/MarkerPlate.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include <cstdint>
#include <string>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/world/diff_drive.hpp"
#include "leader_follower/world/plates.hpp"
#include "leader_follower/world/waffle.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

// Sim time of a tick, exact in integer nanoseconds.
ros::Time tickTime(uint64_t tick, int physics_rate);

geometry_msgs::Pose toPoseMsg(const Pose2D& pose);
geometry_msgs::TransformStamped toTransform(const Pose2D& pose, const std::string& parent,
                                            const std::string& child, const ros::Time& stamp);
geometry_msgs::TransformStamped toTransform(const StaticFrame& frame, const std::string& robot,
                                            const ros::Time& stamp);
nav_msgs::Odometry toOdometry(const Pose2D& pose, const Twist2D& twist, const std::string& frame,
                              const std::string& child, const ros::Time& stamp);
sensor_msgs::LaserScan toScanMsg(const LaserScan& scan, double rate, const std::string& frame,
                                 const ros::Time& stamp);

MarkerPlate toPlateMsg(const Plate& plate);
Plate fromPlateMsg(const MarkerPlate& msg);

}  // namespace world
}  // namespace leader_follower
