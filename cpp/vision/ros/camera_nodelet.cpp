#include <geometry_msgs/Pose.h>
#include <leader_follower/WorldState.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <boost/make_shared.hpp>
#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <set>

#include "camera_parameters.hpp"
#include "leader_follower/core/config_error.hpp"
#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/ros/checked_nodelet.hpp"
#include "leader_follower/ros/drop_service.hpp"
#include "leader_follower/ros/lockstep_participant.hpp"
#include "leader_follower/vision/frame_schedule.hpp"
#include "leader_follower/vision/renderer.hpp"

namespace leader_follower {
namespace vision {
namespace {

Eigen::Isometry3d toEigen(const geometry_msgs::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

Eigen::Isometry3d toEigen(const geometry_msgs::Transform& tf) {
  geometry_msgs::Pose p;
  p.position.x = tf.translation.x;
  p.position.y = tf.translation.y;
  p.position.z = tf.translation.z;
  p.orientation = tf.rotation;
  return toEigen(p);
}

// A planar pose advanced by dt s at the twist of /world/state (map frame).
Eigen::Isometry3d movedOn(const Eigen::Isometry3d& pose, const geometry_msgs::Twist& twist,
                          double dt) {
  Eigen::Isometry3d moved = pose;
  moved.translation() += dt * Eigen::Vector3d(twist.linear.x, twist.linear.y, 0.0);
  moved.linear() =
      Eigen::AngleAxisd(dt * twist.angular.z, Eigen::Vector3d::UnitZ()) * pose.linear();
  return moved;
}

}  // namespace

// Renders the world from a robot's camera as a real driver delivers it: frames captured on
// the camera's own clock (FrameSchedule: rate, jitter, drops) between two /world/state
// messages, the scene moved to the capture instant, stamped at capture and published after
// the capture-to-publish latency. The sensor effects and distortion are the renderer's.
// ~drop_frames (DropMessages) drops a share of the captured frames for a while (fault
// injection).
class CameraNodelet : public CheckedNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string ns = nh.getNamespace();
    while (!ns.empty() && ns[0] == '/') ns.erase(0, 1);
    robot_ = pnh.param<std::string>("robot", ns);
    frame_id_ = pnh.param<std::string>("frame_id", robot_ + "_tf/camera_rgb_optical_frame");
    base_frame_ = pnh.param<std::string>("base_frame", robot_ + "_tf/base_footprint");
    const CameraParameters params = readCameraParameters(pnh);
    try {
      const WorldView view = loadWorldView(params.world_file);
      renderer_ = std::make_unique<Renderer>(loadOccupancyMap(view.map_yaml), view.appearance,
                                             view.unknown_is_solid);
    } catch (const ConfigError& e) {
      if (!e.key().empty() || e.file() != params.world_file)
        throw std::runtime_error(std::string("camera: ") + e.what());
      // The file itself: name the parameter that gave it.
      const std::string why = std::string(e.what()).substr(e.file().size() + 4);
      throw std::runtime_error("camera: parameter " + pnh.resolveName("world_file") + " = '" +
                               params.world_file + "': " + why);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("camera: ") + e.what());
    }
    renderer_->setEffects(params.effects);
    camera_ = params.camera;
    schedule_ = std::make_unique<FrameSchedule<sensor_msgs::ImagePtr>>(params.timing);
    release_timer_ = nh.createTimer(
        ros::Duration(0.01), [this](const ros::TimerEvent&) { onReleaseTimer(); }, true, false);
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 1);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 1);
    state_sub_ = nh.subscribe("/world/state", 1, &CameraNodelet::onState, this,
                              ros::TransportHints().tcpNoDelay());
    lockstep_ = std::make_unique<LockstepParticipant>(nh, pnh.getNamespace(),
                                                      std::vector<ros::Subscriber>{state_sub_});
    drops_.advertise(pnh, "drop_frames", static_cast<unsigned>(pnh.param("seed", 0)) + 1u);
    NODELET_INFO("camera: %dx%d at %.1f Hz (sim time) for robot '%s', world %s, effects %s",
                 camera_.width, camera_.height, params.timing.rate, robot_.c_str(),
                 params.world_file.c_str(), params.effects_on ? "on" : "off");
  }

  bool lookUpMount() {
    if (have_mount_) return true;
    try {
      mount_ = toEigen(tf_buffer_.lookupTransform(base_frame_, frame_id_, ros::Time(0)).transform);
      have_mount_ = true;
    } catch (const tf2::TransformException& e) {
      NODELET_WARN_THROTTLE(5.0, "camera: waiting for tf %s -> %s: %s", base_frame_.c_str(),
                            frame_id_.c_str(), e.what());
    }
    return have_mount_;
  }

  Scene sceneOf(const WorldState& state, double dt, const Eigen::Isometry3d** own) {
    Scene scene;
    *own = nullptr;
    for (const RobotState& robot : state.robots)
      scene.robots.push_back({robot.name, movedOn(toEigen(robot.pose), robot.twist, dt)});
    for (const RobotBody& body : scene.robots)
      if (body.name == robot_) *own = &body.pose;
    for (const leader_follower::MarkerPlate& plate : state.plates) {
      std::string robot;
      double z = 0.0;
      if (!robotOfFrame(plate.parent_frame, &robot, &z)) {
        if (warned_frames_.insert(plate.parent_frame).second)
          NODELET_WARN(
              "camera: plate %s hangs on '%s', not a robot's base_footprint or "
              "base_link; not drawn",
              plate.name.c_str(), plate.parent_frame.c_str());
        continue;
      }
      vision::MarkerPlate drawn;
      drawn.robot = robot;
      drawn.offset = Eigen::Translation3d(0, 0, z) * toEigen(plate.offset);
      drawn.dictionary = plate.dictionary;
      drawn.marker_id = plate.marker_id;
      drawn.size = plate.size;
      drawn.border = plate.border;
      scene.plates.push_back(drawn);
    }
    return scene;
  }

  void onState(const WorldStateConstPtr& state) {
    LockstepParticipant::Scope ack(lockstep_.get(), state->header.stamp);
    const double stamp = state->header.stamp.toSec();
    if (stamp < last_stamp_) {
      release_timer_.stop();
      release_armed_ = false;
    }
    last_stamp_ = stamp;
    // In lockstep the held frames go out with the first state at or after their release
    // time (no timer), each announced to the world with its capture stamp.
    publishDue(stamp);
    double capture = 0.0;
    if (!lookUpMount() || !schedule_->capture(stamp, &capture)) return;
    if (drops_.drops(capture)) return;
    if (image_pub_.getNumSubscribers() == 0 && info_pub_.getNumSubscribers() == 0) return;
    sensor_msgs::ImagePtr image = renderAt(*state, capture);
    if (!image) return;
    const double publish = schedule_->hold(capture, image);
    if (publish <= stamp + 1e-9)
      publishDue(stamp);
    else if (!release_armed_ && !(lockstep_ && lockstep_->active()))
      armReleaseTimer(publish);
  }

  // The scene of `state` moved on by each robot's velocity to the capture instant.
  sensor_msgs::ImagePtr renderAt(const WorldState& state, double capture) {
    const double dt = capture - state.header.stamp.toSec();
    const Eigen::Isometry3d* own = nullptr;
    const Scene scene = sceneOf(state, dt, &own);
    if (!own) {
      NODELET_WARN_THROTTLE(5.0, "camera: robot '%s' is not in /world/state", robot_.c_str());
      return nullptr;
    }
    const RobotState* own_state = nullptr;
    for (const RobotState& robot : state.robots)
      if (robot.name == robot_) own_state = &robot;
    auto image = boost::make_shared<sensor_msgs::Image>();
    image->header.stamp = ros::Time(capture);
    image->header.frame_id = frame_id_;
    image->width = camera_.width;
    image->height = camera_.height;
    image->encoding = "rgb8";
    image->step = 3 * camera_.width;
    image->data.resize(static_cast<size_t>(image->step) * camera_.height);
    cv::Mat pixels(camera_.height, camera_.width, CV_8UC3, image->data.data());
    const Eigen::Isometry3d camera_in_map = *own * mount_;
    const CameraMotion motion =
        cameraMotion(camera_in_map, own->translation(),
                     Eigen::Vector3d(own_state->twist.linear.x, own_state->twist.linear.y, 0.0),
                     Eigen::Vector3d(0.0, 0.0, own_state->twist.angular.z));
    try {
      renderer_->render(scene, camera_in_map, camera_, robot_, &pixels, motion);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "camera: cannot render: %s", e.what());
      return nullptr;
    }
    return image;
  }

  void armReleaseTimer(double publish) {
    release_timer_.stop();
    release_timer_.setPeriod(ros::Duration(std::max(1e-4, publish - ros::Time::now().toSec())));
    release_timer_.start();
    release_armed_ = true;
  }

  void onReleaseTimer() {
    release_armed_ = false;
    publishDue(std::max(ros::Time::now().toSec(), last_stamp_));
    if (schedule_->holding()) armReleaseTimer(schedule_->nextRelease());
  }

  void publishDue(double now) {
    for (const sensor_msgs::ImagePtr& image : schedule_->release(now)) publishFrame(image);
  }

  void publishFrame(const sensor_msgs::ImageConstPtr& image) {
    image_pub_.publish(image);
    info_pub_.publish(cameraInfo(image->header));
    if (lockstep_) lockstep_->done(image->header.stamp, {image_pub_.getTopic()});
  }

  sensor_msgs::CameraInfoPtr cameraInfo(const std_msgs::Header& header) const {
    auto info = boost::make_shared<sensor_msgs::CameraInfo>();
    info->header = header;
    info->width = camera_.width;
    info->height = camera_.height;
    info->distortion_model = "plumb_bob";
    info->D.assign(camera_.distortion.begin(), camera_.distortion.end());
    info->K = {camera_.fx, 0, camera_.cx, 0, camera_.fy, camera_.cy, 0, 0, 1};
    info->R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info->P = {camera_.fx, 0, camera_.cx, 0, 0, camera_.fy, camera_.cy, 0, 0, 0, 1, 0};
    return info;
  }

  std::unique_ptr<Renderer> renderer_;
  PinholeCamera camera_;
  std::string robot_, frame_id_, base_frame_;
  std::unique_ptr<FrameSchedule<sensor_msgs::ImagePtr>> schedule_;
  ros::Timer release_timer_;
  bool release_armed_ = false;
  double last_stamp_ = 0.0;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  Eigen::Isometry3d mount_ = Eigen::Isometry3d::Identity();
  bool have_mount_ = false;
  std::set<std::string> warned_frames_;
  ros::Publisher image_pub_, info_pub_;
  ros::Subscriber state_sub_;
  std::unique_ptr<LockstepParticipant> lockstep_;  // each state taken in, each image out
  DropService drops_{"camera", "dropping", "frames"};
};

}  // namespace vision
}  // namespace leader_follower

PLUGINLIB_EXPORT_CLASS(leader_follower::vision::CameraNodelet, nodelet::Nodelet)
