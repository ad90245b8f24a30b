#pragma once

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>

#include "costmap_publisher.hpp"
#include "leader_follower/nav/navigator.hpp"
#include "leader_follower/ros/lockstep_participant.hpp"
#include "nav_params.hpp"

namespace leader_follower {
namespace nav {

// The ROS edge of navigation, move_base's contract: the `move_base` action and
// `~make_plan` (both only once the map has arrived), the `move_base_simple/goal` topic,
// `~clear_costmaps`, cmd_vel only while a goal is served, `~current_goal`, the plans
// (`~<planner>/plan`, `~<local planner>/local_plan`) and the costmaps
// (`~global_costmap/costmap`, `~local_costmap/costmap` and their `_updates`) for rviz. Everything
// else is the Navigator. Velocity requests of other nodes (`cmd_vel_request`) reach cmd_vel only
// while no goal is served, and only after the same footprint check as the controller's
// (MotionCheck).
class MoveBaseRos {
 public:
  // Throws std::invalid_argument on a bad parameter.
  MoveBaseRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~MoveBaseRos();

 private:
  using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onOdom(const nav_msgs::Odometry::ConstPtr& msg);
  void onSimpleGoal(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onVelocityRequest(const geometry_msgs::Twist::ConstPtr& msg);
  void onGoal();
  void onPreempt();
  bool onMakePlan(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res);
  bool onClearCostmaps(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  void onPublishLocalCostmap(const ros::TimerEvent& event);
  void publishLocalPlan(const Pose2D& robot, const Twist& cmd, double sim_time);
  void onControl(const ros::TimerEvent& event);
  void onPublishCostmap(const ros::TimerEvent& event);

  // The robot's latest pose in the global frame; false (with the reason) when tf has none.
  // *fresh (optional) tells whether it is within transform_tolerance of now; when it is not,
  // *error says so.
  bool robotPose(Pose2D* pose, std::string* error, bool* fresh = nullptr) const;
  // A PoseStamped checked and expressed in the global frame, or the reason it is refused.
  std::string toGlobal(const geometry_msgs::PoseStamped& in, Pose2D* out) const;
  void stopRobot();
  void publishPlan(const Path& path, const ros::Time& stamp);

  ros::NodeHandle nh_, pnh_;
  MoveBaseParams params_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Publisher cmd_pub_, plan_pub_, local_plan_pub_, goal_pub_, current_goal_pub_;
  std::unique_ptr<CostmapPublisher> costmap_pub_, local_costmap_pub_;
  ros::Subscriber map_sub_, odom_sub_, simple_goal_sub_, request_sub_;
  std::vector<ros::Subscriber> scan_subs_;
  ros::ServiceServer make_plan_srv_, clear_costmaps_srv_;
  ros::Timer control_timer_, costmap_timer_, local_costmap_timer_;
  bool server_started_ = false;
  NavState last_state_ = NavState::kIdle;
  std::unique_ptr<Server> server_;
  // make_plan is served by its own thread, so that a client never waits behind the control
  // cycle, the scans and the costmap publication in the node's queue.
  ros::CallbackQueue service_queue_;
  std::unique_ptr<ros::AsyncSpinner> service_spinner_;

  std::mutex mutex_;  // the costmap, the navigator and the goal state
  std::unique_ptr<Costmap> costmap_;
  std::unique_ptr<Navigator> navigator_;
  Twist odom_twist_;
  bool serving_ = false;
  double last_control_ = -1.0;
  double stale_since_ = -1.0;
  uint64_t published_costmap_version_ = ~0ull;
  std::unique_ptr<LockstepParticipant> lockstep_;  // the scans and control ticks
};

}  // namespace nav
}  // namespace leader_follower
