# Two short live runs (make test's smoke test of the sweep; a quick check of a set-up).
base: {mode: live, path: rectangle, max_duration: 30}
grid: {target_speed: [0.3, 0.5]}
seeds: [0]
timeout: 300
