# Live tracking: the paper's sections with what changes when the tracker moves.
target_detector:
  level: 0.5
  connectivity: 8
  rank: 2             # (only before camera_info and a pose have come)
  min_area: 1
  selection: expected # acquire by the expected size and shape; then the nearest area
  target_area: 0.254  # m², the target's dark area from above (3200 px at 2.4 m, fx 268.5)
  size_tolerance: 2.0 # a candidate within 2x of the expected area
  max_aspect: 3.0     # and at most 3x as long as wide (not a wall's edge)
  target_height: 0.335 # m, the target's visible top (its rotors; it flies at 0.3)
  area_min: 800       # px: the target is ~3400 px at 2.4 m
  area_max: 12000
  max_jump: 100.0     # px between images
  reacquire_after: 10 # images without the target, then the gate is lifted
target_localizer:
  transform: pinhole
  tf_scale: 32.0
  tf_resolution: 3780.0
  target_height: 0.335 # m, the target's visible top (its rotors; it flies at 0.3)
  desired_path: above
  map_frame: map
  tf_timeout: 0.2
  max_path_length: 5000
  path_every: 10      # publish desired_path every n detections
trajectory_follower:
  mode: live
  rate: 20.0
  altitude: -1.0
  max_accel: 1.5      # m/s^2, rate limit of the command while holding
  search_altitude: 2.7 # m: without the target for search_after s, climb here to see more
  search_after: 1.0   # s
  live_max_accel: 2.5 # m/s^2, rate limit of the reference velocity (14 deg of tilt: the
                      # figure8 at 0.8 m/s asks 2 m/s^2; with 1.5 it tracked at 0.138 m, 0.090 with 2.5)
  kz: 1.0
  kyaw: 1.0
  live_kp: 3.0        # 1/s on the position error
  live_ki: 0.0
  live_kd: 0.2
  live_max_speed: 1.5 # m/s
  live_feedforward: 1.0    # times the target's filtered velocity
  live_target_noise: 0.008 # m, sigma of a target estimate (4-6 mm measured: the IMU attitude noise at 2.4 m, and margin)
  live_target_accel_psd: 0.1  # m^2/s^3, how hard the target may accelerate
  live_target_gate: 0.5    # m, an estimate this far from the prediction restarts the filter
  live_timeout: 0.5 # s without an estimate: target lost, hold
  live_lead: 0.0           # s: aim this far ahead along the target's velocity
  live_vehicle_lag: 0.33   # s, the vehicle's velocity time constant (1/3 s: hector's kp 3), fed forward
  live_velocity_gain: 0.0  # inner loop on the tracker's own velocity from its poses (0: off)
  live_pose_filter: 0.3    # smoothing of that velocity, per pose
  live_approach_accel: 0.6 # m/s^2: closing speed <= sqrt(2 a |e|), no overshoot
  live_offset: [0.0, 0.0]  # m, where it holds relative to the target (a formation: two_trackers.launch)
