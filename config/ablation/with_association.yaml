# The realism sweep's ablation (#37): the tracking size gate on (off in live.yaml: a
# target half hidden, or cut by the image's border, is lost rather than followed by its
# visible part's centroid; doc/realism.md).
target_detector:
  track_tolerance: 1.5
