#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "leader_follower/vision/camera_model.hpp"

namespace leader_follower {
namespace vision {

// What a real camera does to the ideal image, in the order light meets it: motion blur over
// the exposure (from the camera's own motion and each pixel's depth), lens distortion
// (PinholeCamera::distortion), optical blur, vignetting, exposure (a fixed gain, then auto
// exposure), shot and read noise, 8-bit quantisation. Every value off by default.
struct SensorEffects {
  double read_noise_sd = 0.0;    // grey levels, Gaussian, per channel
  double shot_noise_gain = 0.0;  // grey levels per electron: variance = gain * signal
  double blur_sigma = 0.0;       // px, Gaussian (optics)
  double exposure_time = 0.0;    // s, motion blur window centred on the capture time
  double vignetting = 0.0;       // relative light loss at the image corners, 0..1
  double brightness = 1.0;       // fixed gain on the scene before exposure control
  double offset = 0.0;           // grey levels added after the fixed gain
  bool auto_exposure = false;
  double exposure_target = 0.45;  // mean output level as a fraction of 255
  double exposure_speed = 0.3;    // fraction of the log error corrected per frame
  double exposure_min_gain = 0.25, exposure_max_gain = 4.0;
  unsigned seed = 1;
};

// The camera's own velocity in its optical frame (x right, y down, z forward).
struct CameraMotion {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // rad/s
};

// A camera mounted on a body moving with linear (m/s, map) and angular (rad/s, map) velocity
// at body_position: the optical frame's velocity, expressed in the optical frame.
CameraMotion cameraMotion(const Eigen::Isometry3d& camera_in_map,
                          const Eigen::Vector3d& body_position, const Eigen::Vector3d& linear,
                          const Eigen::Vector3d& angular);

// Applies SensorEffects to ideal pinhole renders. Keeps state between frames (the exposure
// gain, the frame count that seeds the noise): one instance per camera stream.
class CameraEffects {
 public:
  explicit CameraEffects(const SensorEffects& effects = SensorEffects());

  const SensorEffects& effects() const { return effects_; }
  bool active() const;

  // The undistorted camera to render for `camera` (same focal lengths; larger, so that every
  // output pixel's undistorted ray falls inside it). `camera` itself when there is no
  // distortion.
  PinholeCamera idealCamera(const PinholeCamera& camera);

  // ideal: CV_8UC3 rendered with idealCamera(camera); depth: its CV_32F optical z (inf: none).
  // Writes `camera`'s image into out (CV_8UC3, reallocated unless of that size).
  void apply(const cv::Mat& ideal, const cv::Mat& depth, const PinholeCamera& camera,
             const CameraMotion& motion, cv::Mat* out);

  double exposureGain() const { return gain_; }
  void reset();

 private:
  void prepare(const PinholeCamera& camera);
  double flow(const cv::Mat& depth, const PinholeCamera& ideal_camera, const CameraMotion& motion);
  void motionBlur(const cv::Mat& ideal, const cv::Mat& depth, const PinholeCamera& ideal_camera,
                  const CameraMotion& motion, cv::Mat* out);
  void expose(cv::Mat* image);

  SensorEffects effects_;
  PinholeCamera prepared_for_, ideal_;
  bool prepared_ = false;
  cv::Mat map1_, map2_;             // output pixel -> ideal pixel (cv::remap, fixed point)
  std::vector<uint16_t> vignette_;  // per output pixel, gain * 2^15
  std::vector<float> normal_;       // N(0, 1) samples, seeded
  cv::Mat blurred_, flow_u_;        // scratch, kept between frames
  std::vector<float> prefix_, row_gain_;
  double gain_ = 1.0;
  uint64_t frame_ = 0;
};

}  // namespace vision
}  // namespace leader_follower
