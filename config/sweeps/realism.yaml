# The unkind testbed (#36): today's live tracker, untuned, in each of the testbed's models
# alone and in a realistic preset of them all at once (the baseline of #37). A case is a
# set of demo.launch args over the base; each case runs on the three paths and two seeds.
# make realism-doc (or make sweep SPEC=config/sweeps/realism.yaml OUT=output/realism);
# 90 runs, at real time (max_rtf 1): runs side by side must not starve each other's nodes.
# lockstep: every case paced alike (a case with a link on is in lockstep anyway: with
# it off the ideal and the models without links ran free, the others not)
base: {mode: live, max_rtf: 1.0, target_speed: 0.6, lockstep: true}
grid:
  path: [rectangle, circle, figure8]
cases:
  ideal: {}
  delay_100ms: {camera_delay: 0.1, camera_jitter: 0.02}
  delay_200ms_drop_10: {camera_delay: 0.2, camera_jitter: 0.02, camera_drop: 0.1}
  delay_400ms: {camera_delay: 0.4, camera_jitter: 0.05}
  drops_bursts: {camera_drop: 0.1, camera_burst_rate: 0.2}
  frozen_camera: {camera_freeze_rate: 0.1}
  lidar_delay_blackouts: {lidar_delay: 0.03, lidar_blackout_rate: 0.1}
  command_delay_50ms: {command_delay: 0.05}
  wind_3_gust_1.5: {wind_speed: 3.0, wind_gust: 1.5}
  # fast targets: the target holds its speed (target_lag: without it a 1 m/s target reached
  # 1.8 m/s catching up), the follower with config/fast_targets.yaml's limits
  speed_1.0: {target_speed: 1.0, target_accel: 3.0, target_lag: 0.33,
              overrides: fast_targets.yaml}
  speed_2.0: {target_speed: 2.0, target_accel: 3.0, target_lag: 0.33,
              overrides: fast_targets.yaml}
  occluders: {world: occluders}
  # #37's "occluded for 2 s under an object": one canopy, about 2 s a lap (rectangle, circle)
  occluded_2s: {world: canopy}
  lookalike_0.5m: {lookalikes: 1, lookalike_distance: 0.5}
  realistic: {camera_delay: 0.1, camera_jitter: 0.05, camera_drop: 0.05,
              camera_burst_rate: 0.05, lidar_delay: 0.02, command_delay: 0.02,
              wind_speed: 1.5, wind_gust: 0.5, target_speed: 0.8, target_accel: 2.0,
              world: occluders, lookalikes: 1, lookalike_distance: 1.0}
seeds: [0, 1]
timeout: 900
