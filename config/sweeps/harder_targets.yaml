# Faster and harder targets (#36, #37): make sweep SPEC=config/sweeps/harder_targets.yaml
# OUT=output/harder_targets. 30 runs, still air, in lockstep (so uncapped). The target
# brakes into turns at 3 m/s^2 (a fast ground robot), so that on the circle (0.8 m radius)
# it reaches 1.55 m/s at most, and holds the speed it is given (target_lag 0.33: without
# it a 1 m/s target reached 1.8 m/s catching up); the follower with
# config/fast_targets.yaml's limits over live.yaml.
base: {mode: live, max_rtf: 0, lockstep: true, target_accel: 3.0, target_lag: 0.33,
       overrides: fast_targets.yaml}
grid:
  path: [rectangle, circle, figure8, star, random]
  target_speed: [1.0, 2.0, 3.0]
seeds: [0, 1]
timeout: 900
