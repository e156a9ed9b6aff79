# target_driver: the target's path (the paper's rectangle at constant speed).
path: rectangle       # rectangle | circle | figure8 | waypoints | teleop
center: [-2.4, -0.2]  # m, world
size: [2.0, 1.6]      # m, rectangle / figure8 extents
radius: 0.8           # m, circle
waypoints_file: ''    # YAML {waypoints: [[x, y], ...], closed: bool}
speed: 0.3            # m/s
altitude: 0.3         # m
repeats: 1            # laps
start_delay: 2.0      # s of sim time before moving
kp: 3.0               # 1/s, position gain around the moving reference
vehicle_lag: 0.0      # s, the velocity loop's time constant fed forward (0.33 = hector's kp 3:
                      # the target keeps to its path within 5 cm; 0: it catches up after
                      # each corner, ~25% over speed, as the paper's keyboard pilot might)
rate: 50.0            # Hz
