#include "leader_follower/vision/input_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace leader_follower {
namespace vision {
namespace {

class Problem {
 public:
  explicit Problem(const char* kind) : kind_(kind) {}
  template <typename T>
  Problem& operator<<(const T& value) {
    text_ << value;
    return *this;
  }
  operator InputProblem() const { return {kind_, text_.str()}; }

 private:
  std::string kind_;
  std::ostringstream text_;
};

}  // namespace

InputProblem imageProblem(const ImageLayout& image, const PinholeCamera* camera) {
  const uint64_t row = static_cast<uint64_t>(image.width) * std::max(image.bytes_per_pixel, 0);
  const uint64_t needed = static_cast<uint64_t>(image.step) * image.height;
  if (image.bytes_per_pixel <= 0)
    return Problem("encoding") << "unknown encoding '" << image.encoding << "'";
  if (image.width == 0 || image.height == 0)
    return Problem("empty") << "no pixels (" << image.width << " x " << image.height << ")";
  if (image.step < row)
    return Problem("step") << "step " << image.step << " is shorter than a row of " << image.width
                           << " x " << image.bytes_per_pixel << " bytes (" << image.encoding << ")";
  if (image.data_size < needed)
    return Problem("data") << "data has " << image.data_size << " bytes, step x height is "
                           << needed;
  if (camera != nullptr && (static_cast<int64_t>(image.width) != camera->width ||
                            static_cast<int64_t>(image.height) != camera->height))
    return Problem("size") << "size " << image.width << " x " << image.height
                           << " differs from camera_info's " << camera->width << " x "
                           << camera->height;
  return {};
}

InputProblem cameraProblem(uint32_t width, uint32_t height, const std::array<double, 9>& k,
                           const double* distortion, size_t distortion_count) {
  static const char* const kNames[9] = {"fx", "K[1]", "cx",   "K[3]", "fy",
                                        "cy", "K[6]", "K[7]", "K[8]"};
  if (width == 0 || height == 0)
    return Problem("info_size") << "size " << width << " x " << height << " has no pixels";
  for (size_t i = 0; i < k.size(); ++i)
    if (!std::isfinite(k[i]))
      return Problem("info_finite") << "K: " << kNames[i] << " = " << k[i] << " is not finite";
  if (!(k[0] > 0.0) || !(k[4] > 0.0))
    return Problem("info_focal") << "K: fx = " << k[0] << ", fy = " << k[4] << " must be > 0";
  if (k[2] < 0.0 || k[5] < 0.0)
    return Problem("info_centre") << "K: cx = " << k[2] << ", cy = " << k[5] << " must be >= 0";
  for (size_t i = 0; i < distortion_count; ++i)
    if (!std::isfinite(distortion[i]))
      return Problem("info_finite") << "D[" << i << "] = " << distortion[i] << " is not finite";
  return {};
}

}  // namespace vision
}  // namespace leader_follower
