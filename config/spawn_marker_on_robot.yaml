# spawn_marker_on_robot: attaches <robot>_marker_front, <robot>_marker_back and (sides: true)
# <robot>_marker_left, <robot>_marker_right through the simulator's /world/attach_object: a
# box of plates with the same marker, so that one face is always within 45 degrees of any
# view (docs/mission.md, "The marker"). The course's two plates: front_x -0.04, back_x -0.05,
# sides false.
robot: leader                # plates go on <robot>_tf/base_footprint unless parent_frame is set
parent_frame: ''             # (string) '' means <robot>_tf/base_footprint
# The plates are the course marker (leader_follower._core.course_marker, defined in
# cpp/include/leader_follower/world/course_marker.hpp); each of these keys, set here,
# overrides one of its facts (the follower's marker_* keys must then match):
#   dictionary      OpenCV predefined dictionary (0 = DICT_4X4_50)
#   marker_id
#   size            (m) side of the black square
#   border_modules  white quiet zone, in modules (size / 6 for 4x4)
#   height          (m) plate centre above the floor
#   front_x         (m) front face (yaw 0) position along the robot's x
#   back_x          (m) back face (yaw pi)
#   sides           (bool) also the left (yaw pi/2) and right (yaw -pi/2) faces
#   side_x, side_y  (m) their position along the robot's x and across it (left +side_y)
service: /world/attach_object
service_timeout: 30.0        # (s, wall time) wait for the service, then fail with a message
stay_up: true                # stay up once attached (a respawning launch would start it again);
                             #   false: exit 0 once attached
