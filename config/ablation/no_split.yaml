# The realism sweep's ablation (#37): a merged area of the target and a look-alike taken by
# its whole centroid, not split in two by its moments (~track_split 1.5 in live.yaml).
target_detector:
  track_split: 0.0
