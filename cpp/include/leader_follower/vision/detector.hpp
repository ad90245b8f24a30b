#pragma once

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <set>
#include <vector>

#include "leader_follower/vision/camera_model.hpp"
#include "leader_follower/world/course_marker.hpp"

namespace leader_follower {
namespace vision {

// aruco_detect's parameters (same names and meaning) plus the search strategy; dictionary and
// fiducial_len default to the course marker's.
struct DetectorConfig {
  int dictionary = world::course_marker::kDictionary;  // OpenCV's predefined dictionary number
  double fiducial_len = world::course_marker::kSize;   // m, side of the black square
  std::set<int> ignore_fiducials;
  std::map<int, double> fiducial_len_override;  // id -> m
  bool do_pose_estimation = true;
  // Search a window around last frame's markers first, the whole frame when nothing is
  // found there, and the whole frame at least every full_frame_interval frames.
  bool track_regions = true;
  int full_frame_interval = 10;
  // Solutions of IPPE whose reprojection errors are within this ratio are ambiguous.
  double ambiguity_ratio = 3.0;
  double history_timeout = 1.0;  // s: how long a previous pose breaks ties
};

// One marker seen in one image, with aruco_detect's fields.
struct FiducialDetection {
  int id = 0;
  std::array<cv::Point2f, 4> corners;  // top-left, top-right, bottom-right, bottom-left
  bool has_pose = false;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // marker in the optical frame, m
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  double image_error = 0.0;    // px^2: mean squared reprojection error of the corners
  double object_error = 0.0;   // image_error scaled to metres as aruco_detect does
  double fiducial_area = 0.0;  // px^2: quadrilateral area of the corners
  bool ambiguous = false;      // IPPE's two solutions fitted equally well
};

class MarkerFinder;

// ArUco detection with sub-pixel corners and IPPE_SQUARE pose; keeps the previous pose of
// each id to choose consistently between IPPE's two solutions. Not thread-safe.
class FiducialDetector {
 public:
  explicit FiducialDetector(const DetectorConfig& config);
  ~FiducialDetector();

  // image: 8-bit grey, or 3-channel (bgr true: BGR order, else RGB). camera: intrinsics and
  // distortion for pose; nullptr or do_pose_estimation false gives corners only. stamp: s,
  // the image's time (a stamp going backwards clears the history).
  std::vector<FiducialDetection> detect(const cv::Mat& image, const PinholeCamera* camera,
                                        double stamp, bool bgr = false);

  const DetectorConfig& config() const { return config_; }
  void reset();

 private:
  struct Previous {
    Eigen::Quaterniond rotation;
    double stamp;
  };
  std::vector<std::vector<cv::Point2f>> findCorners(const cv::Mat& grey, std::vector<int>* ids);
  void estimatePose(const PinholeCamera& camera, double stamp, FiducialDetection* detection);

  DetectorConfig config_;
  std::unique_ptr<MarkerFinder> finder_;
  std::map<int, Previous> previous_;
  std::vector<cv::Rect> last_regions_;
  double last_stamp_ = -1e300;
  int frames_since_full_ = 0;
};

// aruco_detect's ignore_fiducials: comma-separated ids and ranges, e.g. "1,4,8-12".
// fiducial_len_override: "id: len" or "first-last: len", comma-separated, e.g. "1-5: 0.1, 7: 0.2".
// Both throw std::invalid_argument naming the offending element.
std::set<int> parseIgnoreFiducials(const std::string& text);
std::map<int, double> parseFiducialLenOverride(const std::string& text);

// aruco_detect's fiducial_area: two triangles (0, 1, 3) and (1, 2, 3) by Heron's formula.
double fiducialArea(const std::array<cv::Point2f, 4>& corners);

}  // namespace vision
}  // namespace leader_follower
