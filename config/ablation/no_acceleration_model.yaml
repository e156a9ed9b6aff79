# The realism sweep's ablation (#37): the target filter's constant-velocity model (as
# before it) instead of constant acceleration.
trajectory_follower:
  live:
    target:
      model: velocity
