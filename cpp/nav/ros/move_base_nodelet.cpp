#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "move_base_ros.hpp"

namespace leader_follower {
namespace nav {

// move_base as a nodelet: scans, odometry and cmd_vel without serialisation when the
// simulator runs in the same manager.
class MoveBaseNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      move_base_ = std::make_unique<MoveBaseRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("move_base: %s", e.what());
      ros::shutdown();
    }
  }

  std::unique_ptr<MoveBaseRos> move_base_;
};

}  // namespace nav
}  // namespace leader_follower

PLUGINLIB_EXPORT_CLASS(leader_follower::nav::MoveBaseNodelet, nodelet::Nodelet)
