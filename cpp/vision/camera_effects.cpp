#include "leader_follower/vision/camera_effects.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

namespace leader_follower {
namespace vision {
namespace {

constexpr int kNormalBits = 21;  // 2^21 noise samples: a 640x480x3 frame uses 44 % of them

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool distorted(const PinholeCamera& camera) {
  return std::any_of(camera.distortion.begin(), camera.distortion.end(),
                     [](double d) { return d != 0.0; });
}

bool sameCamera(const PinholeCamera& a, const PinholeCamera& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy && a.distortion == b.distortion;
}

}  // namespace

CameraMotion cameraMotion(const Eigen::Isometry3d& camera_in_map,
                          const Eigen::Vector3d& body_position, const Eigen::Vector3d& linear,
                          const Eigen::Vector3d& angular) {
  const Eigen::Vector3d lever = camera_in_map.translation() - body_position;
  const Eigen::Matrix3d to_camera = camera_in_map.linear().transpose();
  CameraMotion motion;
  motion.linear = to_camera * (linear + angular.cross(lever));
  motion.angular = to_camera * angular;
  return motion;
}

CameraEffects::CameraEffects(const SensorEffects& effects) : effects_(effects) {
  if (effects_.read_noise_sd > 0.0 || effects_.shot_noise_gain > 0.0) {
    std::mt19937 rng(effects_.seed);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    normal_.resize(size_t{1} << kNormalBits);
    for (float& n : normal_) n = normal(rng);
  }
  gain_ = 1.0;
}

bool CameraEffects::active() const {
  const SensorEffects& e = effects_;
  return e.read_noise_sd > 0 || e.shot_noise_gain > 0 || e.blur_sigma > 0 || e.exposure_time > 0 ||
         e.vignetting > 0 || e.brightness != 1.0 || e.offset != 0.0 || e.auto_exposure;
}

void CameraEffects::reset() {
  gain_ = 1.0;
  frame_ = 0;
}

void CameraEffects::prepare(const PinholeCamera& camera) {
  if (prepared_ && sameCamera(camera, prepared_for_)) return;
  prepared_for_ = camera;
  prepared_ = true;
  ideal_ = camera;
  ideal_.distortion = {0, 0, 0, 0, 0};
  map1_.release();
  map2_.release();
  if (distorted(camera)) {
    std::vector<cv::Point2f> pixels;
    pixels.reserve(static_cast<size_t>(camera.width) * camera.height);
    for (int v = 0; v < camera.height; ++v)
      for (int u = 0; u < camera.width; ++u) pixels.emplace_back(u, v);
    const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
    std::vector<cv::Point2f> rays;
    cv::undistortPoints(
        pixels, rays, k, std::vector<double>(camera.distortion.begin(), camera.distortion.end()),
        cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-10));
    float min_u = 0, max_u = camera.width - 1, min_v = 0, max_v = camera.height - 1;
    for (const cv::Point2f& r : rays) {
      const float u = camera.fx * r.x + camera.cx, v = camera.fy * r.y + camera.cy;
      min_u = std::min(min_u, u);
      max_u = std::max(max_u, u);
      min_v = std::min(min_v, v);
      max_v = std::max(max_v, v);
    }
    const int left = static_cast<int>(std::ceil(-min_u)) + 2;
    const int top = static_cast<int>(std::ceil(-min_v)) + 2;
    ideal_.cx = camera.cx + left;
    ideal_.cy = camera.cy + top;
    ideal_.width = left + static_cast<int>(std::ceil(max_u)) + 3;
    ideal_.height = top + static_cast<int>(std::ceil(max_v)) + 3;
    cv::Mat map_x(camera.height, camera.width, CV_32F), map_y(camera.height, camera.width, CV_32F);
    for (int v = 0; v < camera.height; ++v)
      for (int u = 0; u < camera.width; ++u) {
        const cv::Point2f& r = rays[static_cast<size_t>(v) * camera.width + u];
        map_x.at<float>(v, u) = static_cast<float>(camera.fx * r.x + ideal_.cx);
        map_y.at<float>(v, u) = static_cast<float>(camera.fy * r.y + ideal_.cy);
      }
    cv::convertMaps(map_x, map_y, map1_, map2_, CV_16SC2);
  }
  vignette_.assign(static_cast<size_t>(camera.width) * camera.height, 1 << 15);
  if (effects_.vignetting > 0.0) {
    const double corner2 = camera.cx * camera.cx + camera.cy * camera.cy;
    for (int v = 0; v < camera.height; ++v)
      for (int u = 0; u < camera.width; ++u) {
        const double r2 =
            ((u - camera.cx) * (u - camera.cx) + (v - camera.cy) * (v - camera.cy)) / corner2;
        vignette_[static_cast<size_t>(v) * camera.width + u] =
            static_cast<uint16_t>(std::lround((1.0 - effects_.vignetting * r2) * 32768.0));
      }
  }
}

PinholeCamera CameraEffects::idealCamera(const PinholeCamera& camera) {
  prepare(camera);
  return ideal_;
}

// Horizontal image motion of each pixel over the exposure (px): the interaction matrix of a
// static point at the pixel's depth, times the camera's displacement and rotation.
double CameraEffects::flow(const cv::Mat& depth, const PinholeCamera& cam,
                           const CameraMotion& motion) {
  const double t = effects_.exposure_time;
  const Eigen::Vector3f v = (motion.linear * t).cast<float>(),
                        w = (motion.angular * t).cast<float>();
  flow_u_.create(depth.size(), CV_32F);
  const float fx = static_cast<float>(cam.fx);
  const bool translating = v.x() != 0 || v.z() != 0;
  float most = 0;
  for (int row = 0; row < depth.rows; ++row) {
    const float* z = depth.ptr<float>(row);
    float* du = flow_u_.ptr<float>(row);
    const float y = static_cast<float>((row - cam.cy) / cam.fy);
    for (int col = 0; col < depth.cols; ++col) {
      const float x = static_cast<float>((col - cam.cx) / cam.fx);
      float dx = x * y * w.x() - (1 + x * x) * w.y() + y * w.z();
      if (translating && z[col] < 1e30f) dx += (-v.x() + x * v.z()) / z[col];
      du[col] = std::abs(fx * dx);
      most = std::max(most, du[col]);
    }
  }
  return most;
}

// Motion blur as the average of the image over the pixel's horizontal motion during the
// exposure: a box along the row, of that length, O(1) per pixel at any length. The vertical
// motion is left out: zero on the centre row and column, and for the robot's own turn at
// most x y / (1 + x^2) of the horizontal one (0.3 in the image corners).
void CameraEffects::motionBlur(const cv::Mat& ideal, const cv::Mat& depth, const PinholeCamera& cam,
                               const CameraMotion& motion, cv::Mat* out) {
  constexpr float kMin = 0.25f;
  if (flow(depth, cam, motion) < kMin) {
    ideal.copyTo(*out);
    return;
  }
  ideal.copyTo(*out);
  const int w = ideal.cols, h = ideal.rows;
  {
    prefix_.resize(3 * static_cast<size_t>(w + 1));
    for (int row = 0; row < h; ++row) {
      const uint8_t* in = ideal.ptr<uint8_t>(row);
      uint8_t* o = out->ptr<uint8_t>(row);
      const float* du = flow_u_.ptr<float>(row);
      for (int c = 0; c < 3; ++c) prefix_[c] = 0;
      for (int k = 0; k < w; ++k)
        for (int c = 0; c < 3; ++c) prefix_[3 * (k + 1) + c] = prefix_[3 * k + c] + in[3 * k + c];
      for (int col = 0; col < w; ++col) {
        if (du[col] < kMin) continue;
        // Pixel k covers [k - 0.5, k + 0.5]: the integral up to x is prefix[k] + (x - k) in[k]
        // with k = floor(x + 0.5), clamped to the row.
        const float half = 0.5f * du[col], inv = 1.0f / du[col];
        const float xa = std::clamp(col - half + 0.5f, 0.0f, w - 1e-3f);
        const float xb = std::clamp(col + half + 0.5f, 0.0f, w - 1e-3f);
        const int ka = static_cast<int>(xa), kb = static_cast<int>(xb);
        const float fa = xa - ka, fb = xb - kb;
        const float* sa = prefix_.data() + 3 * ka;
        const float* sb = prefix_.data() + 3 * kb;
        const uint8_t* va = in + 3 * ka;
        const uint8_t* vb = in + 3 * kb;
        // Beyond the row's ends the edge pixels continue: add them for the part cut off.
        const float before = std::max(0.0f, half - col - 0.5f) * inv;
        const float after = std::max(0.0f, col + half + 0.5f - w) * inv;
        for (int c = 0; c < 3; ++c) {
          const float sum = (sb[c] + fb * vb[c]) - (sa[c] + fa * va[c]);
          const float value = sum * inv + before * in[c] + after * in[3 * (w - 1) + c];
          o[3 * col + c] = static_cast<uint8_t>(std::min(value + 0.5f, 255.0f));
        }
      }
    }
  }
}

void CameraEffects::expose(cv::Mat* image) {
  const SensorEffects& e = effects_;
  const bool noisy = !normal_.empty();
  const float scale = static_cast<float>(e.brightness * gain_ / 32768.0);
  const float offset = static_cast<float>(e.offset * gain_);
  const float read2 = static_cast<float>(e.read_noise_sd * e.read_noise_sd);
  const float shot = static_cast<float>(e.shot_noise_gain);
  const size_t row_len = 3 * static_cast<size_t>(image->cols);
  const size_t needed = row_len * image->rows;
  // One contiguous run of the noise table per frame, starting at a seeded place.
  const size_t span = normal_.size() > needed ? normal_.size() - needed : 1;
  const size_t start =
      noisy ? static_cast<size_t>(splitmix64(e.seed * 0x100000001b3ULL + frame_)) % span : 0;
  const bool wraps = noisy && normal_.size() < needed;
  ++frame_;
  std::vector<float>& gains = row_gain_;
  gains.resize(row_len);
  double total = 0.0;
  for (int row = 0; row < image->rows; ++row) {
    uint8_t* p = image->ptr<uint8_t>(row);
    const uint16_t* vig = vignette_.data() + static_cast<size_t>(row) * image->cols;
    for (int col = 0; col < image->cols; ++col)
      gains[3 * col] = gains[3 * col + 1] = gains[3 * col + 2] = scale * vig[col];
    const size_t first = start + row_len * row;
    float row_total = 0.0f;
    if (noisy && !wraps) {
      const float* n = normal_.data() + first;
      for (size_t k = 0; k < row_len; ++k) {
        float value = p[k] * gains[k] + offset;
        value += std::sqrt(read2 + shot * std::max(value, 0.0f)) * n[k];
        value = std::clamp(value + 0.5f, 0.0f, 255.0f);
        p[k] = static_cast<uint8_t>(value);
        row_total += value;
      }
    } else {
      const size_t mask = normal_.size() - 1;
      for (size_t k = 0; k < row_len; ++k) {
        float value = p[k] * gains[k] + offset;
        if (noisy)
          value += std::sqrt(read2 + shot * std::max(value, 0.0f)) * normal_[(first + k) & mask];
        value = std::clamp(value + 0.5f, 0.0f, 255.0f);
        p[k] = static_cast<uint8_t>(value);
        row_total += value;
      }
    }
    total += row_total;
  }
  if (!e.auto_exposure) return;
  const double mean = std::max(1e-3, total / needed / 255.0);
  gain_ = std::clamp(gain_ * std::pow(e.exposure_target / mean, e.exposure_speed),
                     e.exposure_min_gain, e.exposure_max_gain);
}

void CameraEffects::apply(const cv::Mat& ideal, const cv::Mat& depth, const PinholeCamera& camera,
                          const CameraMotion& motion, cv::Mat* out) {
  prepare(camera);
  const cv::Mat* source = &ideal;
  const bool moving = motion.linear.squaredNorm() > 0 || motion.angular.squaredNorm() > 0;
  if (effects_.exposure_time > 0 && moving) {
    motionBlur(ideal, depth, ideal_, motion, &blurred_);
    source = &blurred_;
  }
  if (out->rows != camera.height || out->cols != camera.width || out->type() != CV_8UC3)
    out->create(camera.height, camera.width, CV_8UC3);
  if (!map1_.empty())
    cv::remap(*source, *out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  else if (source->data != out->data)
    source->copyTo(*out);
  if (effects_.blur_sigma > 0.0) cv::GaussianBlur(*out, *out, cv::Size(0, 0), effects_.blur_sigma);
  if (effects_.read_noise_sd > 0 || effects_.shot_noise_gain > 0 || effects_.vignetting > 0 ||
      effects_.brightness != 1.0 || effects_.offset != 0.0 || effects_.auto_exposure)
    expose(out);
}

}  // namespace vision
}  // namespace leader_follower
