#pragma once

#include <leader_follower/DropMessages.h>
#include <ros/ros.h>

#include <mutex>
#include <random>
#include <string>
#include <utility>

#include "leader_follower/core/drop_window.hpp"

namespace leader_follower {

// Fault injection for the ROS edge: a DropMessages service that opens a DropWindow over the
// messages a node sends, and the draw that decides, message by message, which are dropped.
// `node` prefixes the log line; "<effect> a share F of the <what> for D s" is the reply.
class DropService {
 public:
  DropService(std::string node, std::string effect, std::string what)
      : node_(std::move(node)), effect_(std::move(effect)), what_(std::move(what)) {}

  // Serves <nh namespace>/<name>; `seed` seeds the draws.
  void advertise(ros::NodeHandle& nh, const std::string& name, unsigned seed) {
    rng_.seed(seed);
    server_ = nh.advertiseService(name, &DropService::onCall, this);
  }

  // Whether the message stamped `stamp` (sim time, s) is dropped.
  bool drops(double stamp) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!window_.active(stamp)) return false;
    return window_.drop(stamp, std::uniform_real_distribution<double>(0.0, 1.0)(rng_));
  }

 private:
  bool onCall(DropMessages::Request& req, DropMessages::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string error = window_.open(ros::Time::now().toSec(), req.fraction, req.duration);
    res.success = error.empty();
    res.message = error.empty()
                      ? effect_ + " a share " + std::to_string(req.fraction) + " of the " + what_ +
                            " for " + std::to_string(req.duration) + " s"
                      : error;
    if (error.empty())
      ROS_WARN("%s: fault injection: %s a share %.2f of the %s for %.1f s", node_.c_str(),
               effect_.c_str(), req.fraction, what_.c_str(), req.duration);
    return true;
  }

  std::string node_, effect_, what_;
  std::mutex mutex_;  // service calls and messages may come on different threads
  DropWindow window_;
  std::mt19937 rng_;
  ros::ServiceServer server_;
};

}  // namespace leader_follower
