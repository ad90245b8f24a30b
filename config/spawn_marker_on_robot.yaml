# spawn_marker_on_robot: attaches <robot>_marker_front, <robot>_marker_back and (sides: true)
# <robot>_marker_left, <robot>_marker_right through the simulator's /world/attach_object: a
# box of plates with the same marker, so that one face is always within 45 degrees of any
# view (docs/mission.md, "The marker"). The course's two plates: front_x -0.04, back_x -0.05,
# sides false.
robot: leader                # plates go on <robot>_tf/base_footprint unless parent_frame is set
parent_frame: ''             # (string) '' means <robot>_tf/base_footprint
dictionary: 0                # OpenCV predefined dictionary (0 = DICT_4X4_50)
marker_id: 0
size: 0.15                   # (m) side of the black square
border_modules: 2            # white quiet zone, in modules (size / 6 for 4x4): 2 = 0.05 m
height: 0.30                 # (m) plate centre above the floor
front_x: 0.061               # (m) front face (yaw 0) position along the robot's x
back_x: -0.189               # (m) back face (yaw pi)
sides: true                  # also the left (yaw pi/2) and right (yaw -pi/2) faces
side_x: -0.064               # (m) their position along the robot's x
side_y: 0.125                # (m) and across it (left +side_y, right -side_y)
service: /world/attach_object
service_timeout: 30.0        # (s, wall time) wait for the service, then fail with a message
