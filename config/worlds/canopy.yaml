# The indoor world (indoor.yaml) with one occluder over the target's default paths (centre
# (-2.4, -0.2), within 2 x 1.6 m): a canopy over their north side, held by a wall north of
# it, light, high enough for the target (0.3 m) to pass under and low enough for the
# tracker (1.6-2.7 m) to pass over (#37's "occluded for 2 s under an object"; the
# occluders world hides it twice in a row, 3.2-4.7 s of a run). At 0.6 m/s the target is
# under it for about 2 s on the rectangle (its north edge) and on the circle (its top),
# 0.5 s at each of the figure 8's two tops. The camera cannot see through it. Nothing
# stands where the target's body (0.79 m square) goes on the rectangle, circle, figure 8
# or star, nor on its way from its start (test/unit/test_detector.py).
name: canopy
ground:
  size: [40.0, 40.0]
  color: [0.86, 0.84, 0.8]
boxes:
- name: wall_south
  center: [-1.0, -2.3, 1.5]
  size: [16.4, 0.2, 3.0]
  yaw: 0.0
  color: [0.3, 0.3, 0.34]
- name: wall_north
  center: [-1.0, 7.9, 1.5]
  size: [16.4, 0.2, 3.0]
  yaw: 0.0
  color: [0.3, 0.3, 0.34]
- name: wall_west
  center: [-9.1, 2.8, 1.5]
  size: [0.2, 10.0, 3.0]
  yaw: 0.0
  color: [0.3, 0.3, 0.34]
- name: wall_east
  center: [7.1, 2.8, 1.5]
  size: [0.2, 10.0, 3.0]
  yaw: 0.0
  color: [0.3, 0.3, 0.34]
- name: partition_a
  center: [-6.5, 3.7, 1.5]
  size: [5.0, 0.15, 3.0]
  yaw: 0.0
  color: [0.78, 0.76, 0.72]
- name: partition_b
  center: [0.25, 3.7, 1.5]
  size: [3.5, 0.15, 3.0]
  yaw: 0.0
  color: [0.78, 0.76, 0.72]
- name: partition_c
  center: [2.0, 5.75, 1.5]
  size: [0.15, 4.1, 3.0]
  yaw: 0.0
  color: [0.78, 0.76, 0.72]
- name: partition_d
  center: [4.5, 1.0, 1.5]
  size: [0.15, 2.4, 3.0]
  yaw: 0.0
  color: [0.78, 0.76, 0.72]
- name: pillar_0
  center: [-6.5, 0.5, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: pillar_1
  center: [-0.2, 1.6, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: pillar_2
  center: [-6.0, -1.2, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: pillar_3
  center: [1.2, -1.0, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: pillar_4
  center: [4.5, -1.0, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: pillar_5
  center: [-3.0, 5.5, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: pillar_6
  center: [5.0, 5.5, 1.5]
  size: [0.35, 0.35, 3.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: table_0
  center: [-7.5, -1.2, 0.375]
  size: [1.6, 0.8, 0.75]
  yaw: 0.0
  color: [0.86, 0.78, 0.62]
- name: table_1
  center: [2.8, 0.2, 0.375]
  size: [1.2, 1.2, 0.75]
  yaw: 0.0
  color: [0.86, 0.78, 0.62]
- name: desk_0
  center: [-6.0, 5.0, 0.375]
  size: [1.8, 0.9, 0.75]
  yaw: 0.0
  color: [0.86, 0.78, 0.62]
- name: shelf_0
  center: [6.6, 2.0, 0.9]
  size: [0.5, 2.0, 1.8]
  yaw: 0.0
  color: [0.88, 0.86, 0.8]
- name: shelf_1
  center: [-8.6, 2.0, 0.9]
  size: [0.5, 1.6, 1.8]
  yaw: 0.0
  color: [0.88, 0.86, 0.8]
- name: cabinet_0
  center: [0.5, 7.3, 0.6]
  size: [2.0, 0.6, 1.2]
  yaw: 0.0
  color: [0.88, 0.86, 0.8]
- name: sofa_0
  center: [4.0, 6.5, 0.4]
  size: [2.2, 0.9, 0.8]
  yaw: 0.0
  color: [0.86, 0.78, 0.62]
- name: occluder_canopy
  center: [-2.4, 0.8, 1.0]
  size: [1.2, 0.9, 0.08]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
- name: occluder_canopy_wall
  center: [-2.4, 1.29, 0.5]
  size: [1.2, 0.08, 1.0]
  yaw: 0.0
  color: [0.8, 0.8, 0.78]
