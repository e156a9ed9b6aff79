# Issue 12: at 2.2 m with the camera's noise, motion blur, brightness variation and lens
# distortion on (24 live runs): make sweep SPEC=config/sweeps/camera.yaml
base: {mode: live, max_rtf: 1.0, tracker_z: 2.2, camera_noise: 4.0, camera_exposure: 0.02,
       camera_brightness: 0.1, camera_k1: -0.25}
grid:
  path: [rectangle, circle, figure8]
  target_speed: [0.2, 0.4, 0.6, 0.8]
seeds: [0, 1]
timeout: 900
