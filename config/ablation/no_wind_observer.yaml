# The realism sweep's ablation (#37): no wind observer (the schema's default) instead of
# live.yaml's.
trajectory_follower:
  live:
    wind_observer: 0.0
