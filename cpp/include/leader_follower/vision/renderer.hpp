#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "leader_follower/core/occupancy_map.hpp"
#include "leader_follower/vision/appearance.hpp"
#include "leader_follower/vision/camera_effects.hpp"
#include "leader_follower/vision/camera_model.hpp"
#include "leader_follower/vision/scene.hpp"

namespace leader_follower {
namespace vision {

struct MarkerTexture;

// Draws the world through a level pinhole camera: walls by column ray casting on the
// occupancy grid (exact for vertical walls on a flat floor), robots as Waffle-sized boxes,
// marker plates as textured quads, with a per-pixel depth test.
class Renderer {
 public:
  struct Columns;  // per-frame column state (renderer_columns.hpp)

  Renderer(OccupancyMap map, Appearance appearance, bool unknown_is_solid);
  ~Renderer();

  // Renders `scene` seen from `camera_in_map` (the optical frame's pose in the map) into rgb
  // (CV_8UC3, RGB order; reallocated unless it already has the camera's size). The robot
  // named skip_robot (the one carrying the camera) is not drawn. The camera's distortion and
  // the sensor effects are applied (motion: the camera's own velocity, for motion blur).
  // Throws std::invalid_argument when the camera is not level (optical y must point down).
  void render(const Scene& scene, const Eigen::Isometry3d& camera_in_map,
              const PinholeCamera& camera, const std::string& skip_robot, cv::Mat* rgb,
              const CameraMotion& motion = CameraMotion()) const;

  void setEffects(const SensorEffects& effects);
  const CameraEffects& effects() const { return *effects_; }
  const Appearance& appearance() const { return appearance_; }

 private:
  void castWalls(const Eigen::Vector3d& position, const Eigen::Vector2d& forward,
                 const Eigen::Vector2d& right, Columns* columns) const;
  void fillBackground(const Columns& columns, double camera_z, cv::Mat* rgb, cv::Mat* depth) const;
  void drawRobot(const RobotBody& robot, const Eigen::Isometry3d& map_to_camera,
                 const Columns& columns, double camera_z, cv::Mat* rgb, cv::Mat* depth) const;
  void drawPlate(const MarkerPlate& plate, const Eigen::Isometry3d& plate_in_camera,
                 const Columns& columns, cv::Mat* rgb, cv::Mat* depth) const;
  const MarkerTexture& texture(const MarkerPlate& plate) const;
  void renderPinhole(const Scene& scene, const Eigen::Isometry3d& camera_in_map,
                     const PinholeCamera& camera, const std::string& skip_robot,
                     cv::Mat* rgb) const;

  OccupancyMap map_;
  Appearance appearance_;
  std::vector<uint8_t> solid_;              // per cell: 0 free, else 1 + index into colours_
  std::vector<Rgb> colours_;                // wall colour per region (0 = default)
  std::unique_ptr<CameraEffects> effects_;  // mutable state: exposure gain, noise frame
  mutable std::map<std::tuple<int, int, double, double>, std::shared_ptr<MarkerTexture>> textures_;
  // Per-frame scratch kept between calls (render is not reentrant).
  mutable std::unique_ptr<Columns> columns_;
  mutable cv::Mat depth_, ideal_;
};

}  // namespace vision
}  // namespace leader_follower
