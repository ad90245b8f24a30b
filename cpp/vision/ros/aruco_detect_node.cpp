#include <nodelet/loader.h>
#include <ros/ros.h>

// The aruco_detect nodelet in a process of its own.
int main(int argc, char** argv) {
  ros::init(argc, argv, "aruco_detect");
  nodelet::Loader loader;
  const nodelet::M_string remappings(ros::names::getRemappings());
  if (!loader.load(ros::this_node::getName(), "leader_follower/ArucoDetect", remappings, {})) {
    ROS_FATAL("aruco_detect: cannot load the nodelet leader_follower/ArucoDetect");
    return 1;
  }
  ros::spin();
  return 0;
}
