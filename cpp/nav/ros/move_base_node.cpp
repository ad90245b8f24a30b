#include <ros/ros.h>

#include <exception>
#include <memory>

#include "move_base_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "move_base");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<leader_follower::nav::MoveBaseRos> move_base;
  try {
    move_base = std::make_unique<leader_follower::nav::MoveBaseRos>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("move_base: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
