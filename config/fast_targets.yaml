# Over config/live.yaml for targets of 1 m/s and more (demo.launch overrides:=fast_targets.yaml):
# a faster, harder-tilting follower. live.yaml's 1.5 m/s and 2.5 m/s^2 (14 deg) are below what
# a 1 m/s target braking at 3 m/s^2 does: on the star and the random path it was lost
# (tracking_rmse_m 0.18-0.38 m); with these, 10/10 on five paths (doc/realism.md). Slower
# targets keep live.yaml: at 1.6 m and 0.8 m/s this tilts more and tracks a little worse.
trajectory_follower:
  live:
    max_speed: 3.5    # m/s: the PID's and the reference's limit (the command's: twice it)
    max_accel: 4.0    # m/s^2, the reference's rate limit: 22 deg of tilt
