# Overrides of config/navigation.yaml for the follower: the Waffle's full speed, faster than
# the leader. Same units.
# The follower re-sends goals several times a second: check the plan twice a second.
# Default here 2.0 Hz (navigation.yaml: 1.0).
planner_frequency: 2.0
DWAPlannerROS:
  # Default here 0.26 m/s.
  max_vel_x: 0.26
  # Default here 1.82 rad/s.
  max_vel_theta: 1.82
  # The follower catches up through doorways and along furniture: speed falls only within
  # 0.2 m beyond the inscribed radius, to half; each command's footprint rollout still keeps
  # it clear. Default here 0.2 m and 0.5 (navigation.yaml: 0.4 and 0.3).
  slowdown_distance: 0.2
  min_speed_scale: 0.5
