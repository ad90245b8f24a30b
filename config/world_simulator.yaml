# world_simulator parameters (private, ~name). Every key with its default and unit.

# World file (config/worlds/*.yaml, schema in config/worlds/README.md). Required.
world_file: $(find leader_follower)/config/worlds/small_house.yaml
# Sim seconds per wall second: 1 = real time, 10 = ten times faster, 0 = as fast as
# possible (world.launch and mission.launch also take max). The physics tick is fixed (the
# world file's physics.rate, default 100 Hz) and does not depend on this. Default 1.0.
real_time_factor: 1.0
# Seed of every random model (odometry drift, laser noise, localization noise); the same
# world, seed and command sequence give a bit-identical trajectory. Integer >= 0. Default 0.
seed: 0
# Rate of odom, ground_truth, tf (map->odom->base_footprint) and /world/state, Hz of sim
# time; rounded to a whole number of physics ticks. Default 50.0.
publish_rate: 50.0
# Rate of /clock, Hz of sim time, rounded to whole ticks; in lockstep /clock also goes out
# at every tick a participant is due, so no participant's timer is coarsened. A node outside
# lockstep sees sim time advance in steps of 1 / clock_rate. Default 10.0.
clock_rate: 10.0
# Localization stand-in: 0 gives the exact map->odom (like fake_localization); > 0 adds
# white Gaussian noise of this standard deviation to each published map->odom.
# Default 0.0 m and 0.0 rad.
localization_noise_xy: 0.0
localization_noise_yaw: 0.0
# Publish map -> <robot>_tf/odom from ground truth (plus the noise above). false when a
# localization node (amcl, launch/localization.launch) publishes it. Default true.
publish_map_to_odom: true
# Start paused (step with /world/step, run with /world/unpause). Default false.
paused: false
# Lockstep (docs/world.md, "Lockstep"): the world advances only when the participants of
# /world/lockstep are done with the last sensor data and with their ticks due. Default true;
# without participants it runs free.
lockstep: true
# Wall s one wait may last before the world goes on without the participants still holding
# it (each such timeout is logged and counted in ~lockstep_timeouts). > 0. Default 5.0.
lockstep_timeout: 5.0
# Participants (names, space-separated) the world waits for, at its first tick, before it
# starts; wall s it waits for them at most. Defaults "" and 60.0.
lockstep_expect: ""
lockstep_startup_timeout: 60.0
