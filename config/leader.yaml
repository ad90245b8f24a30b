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
exit_when_done: false                # (bool) exit after the tour instead of keeping the
                                     #   latched end state available
