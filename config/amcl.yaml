# amcl parameters (private, ~name), one robot each (launch/localization.launch). Names and
# meanings as in ROS amcl; "amcl default" is ROS amcl's own default, used when a key is
# absent. Values here start from the TurtleBot3 navigation package's amcl.launch and are
# tuned for the simulated Waffle (docs/localization.md has the figures). A value of the
# wrong type or out of range stops the node with a message naming the parameter and value.

# --- filter ---
# Particle count bounds of KLD-sampling. amcl defaults 100 and 5000.
min_particles: 500
max_particles: 3000
# KLD-sampling: maximum error between the true and the estimated distribution, and the
# upper standard normal quantile (the quantile itself, as amcl reads it). amcl defaults 0.01
# and 0.99.
kld_err: 0.02
kld_z: 0.99
# Odometry translation (m, along odom x or y) or rotation (rad) before a filter update.
# amcl defaults 0.2 m and pi/6 rad.
update_min_d: 0.1
update_min_a: 0.1
# Filter updates between resamplings. amcl default 2.
resample_interval: 1
# Resample only when the weights have become uneven (effective particle count 1 / sum w^2
# below half the particles); otherwise the weights carry on to the next update. Where the
# laser fixes nothing along the way (a long corridor, an open hall) resampling a nearly flat
# distribution only makes the estimate and the learnt odometry scale wander. amcl default
# false.
selective_resampling: true
# Decay rates of the slow and fast averages of the measurement likelihood; random particles
# are added when the fast one drops below the slow one (augmented MCL; e.g. 0.001 and 0.1).
# 0 and 0: off (amcl default). A kidnapped robot is found with global_localization.
recovery_alpha_slow: 0.0
recovery_alpha_fast: 0.0
# Seconds the published map -> odom is post-dated by (tf lookups up to this long after the
# last scan succeed; the laser runs at 5 Hz). amcl default 0.1 s.
transform_tolerance: 0.5
# Publish map -> odom on tf. amcl default true.
tf_broadcast: true
# Seed of the filter's random draws (an addition: amcl seeds from the clock). Default 0.
seed: 0

# --- initial pose ---
# initial_pose_x, initial_pose_y (m) and initial_pose_a (rad) in the global frame; when none
# is set, the robot's start pose in world_file (the world the simulator runs, set by
# localization.launch). amcl default 0, 0, 0.
# Variances of the initial Gaussian, m^2 and rad^2: the start pose is known to ~0.1 m and
# ~0.1 rad. amcl defaults 0.25, 0.25 and (pi/12)^2.
initial_cov_xx: 0.01
initial_cov_yy: 0.01
initial_cov_aa: 0.01

# --- laser model ---
# likelihood_field (Probabilistic Robotics table 6.3) or beam (table 6.1). amcl default
# likelihood_field.
laser_model_type: likelihood_field
# Beams used per scan, evenly spaced over the scan's 360. amcl default 30.
laser_max_beams: 60
# Range limits in m; -1 uses the scan's range_min and range_max. amcl defaults -1.
laser_min_range: -1.0
laser_max_range: -1.0
# Mixture weights of the hit and random parts (and, beam model only, short and max).
# amcl defaults 0.95, 0.05, 0.1, 0.05.
laser_z_hit: 0.5
laser_z_rand: 0.5
laser_z_short: 0.05
laser_z_max: 0.05
# Standard deviation of the hit part, m (LDS-01 noise 0.01 m, the map's 0.05 m cells, the
# distance looked up at the end point's cell). amcl default 0.2.
laser_sigma_hit: 0.08
# Beam model: rate of the short part, 1/m. amcl default 0.1.
laser_lambda_short: 0.1
# Likelihood field: distances to obstacles are computed up to this far, m. amcl default 2.0.
laser_likelihood_max_dist: 2.0
# An addition to amcl: unknown map cells (-1) are obstacles to both laser models. Not set
# here: the node takes world_file's unknown_is_solid (true in every shipped world, whose laser
# stops at unknown cells, e.g. cluttered_room's furniture), false without a world file (amcl's
# likelihood field takes unknown cells for free space).
# laser_unknown_is_obstacle: true

# An addition to amcl (absent from its files, so they load as before): a max-range return
# (nothing within range) says the beam passed through no obstacle, so the likelihood field
# counts it as a miss for a particle that puts its point at max range inside an obstacle
# (deeper than the surface's cells) or off the map (docs/localization.md, "Max-range
# returns"). amcl's likelihood field skips such returns, so a solid block or the map's solid
# outside only ever pushes the estimate one way (u_turn_loop's corridors, open_hall, the
# office's). Default false (amcl's model).
laser_max_range_free: true

# --- odometry model ---
# diff (differential drive, sample_motion_model_odometry), the only one here. amcl default diff.
odom_model_type: diff
# Noise of the motion model (variances per unit squared): alpha1 rotation from rotation,
# alpha2 rotation from translation, alpha3 translation from translation, alpha4 translation
# from rotation. Small here: the simulated Waffle's odometry errs by its scale factors (which
# odom_scale_sd_* below model), not from one update to the next; sqrt(0.001) is 3 % of each
# turn, sqrt(0.0005) 2 % of each step. alpha4 is larger so that a robot turning in place
# still spreads its particles' positions, as global localization needs to close in on the
# robot (7 mm per 0.1 rad; at 0.0005 localization_kidnapped.test ended 0.25 m off).
# amcl defaults 0.2 each.
odom_alpha1: 0.001
odom_alpha2: 0.001
odom_alpha3: 0.0005
odom_alpha4: 0.005
# An addition to amcl (absent from its files, so they load as before; 0 and 0 is amcl's
# model): standard deviations of the systematic odometry scale errors, translation and
# rotation, that each particle draws a guess of and the filter learns from the scans
# (docs/localization.md, "Odometry scale"). Here the simulated Waffle's drift levels
# (config/worlds/README.md, "Noise": 0.01 and 0.02), the rotation's widened by half so that
# a robot 2-3 standard deviations out still has particles near its true scale. Default 0 and 0.
odom_scale_sd_trans: 0.01
odom_scale_sd_rot: 0.03

# --- frames ---
# Set per robot by localization.launch: odom_frame_id <robot>_tf/odom, base_frame_id
# <robot>_tf/base_footprint. amcl defaults odom and base_link.
global_frame_id: map
