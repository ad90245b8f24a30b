#include "marker_texture.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "aruco_compat.hpp"

namespace leader_follower {
namespace vision {

MarkerTexture makeMarkerTexture(int dictionary, int id, double size, double border) {
  if (!(size > 0.0) || !(border >= 0.0))
    throw std::invalid_argument("marker size must be > 0 and border >= 0 (size " +
                                std::to_string(size) + ", border " + std::to_string(border) + ")");
  if (id < 0 || id >= dictionarySize(dictionary))
    throw std::invalid_argument("marker id " + std::to_string(id) + " is not in dictionary " +
                                std::to_string(dictionary));
  const int modules = markerBits(dictionary) + 2;
  const int marker_px = modules * MarkerTexture::kModulePixels;
  const int border_px = static_cast<int>(std::lround(border / size * marker_px));
  cv::Mat face(marker_px + 2 * border_px, marker_px + 2 * border_px, CV_8U, cv::Scalar(255));
  markerImage(dictionary, id, marker_px)
      .copyTo(face(cv::Rect(border_px, border_px, marker_px, marker_px)));
  MarkerTexture texture;
  texture.side = size * face.cols / marker_px;
  cv::Mat level;
  face.convertTo(level, CV_32F, 1.0 / 255.0);
  texture.levels.push_back(level);
  while (level.cols >= 8) {
    cv::Mat half;
    cv::resize(level, half, cv::Size((level.cols + 1) / 2, (level.rows + 1) / 2), 0, 0,
               cv::INTER_AREA);
    texture.levels.push_back(half);
    level = half;
  }
  return texture;
}

float MarkerTexture::sample(int level, double s, double q) const {
  const cv::Mat& t = levels[level];
  const double scale = t.cols / side;
  const double x = (s + 0.5 * side) * scale - 0.5;
  const double y = (0.5 * side - q) * scale - 0.5;
  const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, t.cols - 2);
  const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, t.rows - 2);
  const float fx = static_cast<float>(std::clamp(x - x0, 0.0, 1.0));
  const float fy = static_cast<float>(std::clamp(y - y0, 0.0, 1.0));
  const float* r0 = t.ptr<float>(y0) + x0;
  const float* r1 = t.ptr<float>(y0 + 1) + x0;
  const float top = r0[0] + fx * (r0[1] - r0[0]);
  const float bottom = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bottom - top);
}

}  // namespace vision
}  // namespace leader_follower
