# The tracker's capabilities of #37, each off in the case it is for (config/ablation/*.yaml
# over config/live.yaml): compare each with the same case of config/sweeps/realism.yaml
# (on). make sweep SPEC=config/sweeps/ablation.yaml OUT=output/ablation; 36 runs.
base: {mode: live, max_rtf: 1.0, target_speed: 0.6}
grid:
  path: [rectangle, circle, figure8]
cases:
  ideal_no_acceleration_model: {overrides: ablation/no_acceleration_model.yaml}
  delay_200ms_drop_10_no_acceleration_model: {camera_delay: 0.2, camera_jitter: 0.02,
                                              camera_drop: 0.1,
                                              overrides: ablation/no_acceleration_model.yaml}
  delay_200ms_drop_10_no_compensation: {camera_delay: 0.2, camera_jitter: 0.02,
                                        camera_drop: 0.1,
                                        overrides: ablation/no_compensation.yaml}
  frozen_camera_no_frozen_check: {camera_freeze_rate: 0.1,
                                  overrides: ablation/no_frozen_check.yaml}
  occluders_no_occlusion_coast: {world: occluders, overrides: ablation/no_occlusion_coast.yaml}
  lookalike_0.5m_no_association: {lookalikes: 1, lookalike_distance: 0.5,
                                  overrides: ablation/no_association.yaml}
seeds: [0, 1]
timeout: 900
