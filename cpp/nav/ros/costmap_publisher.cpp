#include "costmap_publisher.hpp"

#include <map_msgs/OccupancyGridUpdate.h>

#include "leader_follower/nav/grid_update.hpp"

namespace leader_follower {
namespace nav {
namespace {

bool sameGeometry(const nav_msgs::MapMetaData& a, const nav_msgs::MapMetaData& b) {
  return a.width == b.width && a.height == b.height && a.resolution == b.resolution &&
         a.origin.position.x == b.origin.position.x && a.origin.position.y == b.origin.position.y &&
         a.origin.orientation.z == b.origin.orientation.z &&
         a.origin.orientation.w == b.origin.orientation.w;
}

}  // namespace

CostmapPublisher::CostmapPublisher(ros::NodeHandle& nh, const std::string& ns) {
  grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>(
      ns + "/costmap", 1, [this](const ros::SingleSubscriberPublisher& pub) { onSubscriber(pub); },
      ros::SubscriberStatusCallback());
  update_pub_ = nh.advertise<map_msgs::OccupancyGridUpdate>(ns + "/costmap_updates", 1);
}

bool CostmapPublisher::unheard() const {
  return grid_pub_.getNumSubscribers() == 0 && update_pub_.getNumSubscribers() == 0;
}

void CostmapPublisher::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  have_last_ = false;
}

void CostmapPublisher::publish(const nav_msgs::OccupancyGrid& grid) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_last_ || !sameGeometry(last_.info, grid.info)) {
    last_ = grid;
    have_last_ = true;
    grid_pub_.publish(grid);
    return;
  }
  const int width = static_cast<int>(grid.info.width);
  const CellBox box = changedCells(last_.data, grid.data, width);
  if (box.empty()) return;
  map_msgs::OccupancyGridUpdate update;
  update.header = grid.header;
  update.x = box.x;
  update.y = box.y;
  update.width = box.width;
  update.height = box.height;
  update.data = cropCells(grid.data, width, box);
  last_ = grid;
  update_pub_.publish(update);
}

void CostmapPublisher::onSubscriber(const ros::SingleSubscriberPublisher& pub) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (have_last_) pub.publish(last_);
}

}  // namespace nav
}  // namespace leader_follower
