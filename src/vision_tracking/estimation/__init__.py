"""Estimation, ROS-free: the tracker's pose and the target's motion.

- :mod:`.scan_matcher`: 2D lidar scan-to-map matching with failure detection.
- :mod:`.altitude`: barometer + sonar altitude filter.
- :mod:`.attitude`: roll and pitch at a scan's stamp from the IMU history.
- :mod:`.localizer`: the three together, scans synchronised with the IMU: what
  ``scan_matcher`` runs.
- :mod:`.target_filter`: the target's constant-velocity Kalman filter.
"""
