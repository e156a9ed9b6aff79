"""Control, ROS-free: every loop component has ``reset()`` and ``step(t, ...)``.

- :mod:`.pid`: the per-axis PID and the rate limiter both controllers use.
- :mod:`.waypoints`: the paper's point-to-point law over N frames.
- :mod:`.live`: live tracking of a moving target (the target's filter from
  :mod:`vision_tracking.estimation.target_filter`).
- :mod:`.tracker`: the tracker's state machine (capture, follow, hold; paper or live),
  what ``trajectory_follower`` runs.
- :mod:`.paths`, :mod:`.driver`, :mod:`.teleop`: the target's paths and what drives it
  along them (``target_driver``).
"""
