# scan_matcher parameters (private). Units SI.
map_frame: map
# base_frame: defaults to <ns>/base_link
baro_noise: 0.1            # m, barometer white noise sigma
sonar_noise: 0.01          # m, sonar sigma (it is fused when within range and gate)
altitude_q: 0.001          # m^2/s, random walk of the altitude in the filter
trajectory_every: 10       # publish trajectory every n scans
max_trajectory: 5000       # poses kept (the oldest go first)
trajectory_min_distance: 0.02  # m between kept poses
# matcher
min_points: 80             # valid returns needed to match (fewer: localization lost)
max_iterations: 4          # correspondence look-ups per scan
inner_iterations: 3        # Gauss-Newton steps per look-up
max_correspondence: 0.30   # m, nearest-neighbour gate at the first look-up
min_correspondence: 0.08   # m, gate afterwards
huber: 0.02                # m, Huber kernel width
min_inlier_ratio: 0.35     # of valid points with a correspondence
max_rms: 0.05              # m, residual RMS above which the match fails
degeneracy_threshold: 0.01 # min eigenvalue of the translation information per point
map_resolution: 0.03       # m, spacing of map points
keyframe_distance: 0.25    # m, map update after moving this far
keyframe_angle: 0.25       # rad, or turning this much
normal_window: 5           # points each side for normals
normal_max_spread: 0.6     # m
normal_max_thickness: 0.015  # m
max_jump: 0.3              # m, a recovery moving the pose more than this is reported
beam_step: 1               # use every n-th beam
