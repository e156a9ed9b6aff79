#!/usr/bin/env bash
# Idempotent set-up: Debian packages, the venv, the catkin workspace build.
#   tools/setup.sh [apt|venv|build|bench-deps|test-deps|install]...   (default: apt venv build)
#   PREFIX=DIR tools/setup.sh install    a catkin install space in DIR
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SYS_PY=/usr/bin/python3
VENV="$ROOT/.venv"
WS="$ROOT/.build/ws"

APT_PKGS=(
  ros-core-dev catkin python3-catkin-pkg python3-rospy python3-rostest python3-rosbag
  python3-roslaunch python3-rosmaster python3-rostopic python3-tf2-ros python3-tf2-msgs tf2-tools
  python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs
  python3-visualization-msgs
  python3-diagnostic-msgs python3-diagnostic-updater rosdiagnostic python3-rosgraph-msgs
  python3-std-srvs python3-dynamic-reconfigure
  python3-actionlib python3-actionlib-msgs libactionlib-msgs-dev
  rosbash python3-yaml python3-venv python3-pip rviz xvfb xauth python3-xlib libegl1
  libgl1-mesa-dri
  cmake g++ make
)

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

step_apt() {
  local missing=()
  for p in "${APT_PKGS[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
      || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing Debian packages: ${missing[*]}"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      --no-install-recommends "${missing[@]}"
  fi
}

step_venv() {
  local want have=""
  want=$(cat requirements.txt | sha1sum | cut -c1-40)
  [ -f "$VENV/.requirements.sha1" ] && have=$(cat "$VENV/.requirements.sha1")
  if [ ! -x "$VENV/bin/python" ] || [ "$want" != "$have" ]; then
    echo "setup: building the venv in $VENV (pinned: requirements.txt)"
    [ -x "$VENV/bin/python" ] || "$SYS_PY" -m venv --system-site-packages "$VENV"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r requirements.txt
    echo "$want" > "$VENV/.requirements.sha1"
  fi
}

pip_requirements() {   # pip_requirements NAME: requirements-NAME.txt, once per content
  step_venv
  local want have="" stamp="$VENV/.requirements-$1.sha1"
  want=$(cat requirements.txt "requirements-$1.txt" | sha1sum | cut -c1-40)
  [ -f "$stamp" ] && have=$(cat "$stamp")
  if [ "$want" != "$have" ]; then
    # requirements.txt as constraints: a test or benchmark tool must not move the pinned numpy
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check \
      -r "requirements-$1.txt" -c requirements.txt
    echo "$want" > "$stamp"
  fi
}

step_bench_deps() {
  pip_requirements bench
}

step_build() {
  # The package dir in the workspace links each top-level entry of this checkout but
  # not .build/.venv/.git: a link to the whole checkout would contain the workspace
  # itself, and rosrun / roslaunch's file search would loop through it.
  local pkg="$WS/src/vision_tracking"
  mkdir -p "$WS/src"
  [ -L "$pkg" ] && rm -f "$pkg"
  mkdir -p "$pkg"
  find "$pkg" -maxdepth 1 -type l -delete
  for entry in "$ROOT"/* "$ROOT"/.ci; do
    case "$(basename "$entry")" in output) continue ;; esac
    [ -e "$entry" ] && ln -sfn "$entry" "$pkg/$(basename "$entry")"
  done
  (cd "$WS" && catkin_make -DPYTHON_EXECUTABLE="$VENV/bin/python" \
     -DCATKIN_ENABLE_TESTING=ON -DCMAKE_BUILD_TYPE=Release > "$ROOT/.build/catkin_make.log" 2>&1) \
    || { tail -40 "$ROOT/.build/catkin_make.log"; echo "setup: catkin_make failed"; exit 1; }
}

step_test_deps() {
  pip_requirements test
}

step_install() {
  # A catkin install space in $PREFIX, built apart from the devel workspace (its own build
  # and devel folders). The nodes run with Debian's python3 (their shebang), so the pinned
  # PyPI packages they need (pybullet is no Debian package) go into the install space's
  # own dist-packages, which its setup.bash puts on PYTHONPATH: nothing of this checkout
  # is needed once installed.
  local prefix="${PREFIX:?install needs PREFIX=DIR}"
  prefix="$(realpath -m "$prefix")"
  step_build
  (cd "$WS" && catkin_make --build "$ROOT/.build/install_build" \
     -DCATKIN_DEVEL_PREFIX="$ROOT/.build/install_devel" \
     -DPYTHON_EXECUTABLE="$SYS_PY" -DCATKIN_ENABLE_TESTING=OFF \
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" install \
     > "$ROOT/.build/catkin_install.log" 2>&1) \
    || { tail -40 "$ROOT/.build/catkin_install.log"; echo "setup: install failed"; exit 1; }
  local site="$prefix/lib/python3/dist-packages" want have=""
  want=$(grep -v '^pytest' requirements.txt | sha1sum | cut -c1-40)
  [ -f "$site/.requirements.sha1" ] && have=$(cat "$site/.requirements.sha1")
  if [ "$want" != "$have" ]; then
    echo "setup: the pinned PyPI packages into $site"
    grep -v '^pytest' requirements.txt > "$ROOT/.build/requirements-run.txt"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check --upgrade \
      --target "$site" -r "$ROOT/.build/requirements-run.txt"
    echo "$want" > "$site/.requirements.sha1"
  fi
  echo "setup: installed in $prefix (source $prefix/setup.bash)"
}

steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(apt venv build)
mkdir -p "$ROOT/.build"
for s in "${steps[@]}"; do
  case "$s" in
    apt) step_apt ;;
    venv) step_venv ;;
    build) step_build ;;
    bench-deps) step_bench_deps ;;
    test-deps) step_test_deps ;;
    install) step_install ;;
    *) echo "setup: unknown step $s"; exit 2 ;;
  esac
done
