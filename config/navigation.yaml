# move_base parameters common to every robot (private, ~name), under move_base's own names
# and namespaces: move_base itself at the top, global_costmap/ and local_costmap/ as in
# costmap_2d, NavfnROS/ for the global planner and DWAPlannerROS/ for the local one (the
# namespace is the planner's name). Per-robot overrides in config/navigation_<robot>.yaml.
# Every key with its default and unit. A value of the wrong type or out of range stops the
# node with a message naming the parameter and the value; a name it does not know, or one it
# accepts without acting on it, gets a warning.

# --- move_base ---
# The planners, by move_base's plugin names: navfn/NavfnROS or global_planner/GlobalPlanner
# (both: the OMPL planner, see docs/nav.md); dwa_local_planner/DWAPlannerROS or
# base_local_planner/TrajectoryPlannerROS (both: the controller). Defaults navfn/NavfnROS
# and base_local_planner/TrajectoryPlannerROS.
base_global_planner: navfn/NavfnROS
base_local_planner: dwa_local_planner/DWAPlannerROS
# Control cycles per second of sim time. Default 10.0 Hz.
controller_frequency: 10.0
# How often the plan is checked against the costmap (and replanned when blocked), and how
# often PLANNING tries again; 0 checks only when the controller is blocked and retries
# every cycle. Default 1.0 Hz.
planner_frequency: 1.0
# Seconds the controller may find no safe command before recovery. Default 5.0 s.
controller_patience: 5.0
# Seconds planning may fail before recovery. Default 5.0 s.
planner_patience: 5.0
# Failed plans before recovery; -1: planner_patience alone decides. Default -1.
max_planning_retries: -1
# Seconds without moving oscillation_distance before recovery (0: never). Default 10.0 s.
oscillation_timeout: 10.0
# Default 0.2 m.
oscillation_distance: 0.2
# conservative_reset keeps the laser obstacles closer than this to the robot, so that
# turning on the spot cannot hit them (move_base's default is 3.0, for a 3.5 m laser that
# would clear almost nothing). Default 1.0 m.
conservative_reset_dist: 1.0
# Recovery as move_base, when recovery_behaviors is not set: conservative_reset,
# rotate_recovery, aggressive_reset, rotate_recovery, each followed by PLANNING again; the
# goal is aborted when none is left. Default true.
recovery_behavior_enabled: true
# Whether the rotate_recovery steps are part of the default list. Default true.
clearing_rotation_allowed: true
# move_base stops its costmaps while idle; here the costmap stays live for the
# cmd_vel_request check, so true only gets a warning. Default false.
shutdown_costmaps: false

# --- costmap (costmap_2d names; one costmap serves planner and controller) ---
global_costmap:
  # Frame of goals, plans and the costmap. Default "map".
  global_frame: map
  # The robot's base frame; default "<namespace>_tf/base_footprint" (e.g.
  # leader_tf/base_footprint), which is what navigation.launch passes.
  # robot_base_frame: leader_tf/base_footprint
  # The navigation map (nav_msgs/OccupancyGrid, latched). Default "/map".
  map_topic: /map
  # A robot pose older than this (sim time) aborts the goal. Default 0.5 s.
  transform_tolerance: 0.5
  # ~global_costmap/costmap is republished when it changed, at most this often. Default 1.0 Hz.
  publish_frequency: 1.0
  # Robot footprint in base_footprint, a list of [x, y] in m (or robot_radius, m, for a
  # round robot). Default: the TurtleBot3 Waffle's, from the robot model, so it is not
  # repeated here; set it only for another robot.
  # footprint: [[x0, y0], [x1, y1], [x2, y2], ...]
  # The footprint keeps this margin from laser obstacles (a laser hit marks the whole 5 cm
  # cell it falls in, so the surface may be anywhere in it; static walls are kept off by
  # NavfnROS/plan_clearance). Default 0.075 m.
  footprint_padding: 0.075
  # Inflation cost falls to 0 beyond this distance from an obstacle (also read as
  # inflation_layer/inflation_radius). Default 1.0 m.
  inflation_radius: 1.0
  # Exponential decay of the inflation cost, 1/m (costmap_2d's formula). Default 3.0.
  cost_scaling_factor: 3.0
  # Map cells of unknown_cost_value (map_server's -1) are unknown. track_unknown_space true
  # keeps them unknown (cost 255, published -1) and never routes the planner or the
  # controller through them: the simulator's unknown_is_solid (true in every world file,
  # its default) treats them as walls. false makes them free space, for a world with
  # unknown_is_solid false. Defaults true and -1.
  track_unknown_space: true
  unknown_cost_value: -1
  # The footprint keeps this margin from the points of the latest scan themselves (exact
  # positions: only the range noise matters). Default 0.02 m.
  scan_padding: 0.02
  # Laser returns farther than this do not mark obstacles. Default 3.0 m.
  obstacle_range: 3.0
  # Laser rays clear obstacles up to this distance. Default 3.5 m.
  raytrace_range: 3.5
  # Every scan clears the laser obstacles under the robot's footprint (costmap_2d's obstacle
  # layer; also read as obstacle_layer/footprint_clearing_enabled). Default true.
  footprint_clearing_enabled: true
  # The laser: LaserScan sources only; topic relative to the robot's namespace. Default: scan.
  # marking: its hits mark obstacles; clearing: its rays clear them. Defaults true.
  observation_sources: scan
  scan: {data_type: LaserScan, topic: scan, marking: true, clearing: true}
