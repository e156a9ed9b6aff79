#!/usr/bin/env bash
# make faults: each node-death rostest with KILLS kills (default 10) at random moments of one
# run (seeded: SEED, default 0), one after another, then the table of every kill (the hold
# while the node was down, when it was back, when the job resumed) and the worst of each:
# output/faults/faults.md (and faults.jsonl, one JSON row per kill). A failed assertion
# (a hold over 0.3 m, no recovery within 10 s, paper's path_rmse_m over its bound) fails it.
#   tools/faults.sh [NAME ...]   (NAME: node_death_<NAME>.test; default all six)
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
KILLS=${KILLS:-10}
SEED=${SEED:-0}
OUT=${OUT:-$ROOT/output/faults}
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(scan_matcher_paper scan_matcher_live detector localizer
                                 follower follower_paper)
mkdir -p "$OUT"
rm -f "$OUT"/faults.jsonl "$OUT"/*.log
status=0
for n in "${names[@]}"; do
  # live: laps enough for KILLS faults (each within 3-12 s of the last recovery, about 10 s
  # to recover); paper: the whole job is one path, its kills 2-6 s apart
  case $n in *paper) repeats=2 ;; *) repeats=$(( (KILLS * 22) / 14 + 3 )) ;; esac
  export ROS_HOME="$OUT/ros_home_$n"
  rm -rf "$ROS_HOME"; mkdir -p "$ROS_HOME"
  start=$(date +%s)
  if ./env.sh rostest --text vision_tracking "node_death_$n.test" kills:="$KILLS" \
       seed:="$SEED" repeats:="$repeats" report:="$OUT/faults.jsonl" > "$OUT/$n.log" 2>&1 \
     && grep -q "RESULT: SUCCESS" "$OUT/$n.log"; then
    echo "faults: $n: passed ($(( $(date +%s) - start )) s)"
  else
    status=1
    echo "faults: $n: FAILED ($(( $(date +%s) - start )) s): $OUT/$n.log"
    grep -h "AssertionError" "$OUT/$n.log" | head -3
  fi
done
./env.sh python tools/faults_table.py "$OUT/faults.jsonl" "$KILLS" "$SEED" > "$OUT/faults.md"
cat "$OUT/faults.md"
exit $status
