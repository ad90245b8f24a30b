#include "leader_follower/vision/detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "aruco_compat.hpp"
#include "corner_refine.hpp"

namespace leader_follower {
namespace vision {
namespace {

constexpr double kMinPerimeterPx = 40.0;  // 10 px sides: smaller markers carry no pose
constexpr double kRegionGrowth = 0.6;     // of the marker's size, on each side
constexpr int kRegionMarginPx = 24;

double distance(const cv::Point2f& a, const cv::Point2f& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

cv::Rect regionAround(const std::vector<cv::Point2f>& corners, const cv::Size& size) {
  cv::Rect box = cv::boundingRect(corners);
  const int grow =
      static_cast<int>(kRegionGrowth * std::max(box.width, box.height)) + kRegionMarginPx;
  box.x -= grow;
  box.y -= grow;
  box.width += 2 * grow;
  box.height += 2 * grow;
  return box & cv::Rect(cv::Point(0, 0), size);
}

cv::Mat toGrey(const cv::Mat& image, bool bgr) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, bgr ? cv::COLOR_BGR2GRAY : cv::COLOR_RGB2GRAY);
  else
    cv::cvtColor(image, grey, bgr ? cv::COLOR_BGRA2GRAY : cv::COLOR_RGBA2GRAY);
  return grey;
}

// Refines the corners with cornerSubPix in a window smaller than one module of the marker.
void refineCorners(const cv::Mat& grey, int modules, std::vector<cv::Point2f>* corners) {
  double side = 1e30;
  for (int i = 0; i < 4; ++i)
    side = std::min(side, distance((*corners)[i], (*corners)[(i + 1) % 4]));
  const int half = std::clamp(static_cast<int>(0.6 * side / modules), 2, 6);
  cv::cornerSubPix(grey, *corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.005));
}

Eigen::Quaterniond quaternionOf(const cv::Vec3d& rvec) {
  const double angle = cv::norm(rvec);
  if (angle < 1e-12) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d axis(rvec[0] / angle, rvec[1] / angle, rvec[2] / angle);
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis));
}

}  // namespace

FiducialDetector::FiducialDetector(const DetectorConfig& config)
    : config_(config), finder_(new MarkerFinder(config.dictionary)) {
  if (!(config.fiducial_len > 0.0))
    throw std::invalid_argument("fiducial_len must be > 0 (got " +
                                std::to_string(config.fiducial_len) + ")");
  for (const auto& [id, len] : config.fiducial_len_override)
    if (!(len > 0.0))
      throw std::invalid_argument("fiducial_len_override for id " + std::to_string(id) +
                                  " must be > 0");
}

FiducialDetector::~FiducialDetector() = default;

void FiducialDetector::reset() {
  previous_.clear();
  last_regions_.clear();
  frames_since_full_ = 0;
}

std::vector<std::vector<cv::Point2f>> FiducialDetector::findCorners(const cv::Mat& grey,
                                                                    std::vector<int>* ids) {
  const double max_perimeter = 4.0 * std::max(grey.cols, grey.rows);
  std::vector<std::vector<cv::Point2f>> corners;
  ids->clear();
  const bool full = !config_.track_regions || last_regions_.empty() ||
                    frames_since_full_ + 1 >= config_.full_frame_interval;
  if (!full) {
    for (const cv::Rect& region : last_regions_) {
      std::vector<std::vector<cv::Point2f>> found;
      std::vector<int> found_ids;
      finder_->find(grey(region), kMinPerimeterPx, max_perimeter, &found, &found_ids);
      for (size_t i = 0; i < found.size(); ++i) {
        for (cv::Point2f& p : found[i]) p += cv::Point2f(region.x, region.y);
        if (std::find(ids->begin(), ids->end(), found_ids[i]) != ids->end()) continue;
        corners.push_back(found[i]);
        ids->push_back(found_ids[i]);
      }
    }
    ++frames_since_full_;
  }
  if (full || ids->empty()) {
    corners.clear();
    finder_->find(grey, kMinPerimeterPx, max_perimeter, &corners, ids);
    frames_since_full_ = 0;
  }
  last_regions_.clear();
  for (const auto& c : corners) last_regions_.push_back(regionAround(c, grey.size()));
  return corners;
}

