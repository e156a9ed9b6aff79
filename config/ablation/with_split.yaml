# The realism sweep's ablation (#37): a merged area of the target and a look-alike taken by
# its part around the last detection (a mean shift), not its whole centroid (off in
# live.yaml: doc/realism.md).
target_detector:
  track_split: 1.3
