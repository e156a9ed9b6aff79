#!/usr/bin/env bash
# make profile: the live demo (three laps at 0.5 m/s, as fast as it goes) with py-spy
# sampling sim_bridge, scan_matcher, target_detector, target_localizer and the evaluator
# for SECONDS (default 12) of wall time once it runs; prints each one's top functions.
# Profiles (py-spy raw format) in OUT (default output/profile).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="${1:-$ROOT/output/profile}"; SECONDS_="${2:-12}"
mkdir -p "$OUT"
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
ROS_MASTER_URI="http://127.0.0.1:$port" ./env.sh roslaunch -p "$port" vision_tracking \
  demo.launch mode:=live target_speed:=0.5 repeats:=3 output_dir:="$OUT/run" \
  > "$OUT/launch.log" 2>&1 &
launch=$!
sleep 10
pids=()
for n in sim_bridge scan_matcher target_detector target_localizer trajectory_follower target_driver evaluator; do
  pid=$(pgrep -f "__name:=$n( |$)" | head -1 || true)
  [ -n "$pid" ] || { echo "profile: no $n running"; continue; }
  "$ROOT/.venv/bin/py-spy" record -p "$pid" -d "$SECONDS_" -r 200 -f raw --nonblocking \
    -o "$OUT/$n.txt" > /dev/null 2>&1 &
  pids+=($!)
done
wait "${pids[@]}" || true
wait "$launch" || true
for n in sim_bridge scan_matcher target_detector target_localizer trajectory_follower target_driver evaluator; do
  [ -f "$OUT/$n.txt" ] || continue
  echo "== $n"
  ./env.sh python tools/pyspy_top.py "$OUT/$n.txt" 12
done
