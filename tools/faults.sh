#!/usr/bin/env bash
# make faults: each node-death rostest with KILLS kills (default 10) at random moments
# (seeded: SEED, default 0; live: one run, paper: two of half the kills), one after another, then the table of every kill (the hold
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
run() {   # run NAME KILLS SEED REPEATS
  local n=$1 kills=$2 seed=$3 repeats=$4 start
  export ROS_HOME="$OUT/ros_home_${n}_$seed"
  rm -rf "$ROS_HOME"; mkdir -p "$ROS_HOME"
  start=$(date +%s)
  if ./env.sh rostest --text vision_tracking "node_death_$n.test" kills:="$kills" \
       seed:="$seed" repeats:="$repeats" report:="$OUT/faults.jsonl" > "$OUT/${n}_$seed.log" 2>&1 \
     && grep -q "RESULT: SUCCESS" "$OUT/${n}_$seed.log"; then
    echo "faults: $n, $kills kills, seed $seed: passed ($(( $(date +%s) - start )) s)"
  else
    status=1
    echo "faults: $n, $kills kills, seed $seed: FAILED ($(( $(date +%s) - start )) s): $OUT/${n}_$seed.log"
    grep -h "AssertionError" "$OUT/${n}_$seed.log" | head -3
  fi
}
for n in "${names[@]}"; do
  case $n in
    # paper: the job is one path (about 55 s of following), room for about 5 kills 2-6 s
    # apart: two runs (seeds SEED, SEED+1) of half the kills each
    *paper) run "$n" $(( (KILLS + 1) / 2 )) "$SEED" 1
            run "$n" $(( KILLS / 2 )) $(( SEED + 1 )) 1 ;;
    # live: laps enough for KILLS faults (each 3-12 s after the last recovery, about 5 s
    # to recover; a lap is 14.4 s)
    *) run "$n" "$KILLS" "$SEED" $(( (KILLS * 13) / 14 + 3 )) ;;
  esac
done
./env.sh python tools/faults_table.py "$OUT/faults.jsonl" "$KILLS" "$SEED" > "$OUT/faults.md"
echo "faults: at $(git rev-parse --short HEAD)$(git diff --quiet HEAD || echo ' (modified)')"
cat "$OUT/faults.md"
exit $status
