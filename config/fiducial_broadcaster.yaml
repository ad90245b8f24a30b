# fiducial_broadcaster: /fiducial_transforms -> tf camera_rgb_optical_frame -> fiducial_marker,
# stamped with the image's stamp (never now()).
# marker_id: 0               # id published as child_frame (default: the marker layout's,
                             #   course_marker.hpp); -1: the first detection of any id
child_frame: fiducial_marker # the course's frame name
per_id_frames: true          # also publish fiducial_<id> for every detection
camera_frame: follower_tf/camera_rgb_optical_frame  # parent when the message has no frame_id
map_frame: map
max_distance: 20.0           # (m) a detection farther from the camera is dropped with a warning
report_rate: 1.0             # (Hz, sim time) log map -> child_frame and publish
                             #   ~marker_in_map (PoseStamped); 0 disables
