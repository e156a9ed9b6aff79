# The realism sweep's ablation (#37): no coasting through an occlusion (live.yaml follows
# the prediction 2.5 s, a turn beyond 0.5 s): the tracker brakes 0.3 s after the target
# went under and holds where it is.
trajectory_follower:
  live:
    occlusion_coast: 0.0
    target:
      turn_after: 0.0
