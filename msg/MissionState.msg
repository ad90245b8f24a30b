# The leader's tour: the room it drives to now, or the end of the tour.
Header header
string room               # room name; "end" once the tour is over
geometry_msgs/Pose goal   # room pose in the map frame (identity at the end)
bool ended
uint32 room_index         # 0-based index of the room in the waypoint file
uint32 room_count
