#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <cmath>
#include <exception>

#include "leader_follower/core/occupancy_map.hpp"

// map_server's command line and topics: `map_server <map.yaml>` publishes the map latched on
// /map and /map_metadata (frame ~frame_id, default "map").
int main(int argc, char** argv) {
  ros::init(argc, argv, "map_server");
  if (argc < 2) {
    ROS_FATAL("usage: map_server <map.yaml>");
    return 1;
  }
  leader_follower::OccupancyMap map;
  try {
    map = leader_follower::loadOccupancyMap(argv[1]);
  } catch (const std::exception& e) {
    ROS_FATAL("map_server: %s", e.what());
    return 1;
  }
  // The map is loaded before any NodeHandle, so a bad file fails at once, master or not.
  ros::NodeHandle nh, pnh("~");
  std::string frame_id;
  pnh.param<std::string>("frame_id", frame_id, "map");

  nav_msgs::OccupancyGrid grid;
  grid.header.frame_id = frame_id;
  grid.header.stamp = ros::Time::now();
  grid.info.map_load_time = grid.header.stamp;
  grid.info.resolution = static_cast<float>(map.resolution);
  grid.info.width = static_cast<uint32_t>(map.width);
  grid.info.height = static_cast<uint32_t>(map.height);
  grid.info.origin.position.x = map.origin_x;
  grid.info.origin.position.y = map.origin_y;
  grid.info.origin.orientation.z = std::sin(map.origin_yaw / 2.0);
  grid.info.origin.orientation.w = std::cos(map.origin_yaw / 2.0);
  grid.data = map.data;

  ros::Publisher map_pub = nh.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  ros::Publisher meta_pub = nh.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
  meta_pub.publish(grid.info);
  map_pub.publish(grid);
  ROS_INFO("map_server: %s, %d x %d cells at %.3f m/cell", argv[1], map.width, map.height,
           map.resolution);
  ros::spin();
  return 0;
}
