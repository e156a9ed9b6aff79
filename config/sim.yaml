# sim_bridge parameters (private, ~). Units SI, frames REP-103/105.
physics_rate: 400.0        # Hz, fixed physics step (>= 240); 400 divides every sensor rate
seed: 0                    # seeds every simulated noise source
renderer: raster           # raster (flat-shaded rasterizer, ~4 ms/frame) | tiny | egl (PyBullet)
max_rtf: 0.0               # cap on the real-time factor; 0 = as fast as possible
duration: 0.0              # s of sim time after which the node exits; 0 = run forever
clock_rate: 50.0          # Hz of /clock (each message is a write to every node)
wait_for: []               # topics ('topic' or 'topic:n') whose nodes must be up before the clock starts
                           # (n live connections for the sim's own topics, /tf_static included)
wait_timeout: 60.0         # s of wall time to wait for them at most
# world_file: defaults to $(find vision_tracking)/config/worlds/indoor.yaml

tracker:
  ns: tracker
  # spawn: x, y, z (m), yaw (rad); default the paper's start (launch arg tracker_x ...)
  sensors: [camera, lidar, baro, sonar, imu]
  ground_truth_tf: false   # world -> tracker/base_link comes from its localization
target:
  ns: target
  # spawn: default [-3.4, -1.0, 0.3, 0.0] (launch args target_x ...)
  sensors: []
  ground_truth_tf: true    # world -> target/base_link from ground truth
vehicles: []               # more: [{ns: tracker2, spawn: [x, y, z, yaw], sensors: [...], ground_truth_tf: false}]

camera:                    # downward camera, <ns>/downward_cam_optical_frame
  rate: 20.0               # Hz
  width: 640               # px
  height: 480              # px
  hfov_deg: 100.0          # horizontal field of view; fx = (width/2) / tan(hfov/2)
  encoding: mono8          # mono8 (hector's L8, rendered grey) | rgb8
  xyz: [0.4, 0.0, 0.0]     # m, in base_link (hector's mount); looks straight down
lidar:                     # Hokuyo UTM-30LX, <ns>/laser0_frame
  rate: 40.0               # Hz
  beams: 1081
  angle_min_deg: -135.0
  angle_max_deg: 135.0
  range_min: 0.1           # m; closer returns are -inf (REP-117)
  range_max: 30.0          # m; no return is +inf
  noise: 0.005             # m, Gaussian sigma
  xyz: [0.0, 0.0, -0.097]  # m, in base_link
  rpy: [3.14159265, 0.0, 0.0]   # mounted upside down, as in hector's model
  threads: 2               # Bullet ray-test threads (0 = Bullet decides)
baro:                      # pressure_height: z + bias + drift + noise
  rate: 10.0               # Hz
  noise: 0.1               # m, white noise sigma
  bias_sigma: 1.0          # m, sigma of the per-run bias
  drift_sigma: 0.05        # m, Gauss-Markov drift sigma
  drift_tau: 300.0         # s, drift correlation time
sonar:                     # sonar_height, <ns>/sonar_link (x axis down)
  rate: 10.0
  range_min: 0.03
  range_max: 3.0
  noise: 0.005
  fov: 0.35                # rad (reported only)
  xyz: [-0.1, 0.0, -0.07]
imu:                       # raw_imu, frame <ns>/base_link
  rate: 100.0
  accel_noise: [0.35, 0.35, 0.3]     # m/s^2 sigma
  gyro_noise: [0.05, 0.05, 0.015]    # rad/s sigma
  orientation_noise: 0.002           # rad sigma per axis
ground_truth:
  rate: 100.0              # Hz, <ns>/ground_truth/state and the ground-truth tf
quadrotor: {}              # overrides of the vehicle model, see README (mass, gains, limits)
