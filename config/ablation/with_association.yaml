# The realism sweep's ablation (#37): the tracking size gate on (off in live.yaml: in the
# ablation it did not pay, doc/realism.md).
target_detector:
  track_tolerance: 1.5
