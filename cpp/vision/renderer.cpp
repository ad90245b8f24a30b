#include "leader_follower/vision/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "marker_texture.hpp"
#include "renderer_columns.hpp"

namespace leader_follower {
namespace vision {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr double kLevelTolerance = 1e-3;

bool inside(const WallRegion& region, double x, double y) {
  return x >= region.min_x && x <= region.max_x && y >= region.min_y && y <= region.max_y;
}

}  // namespace

Renderer::Renderer(OccupancyMap map, Appearance appearance, bool unknown_is_solid)
    : map_(std::move(map)),
      appearance_(std::move(appearance)),
      effects_(new CameraEffects),
      columns_(new Columns) {
  colours_.push_back(appearance_.dark_walls ? appearance_.dark_wall_colour
                                            : appearance_.wall_colour);
  for (const WallRegion& region : appearance_.regions)
    colours_.push_back(appearance_.dark_walls ? appearance_.dark_wall_colour : region.wall_colour);
  solid_.assign(map_.data.size(), 0);
  for (int cy = 0; cy < map_.height; ++cy) {
    for (int cx = 0; cx < map_.width; ++cx) {
      const int8_t value = map_.at(cx, cy);
      const bool solid =
          value == OccupancyMap::kUnknown ? unknown_is_solid : value >= OccupancyMap::kOccupied;
      if (!solid) continue;
      double x = 0, y = 0;
      map_.cellToWorld(cx, cy, &x, &y);
      uint8_t index = 0;
      for (size_t r = 0; r < appearance_.regions.size(); ++r)
        if (inside(appearance_.regions[r], x, y)) index = static_cast<uint8_t>(r + 1);
      solid_[static_cast<size_t>(cy) * map_.width + cx] = static_cast<uint8_t>(index + 1);
    }
  }
}

Renderer::~Renderer() = default;

void Renderer::castWalls(const Eigen::Vector3d& position, const Eigen::Vector2d& forward,
                         const Eigen::Vector2d& right, Columns* columns) const {
  const double c = std::cos(map_.origin_yaw), s = std::sin(map_.origin_yaw);
  const double inv_res = 1.0 / map_.resolution;
  const double px = position.x() - map_.origin_x, py = position.y() - map_.origin_y;
  const double gx = (c * px + s * py) * inv_res, gy = (-s * px + c * py) * inv_res;
  const double wall_top = position.z() - appearance_.wall_height;
  for (int u = 0; u < columns->width; ++u) {
    const Eigen::Vector2d d = forward + columns->xn[u] * right;
    const double dx = (c * d.x() + s * d.y()) * inv_res, dy = (-s * d.x() + c * d.y()) * inv_res;
    int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    const double delta_x = dx != 0 ? std::abs(1.0 / dx) : 1e30;
    const double delta_y = dy != 0 ? std::abs(1.0 / dy) : 1e30;
    double next_x = dx != 0 ? (dx > 0 ? ix + 1 - gx : gx - ix) * delta_x : 1e30;
    double next_y = dy != 0 ? (dy > 0 ? iy + 1 - gy : gy - iy) * delta_y : 1e30;
    float depth = kInfinity;
    uint8_t hit = 0;
    bool x_face = true;
    while (map_.inBounds(ix, iy)) {
      double t;
      if (next_x < next_y) {
        t = next_x;
        next_x += delta_x;
        ix += step_x;
        x_face = true;
      } else {
        t = next_y;
        next_y += delta_y;
        iy += step_y;
        x_face = false;
      }
      if (!map_.inBounds(ix, iy)) break;
      hit = solid_[static_cast<size_t>(iy) * map_.width + ix];
      if (hit) {
        depth = static_cast<float>(t);
        break;
      }
    }
    columns->depth[u] = depth;
    if (!hit) {
      columns->top[u] = columns->bottom[u] = 0;
      continue;
    }
    const double top = columns->cy + columns->fy * wall_top / depth;
    const double bottom = columns->cy + columns->fy * position.z() / depth;
    columns->top[u] = std::clamp(static_cast<int>(std::ceil(top)), 0, columns->height);
    columns->bottom[u] = std::clamp(static_cast<int>(std::floor(bottom)) + 1, 0, columns->height);
    columns->colour[u] = shade(colours_[hit - 1], x_face ? 1.0 : 0.82);
  }
}

void Renderer::fillBackground(const Columns& columns, double camera_z, cv::Mat* rgb,
                              cv::Mat* depth) const {
  const Rgb above =
      appearance_.ceiling ? appearance_.ceiling_colour : appearance_.background_colour;
  std::vector<Rgb> row_colour(columns.height);
  for (int v = 0; v < columns.height; ++v) {
    const double yn = columns.yn[v];
    if (yn > 0) {
      const double distance = camera_z / yn;
      row_colour[v] = shade(appearance_.floor_colour, 0.75 + 0.25 * std::exp(-distance / 6.0));
    } else {
      row_colour[v] = above;
    }
  }
  for (int v = 0; v < columns.height; ++v) {
    uint8_t* out = rgb->ptr<uint8_t>(v);
    float* z = depth->ptr<float>(v);
    const Rgb& background = row_colour[v];
    for (int u = 0; u < columns.width; ++u, out += 3) {
      const bool wall = v >= columns.top[u] && v < columns.bottom[u];
      const Rgb& c = wall ? columns.colour[u] : background;
      out[0] = c[0];
      out[1] = c[1];
      out[2] = c[2];
      z[u] = wall ? columns.depth[u] : kInfinity;
    }
  }
}

void Renderer::setEffects(const SensorEffects& effects) {
  effects_ = std::make_unique<CameraEffects>(effects);
}

void Renderer::render(const Scene& scene, const Eigen::Isometry3d& camera_in_map,
                      const PinholeCamera& camera, const std::string& skip_robot, cv::Mat* rgb,
                      const CameraMotion& motion) const {
  const PinholeCamera ideal = effects_->idealCamera(camera);
  if (!effects_->active() && ideal.width == camera.width && ideal.height == camera.height) {
    renderPinhole(scene, camera_in_map, camera, skip_robot, rgb);
    return;
  }
  renderPinhole(scene, camera_in_map, ideal, skip_robot, &ideal_);
  effects_->apply(ideal_, depth_, camera, motion, rgb);
}

void Renderer::renderPinhole(const Scene& scene, const Eigen::Isometry3d& camera_in_map,
                             const PinholeCamera& camera, const std::string& skip_robot,
                             cv::Mat* rgb) const {
  const Eigen::Matrix3d rotation = camera_in_map.linear();
  if (std::abs(rotation(2, 1) + 1.0) > kLevelTolerance)
    throw std::invalid_argument(
        "the renderer needs a level camera: the optical y axis must point straight down");
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0) || !(camera.fy > 0))
    throw std::invalid_argument("camera size and focal lengths must be positive");
  if (rgb->rows != camera.height || rgb->cols != camera.width || rgb->type() != CV_8UC3)
    rgb->create(camera.height, camera.width, CV_8UC3);
  depth_.create(camera.height, camera.width, CV_32F);
  Columns& columns = *columns_;
  columns.setCamera(camera);
  const Eigen::Vector2d forward = rotation.col(2).head<2>().normalized();
  const Eigen::Vector2d right = rotation.col(0).head<2>().normalized();
  const Eigen::Vector3d position = camera_in_map.translation();
  castWalls(position, forward, right, &columns);
  fillBackground(columns, position.z(), rgb, &depth_);

  const Eigen::Isometry3d map_to_camera = camera_in_map.inverse();
  std::map<std::string, const RobotBody*> robots;
  for (const RobotBody& robot : scene.robots) {
    robots[robot.name] = &robot;
    if (robot.name != skip_robot)
      drawRobot(robot, map_to_camera, columns, position.z(), rgb, &depth_);
  }
  for (const MarkerPlate& plate : scene.plates) {
    const auto it = robots.find(plate.robot);
    if (it == robots.end()) continue;
    drawPlate(plate, map_to_camera * it->second->pose * plate.offset, columns, rgb, &depth_);
  }
}

}  // namespace vision
}  // namespace leader_follower
