# The realism sweep's ablation (#37): the areas chosen around the last detection's pixel,
# not around where the camera's motion carried it (~track_motion on in live mode).
target_detector:
  track_motion: false
