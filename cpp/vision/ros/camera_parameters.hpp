#pragma once

#include <ros/node_handle.h>

#include <string>

#include "leader_follower/vision/camera_effects.hpp"
#include "leader_follower/vision/camera_model.hpp"
#include "leader_follower/vision/frame_schedule.hpp"

namespace leader_follower {
namespace vision {

// The camera nodelet's private parameters (config/camera.yaml documents each one).
struct CameraParameters {
  std::string world_file;
  PinholeCamera camera;  // with the distortion when the effects are on
  SensorEffects effects;
  FrameTiming timing;
  bool effects_on = true;
};

// Reads and checks them; `effects: false` gives a clean pinhole camera delivering each frame
// at once. Throws std::runtime_error with one line naming the parameter and its value.
CameraParameters readCameraParameters(const ros::NodeHandle& pnh);

}  // namespace vision
}  // namespace leader_follower
