#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "simulator_ros.hpp"

namespace leader_follower {
namespace world {

// The world simulator as a nodelet, so a camera nodelet in the same manager receives
// /world/state without serialisation.
class WorldSimulatorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      simulator_ = std::make_unique<SimulatorRos>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL("world_simulator: %s", e.what());
      ros::shutdown();
      return;
    }
    simulator_->start();
  }

  std::unique_ptr<SimulatorRos> simulator_;
};

}  // namespace world
}  // namespace leader_follower

PLUGINLIB_EXPORT_CLASS(leader_follower::world::WorldSimulatorNodelet, nodelet::Nodelet)
