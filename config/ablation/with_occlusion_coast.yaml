# The realism sweep's ablation (#37): coasting through an occlusion on (off in live.yaml:
# in the ablation it cost more than it saved, doc/realism.md).
trajectory_follower:
  live:
    occlusion_coast: 2.5
