# The demo as it ships (no sensor link, no wind), paper and live, alone and beside
# CPU-bound processes (#39: "the same demo run alone and beside two CPU-bound processes:
# metrics equal within noise, seeds 0-2"), uncapped; and the same with ~lockstep (#36: the
# same seed gives the same run, loaded or idle):
# make loaded SPEC=config/sweeps/loaded_demo.yaml LOAD=2 (LOAD=0: idle against idle)
base: {max_rtf: 0}
cases:
  paper: {mode: paper}
  live: {mode: live}
  paper_lockstep: {mode: paper, lockstep: true}
  live_lockstep: {mode: live, lockstep: true}
seeds: [0, 1, 2]
timeout: 900
