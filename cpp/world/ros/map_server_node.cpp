#include <nav_msgs/MapMetaData.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/world/world_config.hpp"

// map_server's command line and topics: `map_server <map.yaml>` publishes the map latched on
// /map and /map_metadata (frame ~frame_id, default "map"). Without an argument it serves the
// map that the world file in ~world_file names, so that the world file is the one place
// naming the map.
namespace {

std::string mapOfWorldFile() {
  if (!ros::master::check()) {
    throw std::runtime_error(
        "usage: map_server <map.yaml>, or no argument and ~world_file (that needs a ROS master, "
        "and none answers at " +
        ros::master::getURI() + ")");
  }
  ros::NodeHandle pnh("~");
  std::string world_file;
  if (!pnh.getParam("world_file", world_file) || world_file.empty()) {
    throw std::runtime_error("usage: map_server <map.yaml>, or no argument and ~world_file");
  }
  return leader_follower::world::parseWorldFile(world_file).map_yaml;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_server");
  std::string map_yaml = argc >= 2 ? argv[1] : "";
  leader_follower::OccupancyMap map;
  // A map file given as the argument is loaded before any NodeHandle, so a bad one fails at
  // once, master or not.
  try {
    if (map_yaml.empty()) {
      map_yaml = mapOfWorldFile();
    }
    map = leader_follower::loadOccupancyMap(map_yaml);
  } catch (const std::exception& e) {
    ROS_FATAL("map_server: %s", e.what());
    return 1;
  }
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
  ROS_INFO("map_server: %s, %d x %d cells at %.3f m/cell", map_yaml.c_str(), map.width, map.height,
           map.resolution);
  ros::spin();
  return 0;
}
