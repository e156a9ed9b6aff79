#!/usr/bin/env bash
# Idempotent set-up: Debian packages, the venv, the catkin workspace build.
#   tools/setup.sh [apt|venv|build|bench-deps|test-deps|sweep-deps|install]...
#                                                        (default: apt venv build)
#   PREFIX=DIR tools/setup.sh install    a catkin install space in DIR
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SYS_PY=/usr/bin/python3
VENV="$ROOT/.venv"
WS="$ROOT/.build/ws"

# Which ROS 1 this is: ROS Noetic (Ubuntu 20.04, /opt/ros/noetic) or Debian 12's own ROS
# packages (bookworm). VT_PLATFORM=noetic|debian overrides the guess.
platform() {
  if [ -n "${VT_PLATFORM:-}" ]; then
    case "$VT_PLATFORM" in noetic|debian) echo "$VT_PLATFORM" ;; *) echo unknown ;; esac
  elif [ -f /opt/ros/noetic/setup.bash ] || grep -qs 'VERSION_CODENAME=focal' /etc/os-release
  then echo noetic
  elif grep -qs 'VERSION_CODENAME=bookworm' /etc/os-release; then echo debian
  else echo unknown; fi
}
PLATFORM=$(platform)

# The distribution's packages, as rosdep installs package.xml's keys (the python3-* libraries
# included: the venv below never holds a second copy of them), plus the build and test tools.
COMMON_PKGS=(
  python3-numpy python3-opencv python3-scipy python3-matplotlib python3-yaml
  python3-pytest python3-psutil python3-xlib python3-rospkg python3-venv python3-pip
  xvfb xauth libegl1 libgl1-mesa-dri cmake g++ make
)
case "$PLATFORM" in
  debian) APT_PKGS=(
    ros-core-dev catkin python3-catkin-pkg python3-rospy python3-rostest python3-rosbag
    python3-roslaunch python3-rosmaster python3-rostopic python3-tf2-ros python3-tf2-msgs tf2-tools
    python3-std-msgs python3-geometry-msgs python3-sensor-msgs python3-nav-msgs
    python3-visualization-msgs
    python3-diagnostic-msgs python3-diagnostic-updater rosdiagnostic python3-rosgraph-msgs
    python3-std-srvs python3-dynamic-reconfigure
    python3-actionlib python3-actionlib-msgs libactionlib-msgs-dev
    rosbash rviz "${COMMON_PKGS[@]}") ;;
  noetic) APT_PKGS=(   # package.xml's ROS keys as ROS Noetic's apt packages
    ros-noetic-ros-base ros-noetic-rostest ros-noetic-rosbag ros-noetic-tf2-ros
    ros-noetic-tf2-tools ros-noetic-tf2-msgs ros-noetic-std-msgs ros-noetic-geometry-msgs
    ros-noetic-sensor-msgs ros-noetic-nav-msgs ros-noetic-visualization-msgs
    ros-noetic-diagnostic-msgs ros-noetic-diagnostic-updater ros-noetic-rosgraph-msgs
    ros-noetic-std-srvs ros-noetic-dynamic-reconfigure ros-noetic-actionlib
    ros-noetic-actionlib-msgs ros-noetic-message-generation ros-noetic-message-runtime
    ros-noetic-rviz python3-catkin-tools "${COMMON_PKGS[@]}") ;;
  *) APT_PKGS=() ;;
esac

ros_env() {   # catkin on the PATH: Noetic's is in /opt/ros/noetic, Debian's in /usr/bin
  if [ "$PLATFORM" = noetic ] && [ -z "${ROS_DISTRO:-}" ]; then
    set +u; source /opt/ros/noetic/setup.bash; set -u
  fi
}

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

step_apt() {
  if [ "$PLATFORM" = unknown ]; then
    echo "setup: neither ROS Noetic (Ubuntu 20.04, /opt/ros/noetic) nor Debian 12 (bookworm):"
    echo "  install ROS 1 and package.xml's dependencies yourself (rosdep install --from-paths"
    echo "  . --ignore-src -y), then run again with VT_PLATFORM=noetic or debian (doc/setup.md)"
    exit 1
  fi
  if [ "$PLATFORM" = noetic ] && [ ! -f /opt/ros/noetic/setup.bash ] && \
      ! apt-cache policy ros-noetic-ros-base 2>/dev/null | grep -q Candidate; then
    echo "setup: Ubuntu 20.04 without ROS Noetic's apt source: add it first"
    echo "  (http://wiki.ros.org/noetic/Installation/Ubuntu, steps 1.2-1.3), then run again"
    exit 1
  fi
  apt_install "${APT_PKGS[@]}"
}

