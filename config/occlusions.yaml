# Over config/live.yaml for a target that passes under things (demo.launch
# overrides:=occlusions.yaml): while images come without the target, follow its prediction
# for 2.5 s, and beyond 0.5 s predict it as a turn at constant speed (half the turn rate
# fitted to its last 0.75 s) rather than carry its acceleration on. In the occluders world
# (0.6 m/s, 3 paths x 2 seeds) tracking_rmse_m median 0.83 -> 0.43 m, the tracker back on
# the target 1.6-5.7 s after it comes out (doc/realism.md); not in live.yaml, because
# without occluders it did not pay: with a look-alike 0.80 against 0.67, with lidar
# blackouts 0.144 against 0.116 (CHANGELOG.rst).
trajectory_follower:
  live:
    occlusion_coast: 2.5 # s: images without the target: its prediction followed this long
    target:
      turn_after: 0.5 # s: a prediction further ahead is a turn at constant speed
