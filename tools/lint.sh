#!/usr/bin/env bash
# catkin_lint -W2 --strict on a copy of the package's files (git's view of this checkout)
# in a folder named vision_tracking (the checkout's folder name need not be the package's).
# Exits 1 on any problem. Ignored, and why (README, Tests):
#   uninstalled_script  env.sh, tools/*.sh and .ci/run are the checkout's development
#                       tools, not programs of the installed package
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/vision_tracking"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$tmp/vision_tracking"
else    # a copy of a checkout (tools/mutants.py): everything but what is built
  tar -C "$ROOT" --exclude=./.build --exclude=./.venv --exclude=./output -cf - . \
    | tar -C "$tmp/vision_tracking" -xf -
fi
out=$(./env.sh catkin_lint -W2 --strict --ignore uninstalled_script \
      "$tmp/vision_tracking" 2>&1) || { echo "$out"; echo "lint: catkin_lint failed"; exit 1; }
# rosdep findings are shown: here catkin_lint has no rosdep database (it says so), and
# test/unit/test_package_xml.py resolves the keys in rosdistro's database (test/rosdep/)
echo "$out"
echo "lint: catkin_lint -W2 clean"
# the Python linter: pyflakes' and pycodestyle's checks (ruff.toml), every Python file
./env.sh ruff check --no-cache src scripts test tools bench || { echo "lint: ruff failed"; exit 1; }
echo "lint: ruff clean"
