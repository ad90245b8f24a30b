# camera (nodelet leader_follower/Camera, node `camera`): renders a robot's RGB camera from
# /world/state, modelled on the TurtleBot3 Waffle's RealSense R200 colour stream.
# docs/vision.md gives the source of each value (datasheet, measurement or assumption).
# world_file, robot, effects and seed are set by launch/vision.launch (and width, height,
# rate when its arguments are given).
# Set per robot by the launch file, not here:
#   world_file (string, required): world file; its map and `appearance:` section are drawn
#   robot (string, default: the node's namespace): the robot carrying the camera
#   frame_id (string, default: <robot>_tf/camera_rgb_optical_frame): the images' frame
#   base_frame (string, default: <robot>_tf/base_footprint): the camera mount's parent in tf
#   effects (bool, default: true): false gives a clean pinhole camera (no distortion, noise,
#     blur, vignetting or exposure control) that publishes every frame at once, on time
#   seed (int, default: 0): seeds the noise, jitter, latency and drops (the world's seed)
# width, height (int, px), rate (double, Hz of sim time, mean frame rate) and hfov (double,
#   rad, horizontal field of view): default the Waffle's R200 (the robot model,
#   leader_follower._core.waffle); set them here to override.
# Lens: plumb_bob [k1, k2, p1, p2, k3], applied in the render and published in camera_info D.
distortion: [-0.08, 0.04, 0.0005, -0.0005, 0.0]  # (list, default: as here)
blur_sigma: 0.0          # (double, default: 0.0) px, Gaussian blur of optics and demosaicing
vignetting: 0.3          # (double, default: 0.3) relative light loss at the image corners
# Motion blur from the robot's own linear and angular velocity over the exposure.
exposure_time: 0.02      # (double, default: 0.02) s
# Exposure: a fixed gain and offset, then auto exposure towards a mean level.
brightness: 1.0          # (double, default: 1.0) gain on the scene
brightness_offset: 0.0   # (double, default: 0.0) grey levels added after the gain
auto_exposure: true      # (bool, default: true)
exposure_target: 0.45    # (double, default: 0.45) mean output level, fraction of 255
exposure_speed: 0.3      # (double, default: 0.3) fraction of the log error corrected a frame
exposure_min_gain: 0.25  # (double, default: 0.25) lowest auto exposure gain
exposure_max_gain: 4.0   # (double, default: 4.0) highest auto exposure gain
# Sensor noise per channel: variance = read_noise_sd^2 + shot_noise_gain * level.
read_noise_sd: 2.0       # (double, default: 2.0) grey levels
shot_noise_gain: 0.06    # (double, default: 0.06) grey levels per electron
# Delivery: images stamped at capture, published after the latency.
latency: 0.03            # (double, default: 0.03) s, mean capture-to-publish delay
latency_sd: 0.003        # (double, default: 0.003) s, its standard deviation
jitter_sd: 0.002         # (double, default: 0.002) s, standard deviation of frame intervals
drop_rate: 0.01          # (double, default: 0.01) fraction of frames lost
