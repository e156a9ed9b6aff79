# Two short live runs (make test's smoke test of the sweep; a quick check of a set-up).
# At real time (max_rtf 1): two demos side by side as fast as they go on 2 cores starve
# each other's follower (one run tracked at 0.21 m instead of 0.05).
base: {mode: live, path: rectangle, max_duration: 30, max_rtf: 1.0}
grid: {target_speed: [0.3, 0.5]}
seeds: [0]
timeout: 300
