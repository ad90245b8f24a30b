#pragma once

// The one place that knows which OpenCV ArUco API is available: cv::aruco::detectMarkers and
// DetectorParameters::create up to 4.6, cv::aruco::ArucoDetector from 4.7.
#include <memory>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <vector>

namespace leader_follower {
namespace vision {

// Bits per side of a predefined dictionary's markers (4 for DICT_4X4_50); throws
// std::invalid_argument for an unknown dictionary number.
int markerBits(int dictionary);
int dictionarySize(int dictionary);

// The marker's image with a one-module black border, side_px square, 0 black 255 white.
cv::Mat markerImage(int dictionary, int id, int side_px);

// Candidate search and identification (no corner refinement: done by the caller).
class MarkerFinder {
 public:
  explicit MarkerFinder(int dictionary);
  ~MarkerFinder();
  // min/max perimeter in px (OpenCV's rates are relative to the searched image's size).
  void find(const cv::Mat& grey, double min_perimeter_px, double max_perimeter_px,
            std::vector<std::vector<cv::Point2f>>* corners, std::vector<int>* ids);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vision
}  // namespace leader_follower
