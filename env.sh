#!/usr/bin/env bash
# The built environment of vision_tracking.
#   source env.sh          activate it in this shell
#   ./env.sh CMD ARGS...   run one command in it
# A ROS_MASTER_URI set by the caller is kept, so runs can live side by side on ports.
_vt_root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
_vt_master="${ROS_MASTER_URI:-}"
if [ ! -f "$_vt_root/.build/ws/devel/setup.bash" ]; then
  echo "env.sh: not built yet; run 'make build' first" >&2
  return 1 2>/dev/null || exit 1
fi
# (catkin's setup.bash parses the positional parameters: hide ours, e.g. a --help)
_vt_args=("$@")
set --
# shellcheck disable=SC1091
source "$_vt_root/.build/ws/devel/setup.bash"
set -- "${_vt_args[@]}"
unset _vt_args
# (the workspace's setup.bash sets http://localhost:11311 when unset: not the caller's)
export ROS_MASTER_URI="${_vt_master:-http://127.0.0.1:11311}"
# ROS 1 has no authentication: by default the master and every node bind to loopback only
# (rosgraph binds to 127.0.0.1 when ROS_IP or ROS_HOSTNAME is a loopback address). A caller
# who set either keeps it: that is how to open the system to a trusted network (README).
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ]; then
  export ROS_IP=127.0.0.1
fi
export VIRTUAL_ENV="$_vt_root/.venv"
export PATH="$VIRTUAL_ENV/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$_vt_root/.build/ros_home}"
export PYTHONDONTWRITEBYTECODE=1
# one BLAS thread per process: its spinning workers only burn the other core here
export OPENBLAS_NUM_THREADS="${OPENBLAS_NUM_THREADS:-1}" OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}"
unset _vt_master
if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  [ $# -gt 0 ] || { echo "usage: ./env.sh CMD ARGS... | source env.sh" >&2; exit 2; }
  exec "$@"
fi
