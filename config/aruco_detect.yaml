# aruco_detect (nodelet leader_follower/ArucoDetect, node `aruco_detect`): upstream's
# parameters with the course's values; the code's defaults are upstream's (7, 0.14).
dictionary: 0            # (int, default: 7) OpenCV predefined dictionary, 0 = DICT_4X4_50
fiducial_len: 0.15       # (double, default: 0.14) m, side of the black square
ignore_fiducials: ""     # (string, default: "") ids and ranges not reported, e.g. "1,4,8-12"
fiducial_len_override: ""  # (string, default: "") per-id sides, e.g. "1-5: 0.1, 7: 0.2" (m)
publish_images: false    # (bool, default: false) publish /fiducial_images with markers drawn
do_pose_estimation: true # (bool, default: true) publish /fiducial_transforms (needs camera_info)
track_regions: true      # (bool, default: true) search around last frame's markers first
