# The realism sweep's ablation (#37): coasting 0.1 s through lost images (the schema's
# default) instead of live.yaml's 0.3 s.
trajectory_follower:
  live:
    coast: 0.1
