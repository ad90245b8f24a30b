#pragma once

#include <vector>

#include "leader_follower/vision/appearance.hpp"
#include "leader_follower/vision/camera_model.hpp"
#include "leader_follower/vision/renderer.hpp"

namespace leader_follower {
namespace vision {

// Per-frame state of the column caster: one entry per image column (or row for yn).
struct Renderer::Columns {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::vector<double> xn;    // normalised image x of each column
  std::vector<double> yn;    // normalised image y of each row
  std::vector<float> depth;  // optical z of the wall seen in the column (inf: none)
  std::vector<int> top;      // first wall row
  std::vector<int> bottom;   // one past the last wall row
  std::vector<Rgb> colour;   // wall colour, shaded by the face's orientation

  void setCamera(const PinholeCamera& camera) {
    if (camera.width == width && camera.height == height && camera.fx == fx && camera.fy == fy &&
        camera.cx == cx && camera.cy == cy)
      return;
    width = camera.width;
    height = camera.height;
    fx = camera.fx;
    fy = camera.fy;
    cx = camera.cx;
    cy = camera.cy;
    xn.resize(width);
    yn.resize(height);
    for (int u = 0; u < width; ++u) xn[u] = (u - cx) / fx;
    for (int v = 0; v < height; ++v) yn[v] = (v - cy) / fy;
    depth.resize(width);
    top.resize(width);
    bottom.resize(width);
    colour.resize(width);
  }
};

inline Rgb shade(const Rgb& c, double factor) {
  Rgb out;
  for (int i = 0; i < 3; ++i) {
    const double v = c[i] * factor;
    out[i] = static_cast<uint8_t>(v > 255.0 ? 255.0 : v);
  }
  return out;
}

}  // namespace vision
}  // namespace leader_follower
