#include <cv_bridge/cv_bridge.h>
#include <leader_follower/FiducialArray.h>
#include <leader_follower/FiducialTransformArray.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <pluginlib/class_list_macros.hpp>

#include "leader_follower/ros/checked_nodelet.hpp"
#include "leader_follower/ros/drop_service.hpp"
#include "leader_follower/ros/lockstep_participant.hpp"
#include "leader_follower/vision/detector.hpp"
#include "leader_follower/vision/input_check.hpp"

namespace leader_follower {
namespace vision {

// aruco_detect's node: same topics, parameters and message fields; the pose maths is in
// FiducialDetector. ~drop_detections (DropMessages) leaves a share of the images without
// any output for a while, fraction 1 as a stalled detector (fault injection).
class ArucoDetectNodelet : public CheckedNodelet {
 private:
  void init() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const DetectorConfig config = readConfig(pnh);
    publish_images_ = pnh.param("publish_images", false);
    detector_ = std::make_unique<FiducialDetector>(config);
    vertices_pub_ = nh.advertise<FiducialArray>("/fiducial_vertices", 1);
    transforms_pub_ = nh.advertise<FiducialTransformArray>("/fiducial_transforms", 1);
    if (publish_images_) images_pub_ = nh.advertise<sensor_msgs::Image>("/fiducial_images", 1);
    info_sub_ = nh.subscribe("/camera_info", 1, &ArucoDetectNodelet::onInfo, this);
    image_sub_ = nh.subscribe("/camera", 1, &ArucoDetectNodelet::onImage, this,
                              ros::TransportHints().tcpNoDelay());
    lockstep_ = std::make_unique<LockstepParticipant>(nh, pnh.getNamespace(),
                                                      std::vector<ros::Subscriber>{image_sub_});
    drops_.advertise(pnh, "drop_detections", 1u);
    NODELET_INFO("aruco_detect: dictionary %d, fiducial_len %.3f m, listening on %s",
                 config.dictionary, config.fiducial_len, image_sub_.getTopic().c_str());
  }

  static DetectorConfig readConfig(const ros::NodeHandle& pnh) {
    DetectorConfig config;
    config.dictionary = pnh.param("dictionary", config.dictionary);
    config.fiducial_len = pnh.param("fiducial_len", config.fiducial_len);
    config.do_pose_estimation = pnh.param("do_pose_estimation", true);
    config.track_regions = pnh.param("track_regions", true);
    const std::string ignore = pnh.param<std::string>("ignore_fiducials", "");
    const std::string lengths = pnh.param<std::string>("fiducial_len_override", "");
    try {
      config.ignore_fiducials = parseIgnoreFiducials(ignore);
      config.fiducial_len_override = parseFiducialLenOverride(lengths);
      FiducialDetector check(config);  // the dictionary and the lengths
    } catch (const std::exception& e) {
      throw std::runtime_error("aruco_detect: parameters of " + pnh.getNamespace() + ": " +
                               e.what());
    }
    return config;
  }

  void onInfo(const sensor_msgs::CameraInfoConstPtr& info) {
    std::array<double, 9> k;
    std::copy(info->K.begin(), info->K.end(), k.begin());
    if (const InputProblem problem =
            cameraProblem(info->width, info->height, k, info->D.data(), info->D.size())) {
      warnDropped(problem, info_sub_.getTopic());
      return;
    }
    PinholeCamera camera;
    camera.width = info->width;
    camera.height = info->height;
    camera.fx = info->K[0];
    camera.cx = info->K[2];
    camera.fy = info->K[4];
    camera.cy = info->K[5];
    for (size_t i = 0; i < std::min<size_t>(5, info->D.size()); ++i)
      camera.distortion[i] = info->D[i];
    std::lock_guard<std::mutex> lock(info_mutex_);
    camera_ = camera;
    info_frame_ = info->header.frame_id;
    have_info_ = true;
  }

