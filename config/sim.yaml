# sim_bridge parameters (private, ~): only what differs from the schema's defaults
# (doc/testbed.md has them all). world_file: the launch file gives it.
lidar:                     # Hokuyo UTM-30LX, <ns>/laser0_frame
  rpy: [3.14159265, 0.0, 0.0]   # mounted upside down, as in hector's model
quadrotor: {}              # overrides of the vehicle model (mass, gains, limits; doc/testbed.md)
