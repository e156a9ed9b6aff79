#!/usr/bin/env bash
# make demo: runs the simulator headless for a short while and prints what it published.
# (The full tracking demo replaces this once the follower exists.)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/output/demo}"
mkdir -p "$OUT"
cd "$ROOT"
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("",0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:$port}"
echo "demo: sim.launch headless for 20 s of sim time (ROS_MASTER_URI=$ROS_MASTER_URI)"
./env.sh roslaunch -p "${ROS_MASTER_URI##*:}" vision_tracking sim.launch duration:=20 2>&1 \
  | tee "$OUT/sim.log" | grep -E "sim_bridge|msgs|ERROR|FATAL" || true
./env.sh python tools/first_frame.py --out "$OUT" | tail -3
echo "demo: results in $OUT"
