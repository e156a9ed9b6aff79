# Wind (#36), today's live tracker untuned (the baseline of #37): a mean wind of 3 m/s
# along +x with gusts of 1.5 m/s (standard deviation per axis, 2 s correlation time) on
# the tracker. make sweep SPEC=config/sweeps/wind.yaml OUT=output/wind; 24 runs.
base: {mode: live, max_rtf: 1.0, wind_speed: 3.0}
grid:
  path: [rectangle, circle, figure8]
  target_speed: [0.5, 1.0]
  wind_gust: [0.0, 1.5]
seeds: [0, 1]
timeout: 900
