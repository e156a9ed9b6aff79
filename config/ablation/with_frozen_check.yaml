# The realism sweep's ablation (#37): the frozen-camera check on (off in live.yaml: in the
# ablation it cost more than it saved, doc/realism.md).
target_detector:
  frozen_images: 4
