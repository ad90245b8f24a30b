# teleop_key: keyboard driving in the style of turtlebot3_teleop_key (w/x, a/d, space/s).
cmd_vel_topic: /leader/cmd_vel
# max_linear (m/s), max_angular (rad/s): default the Waffle's limits (the robot model,
#   leader_follower._core.waffle); set them here to drive slower.
linear_step: 0.01            # (m/s) per key press
angular_step: 0.1            # (rad/s) per key press
rate: 10.0                   # (Hz, sim time) repeat the command (the simulator stops a
                             #   robot after 0.5 s without one)
