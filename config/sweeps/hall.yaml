# Issue 12: at 2.2 m in the second world (light walls, dark distractors on the floor)
# (24 live runs): make sweep SPEC=config/sweeps/hall.yaml
base: {mode: live, max_rtf: 1.0, tracker_z: 2.2, world: hall}
grid:
  path: [rectangle, circle, figure8]
  target_speed: [0.2, 0.4, 0.6, 0.8]
seeds: [0, 1]
timeout: 900
