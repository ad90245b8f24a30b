# A flat ArUco marker plate attached to a frame of a robot.
string name               # unique object name, e.g. leader_marker_front
string parent_frame       # frame it is fixed to, e.g. leader_tf/base_footprint
# Plate centre and orientation in parent_frame. Plate frame as OpenCV's marker frame:
# z out of the marker face, y towards the marker's top edge, x to its right.
geometry_msgs/Pose offset
int32 dictionary          # OpenCV predefined dictionary number (0 = DICT_4X4_50)
int32 marker_id
float64 size              # side of the black marker square, m
float64 border            # white border width around the marker, m
