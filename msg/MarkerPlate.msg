# A flat ArUco marker plate attached to a frame of a robot.
string name               # unique object name, e.g. leader_marker_front
string parent_frame       # frame it is fixed to, e.g. leader_tf/base_footprint
geometry_msgs/Pose offset # plate centre in parent_frame; plate z axis = out of the marker face
int32 dictionary          # OpenCV predefined dictionary number (0 = DICT_4X4_50)
int32 marker_id
float64 size              # side of the black marker square, m
float64 border            # white border width around the marker, m