  // One warning per kind of problem every kWarnPeriod of wall time (log lines are for people).
  void warnDropped(const InputProblem& problem, const std::string& topic) {
    static constexpr double kWarnPeriod = 5.0;
    const ros::WallTime now = ros::WallTime::now();
    {
      std::lock_guard<std::mutex> lock(warn_mutex_);
      auto last = last_warned_.find(problem.kind);
      if (last != last_warned_.end() && (now - last->second).toSec() < kWarnPeriod) return;
      last_warned_[problem.kind] = now;
    }
    NODELET_WARN("aruco_detect: %s dropped: %s", topic.c_str(), problem.text.c_str());
  }

  static int bytesPerPixel(const std::string& encoding) {
    namespace enc = sensor_msgs::image_encodings;
    try {
      return enc::numChannels(encoding) * (enc::bitDepth(encoding) / 8);
    } catch (const std::exception&) {
      return 0;  // an encoding sensor_msgs does not know
    }
  }

  // The image without a copy for the encodings a camera sends; through cv_bridge otherwise.
  cv::Mat view(const sensor_msgs::ImageConstPtr& msg, bool* bgr, cv_bridge::CvImageConstPtr* keep) {
    namespace enc = sensor_msgs::image_encodings;
    *bgr = msg->encoding == enc::BGR8 || msg->encoding == enc::BGRA8;
    if (msg->encoding == enc::MONO8 || msg->encoding == enc::RGB8 || msg->encoding == enc::BGR8 ||
        msg->encoding == enc::RGBA8 || msg->encoding == enc::BGRA8) {
      *keep = cv_bridge::toCvShare(msg);
      return (*keep)->image;
    }
    *bgr = true;
    *keep = cv_bridge::toCvShare(msg, enc::BGR8);
    return (*keep)->image;
  }

  void onImage(const sensor_msgs::ImageConstPtr& msg) {
    LockstepParticipant::Scope ack(lockstep_.get(), msg->header.stamp);
    if (drops_.drops(msg->header.stamp.toSec())) return;
    std::vector<FiducialDetection> found;
    bool bgr = false;
    cv_bridge::CvImageConstPtr keep;
    cv::Mat image;
    PinholeCamera camera;
    bool have_info = false;
    std::string info_frame;
    {
      std::lock_guard<std::mutex> lock(info_mutex_);
      camera = camera_;
      have_info = have_info_;
      info_frame = info_frame_;
    }
    const ImageLayout layout{msg->encoding, bytesPerPixel(msg->encoding),
                             msg->width,    msg->height,
                             msg->step,     msg->data.size()};
    if (const InputProblem problem = imageProblem(layout, have_info ? &camera : nullptr)) {
      warnDropped(problem, image_sub_.getTopic());
      return;
    }
    const bool pose = detector_->config().do_pose_estimation && have_info;
    try {
      image = view(msg, &bgr, &keep);
      found = detector_->detect(image, pose ? &camera : nullptr, msg->header.stamp.toSec(), bgr);
    } catch (const std::exception& e) {
      warnDropped({"convert", msg->encoding + ": " + e.what()}, image_sub_.getTopic());
      return;
    }
    std_msgs::Header header = msg->header;
    if (header.frame_id.empty()) header.frame_id = info_frame;
    auto vertices = boost::make_shared<FiducialArray>();
    vertices->header = header;
    vertices->image_seq = msg->header.seq;
    for (const FiducialDetection& d : found) {
      Fiducial f;
      f.fiducial_id = d.id;
      f.x0 = d.corners[0].x, f.y0 = d.corners[0].y, f.x1 = d.corners[1].x, f.y1 = d.corners[1].y;
      f.x2 = d.corners[2].x, f.y2 = d.corners[2].y, f.x3 = d.corners[3].x, f.y3 = d.corners[3].y;
      vertices->fiducials.push_back(f);
    }
    vertices_pub_.publish(vertices);
    if (detector_->config().do_pose_estimation) {
      if (!have_info) {
        NODELET_ERROR_THROTTLE(5.0, "aruco_detect: no camera intrinsics yet (camera_info)");
      } else {
        transforms_pub_.publish(transforms(found, header, msg->header.seq));
        ack.produced(transforms_pub_.getTopic());
      }
    }
    if (publish_images_) publishImage(image, bgr, camera, found, header);
  }

