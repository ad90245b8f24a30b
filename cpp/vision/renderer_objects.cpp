#include <algorithm>
#include <cmath>

#include "leader_follower/vision/renderer.hpp"
#include "leader_follower/world/waffle.hpp"
#include "marker_texture.hpp"
#include "renderer_columns.hpp"

namespace leader_follower {
namespace vision {
namespace {

namespace waffle = world::waffle;
constexpr double kBodyMinX = waffle::kRearX, kBodyMaxX = waffle::kFrontX;
constexpr double kBodyHalfWidth = waffle::kHalfWidth;
constexpr double kNear = 0.02;  // m: plates closer than this to the image plane are skipped
constexpr uint8_t kBlack = 20, kWhite = 235, kPlateBack = 190;

// Slab test of the ray p + t d against an axis-aligned box in the plane; false if missed.
bool intersectBox(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double* t_in, double* t_out,
                  bool* x_face) {
  double lo = -1e30, hi = 1e30;
  const double box_min[2] = {kBodyMinX, -kBodyHalfWidth}, box_max[2] = {kBodyMaxX, kBodyHalfWidth};
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) {
      if (p[axis] < box_min[axis] || p[axis] > box_max[axis]) return false;
      continue;
    }
    double a = (box_min[axis] - p[axis]) / d[axis], b = (box_max[axis] - p[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    if (a > lo) {
      lo = a;
      *x_face = axis == 0;
    }
    hi = std::min(hi, b);
  }
  *t_in = lo;
  *t_out = hi;
  return hi > lo && lo > 0.0;
}

void put(cv::Mat* rgb, int v, int u, const Rgb& c) {
  uint8_t* out = rgb->ptr<uint8_t>(v) + 3 * u;
  out[0] = c[0];
  out[1] = c[1];
  out[2] = c[2];
}

// Columns an object spans, from its points in the camera frame (all columns if any is behind).
void columnRange(const std::vector<Eigen::Vector3d>& points, const Renderer::Columns& columns,
                 int* first, int* last);

}  // namespace

void Renderer::drawRobot(const RobotBody& robot, const Eigen::Isometry3d& map_to_camera,
                         const Columns& columns, double camera_z, cv::Mat* rgb,
                         cv::Mat* depth) const {
  const Eigen::Isometry3d camera_in_map = map_to_camera.inverse();
  const Eigen::Isometry3d body_to_map = robot.pose;
  const double yaw = std::atan2(body_to_map.linear()(1, 0), body_to_map.linear()(0, 0));
  const Eigen::Rotation2Dd to_body(-yaw);
  const Eigen::Vector2d origin = body_to_map.translation().head<2>();
  const Eigen::Vector2d p = to_body * (camera_in_map.translation().head<2>() - origin);
  const Eigen::Vector2d forward = camera_in_map.linear().col(2).head<2>().normalized();
  const Eigen::Vector2d right = camera_in_map.linear().col(0).head<2>().normalized();
  const double bottom_z = body_to_map.translation().z();
  const double top_z = bottom_z + appearance_.robot_height;

  std::vector<Eigen::Vector3d> corners;
  for (double x : {kBodyMinX, kBodyMaxX})
    for (double y : {-kBodyHalfWidth, kBodyHalfWidth})
      corners.push_back(map_to_camera * (body_to_map * Eigen::Vector3d(x, y, 0.0)));
  int first = 0, last = 0;
  columnRange(corners, columns, &first, &last);

  const Rgb side_colour = appearance_.robot_colour;
  const Rgb end_colour = shade(side_colour, 0.8), top_colour = shade(side_colour, 1.3);
  for (int u = first; u < last; ++u) {
    const Eigen::Vector2d d = to_body * (forward + columns.xn[u] * right);
    double t_in = 0, t_out = 0;
    bool x_face = false;
    if (!intersectBox(p, d, &t_in, &t_out, &x_face)) continue;
    const Rgb& face = x_face ? end_colour : side_colour;
    const int v0 = std::max(
        0, static_cast<int>(std::ceil(columns.cy + columns.fy * (camera_z - top_z) / t_in)));
    const int v1 = std::min(
        columns.height - 1,
        static_cast<int>(std::floor(columns.cy + columns.fy * (camera_z - bottom_z) / t_in)));
    for (int v = v0; v <= v1; ++v) {
      float& z = depth->at<float>(v, u);
      if (t_in >= z) continue;
      z = static_cast<float>(t_in);
      put(rgb, v, u, face);
    }
    if (camera_z <= top_z) continue;
    const double drop = camera_z - top_z;
    const int w0 = std::max(0, static_cast<int>(std::ceil(columns.cy + columns.fy * drop / t_out)));
    for (int v = w0; v < v0 && v < columns.height; ++v) {
      const double t = drop / columns.yn[v];
      float& z = depth->at<float>(v, u);
      if (t >= z) continue;
      z = static_cast<float>(t);
      put(rgb, v, u, top_colour);
    }
  }
}

const MarkerTexture& Renderer::texture(const MarkerPlate& plate) const {
  const auto key = std::make_tuple(plate.dictionary, plate.marker_id, plate.size, plate.border);
  auto it = textures_.find(key);
  if (it == textures_.end()) {
    auto made = std::make_shared<MarkerTexture>(
        makeMarkerTexture(plate.dictionary, plate.marker_id, plate.size, plate.border));
    it = textures_.emplace(key, made).first;
  }
  return *it->second;
}

void Renderer::drawPlate(const MarkerPlate& plate, const Eigen::Isometry3d& plate_in_camera,
                         const Columns& columns, cv::Mat* rgb, cv::Mat* depth) const {
  const MarkerTexture& tex = texture(plate);
  const double half = 0.5 * tex.side;
  const Eigen::Vector3d c = plate_in_camera.translation();
  const Eigen::Vector3d ex = plate_in_camera.linear().col(0);
  const Eigen::Vector3d ey = plate_in_camera.linear().col(1);
  const Eigen::Vector3d n = plate_in_camera.linear().col(2);
  double u_min = 1e30, u_max = -1e30, v_min = 1e30, v_max = -1e30;
  for (double sx : {-half, half}) {
    for (double sy : {-half, half}) {
      const Eigen::Vector3d q = c + sx * ex + sy * ey;
      if (q.z() < kNear) return;
      const double u = columns.cx + columns.fx * q.x() / q.z();
      const double v = columns.cy + columns.fy * q.y() / q.z();
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  const int u0 = std::max(0, static_cast<int>(std::floor(u_min)));
  const int u1 = std::min(columns.width - 1, static_cast<int>(std::ceil(u_max)));
  const int v0 = std::max(0, static_cast<int>(std::floor(v_min)));
  const int v1 = std::min(columns.height - 1, static_cast<int>(std::ceil(v_max)));
  if (u0 > u1 || v0 > v1) return;

  const double nc = n.dot(c);
  const bool front = nc < 0.0;
  // Mip level whose texels match the pixel footprint on the plate (geometric mean of its axes).
  const double cos_view = std::max(0.05, std::abs(nc) / c.norm());
  const double footprint = c.norm() / (columns.fx * std::sqrt(cos_view));
  const double texel = tex.side / tex.levels[0].cols;
  int level = 0;
  if (footprint > texel)
    level = std::min(static_cast<int>(tex.levels.size()) - 1,
                     static_cast<int>(std::lround(std::log2(footprint / texel))));

  const Rgb back = {kPlateBack, kPlateBack, kPlateBack};
  for (int v = v0; v <= v1; ++v) {
    const double yn = columns.yn[v];
    const double row_part = n.y() * yn + n.z();
    float* z = depth->ptr<float>(v);
    for (int u = u0; u <= u1; ++u) {
      const double denom = n.x() * columns.xn[u] + row_part;
      if (std::abs(denom) < 1e-12) continue;
      const double t = nc / denom;
      if (!(t > 0.0) || t >= z[u]) continue;
      const Eigen::Vector3d rel = Eigen::Vector3d(t * columns.xn[u], t * yn, t) - c;
      const double s = rel.dot(ex), q = rel.dot(ey);
      if (std::abs(s) > half || std::abs(q) > half) continue;
      z[u] = static_cast<float>(t);
      if (!front) {
        put(rgb, v, u, back);
        continue;
      }
      const float intensity = tex.sample(level, s, q);
      const uint8_t grey = static_cast<uint8_t>(kBlack + (kWhite - kBlack) * intensity + 0.5f);
      put(rgb, v, u, {grey, grey, grey});
    }
  }
}

namespace {

void columnRange(const std::vector<Eigen::Vector3d>& points, const Renderer::Columns& columns,
                 int* first, int* last) {
  double lo = 1e30, hi = -1e30;
  for (const Eigen::Vector3d& q : points) {
    if (q.z() < kNear) {
      *first = 0;
      *last = columns.width;
      return;
    }
    const double u = columns.cx + columns.fx * q.x() / q.z();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  *first = std::clamp(static_cast<int>(std::floor(lo)) - 1, 0, columns.width);
  *last = std::clamp(static_cast<int>(std::ceil(hi)) + 2, 0, columns.width);
}

}  // namespace

}  // namespace vision
}  // namespace leader_follower