std::vector<FiducialDetection> FiducialDetector::detect(const cv::Mat& image,
                                                        const PinholeCamera* camera, double stamp,
                                                        bool bgr) {
  if (image.empty() || image.depth() != CV_8U)
    throw std::invalid_argument("the detector needs a non-empty 8-bit image");
  if (stamp < last_stamp_) reset();
  last_stamp_ = stamp;
  const cv::Mat grey = toGrey(image, bgr);
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners = findCorners(grey, &ids);
  const int modules = markerBits(config_.dictionary) + 2;
  std::vector<FiducialDetection> detections;
  for (size_t i = 0; i < ids.size(); ++i) {
    if (config_.ignore_fiducials.count(ids[i])) continue;
    refineCorners(grey, modules, &corners[i]);
    refineCornersByEdges(grey, modules, config_.do_pose_estimation ? camera : nullptr, &corners[i]);
    FiducialDetection detection;
    detection.id = ids[i];
    std::copy(corners[i].begin(), corners[i].end(), detection.corners.begin());
    detection.fiducial_area = fiducialArea(detection.corners);
    if (config_.do_pose_estimation && camera) estimatePose(*camera, stamp, &detection);
    detections.push_back(detection);
  }
  return detections;
}

void FiducialDetector::estimatePose(const PinholeCamera& camera, double stamp,
                                    FiducialDetection* detection) {
  const auto override_len = config_.fiducial_len_override.find(detection->id);
  const double len = override_len != config_.fiducial_len_override.end() ? override_len->second
                                                                         : config_.fiducial_len;
  const float h = static_cast<float>(0.5 * len);
  const std::vector<cv::Point3f> object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  const std::vector<cv::Point2f> image(detection->corners.begin(), detection->corners.end());
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const cv::Mat d(camera.distortion.size(), 1, CV_64F,
                  const_cast<double*>(camera.distortion.data()));
  std::vector<cv::Mat> rvecs, tvecs;
  std::vector<double> errors;
  const int count =
      cv::solvePnPGeneric(object, image, k, d, rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE,
                          cv::noArray(), cv::noArray(), errors);
  if (count == 0) return;
  int chosen = 0;
  if (count > 1) {
    const double best = errors[0], other = errors[1];
    detection->ambiguous = other < config_.ambiguity_ratio * std::max(best, 1e-6);
    const auto previous = previous_.find(detection->id);
    if (detection->ambiguous && previous != previous_.end() &&
        stamp - previous->second.stamp <= config_.history_timeout) {
      const Eigen::Quaterniond& before = previous->second.rotation;
      const double a0 = quaternionOf(rvecs[0]).angularDistance(before);
      const double a1 = quaternionOf(rvecs[1]).angularDistance(before);
      chosen = a1 < a0 ? 1 : 0;
    }
  }
  const cv::Vec3d rvec(rvecs[chosen]), tvec(tvecs[chosen]);
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, k, d, projected);
  double squared = 0.0;
  for (int i = 0; i < 4; ++i) squared += std::pow(distance(image[i], projected[i]), 2);
  detection->has_pose = true;
  detection->translation = Eigen::Vector3d(tvec[0], tvec[1], tvec[2]);
  detection->rotation = quaternionOf(rvec);
  detection->image_error = squared / 4.0;
  detection->object_error = detection->image_error / distance(image[0], image[2]) *
                            (cv::norm(tvec) / config_.fiducial_len);
  previous_[detection->id] = {detection->rotation, stamp};
}

double fiducialArea(const std::array<cv::Point2f, 4>& p) {
  const auto heron = [](double a, double b, double c) {
    const double s = 0.5 * (a + b + c);
    return std::sqrt(std::max(0.0, s * (s - a) * (s - b) * (s - c)));
  };
  const double diagonal = distance(p[1], p[3]);
  return heron(distance(p[0], p[1]), distance(p[0], p[3]), diagonal) +
         heron(distance(p[1], p[2]), distance(p[2], p[3]), diagonal);
}

}  // namespace vision
}  // namespace leader_follower
