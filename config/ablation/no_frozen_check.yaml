# The realism sweep's ablation (#37): a frozen camera's repeated images are detected as
# if new.
target_detector:
  frozen_images: 0
