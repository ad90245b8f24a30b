#include "aruco_compat.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#define LF_ARUCO_DETECTOR_API \
  (CV_VERSION_MAJOR > 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR >= 7))

namespace leader_follower {
namespace vision {
namespace {

void checkDictionary(int dictionary) {
  if (dictionary < 0 || dictionary > cv::aruco::DICT_APRILTAG_36h11)
    throw std::invalid_argument("dictionary " + std::to_string(dictionary) +
                                " is not one of OpenCV's predefined dictionaries (0-" +
                                std::to_string(cv::aruco::DICT_APRILTAG_36h11) + ")");
}

void tuneParameters(cv::aruco::DetectorParameters* p) {
  p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE;
  p->minDistanceToBorder = 3;
  p->polygonalApproxAccuracyRate = 0.03;
  p->perspectiveRemovePixelPerCell = 8;  // as aruco_detect: reads 4-pixel modules reliably
}

}  // namespace

#if LF_ARUCO_DETECTOR_API

int markerBits(int dictionary) {
  checkDictionary(dictionary);
  return cv::aruco::getPredefinedDictionary(dictionary).markerSize;
}

int dictionarySize(int dictionary) {
  checkDictionary(dictionary);
  return cv::aruco::getPredefinedDictionary(dictionary).bytesList.rows;
}

cv::Mat markerImage(int dictionary, int id, int side_px) {
  checkDictionary(dictionary);
  cv::Mat image;
  cv::aruco::generateImageMarker(cv::aruco::getPredefinedDictionary(dictionary), id, side_px, image,
                                 1);
  return image;
}

struct MarkerFinder::Impl {
  cv::aruco::Dictionary dictionary;
  cv::aruco::DetectorParameters parameters;
};

MarkerFinder::MarkerFinder(int dictionary) : impl_(new Impl) {
  checkDictionary(dictionary);
  impl_->dictionary = cv::aruco::getPredefinedDictionary(dictionary);
  tuneParameters(&impl_->parameters);
}

void MarkerFinder::find(const cv::Mat& grey, double min_perimeter_px, double max_perimeter_px,
                        std::vector<std::vector<cv::Point2f>>* corners, std::vector<int>* ids) {
  cv::aruco::DetectorParameters parameters = impl_->parameters;
  const double side = std::max(grey.cols, grey.rows);
  parameters.minMarkerPerimeterRate = min_perimeter_px / side;
  parameters.maxMarkerPerimeterRate = max_perimeter_px / side;
  cv::aruco::ArucoDetector detector(impl_->dictionary, parameters);
  detector.detectMarkers(grey, *corners, *ids);
}

#else

int markerBits(int dictionary) {
  checkDictionary(dictionary);
  return cv::aruco::getPredefinedDictionary(dictionary)->markerSize;
}

int dictionarySize(int dictionary) {
  checkDictionary(dictionary);
  return cv::aruco::getPredefinedDictionary(dictionary)->bytesList.rows;
}

cv::Mat markerImage(int dictionary, int id, int side_px) {
  checkDictionary(dictionary);
  cv::Mat image;
  cv::aruco::drawMarker(cv::aruco::getPredefinedDictionary(dictionary), id, side_px, image, 1);
  return image;
}

struct MarkerFinder::Impl {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
};

MarkerFinder::MarkerFinder(int dictionary) : impl_(new Impl) {
  checkDictionary(dictionary);
  impl_->dictionary = cv::aruco::getPredefinedDictionary(dictionary);
  impl_->parameters = cv::aruco::DetectorParameters::create();
  tuneParameters(impl_->parameters.get());
}

void MarkerFinder::find(const cv::Mat& grey, double min_perimeter_px, double max_perimeter_px,
                        std::vector<std::vector<cv::Point2f>>* corners, std::vector<int>* ids) {
  const double side = std::max(grey.cols, grey.rows);
  impl_->parameters->minMarkerPerimeterRate = min_perimeter_px / side;
  impl_->parameters->maxMarkerPerimeterRate = max_perimeter_px / side;
  cv::aruco::detectMarkers(grey, impl_->dictionary, *corners, *ids, impl_->parameters);
}

#endif

MarkerFinder::~MarkerFinder() = default;

}  // namespace vision
}  // namespace leader_follower
