# room_service: `rosservice call room_service "<room>"` saves the leader's current pose
# under that name in the waypoint file (atomically; other rooms and their order kept).
# waypoint_file (string, required): the file to write; record_rooms.launch sets it.
robot_frame: leader_tf/base_footprint
map_frame: map
tf_timeout: 1.0              # (s) wait this long for the robot's pose
