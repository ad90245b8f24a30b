#include <geometry_msgs/Pose.h>
#include <leader_follower/WorldState.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <boost/make_shared.hpp>
#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <set>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/ros/lockstep_participant.hpp"
#include "leader_follower/vision/frame_clock.hpp"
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

}  // namespace

// Renders the world from a robot's camera whenever /world/state has advanced by one frame
// period of sim time; the image carries the stamp of the state it shows.
class CameraNodelet : public nodelet::Nodelet {
 public:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::string ns = nh.getNamespace();
    while (!ns.empty() && ns[0] == '/') ns.erase(0, 1);
    robot_ = pnh.param<std::string>("robot", ns);
    frame_id_ = pnh.param<std::string>("frame_id", robot_ + "_tf/camera_rgb_optical_frame");
    base_frame_ = pnh.param<std::string>("base_frame", robot_ + "_tf/base_footprint");
    const int width = pnh.param("width", 640), height = pnh.param("height", 480);
    const double hfov = pnh.param("hfov", 1.3439), rate = pnh.param("rate", 30.0);
    SensorEffects effects;
    effects.noise_sd = pnh.param("noise_sd", 0.0);
    effects.blur_sigma = pnh.param("blur_sigma", 0.0);
    effects.brightness = pnh.param("brightness", 1.0);
    effects.offset = pnh.param("brightness_offset", 0.0);
    const std::string world_file = pnh.param<std::string>("world_file", "");
    if (width < 16 || height < 16 || width > 8192 || height > 8192 || !(hfov > 0.1) ||
        !(hfov < 3.0) || !(rate > 0.0) || effects.noise_sd < 0 || effects.blur_sigma < 0 ||
        effects.brightness < 0) {
      NODELET_FATAL(
          "camera: bad parameters (width %d, height %d in [16, 8192], hfov %.3f rad "
          "in (0.1, 3), rate %.2f Hz > 0, noise_sd, blur_sigma, brightness >= 0); "
          "not publishing",
          width, height, hfov, rate);
      return;
    }
    if (world_file.empty()) {
      NODELET_FATAL("camera: parameter ~world_file is not set; not publishing");
      return;
    }
    try {
      const WorldView view = loadWorldView(world_file);
      renderer_ = std::make_unique<Renderer>(loadOccupancyMap(view.map_yaml), view.appearance,
                                             view.unknown_is_solid);
    } catch (const std::exception& e) {
      NODELET_FATAL("camera: %s; not publishing", e.what());
      return;
    }
    renderer_->setEffects(effects);
    camera_ = PinholeCamera::fromHorizontalFov(width, height, hfov);
    clock_ = std::make_unique<FrameClock>(rate);
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh);
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/rgb/image_raw", 1);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/rgb/camera_info", 1);
    state_sub_ = nh.subscribe("/world/state", 1, &CameraNodelet::onState, this,
                              ros::TransportHints().tcpNoDelay());
    lockstep_ = std::make_unique<LockstepParticipant>(nh, pnh.getNamespace(),
                                                      std::vector<ros::Subscriber>{state_sub_});
    NODELET_INFO("camera: %dx%d at %.1f Hz (sim time) for robot '%s', world %s", width, height,
                 rate, robot_.c_str(), world_file.c_str());
  }

 private:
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

  Scene sceneOf(const WorldState& state, const Eigen::Isometry3d** own) {
    Scene scene;
    *own = nullptr;
    for (const RobotState& robot : state.robots)
      scene.robots.push_back({robot.name, toEigen(robot.pose)});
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
    if (!lookUpMount() || !clock_->due(state->header.stamp.toSec())) return;
    if (image_pub_.getNumSubscribers() == 0 && info_pub_.getNumSubscribers() == 0) return;
    const Eigen::Isometry3d* own = nullptr;
    const Scene scene = sceneOf(*state, &own);
    if (!own) {
      NODELET_WARN_THROTTLE(5.0, "camera: robot '%s' is not in /world/state", robot_.c_str());
      return;
    }
    auto image = boost::make_shared<sensor_msgs::Image>();
    image->header.stamp = state->header.stamp;
    image->header.frame_id = frame_id_;
    image->width = camera_.width;
    image->height = camera_.height;
    image->encoding = "rgb8";
    image->step = 3 * camera_.width;
    image->data.resize(static_cast<size_t>(image->step) * camera_.height);
    cv::Mat pixels(camera_.height, camera_.width, CV_8UC3, image->data.data());
    try {
      renderer_->render(scene, *own * mount_, camera_, robot_, &pixels);
    } catch (const std::exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "camera: cannot render: %s", e.what());
      return;
    }
    image_pub_.publish(sensor_msgs::ImageConstPtr(image));
    ack.produced(image_pub_.getTopic());
    info_pub_.publish(cameraInfo(image->header));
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
  std::unique_ptr<FrameClock> clock_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  Eigen::Isometry3d mount_ = Eigen::Isometry3d::Identity();
  bool have_mount_ = false;
  std::set<std::string> warned_frames_;
  ros::Publisher image_pub_, info_pub_;
  ros::Subscriber state_sub_;
  std::unique_ptr<LockstepParticipant> lockstep_;  // each state taken in, each image out
};

}  // namespace vision
}  // namespace leader_follower

PLUGINLIB_EXPORT_CLASS(leader_follower::vision::CameraNodelet, nodelet::Nodelet)
