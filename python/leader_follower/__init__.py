"""leader_follower: one robot follows another by sight (ROS 1)."""
