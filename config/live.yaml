# Live tracking: the paper's sections with what changes when the tracker moves.
target_detector:
  selection: expected # acquire by the expected size and shape; then the nearest area
  area_min: 800       # px: the target is ~3400 px at 2.4 m
  area_max: 12000
  max_jump: 100.0     # px between images
target_localizer:
  transform: pinhole
  desired_path: above
trajectory_follower:
  mode: live
  search_altitude: 2.7 # m: without the target for search_after s, climb here to see more
  live_max_accel: 2.5 # m/s^2, rate limit of the reference velocity (14 deg of tilt: the
                      # figure8 at 0.8 m/s asks 2 m/s^2; with 1.5 it tracked at 0.138 m, 0.090 with 2.5)
  live_kp: 3.0        # 1/s on the position error
  live_kd: 0.2
  live_target_noise: 0.008 # m, sigma of a target estimate (4-6 mm measured: the IMU attitude noise at 2.4 m, and margin)
  live_target_model: acceleration # follows turns, and predicts over a camera's delay (CHANGELOG: #37)
  live_target_jerk_psd: 5.0   # m^2/s^5, how hard its acceleration may change
  live_vehicle_lag: 0.33   # s, the vehicle's velocity time constant (1/3 s: hector's kp 3), fed forward
  live_approach_accel: 0.6 # m/s^2: closing speed <= sqrt(2 a |e|), no overshoot
  live_coast: 0.3     # s: a 20 Hz camera losing an image in ten, with jitter, went 0.1 s without an estimate (CHANGELOG: #37)