  FiducialTransformArrayPtr transforms(const std::vector<FiducialDetection>& found,
                                       const std_msgs::Header& header, uint32_t seq) const {
    auto out = boost::make_shared<FiducialTransformArray>();
    out->header = header;
    out->image_seq = seq;
    for (const FiducialDetection& d : found) {
      if (!d.has_pose) continue;
      FiducialTransform t;
      t.fiducial_id = d.id;
      t.transform.translation.x = d.translation.x();
      t.transform.translation.y = d.translation.y();
      t.transform.translation.z = d.translation.z();
      t.transform.rotation.x = d.rotation.x();
      t.transform.rotation.y = d.rotation.y();
      t.transform.rotation.z = d.rotation.z();
      t.transform.rotation.w = d.rotation.w();
      t.image_error = d.image_error;
      t.object_error = d.object_error;
      t.fiducial_area = d.fiducial_area;
      out->transforms.push_back(t);
    }
    return out;
  }

  void publishImage(const cv::Mat& image, bool bgr, const PinholeCamera& camera,
                    const std::vector<FiducialDetection>& found, const std_msgs::Header& header) {
    cv::Mat drawn;
    if (image.channels() == 1)
      cv::cvtColor(image, drawn, cv::COLOR_GRAY2BGR);
    else if (image.channels() == 4)
      cv::cvtColor(image, drawn, bgr ? cv::COLOR_BGRA2BGR : cv::COLOR_RGBA2BGR);
    else if (bgr)
      drawn = image.clone();
    else
      cv::cvtColor(image, drawn, cv::COLOR_RGB2BGR);
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    for (const FiducialDetection& d : found) {
      corners.emplace_back(d.corners.begin(), d.corners.end());
      ids.push_back(d.id);
    }
    if (!ids.empty()) cv::aruco::drawDetectedMarkers(drawn, corners, ids);
    const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
    for (const FiducialDetection& d : found) {
      if (!d.has_pose) continue;
      const Eigen::AngleAxisd aa(d.rotation);
      const cv::Vec3d rvec(aa.axis().x() * aa.angle(), aa.axis().y() * aa.angle(),
                           aa.axis().z() * aa.angle());
      const cv::Vec3d tvec(d.translation.x(), d.translation.y(), d.translation.z());
      cv::drawFrameAxes(drawn, k, camera.distortion, rvec, tvec,
                        static_cast<float>(detector_->config().fiducial_len));
    }
    images_pub_.publish(cv_bridge::CvImage(header, "bgr8", drawn).toImageMsg());
  }

  std::unique_ptr<FiducialDetector> detector_;
  std::mutex info_mutex_;  // camera_info and images may arrive on different worker threads
  PinholeCamera camera_;
  bool have_info_ = false;
  bool publish_images_ = false;
  std::string info_frame_;
  std::mutex warn_mutex_;
  std::map<std::string, ros::WallTime> last_warned_;  // kind of problem -> its last warning
  ros::Publisher vertices_pub_, transforms_pub_, images_pub_;
  ros::Subscriber info_sub_, image_sub_;
  std::unique_ptr<LockstepParticipant> lockstep_;  // each image taken in, each detection out
  DropService drops_{"aruco_detect", "no output for", "images"};
};

}  // namespace vision
}  // namespace leader_follower

PLUGINLIB_EXPORT_CLASS(leader_follower::vision::ArucoDetectNodelet, nodelet::Nodelet)
