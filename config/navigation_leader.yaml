# Overrides of config/navigation.yaml for the leader: slower than the follower, so that the
# follower can keep up (the course wanted this and could not get it). Same units.
DWAPlannerROS:
  # Default here 0.18 m/s (navigation.yaml: 0.26).
  max_vel_x: 0.18
  # Default here 1.2 rad/s (navigation.yaml: 1.82).
  max_vel_theta: 1.2
