#pragma once

#include <array>
#include <cmath>

namespace leader_follower {
namespace vision {

// A pinhole camera with OpenCV's conventions: pixel centres at integer coordinates, optical
// frame x right, y down, z forward; plumb_bob distortion (k1, k2, p1, p2, k3).
struct PinholeCamera {
  int width = 640;
  int height = 480;
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  std::array<double, 5> distortion = {0.0, 0.0, 0.0, 0.0, 0.0};

  // Square pixels, principal point at the image centre, horizontal field of view hfov (rad).
  static PinholeCamera fromHorizontalFov(int width, int height, double hfov) {
    PinholeCamera camera;
    camera.width = width;
    camera.height = height;
    camera.fx = camera.fy = 0.5 * width / std::tan(0.5 * hfov);
    camera.cx = 0.5 * (width - 1);
    camera.cy = 0.5 * (height - 1);
    return camera;
  }
};

}  // namespace vision
}  // namespace leader_follower
