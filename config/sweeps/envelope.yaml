# The envelope of issue 12 (make sweep SPEC=config/sweeps/envelope.yaml): 72 live runs.
# Each run at real time (max_rtf 1): runs side by side must not starve each other's nodes.
base: {mode: live, max_rtf: 1.0}
grid:
  path: [rectangle, circle, figure8]
  target_speed: [0.2, 0.4, 0.6, 0.8]
  tracker_z: [1.6, 2.2, 2.7]
seeds: [0, 1]
timeout: 900
