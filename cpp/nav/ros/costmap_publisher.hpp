#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <mutex>
#include <string>

namespace leader_follower {
namespace nav {

// `<ns>/costmap` and `<ns>/costmap_updates` as costmap_2d's publisher has them: the whole
// grid the first time, when its size, resolution or origin changes and to each new
// subscriber; otherwise a map_msgs/OccupancyGridUpdate of the box of cells that changed.
class CostmapPublisher {
 public:
  CostmapPublisher(ros::NodeHandle& nh, const std::string& ns);

  // Nobody listens on either topic: the caller may skip building the grid.
  bool unheard() const;
  // Forgets the last grid, so that the next one goes out whole.
  void reset();
  void publish(const nav_msgs::OccupancyGrid& grid);

 private:
  void onSubscriber(const ros::SingleSubscriberPublisher& pub);

  ros::Publisher grid_pub_, update_pub_;
  std::mutex mutex_;
  bool have_last_ = false;
  nav_msgs::OccupancyGrid last_;  // what the subscribers hold, updates applied
};

}  // namespace nav
}  // namespace leader_follower
