# The paper's parameters, one section per node (load this file in the tracker's
# namespace: each section becomes that node's private parameters).
target_detector:
  level: 0.5          # binary threshold (fraction of full scale)
  connectivity: 8     # 4 | 8
  rank: 2             # R: the target is the 2nd largest dark area (the wall is the 1st)
  min_area: 1         # px; the paper's text also calls a minimum size "connectivity"
  selection: rank     # rank (the paper) | nearest (survives a moving tracker)
  area_min: 200       # px, nearest selection only
  area_max: 20000     # px, nearest selection only
  max_jump: 80.0      # px, nearest selection only
  reacquire_after: 10 # images without the target, then max_jump is lifted
target_localizer:
  transform: scale    # scale: Eq. (1) | pinhole: camera_info + tf
  tf_scale: 32.0      # TF_scale: 2.5 cm in the image for 0.8 m real
  tf_resolution: 3780.0   # TF_resolution, px/m (96 dpi)
  target_height: 0.335 # m, the target's visible top (its rotors; it flies at 0.3)
  desired_path: relative   # relative (the paper) | above
  map_frame: map
  tf_timeout: 0.2     # s to wait for tf at a detection's stamp
  max_path_length: 5000
  path_every: 10      # publish desired_path every n detections
trajectory_follower:
  mode: paper         # paper | live
  rate: 20.0          # Hz
  n_frames: 23        # N: frames of the target's lap (the paper's 23)
  capture: driver     # driver (target_state running..done) | duration
  capture_duration: 30.0
  kp: 0.5             # the paper's gains (velocity per metre of error, per axis)
  ki: 0.002
  kd: 0.0005
  tolerant_radius: 0.1   # m
  max_speed: 1.0      # m/s
  altitude: -1.0      # m; < 0: hold the altitude of the first pose
  max_accel: 1.5      # m/s^2, rate limit of the horizontal command
  kz: 1.0
  kyaw: 1.0
