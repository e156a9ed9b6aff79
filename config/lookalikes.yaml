# Over config/live.yaml for a target among look-alikes (demo.launch
# overrides:=lookalikes.yaml): an area of 1.5-4 targets (a look-alike merged with it: 1.7-2.0)
# split in two by its moments, and the last detection carried into each image by the
# camera's motion. A look-alike crossing 0.5 m from the target (3 paths x 2 seeds): 0/6 ->
# 6/6, no identity switch (CHANGELOG.rst); not in live.yaml, because with both on a 2 m/s
# target and a 400 ms camera delay went from 3/6 to 0/6 (estimates 0.02-0.08 m off where
# they were 0.006-0.02: not yet understood).
target_detector:
  track_split: 1.5
  track_motion: true
