# Issue 12: paper mode with the pinhole transform at the three altitudes (3 runs):
# make sweep SPEC=config/sweeps/paper_pinhole.yaml
base: {mode: paper, transform: pinhole, max_rtf: 1.0}
grid:
  tracker_z: [1.6, 2.2, 2.7]
seeds: [0]
timeout: 900
