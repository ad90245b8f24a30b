#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "leader_follower/vision/camera_model.hpp"

namespace leader_follower {
namespace vision {

// What an image message says about its pixels; bytes_per_pixel 0: an unknown encoding.
struct ImageLayout {
  std::string encoding;
  int bytes_per_pixel = 0;
  uint32_t width = 0, height = 0, step = 0;
  size_t data_size = 0;
};

// Why an input cannot be used: `kind` names the check (one throttled warning per kind),
// `text` says what is wrong with the value. Both empty when the input can be used.
struct InputProblem {
  std::string kind, text;
  explicit operator bool() const { return !kind.empty(); }
};

// Why an image cannot be used: an unknown encoding, no pixels, a step
// shorter than a row, fewer bytes than step x height, or another size than the camera's
// intrinsics (camera nullptr: none received yet, any size).
InputProblem imageProblem(const ImageLayout& image, const PinholeCamera* camera);

// Why intrinsics from a CameraInfo cannot be used: a size of 0, K with a
// value that is not finite, fx or fy <= 0, cx or cy < 0, a distortion that is not finite.
InputProblem cameraProblem(uint32_t width, uint32_t height, const std::array<double, 9>& k,
                           const double* distortion, size_t distortion_count);

}  // namespace vision
}  // namespace leader_follower
