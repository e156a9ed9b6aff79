# The realism sweep's ablation (#37): no coasting through an occlusion (brake after
# live_coast, lost after live_timeout, whether images come or not).
trajectory_follower:
  live_occlusion_coast: 0.0