apt_install() {   # apt_install PKG...: those not installed yet
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
      || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "setup: installing $PLATFORM packages: ${missing[*]}"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
      --no-install-recommends "${missing[@]}"
  fi
}

# The venv: the distribution's python3 with its packages (--system-site-packages: ROS, numpy,
# OpenCV, ... from apt) and pip's packages for what the distribution lacks. pip takes the
# distribution's versions as constraints, so it can never install a second copy of one of
# them (that copy would shadow parts of the other: doc/setup.md); then the environment is
# checked (one copy of each library; pybullet imports beside numpy).
CONSTRAINTS="$ROOT/.build/distribution-constraints.txt"

venv_stamp() {   # what the venv is made of: the requirements and the distribution's versions
  cat requirements-ros.txt "$@" "$CONSTRAINTS" | sha1sum | cut -c1-40
}

check_environment() {
  PYTHONPATH="$ROOT/src" "$VENV/bin/python" -m vision_tracking.environment \
    > "$ROOT/.build/environment.txt" 2>&1 \
    || { cat "$ROOT/.build/environment.txt"; echo "setup: the venv is not one environment"; exit 1; }
}

step_venv() {
  local want have=""
  "$SYS_PY" tools/distribution_constraints.py > "$CONSTRAINTS"
  want=$(venv_stamp)
  [ -f "$VENV/.requirements.sha1" ] && have=$(cat "$VENV/.requirements.sha1")
  if [ ! -x "$VENV/bin/python" ] || [ "$want" != "$have" ]; then
    # made anew: a package an older venv held must not stay beside the distribution's
    echo "setup: building the venv in $VENV (requirements-ros.txt beside the distribution's packages)"
    rm -rf "$VENV"
    "$SYS_PY" -m venv --system-site-packages "$VENV"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check \
      -r requirements-ros.txt -c "$CONSTRAINTS"
    echo "$want" > "$VENV/.requirements.sha1"
    rm -f "$VENV"/.requirements-*.sha1
  fi
  check_environment
}

pip_requirements() {   # pip_requirements NAME: requirements-NAME.txt, once per content
  step_venv
  local want have="" stamp="$VENV/.requirements-$1.sha1"
  want=$(venv_stamp "requirements-$1.txt" requirements-sweep.txt)
  [ -f "$stamp" ] && have=$(cat "$stamp")
  if [ "$want" != "$have" ]; then
    # the distribution's versions as constraints: a test or benchmark tool must not bring
    # a second numpy or matplotlib
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check \
      -r "requirements-$1.txt" -c "$CONSTRAINTS" \
      || { echo "setup: requirements-$1.txt does not install beside the distribution's packages"; exit 1; }
    echo "$want" > "$stamp"
    check_environment
  fi
}

step_sweep_deps() {
  pip_requirements sweep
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
  ros_env
  (cd "$WS" && catkin_make -DPYTHON_EXECUTABLE="$VENV/bin/python" \
     -DCATKIN_ENABLE_TESTING=ON -DCMAKE_BUILD_TYPE=Release > "$ROOT/.build/catkin_make.log" 2>&1) \
    || { tail -40 "$ROOT/.build/catkin_make.log"; echo "setup: catkin_make failed"; exit 1; }
}

step_test_deps() {
  # rosdep itself (test_package_xml.py resolves package.xml with it, offline)
  case "$PLATFORM" in debian) apt_install python3-rosdep2 ;; noetic) apt_install python3-rosdep ;; esac
  pip_requirements test
}

step_install() {
  # A catkin install space in $PREFIX, built apart from the devel workspace (its own build
  # and devel folders). The nodes run with the distribution's python3 (their shebang), so
  # what pip adds to the distribution's packages (requirements-ros.txt: pybullet) goes into
  # the install space's own dist-packages, which its setup.bash puts on PYTHONPATH: nothing
  # of this checkout is needed once installed.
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
  want=$(venv_stamp)
  [ -f "$site/.requirements.sha1" ] && have=$(cat "$site/.requirements.sha1")
  if [ "$want" != "$have" ]; then
    echo "setup: requirements-ros.txt (what the distribution lacks) into $site"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check --upgrade --no-deps \
      --target "$site" -r requirements-ros.txt -c "$CONSTRAINTS"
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
    sweep-deps) step_sweep_deps ;;
    test-deps) step_test_deps ;;
    install) step_install ;;
    *) echo "setup: unknown step $s"; exit 2 ;;
  esac
done
