#include <ros/ros.h>

#include <exception>

#include "simulator_ros.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "world_simulator");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<leader_follower::world::SimulatorRos> simulator;
  try {
    simulator = std::make_unique<leader_follower::world::SimulatorRos>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("world_simulator: %s", e.what());
    return 1;
  }
  simulator->start();
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
