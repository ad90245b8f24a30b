#pragma once

#include <geometry_msgs/Twist.h>
#include <leader_follower/AttachObject.h>
#include <leader_follower/DetachObject.h>
#include <leader_follower/LockstepAck.h>
#include <leader_follower/SetRobotPose.h>
#include <leader_follower/StepSimulation.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "leader_follower/world/lockstep.hpp"
#include "leader_follower/world/noise.hpp"
#include "leader_follower/world/world.hpp"

namespace leader_follower {
namespace world {

// The ROS edge of the world: reads the private parameters, owns a World, steps it on its own
// thread at the real-time factor and publishes clock, odometry, scans, tf, ground truth,
// contacts and the world state. In lockstep it waits, between ticks, for the participants of
// /world/lockstep (LockstepGate). Commands and acknowledgements reach the stepping thread
// through its own callback queue, so they are taken in between ticks, in arrival order.
// Used by the world_simulator node and nodelet.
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
  // Sensor data of the current tick (scans, contacts; odometry, tf and state on publish
  // ticks); true when any went out. Tells the gate which streams it produced.
  bool publishSensors(LockstepGate* gate);
  void publishClock();
  bool sensorsDue() const;
  void lockstepTick();
  // /clock = now once the messages up to now are taken in, then the ticks due at now and
  // what they sent, before the world steps on.
  void lockstepClock(SimNs now);
  // Paused in lockstep: the world's tick has its /clock (sent as lockstepClock does), so that
  // a paused clock shows the world's time; then pause_settled_.
  void settlePause();
  void holdForExpected();
  // Serves the stepping thread's queue until `blockers` is empty or the wait times out.
  template <typename Blockers>
  void waitFor(const Blockers& blockers, const char* what);
  void dropDeparted();
  void onAck(const ros::MessageEvent<LockstepAck const>& event);
  // "<cmd_vel topic>@<node>" of commands participants said they sent and not yet here.
  std::vector<std::string> commandBlockers() const;
  void reportLockstep() const;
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
  ros::CallbackQueue step_queue_;  // cmd_vel and /world/lockstep, served by the stepping thread
  std::unique_ptr<World> world_;
  double real_time_factor_ = 1.0;
  bool lockstep_ = true;
  double lockstep_timeout_ = 5.0;
  double lockstep_startup_timeout_ = 60.0;
  std::vector<std::string> lockstep_expect_;
  LockstepGate gate_;
  std::atomic<bool> reset_gate_{false};
  ros::Subscriber ack_sub_;
  double lockstep_wait_wall_ = 0.0;                 // s of wall time spent waiting for participants
  double physics_wall_ = 0.0, publish_wall_ = 0.0;  // s of wall time stepping, publishing
  uint64_t lockstep_waits_ = 0;
  uint64_t clock_count_ = 0;
  // commands per "<cmd_vel topic>@<node>": announced in acknowledgements, and received
  std::map<std::string, uint64_t> commands_expected_, commands_received_;
  int publish_period_ticks_ = 2;
  int clock_period_ticks_ = 10;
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
  std::atomic<bool> pause_settled_{false};   // lockstep: paused with /clock at the world's tick
  std::atomic<uint64_t> clock_tick_{~0ull};  // the tick of the last /clock
  std::thread thread_;
};

}  // namespace world
}  // namespace leader_follower
