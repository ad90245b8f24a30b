#include "ros_conversions.hpp"

#include <cmath>

namespace leader_follower {
namespace world {
namespace {

void setRpy(double roll, double pitch, double yaw, geometry_msgs::Quaternion* q) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  q->w = cr * cp * cy + sr * sp * sy;
  q->x = sr * cp * cy - cr * sp * sy;
  q->y = cr * sp * cy + sr * cp * sy;
  q->z = cr * cp * sy - sr * sp * cy;
}

}  // namespace

ros::Time tickTime(uint64_t tick, int physics_rate) {
  const uint64_t rate = static_cast<uint64_t>(physics_rate);
  ros::Time stamp;
  stamp.sec = static_cast<uint32_t>(tick / rate);
  stamp.nsec = static_cast<uint32_t>((tick % rate) * (1000000000ULL / rate));
  return stamp;
}

geometry_msgs::Pose toPoseMsg(const Pose2D& pose) {
  geometry_msgs::Pose msg;
  msg.position.x = pose.x;
  msg.position.y = pose.y;
  setRpy(0.0, 0.0, pose.theta, &msg.orientation);
  return msg;
}

geometry_msgs::TransformStamped toTransform(const Pose2D& pose, const std::string& parent,
                                            const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  msg.transform.translation.x = pose.x;
  msg.transform.translation.y = pose.y;
  setRpy(0.0, 0.0, pose.theta, &msg.transform.rotation);
  return msg;
}

geometry_msgs::TransformStamped toTransform(const StaticFrame& frame, const std::string& robot,
                                            const ros::Time& stamp) {
  geometry_msgs::TransformStamped msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = robotFrame(robot, frame.parent);
  msg.child_frame_id = robotFrame(robot, frame.child);
  msg.transform.translation.x = frame.x;
  msg.transform.translation.y = frame.y;
  msg.transform.translation.z = frame.z;
  setRpy(frame.roll, frame.pitch, frame.yaw, &msg.transform.rotation);
  return msg;
}

nav_msgs::Odometry toOdometry(const Pose2D& pose, const Twist2D& twist, const std::string& frame,
                              const std::string& child, const ros::Time& stamp) {
  nav_msgs::Odometry msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.child_frame_id = child;
  msg.pose.pose = toPoseMsg(pose);
  msg.twist.twist.linear.x = twist.v;
  msg.twist.twist.angular.z = twist.w;
  for (int i : {0, 7, 35}) {
    msg.pose.covariance[i] = 1e-4;
    msg.twist.covariance[i] = 1e-4;
  }
  for (int i : {14, 21, 28}) {
    msg.pose.covariance[i] = 1e6;
    msg.twist.covariance[i] = 1e6;
  }
  return msg;
}

sensor_msgs::LaserScan toScanMsg(const LaserScan& scan, double rate, const std::string& frame,
                                 const ros::Time& stamp) {
  sensor_msgs::LaserScan msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.angle_min = static_cast<float>(scan.angle_min);
  msg.angle_increment = static_cast<float>(scan.angle_increment);
  msg.angle_max =
      static_cast<float>(scan.angle_min + scan.angle_increment * (scan.ranges.size() - 1));
  msg.scan_time = static_cast<float>(1.0 / rate);
  msg.time_increment = 0.0f;
  msg.range_min = static_cast<float>(scan.range_min);
  msg.range_max = static_cast<float>(scan.range_max);
  msg.ranges = scan.ranges;
  return msg;
}

MarkerPlate toPlateMsg(const Plate& plate) {
  MarkerPlate msg;
  msg.name = plate.name;
  msg.parent_frame = plate.parent_frame;
  msg.offset.position.x = plate.position[0];
  msg.offset.position.y = plate.position[1];
  msg.offset.position.z = plate.position[2];
  msg.offset.orientation.x = plate.orientation[0];
  msg.offset.orientation.y = plate.orientation[1];
  msg.offset.orientation.z = plate.orientation[2];
  msg.offset.orientation.w = plate.orientation[3];
  msg.dictionary = plate.dictionary;
  msg.marker_id = plate.marker_id;
  msg.size = plate.size;
  msg.border = plate.border;
  return msg;
}

Plate fromPlateMsg(const MarkerPlate& msg) {
  Plate plate;
  plate.name = msg.name;
  plate.parent_frame = msg.parent_frame;
  plate.position[0] = msg.offset.position.x;
  plate.position[1] = msg.offset.position.y;
  plate.position[2] = msg.offset.position.z;
  plate.orientation[0] = msg.offset.orientation.x;
  plate.orientation[1] = msg.offset.orientation.y;
  plate.orientation[2] = msg.offset.orientation.z;
  plate.orientation[3] = msg.offset.orientation.w;
  plate.dictionary = msg.dictionary;
  plate.marker_id = msg.marker_id;
  plate.size = msg.size;
  plate.border = msg.border;
  return plate;
}

}  // namespace world
}  // namespace leader_follower
