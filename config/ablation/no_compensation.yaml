# The realism sweep's ablation (#37): delay compensation off (coast and timeout from an
# estimate's stamp, as before it).
trajectory_follower:
  live:
    compensate: false
