# camera (nodelet leader_follower/Camera, node `camera`): renders a robot's RGB camera from
# /world/state. world_file, robot, width, height and rate are set by launch/vision.launch.
# Set per robot by the launch file, not here:
#   world_file (string, required): world file; its map and `appearance:` section are drawn
#   robot (string, default: the node's namespace): the robot carrying the camera
#   frame_id (string, default: <robot>_tf/camera_rgb_optical_frame): the images' frame
#   base_frame (string, default: <robot>_tf/base_footprint): the camera mount's parent in tf
width: 640               # (int, default: 640) px
height: 480              # (int, default: 480) px
rate: 30.0               # (double, default: 30.0) Hz of sim time between images
hfov: 1.3439             # (double, default: 1.3439) rad, horizontal field of view (R200)
noise_sd: 0.0            # (double, default: 0.0) grey levels, Gaussian pixel noise
blur_sigma: 0.0          # (double, default: 0.0) px, Gaussian blur
brightness: 1.0          # (double, default: 1.0) gain applied to every pixel
brightness_offset: 0.0   # (double, default: 0.0) grey levels added after the gain
