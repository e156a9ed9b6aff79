#!/usr/bin/env bash
# make demo: the paper's experiment, headless: paper mode on the rectangle. Prints the
# summary and where the results (metrics, figures, TUM files) are.
#   tools/demo.sh [OUTPUT_DIR] [roslaunch args...]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="$(realpath -m "${1:-$ROOT/output/demo}")"
shift || true
mkdir -p "$OUT"
cd "$ROOT"
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
echo "demo: demo.launch mode:=paper path:=rectangle (headless), results in $OUT"
./env.sh roslaunch -p "$port" vision_tracking demo.launch mode:=paper path:=rectangle \
  output_dir:="$OUT" "$@" > "$OUT/demo.log" 2>&1 || true
grep -E "trajectory_follower: (capturing|following|done)|waypoint [0-9]+/[0-9]+ reached" \
  "$OUT/demo.log" | sed -E 's/^\[INFO\] \[[0-9.]+, ([0-9.]+)\]: /  t=\1 s  /' || true
if [ ! -f "$OUT/metrics.json" ]; then
  echo "demo: the run produced no metrics; see $OUT/demo.log"; tail -30 "$OUT/demo.log"; exit 1
fi
echo
cat "$OUT/summary.txt"
# the evaluator exits non-zero when a part of its work failed (its figures): it said why
if grep -qE "\[evaluator-[0-9]+\] process has died \[pid [0-9]+, exit code [1-9]" "$OUT/demo.log"; then
  grep -E "evaluator: |Error|Traceback" "$OUT/demo.log" | tail -20
  echo "demo: the evaluator failed (above; the metrics were kept); see $OUT/demo.log"; exit 1
fi
echo
echo "demo: results in $OUT:"
ls -1 "$OUT" | sed 's/^/  /'
