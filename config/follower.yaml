# follower: follows the leader's ArUco marker (modes detect_follow, rotate_search, explore,
# stopped; see docs/mission.md). Distances in m between robot centres, times in s sim time.
following_distance: 0.8      # goal on the leader's trail, this far (along it) short of the leader
stop_distance: 0.65          # closer than this: cancel the goal and stand still (nearer
                             #   than ~0.69 m the leader's back face leaves the image's top)
backoff_distance: 0.6        # closer than this: back away at backoff_speed
backoff_speed: 0.1           # (m/s)
min_backoff_clearance: 0.15  # back away only with this much laser-free room behind the robot
min_turn_clearance: 0.28     # until a scan gives the swept room per side (clearance.turn_room):
                             #   turn in place only with no laser return closer to the centre
                             #   (Waffle circumscribed radius 0.25)
freshness: 0.3               # a detection whose image stamp is older than this is lost
startup_grace: 3.0           # wait this long for the first detection before searching
lost_timeout: 4.0            # detect_follow's limit without a detection: then rotate_search
predict_limit: 1.5           # after a loss, follow the tracker's prediction this long, then
                             #   drive along the trail to where the leader was last seen
near_wait: 0.0               # then a leader lost near (turning, marker edge-on) is waited for
tracker_gate: 0.5            # a detection farther than this (+ max_leader_speed * dt) from the
max_leader_speed: 0.35       #   prediction is an outlier; (m/s) the tracker's speed bound
crumb_spacing: 0.15          # breadcrumbs of the leader's trail at least this far apart
trail_reach: 0.35            # crumbs the follower came this close to are done
trail_shortcut: 0.9          # and crumbs this close whose way along the trail is over 3x
                             #   longer (the leader turned back past the follower)
lookahead: 2.0               # the goal at most this far along the trail from the follower
line_of_sight_clearance: 0.25  # marker in sight and the straight way to the goal this clear on
                             #   the map: the goal on the line of sight, not the trail; 0: off
speed_lead: 0.75             # (s) a leader in sight: the goal is following_distance short of
                             #   where it will be this long from now (and the trail's goal
                             #   this x its speed closer, at least stop_distance + displacement)
view_limit: 0.45             # (rad) leader this far off the camera axis (half FOV 0.67) and
view_turn_distance: 1.6      #   within this distance: stop and turn towards it
view_turn_pause: 2.0         # after such a turn, none for this long (no turn/drive livelock)
face_tolerance: 0.2          # (rad) standing still: face the leader to within this
turn_gain: 1.5               # (1/s) turn rate per rad of bearing error
max_turn_speed: 1.2          # (rad/s) at most 1.82 (the Waffle)
goal_displacement: 0.1       # no new goal when it moved less than this (and the heading
goal_heading_change: 0.35    #   less than this, rad) since the goal sent last
min_goal_interval: 0.5       # at least this long between two goals to move_base
search_speed: 0.9            # (rad/s) rotate&search turn rate, at most 1.82 (the Waffle)
search_angle: 3.1416         # (rad) turn this far (half a turn: past the side the leader
                             #   was heading to, where it went), then explore towards
                             #   /leader_goal while looking
explore_timeout: 60.0        # explore's limit: then rotate_search again
catch_up_distance: 0.9       # after the leader's tour: this close to the leader ends the run
                             #   (>= following_distance + goal_displacement); 0.1 m under
                             #   the 1.0 m the mission must end within, for the error of
                             #   the marker-based estimate of the leader's centre
end_timeout: 60.0            # after the leader's tour: stop anyway after this long
give_way_distance: 1.5       # give way (back along the follower's own trail, facing the
                             #   leader) to a leader this near that is on its way; 0: never
give_way_approach_speed: 0.08  # (m/s) on its way: the leader comes towards the follower this
give_way_lateral: 0.7        #   fast, the follower within this of the leader's line, or
give_way_stuck_time: 5.0     #   the leader, with a goal farther than give_way_goal_far, has
give_way_stuck_motion: 0.3   #   moved less than give_way_stuck_motion for this long (its
give_way_goal_far: 1.0       #   move_base finds no way past the follower)
give_way_speed: 0.15         # (m/s) backing along the own trail, or aside with none yet
                             #   (rear clearance checked)
give_way_max_back: 3.0       # at most this far back per episode, then stand facing the leader
give_way_hold: 1.5           # the leader off the way this long ends the episode
give_way_timeout: 30.0       # an episode's limit, and the pause before the next one
give_way_margin: 0.3         # during an episode the leader is on the way up to this farther
                             #   (distance and lateral): no episodes starting on noise
give_way_watch: 3.0          # after an episode, turn towards the leader going by this long,
                             #   facing where it drives on while the marker is lost this long
                             #   (at most lost_timeout)
heading_source: marker       # 'marker' (marker pose + attachment) or 'tf' (look up
                             #   leader_frame in tf: ground truth, for comparison only)
leader_frame: leader_tf/base_link       # used only with heading_source tf
map_frame: map
base_frame: follower_tf/base_footprint
marker_frame: fiducial_marker           # child frame from fiducial_broadcaster
move_base_action: /follower/move_base
robot: follower              # the follower's namespace: /<robot>/mode, /<robot>/<cmd_vel_topic>
cmd_vel_topic: cmd_vel_request  # the follower's own velocity commands (relative: /<robot>/...);
                               # move_base checks them against the footprint, then forwards
                               # them to cmd_vel
rate: 10.0                   # (Hz, sim time) state machine ticks
scan_topic: /follower/scan   # laser for the turn/back-off clearance checks; '' disables them
map_topic: /map              # the map: explore's first goal is kept in its free space; '' off
server_timeout: 30.0         # wait this long for move_base at start (then goals wait)
leader: leader               # the robot that carries the marker
# marker_height, marker_front_x, marker_back_x, marker_sides, marker_side_x, marker_side_y
#   (m, bool): where the marker's faces sit on the leader's base_footprint; default the course
#   marker's (leader_follower._core.course_marker), as spawn_marker_on_robot attaches it. Set
#   them only together with its height, front_x, back_x, sides, side_x, side_y.
goal_timeout: 60.0           # (s, sim time) a move_base goal still active after this long is
                             #   cancelled and counts as failed (the machine sends another or
                             #   changes mode); 0: no limit
silence_timeout: 5.0         # (s, sim time) no status listing the goal and no feedback from
                             #   move_base for this long: the same; 0: no limit
exit_when_stopped: true      # exit once stopped; false (follower.launch with respawn): stay up
                             #   stopped, as a respawning launch would start it again
