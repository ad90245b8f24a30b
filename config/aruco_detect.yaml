# aruco_detect (nodelet leader_follower/ArucoDetect, node `aruco_detect`): upstream's
# parameters. dictionary (int, OpenCV predefined dictionary) and fiducial_len (double, m,
# side of the black square) default to the course marker's
# (leader_follower._core.course_marker), not upstream's (7, 0.14); set them to override.
ignore_fiducials: ""     # (string, default: "") ids and ranges not reported, e.g. "1,4,8-12"
fiducial_len_override: ""  # (string, default: "") per-id sides, e.g. "1-5: 0.1, 7: 0.2" (m)
publish_images: false    # (bool, default: false) publish /fiducial_images with markers drawn
do_pose_estimation: true # (bool, default: true) publish /fiducial_transforms (needs camera_info)
track_regions: true      # (bool, default: true) search around last frame's markers first
