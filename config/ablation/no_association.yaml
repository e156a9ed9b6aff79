# The realism sweep's ablation (#37): while tracking, any area of the acquisition's size
# tolerance may be taken (two look-alikes touching make one such area).
target_detector:
  track_tolerance: 0.0
