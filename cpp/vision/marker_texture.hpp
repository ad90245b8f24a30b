#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace leader_follower {
namespace vision {

// A marker plate's face (marker plus white border) as a mip chain of grey textures in [0, 1];
// level 0 has modules of kModulePixels texels, each further level half the size.
struct MarkerTexture {
  static constexpr int kModulePixels = 16;
  double side = 0.0;            // m, plate side (marker + two borders)
  std::vector<cv::Mat> levels;  // CV_32F

  // Bilinear sample at plate coordinates (s right, q up from the centre, m) of one level.
  float sample(int level, double s, double q) const;
};

MarkerTexture makeMarkerTexture(int dictionary, int id, double size, double border);

}  // namespace vision
}  // namespace leader_follower
