# The tracker's capabilities of #37 in the case each is for, against the same case of
# config/sweeps/realism.yaml: <case>_no_<capability> turns off one that live.yaml has on,
# <case>_with_<capability> turns on one it has off (config/ablation/*.yaml over
# config/live.yaml). make sweep SPEC=config/sweeps/ablation.yaml OUT=output/ablation; 66
# runs; make realism-doc puts the table (tools/ablation_table.py) in doc/realism.md.
# lockstep: every case paced alike (a case with a link on is in lockstep anyway: with
# it off the ideal and the models without links ran free, the others not)
base: {mode: live, max_rtf: 1.0, target_speed: 0.6, lockstep: true}
grid:
  path: [rectangle, circle, figure8]
cases:
  ideal_no_acceleration_model: {overrides: ablation/no_acceleration_model.yaml}
  delay_200ms_drop_10_no_acceleration_model: {camera_delay: 0.2, camera_jitter: 0.02,
                                              camera_drop: 0.1,
                                              overrides: ablation/no_acceleration_model.yaml}
  delay_200ms_drop_10_no_long_coast: {camera_delay: 0.2, camera_jitter: 0.02,
                                      camera_drop: 0.1,
                                      overrides: ablation/no_long_coast.yaml}
  delay_200ms_drop_10_no_compensation: {camera_delay: 0.2, camera_jitter: 0.02,
                                        camera_drop: 0.1,
                                        overrides: ablation/no_compensation.yaml}
  lidar_delay_blackouts_no_acceleration_model: {lidar_delay: 0.03, lidar_blackout_rate: 0.1,
                                                overrides: ablation/no_acceleration_model.yaml}
  frozen_camera_with_frozen_check: {camera_freeze_rate: 0.1,
                                    overrides: ablation/with_frozen_check.yaml}
  occluders_with_occlusion_coast: {world: occluders, overrides: occlusions.yaml}
  delay_200ms_drop_10_no_wind_observer: {camera_delay: 0.2, camera_jitter: 0.02,
                                         camera_drop: 0.1,
                                         overrides: ablation/no_wind_observer.yaml}
  wind_3_gust_1.5_no_wind_observer: {wind_speed: 3.0, wind_gust: 1.5,
                                     overrides: ablation/no_wind_observer.yaml}
  lookalike_0.5m_with_association: {lookalikes: 1, lookalike_distance: 0.5,
                                    overrides: ablation/with_association.yaml}
  lookalike_0.5m_no_merge_split: {lookalikes: 1, lookalike_distance: 0.5,
                                  overrides: ablation/no_merge_split.yaml}
seeds: [0, 1]
timeout: 900
