# Issue 22: the live pipeline on another SLAM's 2D pose (localization:=external_2d, the
# testbed's stand-in hector_mapping) beside the same runs on this package's scan matcher:
# tracking_rmse_m within 1.5x of it (per cell, the median over the seeds) over the three
# paths at two altitudes; and on a pose
# from tf alone (the testbed's ground truth, localization:=tf): success.
#   make sweep SPEC=config/sweeps/external_2d.yaml OUT=output/external_2d
base: {mode: live, max_rtf: 1.0, target_speed: 0.4}
grid:
  localization: [scan_matcher, external_2d, tf]
  path: [rectangle, circle, figure8]
  tracker_z: [1.6, 2.7]
seeds: [0, 1, 2, 3]
timeout: 900
