# The demo as it ships (no sensor link, no wind), paper and live, alone and beside
# CPU-bound processes (#39: "the same demo run alone and beside two CPU-bound processes:
# metrics equal within noise, seeds 0-2"), uncapped: make loaded SPEC=config/sweeps/loaded_demo.yaml LOAD=2
base: {max_rtf: 0}
cases:
  paper: {mode: paper}
  live: {mode: live}
seeds: [0, 1, 2]
timeout: 900
