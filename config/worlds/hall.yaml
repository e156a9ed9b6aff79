# A second layout: an open hall with a long corridor along its north side, light walls,
# and dark things on the floor that the detector must not lock onto (a dark rug larger
# than the target, a dark box about its size but solid, a dark mat under the corridor).
# Same outer extents as indoor.yaml (the follower's default geofence holds), so the
# target's paths around (-2.4, -0.2) run in the hall. World frame (REP-103), metres.
# Pillars and partitions are full height so that the 2D lidar sees structure everywhere.
name: hall
ground:
  size: [40.0, 40.0]
  color: [0.86, 0.84, 0.8]
boxes:
- {name: wall_south, center: [-1.0, -2.3, 1.5], size: [16.4, 0.2, 3.0], yaw: 0.0, color: [0.75, 0.74, 0.7]}
- {name: wall_north, center: [-1.0, 7.9, 1.5], size: [16.4, 0.2, 3.0], yaw: 0.0, color: [0.75, 0.74, 0.7]}
- {name: wall_west, center: [-9.1, 2.8, 1.5], size: [0.2, 10.0, 3.0], yaw: 0.0, color: [0.75, 0.74, 0.7]}
- {name: wall_east, center: [7.1, 2.8, 1.5], size: [0.2, 10.0, 3.0], yaw: 0.0, color: [0.75, 0.74, 0.7]}
# the corridor: a long partition at y = 5.6 with two doorways
- {name: corridor_wall_a, center: [-5.8, 5.6, 1.5], size: [6.4, 0.15, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
- {name: corridor_wall_b, center: [1.0, 5.6, 1.5], size: [5.2, 0.15, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
- {name: corridor_wall_c, center: [5.9, 5.6, 1.5], size: [2.2, 0.15, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
# the hall: pillars in two rows, a few benches
- {name: pillar_0, center: [-7.0, -0.5, 1.5], size: [0.4, 0.4, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
- {name: pillar_1, center: [-5.6, 2.8, 1.5], size: [0.4, 0.4, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
- {name: pillar_2, center: [0.6, -1.2, 1.5], size: [0.4, 0.4, 3.0], yaw: 0.785, color: [0.8, 0.78, 0.74]}
- {name: pillar_3, center: [1.5, 2.6, 1.5], size: [0.4, 0.4, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
- {name: pillar_4, center: [4.8, 0.4, 1.5], size: [0.4, 0.4, 3.0], yaw: 0.0, color: [0.8, 0.78, 0.74]}
- {name: pillar_5, center: [-2.2, 3.9, 1.5], size: [0.6, 0.3, 3.0], yaw: 0.3, color: [0.8, 0.78, 0.74]}
- {name: bench_0, center: [-6.8, 1.6, 0.25], size: [1.8, 0.5, 0.5], yaw: 0.0, color: [0.7, 0.6, 0.5]}
- {name: bench_1, center: [3.2, -1.6, 0.25], size: [0.5, 1.6, 0.5], yaw: 0.0, color: [0.7, 0.6, 0.5]}
- {name: kiosk_0, center: [5.6, 3.6, 0.6], size: [1.2, 1.2, 1.2], yaw: 0.4, color: [0.72, 0.7, 0.66]}
# dark distractors on the floor
- {name: rug_dark, center: [-4.5, 1.3, 0.002], size: [0.9, 0.9, 0.004], yaw: 0.2, color: [0.08, 0.08, 0.09]}
- {name: box_dark, center: [-0.6, -1.55, 0.15], size: [0.45, 0.45, 0.3], yaw: 0.0, color: [0.1, 0.1, 0.11]}
- {name: mat_dark, center: [-3.0, 6.7, 0.002], size: [2.5, 0.6, 0.004], yaw: 0.0, color: [0.12, 0.12, 0.12]}
