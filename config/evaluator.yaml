# Parameters of the evaluator node (python/scripts/evaluator); every key optional.
# Times are sim time. Load with <rosparam file="$(find leader_follower)/config/evaluator.yaml"/>
# inside the node; an unknown key or a bad value stops the node with exit status 2.

# Robot names: topics /<leader>/ground_truth, /<leader>/mission_state,
# /<follower>/ground_truth, /<follower>/mode. Default leader, follower.
leader: leader
follower: follower

# ArUco id of the leader's marker; a message on /fiducial_transforms containing it is a
# detection. Default: the marker layout's (cpp/include/leader_follower/world/course_marker.hpp,
# id 0).
# fiducial_id: 0

# Follower-leader distance band counted as "within target", [low, high] in m.
# Default [0.5, 1.5].
target_band: [0.5, 1.5]

# A gap between two detections longer than this is a track loss, s. Default 1.0.
loss_timeout: 1.0

# The leader has reached a room when its ground truth comes this close to the room's
# goal while it is the current goal, m. Default 0.4.
room_tolerance: 0.4

# The leader "moves" (for the distance while moving) above this speed, m/s. Default 0.05.
moving_speed: 0.05

# Grid on which the distance is sampled for its statistics, s. Default 0.1.
sample_period: 0.1

# Contacts of the same two bodies closer together than this count as one collision, s.
# Default 0.5.
contact_merge: 0.5

# Outcomes and exit statuses: succeeded 0, failed 1, time_limit 2, interrupted 3, error 4.
# The run ends with outcome time_limit after this long, s. Default 900.
time_limit: 900.0

# The mission is over once the leader's tour has ended and the follower has been in mode
# "stopped" for this long, s. Default 1.0. It is then judged: succeeded when every room
# was reached, the final distance is at most final_distance_limit and there was no
# collision; failed otherwise, metrics.json and the summary naming each failed criterion.
settle_time: 1.0

# Largest follower-leader distance at the end of a successful mission, m. Default 1.0.
final_distance_limit: 1.0

# Nodes that must stay up during the run; one that dies (down for more than
# respawn_grace wall seconds), or is not up within startup_timeout wall seconds of the
# evaluator's start, ends the run with outcome error naming it. A node respawned by
# roslaunch within respawn_grace counts as restarted, not dead. The follower may exit once
# it is in mode "stopped". Default: none (mission.launch lists the mission's nodes).
watch_nodes: []
startup_timeout: 60.0
respawn_grace: 15.0

# Sim time that does not advance for this many wall seconds (the simulator is paused,
# stalled or dead) ends the run with outcome error. Default 90 (longer than
# lockstep_startup_timeout, the simulator's wait for the nodes to join at the start).
stall_timeout: 90.0

# A robot's ground truth that jumps farther than this (plus 1 m/s x the time between two
# samples) was moved by /world/reset or /world/set_robot_pose: the run ends with outcome
# error naming the jump (it is not a mission that can be judged), m. Default 0.5.
teleport_distance: 0.5

# The run's world file and waypoint file, checked before the run with the simulator's and
# the leader's loaders: a file they cannot use ends the run at once with outcome error, the
# loader's message (file, key or room, field, value) in metrics.json's errors. '' = not
# checked. mission.launch gives both. Default ''.
world_file: ''
waypoint_file: ''

# Folder for metrics.json and summary.txt (created if missing; relative to the node's
# working directory, which roslaunch sets to ROS_HOME). Default ".".
output_dir: .

# Exit (and so end a launch in which the node is required="true") when the run is over.
# false: stay up with the latched /evaluation/summary (for rostests). Default true.
exit_when_done: true

# Publish /evaluation/markers (rooms, leader goal, track losses, collisions). Default true.
publish_markers: true
