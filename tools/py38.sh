#!/usr/bin/env bash
# The Python 3.8 tier of make test: the package as ROS Noetic users on Ubuntu 20.04 run it,
# Python 3.8 with focal's python3-numpy 1.17.4, -opencv 4.2.0, -scipy 1.3.3, -matplotlib
# 3.1.2, -yaml 5.3.1 and pybullet 3.2.5 (test/focal-constraints.txt).
#   tools/py38.sh OUT_DIR [MAIN_CCL_RECORD]
# In a venv kept between runs (${XDG_CACHE_HOME:-~/.cache}/vision_tracking/py38-<hash>,
# made anew when the requirements change): those exact versions; every core module imports;
# vermin (no syntax or standard library newer than 3.8) and tools/api_check.py (no name the
# libraries of those versions lack); then the unit tests (OUT_DIR/py38.xml), the ROS modules
# they use taken from the distribution where they are pure Python (rospy, genpy, the message
# packages). The tests that import the nodes need tf2_ros, whose core (tf2_py) is compiled
# for the distribution's Python: they are deselected here (marker needs_tf2), and so are the
# node tests and rostests. With MAIN_CCL_RECORD (the main pytest run's VT_CCL_RECORD), the
# detector's connected components of the two runs are compared image by image.
# Python 3.8: VT_PYTHON38, else python3.8 on the PATH, pyenv's 3.8, or /usr/bin/python3 if 3.8.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
OUT="${1:?usage: tools/py38.sh OUT_DIR [MAIN_CCL_RECORD]}"
MAIN_CCL="${2:-}"
mkdir -p "$OUT"

is_38() { [ -x "$1" ] && "$1" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 8))' 2>/dev/null; }
PY=""
for c in "${VT_PYTHON38:-}" "$(command -v python3.8 || true)" "$HOME"/.pyenv/versions/3.8*/bin/python \
    /usr/bin/python3; do
  if [ -n "$c" ] && is_38 "$c"; then PY="$c"; break; fi
done
if [ -z "$PY" ]; then
  echo "py38: no Python 3.8 found (VT_PYTHON38=PATH, python3.8 on the PATH, or pyenv install 3.8)"
  exit 1
fi

# requirements.txt as a user of it would install it, with focal's versions as constraints;
# rosbag's pure-Python modules need pycryptodomex and python-gnupg (the distribution's are
# compiled for its own Python)
PIP_ARGS=(-r requirements.txt -r requirements-sweep.txt 'pytest>=7' 'vermin>=1.6' pycryptodomex
          python-gnupg -c test/focal-constraints.txt)
hash=$( (cat requirements.txt requirements-ros.txt requirements-sweep.txt \
         test/focal-constraints.txt; echo "${PIP_ARGS[*]}") | sha1sum | cut -c1-12)
VENV="${XDG_CACHE_HOME:-$HOME/.cache}/vision_tracking/py38-$hash"
if [ ! -f "$VENV/.complete" ]; then
  echo "py38: building $VENV with $PY ($("$PY" --version))"
  rm -rf "$VENV" "$(dirname "$VENV")"/py38-*     # the venvs of older requirements too
  mkdir -p "$(dirname "$VENV")"
  "$PY" -m venv "$VENV"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check "${PIP_ARGS[@]}" \
    || { echo "py38: requirements.txt does not install on Python 3.8"; exit 1; }
  touch "$VENV/.complete"
fi
PY38="$VENV/bin/python"

# the distribution's pure-Python ROS modules, one link each (its other packages, numpy's and
# the like, are compiled for its own Python and stay out)
ROSPY="$ROOT/.build/py38-ros"
rm -rf "$ROSPY"
mkdir -p "$ROSPY"
DIST=/usr/lib/python3/dist-packages
for m in genpy genmsg rospy rosgraph roslib rospkg catkin catkin_pkg roscpp rosbag rosmaster \
    roslaunch rostest rosnode rostopic actionlib diagnostic_updater dynamic_reconfigure \
    dateutil docutils pyparsing distro defusedxml gnupg.py; do
  [ -e "$DIST/$m" ] && ln -s "$DIST/$m" "$ROSPY/$m"
