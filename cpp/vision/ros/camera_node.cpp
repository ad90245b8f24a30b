#include <nodelet/loader.h>
#include <ros/ros.h>

// The camera nodelet in a process of its own.
int main(int argc, char** argv) {
  ros::init(argc, argv, "camera");
  nodelet::Loader loader;
  const nodelet::M_string remappings(ros::names::getRemappings());
  if (!loader.load(ros::this_node::getName(), "leader_follower/Camera", remappings, {})) {
    ROS_FATAL("camera: cannot load the nodelet leader_follower/Camera");
    return 1;
  }
  ros::spin();
  return 0;
}
