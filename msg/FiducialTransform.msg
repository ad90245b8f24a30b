# Pose of one fiducial in the camera's optical frame (aruco_detect's layout).
int32 fiducial_id
geometry_msgs/Transform transform
float64 image_error
float64 object_error
float64 fiducial_area
