# run_trials --sweep: the follower's following_distance on both worlds, two seeds each.
# Schema: docs/evaluation.md (Sweeps).
worlds: [quick_test, small_house]
tours: [world]
seeds: [1, 2]
parameters:
  following_distance: [0.6, 0.8, 1.0]
launch_args:
  record: false
