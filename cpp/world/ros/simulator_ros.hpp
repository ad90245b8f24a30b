#pragma once

#include <geometry_msgs/Twist.h>
#include <leader_follower/AttachObject.h>
#include <leader_follower/DetachObject.h>
#include <leader_follower/SetRobotPose.h>
#include <leader_follower/StepSimulation.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "leader_follower/world/noise.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

// The ROS edge of the world: reads the private parameters, owns a World, steps it on its own
// thread at the real-time factor and publishes clock, odometry, scans, tf, ground truth,
// contacts and the world state. Used by the world_simulator node and nodelet.
class SimulatorRos {
 public:
  // Throws ConfigError (bad world file) or std::invalid_argument (bad parameter).
  SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~SimulatorRos();
  void start();

 private:
  struct RobotIo {
    ros::Publisher odom, scan, ground_truth;
    ros::Subscriber cmd_vel;
  };

  void loop();
  void stepAndPublish(int ticks);
  void publishTick();
  void publishStatic();
  void publishState(const ros::Time& stamp);
  void onCommand(size_t robot, const geometry_msgs::Twist::ConstPtr& msg);

  bool onAttach(AttachObject::Request& req, AttachObject::Response& res);
  bool onDetach(DetachObject::Request& req, DetachObject::Response& res);
  bool onSetPose(SetRobotPose::Request& req, SetRobotPose::Response& res);
  bool onStep(StepSimulation::Request& req, StepSimulation::Response& res);
  bool onPause(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onUnpause(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool onReset(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  // Serialises world access between the stepping thread and ROS callbacks; callbacks raise
  // `waiting_` so the stepping thread lets them in between ticks even at full speed.
  std::unique_lock<std::mutex> lockForCallback();

  ros::NodeHandle nh_;
  std::unique_ptr<World> world_;
  double real_time_factor_ = 1.0;
  int publish_period_ticks_ = 2;
  double localization_noise_xy_ = 0.0;
  bool publish_map_to_odom_ = true;  // false when a localization node (amcl) publishes it
  double localization_noise_yaw_ = 0.0;
  Rng localization_rng_;

  ros::Publisher clock_pub_, contacts_pub_, state_pub_;
  std::vector<RobotIo> robots_;
  std::vector<ros::ServiceServer> services_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster tf_static_;

  std::mutex mutex_;
  std::atomic<int> waiting_{0};
  std::atomic<bool> running_{false};
  std::atomic<bool> paused_{false};
  std::atomic<bool> resync_{true};
  std::thread thread_;
};

}  // namespace world
}  // namespace leader_follower
