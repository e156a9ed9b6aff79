# The realism sweep's ablation (#37): a merged pair no longer split, and the last detection
# no longer carried by the camera's motion (both on in live.yaml: a look-alike crossing
# 0.5 m from the target, 3 paths x 2 seeds, 6/6 with them, 0/6 without).
target_detector:
  track_split: 0.0
  track_motion: false
