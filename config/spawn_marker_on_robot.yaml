# spawn_marker_on_robot: attaches <robot>_marker_front and <robot>_marker_back through the
# simulator's /world/attach_object (the course's small-house marker by default).
robot: leader                # plates go on <robot>_tf/base_footprint unless parent_frame is set
parent_frame: ''             # (string) '' means <robot>_tf/base_footprint
dictionary: 0                # OpenCV predefined dictionary (0 = DICT_4X4_50)
marker_id: 0
size: 0.15                   # (m) side of the black square
border_modules: 2            # white quiet zone, in modules (size / 6 for 4x4): 2 = 0.05 m
height: 0.30                 # (m) plate centre above the floor
front_x: -0.04               # (m) front face (yaw 0) position along the robot's x
back_x: -0.05                # (m) back face (yaw pi)
service: /world/attach_object
service_timeout: 30.0        # (s, wall time) wait for the service, then fail with a message
stay_up: true                # stay up once attached (a respawning launch would start it again);
                             #   false: exit 0 once attached
