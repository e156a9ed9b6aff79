# Live tracking: the paper's sections with what changes when the tracker moves.
target_detector:
  selection: expected # acquire by the expected size and shape; then the nearest area
  area_min: 800       # px: the target is ~3400 px at 2.4 m
  area_max: 12000
  max_jump: 100.0     # px between images
  # a look-alike merged with the target (an area of 1.5-4 targets) split in two by its
  # moments, and the last detection carried into each image by the camera's motion: a
  # look-alike crossing 0.5 m from it, 3 paths x seeds 0-4, 0 -> 15 of 15, no identity
  # switch; the realism sweep's other cases within their spread (CHANGELOG.rst)
  track_split: 1.5
  track_motion: true
target_localizer:
  transform: pinhole
  desired_path: above
trajectory_follower:
  mode: live
  search_altitude: 2.7 # m: without the target for search_after s, climb here to see more
  live:
    max_accel: 2.5    # m/s^2, rate limit of the reference velocity (14 deg of tilt: the
                      # figure8 at 0.8 m/s asks 2 m/s^2)
    kp: 3.0           # 1/s on the position error
    kd: 0.2
    target:           # the target filter
      noise: 0.008    # m, sigma of a target estimate (the IMU's attitude noise at 2.4 m, and margin)
      model: acceleration # follows turns, and predicts over a camera's delay
      jerk_psd: 5.0   # m^2/s^5, how hard its acceleration may change
      accel_decay: 0.1 # s: a prediction over a camera's delay decays the acceleration (its
                       # noise amplified least): 400 ms 2/6 -> 4-5/6, 200 ms median -5 %,
                       # the ideal and 1 m/s unchanged, in two sweeps (CHANGELOG.rst)
    vehicle_lag: 0.33 # s, the vehicle's velocity time constant (1/3 s: hector's kp 3), fed forward
    approach_accel: 0.6 # m/s^2: closing speed <= sqrt(2 a |e|), no overshoot
    wind_observer: 4.0 # rad/s: the push of a wind found and taken out (a 3 m/s wind with
                       # 1.5 m/s gusts, 3 paths x 2 seeds: tracking median 0.083 -> 0.043 m)
    coast: 0.3        # s: a 20 Hz camera losing an image in ten, with jitter, goes 0.1 s without an estimate
