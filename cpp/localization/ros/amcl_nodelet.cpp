#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "amcl_ros.hpp"

namespace leader_follower {
namespace localization {

// amcl as a nodelet: scans without serialisation when the simulator runs in the same
// manager.
class AmclNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      amcl_ = std::make_unique<AmclRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("amcl: %s", e.what());
      ros::shutdown();
    }
  }

  std::unique_ptr<AmclRos> amcl_;
};

}  // namespace localization
}  // namespace leader_follower

PLUGINLIB_EXPORT_CLASS(leader_follower::localization::AmclNodelet, nodelet::Nodelet)
