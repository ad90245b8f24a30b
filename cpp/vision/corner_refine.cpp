#include "corner_refine.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace leader_follower {
namespace vision {
namespace {

constexpr double kStep = 0.25;         // px between profile samples
constexpr double kMinContrast = 12.0;  // grey levels across an edge
constexpr int kIterations = 2;

double bilinear(const cv::Mat& grey, double x, double y) {
  x = std::clamp(x, 0.0, grey.cols - 1.001);
  y = std::clamp(y, 0.0, grey.rows - 1.001);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const double fx = x - x0, fy = y - y0;
  const uint8_t* r0 = grey.ptr<uint8_t>(y0) + x0;
  const uint8_t* r1 = grey.ptr<uint8_t>(y0 + 1) + x0;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

// Sub-pixel points of the edge from a to b (image interior on its right: dark to bright
// going outwards).
std::vector<cv::Point2d> edgePoints(const cv::Mat& grey, cv::Point2d a, cv::Point2d b,
                                    int modules) {
  const double length = cv::norm(b - a);
  const cv::Point2d dir = (b - a) / length, normal(dir.y, -dir.x);
  const double reach = std::clamp(0.5 * length / modules, 1.0, 4.0);
  const int count = std::clamp(static_cast<int>(length / 2), 4, 40);
  std::vector<cv::Point2d> points;
  for (int k = 0; k < count; ++k) {
    const cv::Point2d p = a + (0.2 + 0.6 * k / (count - 1)) * (b - a);
    double weight = 0.0, moment = 0.0;
    double previous = bilinear(grey, p.x - reach * normal.x, p.y - reach * normal.y);
    for (double x = -reach + kStep; x <= reach + 1e-9; x += kStep) {
      const double value = bilinear(grey, p.x + x * normal.x, p.y + x * normal.y);
      const double rise = std::max(0.0, value - previous);
      weight += rise;
      moment += rise * (x - 0.5 * kStep);
      previous = value;
    }
    if (weight < kMinContrast) continue;
    points.push_back(p + (moment / weight) * normal);
  }
  return points;
}

// Line n . x = c through the points (total least squares).
bool fitLine(const std::vector<cv::Point2d>& points, cv::Vec3d* line) {
  if (points.size() < 3) return false;
  cv::Vec4d fit;
  cv::fitLine(points, fit, cv::DIST_L2, 0, 1e-6, 1e-6);
  const cv::Vec2d n(-fit[1], fit[0]);
  *line = cv::Vec3d(n[0], n[1], n[0] * fit[2] + n[1] * fit[3]);
  return true;
}

bool intersect(const cv::Vec3d& l, const cv::Vec3d& m, cv::Point2d* p) {
  const double det = l[0] * m[1] - l[1] * m[0];
  if (std::abs(det) < 1e-12) return false;
  *p = cv::Point2d((l[2] * m[1] - l[1] * m[2]) / det, (l[0] * m[2] - l[2] * m[0]) / det);
  return true;
}

}  // namespace

void refineCornersByEdges(const cv::Mat& grey, int modules, const PinholeCamera* camera,
                          std::vector<cv::Point2f>* corners) {
  const bool undistort = camera && std::any_of(camera->distortion.begin(), camera->distortion.end(),
                                               [](double d) { return d != 0.0; });
  cv::Matx33d k;
  cv::Mat d;
  if (undistort) {
    k = cv::Matx33d(camera->fx, 0, camera->cx, 0, camera->fy, camera->cy, 0, 0, 1);
    d = cv::Mat(std::vector<double>(camera->distortion.begin(), camera->distortion.end()), true);
  }
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    cv::Vec3d lines[4];
    for (int i = 0; i < 4; ++i) {
      std::vector<cv::Point2d> points =
          edgePoints(grey, (*corners)[i], (*corners)[(i + 1) % 4], modules);
      if (undistort && !points.empty()) {
        std::vector<cv::Point2d> normalised;
        // OpenCV's default 5 iterations leave tenths of a pixel at k1 = -0.28 near the edges.
        cv::undistortPoints(
            points, normalised, k, d, cv::noArray(), cv::noArray(),
            cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 1e-10));
        points.swap(normalised);
      }
      if (!fitLine(points, &lines[i])) return;
    }
    std::vector<cv::Point2d> refined(4);
    for (int i = 0; i < 4; ++i)
      if (!intersect(lines[(i + 3) % 4], lines[i], &refined[i])) return;
    if (undistort) {
      std::vector<cv::Point3d> rays;
      for (const auto& p : refined) rays.emplace_back(p.x, p.y, 1.0);
      cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, d, refined);
    }
    for (int i = 0; i < 4; ++i) {
      if (cv::norm(refined[i] - cv::Point2d((*corners)[i])) > 3.0) return;
      (*corners)[i] = cv::Point2f(refined[i]);
    }
  }
}

}  // namespace vision
}  // namespace leader_follower
