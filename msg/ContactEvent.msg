# One new contact between two bodies, reported when it begins.
Header header
string body_a             # robot name, or "wall"
string body_b             # robot name, or "wall"
geometry_msgs/Point point # contact point in the map frame
