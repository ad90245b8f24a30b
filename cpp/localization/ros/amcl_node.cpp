#include <ros/ros.h>

#include <exception>
#include <memory>

#include "amcl_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "amcl");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<leader_follower::localization::AmclRos> amcl;
  try {
    amcl = std::make_unique<leader_follower::localization::AmclRos>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("amcl: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
