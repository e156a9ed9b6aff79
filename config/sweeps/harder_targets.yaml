# Faster and harder targets (#36), today's live tracker untuned (the baseline of #37):
# make sweep SPEC=config/sweeps/harder_targets.yaml OUT=output/harder_targets. 32 runs, still
# air. The target brakes into turns at 3 m/s^2 (a fast ground robot), so that on the circle
# (0.8 m radius) it reaches 1.5 m/s; at real time (max_rtf 1): runs side by side must not
# starve each other's nodes.
base: {mode: live, max_rtf: 1.0, target_accel: 3.0}
grid:
  path: [circle, figure8, star, random]
  target_speed: [1.0, 2.0]
seeds: [0, 1, 2, 3]
timeout: 900
