# Ground-truth state of one robot in the map frame.
string name
geometry_msgs/Pose pose
geometry_msgs/Twist twist
