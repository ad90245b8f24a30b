// map_builder: gmapping's role under teleop, with known poses. Integrates one robot's scans at
// its ground-truth poses into a log-odds grid and saves it in map_saver format on ~save and at
// shutdown. See README.md, "map_builder".
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>

#include <cmath>
#include <deque>
#include <exception>
#include <memory>

#include "leader_follower/core/geometry.hpp"
#include "leader_follower/world/map_builder.hpp"
#include "leader_follower/world/waffle.hpp"

namespace lf = leader_follower;
namespace lfw = leader_follower::world;

namespace {

class MapBuilderNode {
 public:
  MapBuilderNode(ros::NodeHandle nh, ros::NodeHandle pnh) {
    std::string robot;
    pnh.param<std::string>("robot", robot, "leader");
    if (!pnh.getParam("output", output_) || output_.empty())
      throw std::invalid_argument("parameter " + pnh.resolveName("output") +
                                  " is required: the map YAML to write (PGM beside it)");
    lf::OccupancyMap geometry;
    double size_x = 25.0, size_y = 25.0;
    pnh.param("resolution", geometry.resolution, 0.05);
    pnh.param("size_x", size_x, 25.0);
    pnh.param("size_y", size_y, 25.0);
    pnh.param("origin_x", geometry.origin_x, -12.5);
    pnh.param("origin_y", geometry.origin_y, -12.5);
    if (!(geometry.resolution > 0.0) || !(size_x > 0.0) || !(size_y > 0.0))
      throw std::invalid_argument("parameters ~resolution, ~size_x, ~size_y must be > 0");
    geometry.width = static_cast<int>(std::ceil(size_x / geometry.resolution));
    geometry.height = static_cast<int>(std::ceil(size_y / geometry.resolution));
    builder_ = std::make_unique<lfw::MapBuilder>(geometry);
    truth_sub_ = nh.subscribe("/" + robot + "/ground_truth", 100, &MapBuilderNode::onTruth, this);
    scan_sub_ = nh.subscribe("/" + robot + "/scan", 50, &MapBuilderNode::onScan, this);
    save_srv_ = pnh.advertiseService("save", &MapBuilderNode::onSave, this);
    ROS_INFO("map_builder: mapping with %s, %d x %d cells, writing %s", robot.c_str(),
             geometry.width, geometry.height, output_.c_str());
  }

  ~MapBuilderNode() {
    std::string message;
    if (builder_->scanCount() > 0) save(&message);
  }

 private:
  void onTruth(const nav_msgs::Odometry::ConstPtr& msg) {
    truth_.push_back(msg);
    while (truth_.size() > 200) truth_.pop_front();
    integratePending();
  }

  // The simulator publishes a tick's scan before its ground truth: hold each scan until the
  // pose of its stamp has arrived.
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
    pending_.push_back(msg);
    while (pending_.size() > 50) pending_.pop_front();
    integratePending();
  }

  void integratePending() {
    while (!pending_.empty() && !truth_.empty() &&
           truth_.back()->header.stamp >= pending_.front()->header.stamp) {
      integrate(*pending_.front());
      pending_.pop_front();
    }
  }

  void integrate(const sensor_msgs::LaserScan& msg) {
    nav_msgs::Odometry::ConstPtr best;
    for (const auto& truth : truth_)
      if (!best || std::fabs((truth->header.stamp - msg.header.stamp).toSec()) <
                       std::fabs((best->header.stamp - msg.header.stamp).toSec()))
        best = truth;
    if (std::fabs((best->header.stamp - msg.header.stamp).toSec()) > 1e-3) {
      ROS_WARN_THROTTLE(5.0, "map_builder: no ground truth at the scan's stamp; scan skipped");
      return;
    }
    const auto& q = best->pose.pose.orientation;
    const lf::Pose2D base{best->pose.pose.position.x, best->pose.pose.position.y,
                          lf::yawFromQuaternion(q.x, q.y, q.z, q.w)};
    lfw::LaserScan scan;
    scan.angle_min = msg.angle_min;
    scan.angle_increment = msg.angle_increment;
    scan.range_min = msg.range_min;
    scan.range_max = msg.range_max;
    scan.ranges = msg.ranges;
    builder_->integrate(lf::composePose(base, {lfw::kLaserOffsetX, lfw::kLaserOffsetY, 0.0}), scan);
  }

  bool save(std::string* message) {
    try {
      lf::saveOccupancyMap(builder_->result(), output_);
    } catch (const std::exception& e) {
      *message = std::string("cannot save: ") + e.what();
      ROS_ERROR("map_builder: %s", message->c_str());
      return false;
    }
    *message = "saved " + std::to_string(builder_->scanCount()) + " scans to " + output_;
    ROS_INFO("map_builder: %s", message->c_str());
    return true;
  }

  bool onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    res.success = save(&res.message);
    return true;
  }

  std::string output_;
  std::unique_ptr<lfw::MapBuilder> builder_;
  std::deque<nav_msgs::Odometry::ConstPtr> truth_;
  std::deque<sensor_msgs::LaserScan::ConstPtr> pending_;
  ros::Subscriber truth_sub_, scan_sub_;
  ros::ServiceServer save_srv_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_builder");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<MapBuilderNode> node;
  try {
    node = std::make_unique<MapBuilderNode>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("map_builder: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