done
for m in "$DIST"/*_msgs "$DIST"/std_srvs; do [ -d "$m" ] && ln -s "$m" "$ROSPY/"; done
# the package's generated messages through the catkin devel space (make build), then those
export PYTHONPATH="$ROOT/.build/ws/devel/lib/python3/dist-packages:$ROSPY"
export PYTHONDONTWRITEBYTECODE=1

set +e                       # each stage runs; the exit status says whether one failed
status=0
stage() { echo "py38: $*"; }

stage "the libraries"
"$PY38" - <<'PY' || status=1
import sys
import cv2, matplotlib, numpy, pybullet, scipy, yaml
want = {'numpy': '1.17.4', 'cv2': '4.2.0', 'scipy': '1.3.3', 'matplotlib': '3.1.2',
        'yaml': '5.3.1'}
have = {'numpy': numpy.__version__, 'cv2': cv2.__version__, 'scipy': scipy.__version__,
        'matplotlib': matplotlib.__version__, 'yaml': yaml.__version__}
print('  python %s, %s, pybullet %s' % (sys.version.split()[0], ', '.join(
    '%s %s' % kv for kv in sorted(have.items())), pybullet.getAPIVersion()))
bad = {k: (have[k], v) for k, v in want.items() if have[k] != v}
if bad:
    sys.exit('  not focal\'s versions: %s' % bad)
PY
"$PY38" -m vision_tracking.environment > "$OUT/py38-environment.txt" 2>&1 \
  || { cat "$OUT/py38-environment.txt"; status=1; }

stage "every core module imports"
"$PY38" - <<'PY' || status=1
import importlib, os, pkgutil, sys
import vision_tracking
bad, n = [], 0
for m in pkgutil.walk_packages(vision_tracking.__path__, 'vision_tracking.'):
    if m.name.startswith(('vision_tracking.nodes', 'vision_tracking.ros',
                          'vision_tracking.msg')):
        continue                       # the nodes and their ROS side: tf2_ros (compiled
                                       # for the distribution)
    n += 1
    try:
        importlib.import_module(m.name)
    except Exception as e:
        bad.append('%s: %s: %s' % (m.name, type(e).__name__, e))
print('  %d modules, %d failed%s' % (n, len(bad), ''.join('\n  ' + b for b in bad)))
sys.exit(1 if bad or n < 30 else 0)
PY

stage "vermin: nothing newer than Python 3.8"
"$VENV/bin/vermin" -q -t=3.8- --violations --no-tips --eval-annotations \
  src scripts test tools bench > "$OUT/py38-vermin.txt" 2>&1
if [ $? -eq 0 ]; then echo "  vermin: clean"
else cat "$OUT/py38-vermin.txt"; echo "  vermin: a name newer than Python 3.8"; status=1; fi

stage "api_check: every library name exists in focal's versions"
"$PY38" tools/api_check.py src scripts tools bench test 2>&1 | grep -v 'build time' | sed 's/^/  /'
[ "${PIPESTATUS[0]}" -eq 0 ] || status=1

stage "unit tests (deselected: needs_tf2)"
rm -f "$OUT/py38-ccl.txt"
VT_CCL_RECORD="$OUT/py38-ccl.txt" "$PY38" -m pytest -q -p no:cacheprovider -rfEs \
  --disable-warnings -m 'not needs_tf2' --junitxml="$OUT/py38.xml" test/unit 2>&1 | tail -15
[ "${PIPESTATUS[0]}" -eq 0 ] || status=1

if [ -n "$MAIN_CCL" ]; then
  stage "the detector's labels: OpenCV 4.2 against the distribution's"
  "$PY38" tools/ccl_compare.py "$OUT/py38-ccl.txt" "$MAIN_CCL" | sed 's/^/  /'
  [ "${PIPESTATUS[0]}" -eq 0 ] || status=1
fi
exit $status