local_costmap:
  # ~local_costmap/costmap: the window of the costmap around the robot, for rviz, at most this
  # often (0: not published). Defaults 1.0 Hz, 3.0 m by 3.0 m.
  publish_frequency: 1.0
  width: 3.0
  height: 3.0

# --- global planner (OMPL, see docs/nav.md), under the planner's name ---
NavfnROS:
  # A goal closer to obstacles than plan_clearance is reached by a straight end segment from
  # a clear point at most this far away. Default 0.5 m.
  default_tolerance: 0.5
  # navfn's planning through unknown space; the world treats unknown space as solid, so only
  # false is honoured. Default false.
  allow_unknown: false
  # Distance the robot centre keeps from obstacles on the plan; 0 = the footprint's
  # circumscribed radius + 1.41 cells (0.32 m for the Waffle at 0.05 m), so no heading
  # collides. Default 0.0 m.
  plan_clearance: 0.0
  # Roadmap (OMPL PRM on the static map, built once per map): size and time limit.
  # 0 milestones = RRT-Connect only. Defaults 1000 and 2.0 s.
  roadmap_milestones: 1000
  roadmap_build_time: 2.0
  # Time limit of the roadmap query and of each RRT-Connect attempt. Default 0.2 s.
  max_planning_time: 0.2
  # RRT-Connect attempts (best kept) when laser obstacles block the roadmap. Default 4.
  planning_attempts: 4
  # Spacing of the published plan's points. Default 0.05 m.
  path_resolution: 0.05
  # Weight of the inflation cost when choosing between candidate plans (0: length only).
  # Default 0.5.
  cost_weight: 0.5

# --- local planner (the controller), under the planner's name ---
DWAPlannerROS:
  # Default 0.26 m/s (the Waffle's maximum; larger values are refused; max_vel_trans, when
  # set, caps it too).
  max_vel_x: 0.26
  # Fastest backing out (negative; 0 never backs out), used only when neither the plan's
  # command nor a turn on the spot is clear. Default -0.1 m/s.
  min_vel_x: -0.1
  # Default 1.82 rad/s (the Waffle's maximum; larger values are refused).
  max_vel_theta: 1.82
  # Slowest turn on the spot (DWA's min_vel_theta > 0 sets it too). Default 0.3 rad/s.
  min_in_place_vel_theta: 0.3
  # Default 2.5 m/s^2.
  acc_lim_x: 2.5
  # Default 3.2 rad/s^2.
  acc_lim_theta: 3.2
  # Goal reached within these. Defaults 0.10 m and 0.17 rad.
  xy_goal_tolerance: 0.10
  yaw_goal_tolerance: 0.17
  # Once within xy_goal_tolerance, only turn to the goal's heading. Default true.
  latch_xy_goal_tolerance: true
  # Pure pursuit lookahead = speed * lookahead_time, clamped to [min, max]. Defaults 1.5 s,
  # 0.25 m, 0.6 m.
  lookahead_time: 1.5
  min_lookahead_dist: 0.25
  max_lookahead_dist: 0.6
  # Heading errors larger than this turn on the spot first. Default 0.8 rad.
  rotate_to_heading_angle: 0.8
  # Speed falls linearly within this distance beyond the inscribed radius, down to
  # min_speed_scale * max_vel_x. Defaults 0.4 m and 0.3.
  slowdown_distance: 0.4
  min_speed_scale: 0.3
  # Each command is simulated this far ahead and the footprint swept on the way checked
  # against the costmap (static map and laser obstacles) and the latest scan; a turn on the
  # spot only starts when the footprint swept through the whole turn is clear. Requests on
  # cmd_vel_request are checked over the same horizon. Default 1.0 s.
  sim_time: 1.0
  # When the plan's command is blocked: speeds (min_vel_x..max_vel_x) and turn rates sampled,
  # rolled out for sim_time, the clear one nearest the plan kept. Defaults 5, 9.
  vx_samples: 5
  vth_samples: 9
