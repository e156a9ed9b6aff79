# The same runs on an idle machine and beside CPU-bound processes (make loaded,
# tools/loaded.py, #36): the sensors' links on (a 200 ms camera delay with drops, and the
# realistic preset), uncapped (max_rtf 0: as fast as the clock's wait allows), seeds 0-2.
base: {mode: live, max_rtf: 0, path: circle, target_speed: 0.6}
cases:
  delay_200ms_drop_10: {camera_delay: 0.2, camera_jitter: 0.02, camera_drop: 0.1}
  realistic: {camera_delay: 0.1, camera_jitter: 0.05, camera_drop: 0.05,
              camera_burst_rate: 0.05, lidar_delay: 0.02, command_delay: 0.02,
              wind_speed: 1.5, wind_gust: 0.5, target_speed: 0.8, target_accel: 2.0,
              world: occluders, lookalikes: 1, lookalike_distance: 1.0}
seeds: [0, 1, 2]
timeout: 900
