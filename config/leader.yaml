# leader: drives the leader to each room of the waypoint file, in file order.
# Sets /leader_goal = [room, [x, y, z, qx, qy, qz, qw]] before each room and ["end", []]
# after the last; publishes /leader/mission_state (latched). Times are sim time.

# waypoint_file (string, required): the course's waypoint YAML; leader.launch sets it from
# its waypoint_file argument (default config/waypoints/small_house.yaml).
move_base_action: /leader/move_base  # (string) the leader's move_base action
map_frame: map                       # (string) frame of the room poses
continue_after_abort: true           # (bool) go on to the next room when one is not reached
retries: 1                           # (int) try a failed room again this many times first
goal_timeout: 600.0                  # (s) cancel a room not reached in this time; 0: no limit
server_timeout: 60.0                 # (s) wait this long for the move_base action server
start_delay: 2.0                     # (s) pause before the first room (the follower settles)
base_frame: leader_tf/base_footprint # (string) the leader's base frame in tf
follower_frame: ''                   # (string) after start_delay, wait until this frame (in tf,
                                     #   map_frame) is start_distance away; '': no wait.
                                     #   leader.launch sets it with wait_for_follower
start_distance: 1.2                  # (m) the follower is close enough to start the tour
start_timeout: 60.0                  # (s) start anyway after this wait, with a warning;
                                     #   0: no limit
exit_when_done: false                # (bool) exit after the tour instead of keeping the
                                     #   latched end state available
