#!/usr/bin/env bash
# Every test: the package lint and launch-file checks, pytest (unit tests without a master,
# node tests with a private master), then each rostest. Ends with one line
# "tests: N passed, N failed, N skipped". A skipped test fails the run (nothing here is
# optional on a machine that `make build` set up) unless VT_ALLOW_SKIPS=1.
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
passed=0; failed=0; skipped=0; status=0
log=$(mktemp -d)
# stage_time NAME SINCE: a stage's wall seconds (from SECONDS at SINCE) into the list of
# where the run's time went (its slowest stages end the output and output/tests.md)
stage_time() { echo "$((SECONDS - $2)) $1" >> "$log/times.txt"; echo "   ($((SECONDS - $2)) s)"; }
# every run in a fresh ROS_HOME: rostest output folders ($ROS_HOME/demo_*) hold no stale
# bag or metrics of an earlier run; kept (and named) when something failed
export ROS_HOME="$log/ros_home"
mkdir -p "$ROS_HOME"
trap '[ "$status" -eq 0 ] && rm -rf "$log" || echo "tests: logs kept in $log"' EXIT

# VT_FAIL_FAST=1: stop at the first failing stage (tools/mutants.py)
stop_if_failed() {
  if [ "${VT_FAIL_FAST:-0}" = 1 ] && [ "$status" -ne 0 ]; then
    echo "tests: $passed passed, $failed failed, $skipped skipped (stopped at the first failure)"
    exit 1
  fi
}

check() {   # check NAME CMD...: one test that passes when CMD exits 0
  local name=$1; shift
  if "$@" > "$log/check.txt" 2>&1; then
    passed=$((passed + 1)); echo "  ok    $name"
  else
    failed=$((failed + 1)); status=1; echo "  FAIL  $name"; tail -20 "$log/check.txt"
  fi
}

echo "== lint and launch files"
t0=$SECONDS
check "catkin_lint -W2" tools/lint.sh
for f in launch/*.launch; do
  args=(); case "$(basename "$f")" in view_bag.launch|replay.launch) args=(bag:=run.bag) ;;
    tracker.launch) args=(ns:=tracker1 x:=0 y:=0 z:=2 output_dir:=/tmp/tracker1) ;; esac
  check "roslaunch-check $f" ./env.sh python /usr/share/roslaunch/scripts/roslaunch-check \
    -o "$log/check_$(basename "$f").xml" "$f" "${args[@]}"
done

stage_time "lint and launch files" $t0
stop_if_failed
echo "== pytest"
t0=$SECONDS
# count_junit FILE: a pytest run's results into the totals (0 tests run is a failure)
count_junit() {
  if [ -f "$1" ]; then
    local n f e s
    read -r n f e s < <(/usr/bin/python3 - "$1" <<'PY'
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
suites = [r] if r.tag == 'testsuite' else list(r)
tot = [sum(int(x.get(k, 0)) for x in suites) for k in ('tests', 'failures', 'errors', 'skipped')]
print(*tot)
PY
)
    passed=$((passed + n - f - e - s)); failed=$((failed + f + e)); skipped=$((skipped + s))
    [ "$n" -eq 0 ] && { failed=$((failed + 1)); echo "pytest ran no test ($1)"; }
  else
    failed=$((failed + 1)); echo "pytest wrote no results ($1)"
  fi
}
xflag=(); [ "${VT_FAIL_FAST:-0}" = 1 ] && xflag=(-x)
# VT_CCL_RECORD: the detector's connected components, compared with the Python 3.8 tier's
VT_CCL_RECORD="$log/ccl.txt" ./env.sh python -m pytest -q -rfEs "${xflag[@]}" \
  --junitxml="$log/pytest.xml" 2>&1 | tee "$log/pytest.txt"
rc=${PIPESTATUS[0]}
count_junit "$log/pytest.xml"
[ "$rc" -ne 0 ] && status=1
stage_time pytest $t0
stop_if_failed

# Ubuntu 20.04's Python 3.8 and library versions (ROS Noetic): tools/py38.sh, in the
# background beside the mutation check below (its unit tests are timeless: no master, no
# clock), its output printed after it
t38=$SECONDS
( ./env.sh tools/py38.sh "$log/py38" "$log/ccl.txt" > "$log/py38.txt" 2>&1; echo $? > "$log/py38.rc" ) &
py38_pid=$!

# the mutation check's fast tier (test/mutants.yaml: the mutants that unit and node tests
# catch); only on a tree whose tests pass (a failing test would catch every mutant)
echo "== mutants (fast tier, beside the Python 3.8 tier)"
t0=$SECONDS
if [ "$rc" -eq 0 ]; then
  ./env.sh python tools/mutants.py --tier fast --no-baseline --table "$log/mutants.md" \
    > "$log/mutants.txt" 2>&1
  mrc=$?
  grep -v '^|' "$log/mutants.txt"
  if [ "$mrc" -eq 0 ]; then
    passed=$((passed + 1)); echo "  ok    mutants (fast tier)"
  else
    failed=$((failed + 1)); status=1; echo "  FAIL  mutants (fast tier)"
  fi
else
  echo "  (not run: pytest failed)"
fi
stage_time "mutants (fast tier)" $t0

echo "== Python 3.8 tier (ROS Noetic's Python and libraries)"
wait "$py38_pid"
rc38=$(cat "$log/py38.rc" 2>/dev/null || echo 1)
grep -vE '^WARNING: Location|DEPRECATION: PyYAML|build time' "$log/py38.txt" | tail -40
count_junit "$log/py38/py38.xml"
if [ "$rc38" -ne 0 ]; then
  status=1; failed=$((failed + 1)); echo "  FAIL  Python 3.8 tier (exit $rc38)"
else
  passed=$((passed + 1)); echo "  ok    Python 3.8 tier: versions, imports, vermin, api_check, labels"
fi
stage_time "Python 3.8 tier (from its start)" $t38
stop_if_failed

for t in test/rostest/*.test; do
  name=$(basename "$t")
  echo "== rostest $name"
  t0=$SECONDS
  # each in a ROS_HOME of its own: no rostest can read what another one left (each runs
  # as it would alone); rostest starts its master on a free port
  mkdir -p "$ROS_HOME/${name%.test}"
  ROS_HOME="$ROS_HOME/${name%.test}" ./env.sh rostest --text vision_tracking "$name" \
    > "$log/$name.txt" 2>&1
  rc=$?
  grep -E 'SUMMARY|RESULT|TESTS:|ERRORS:|FAILURES:|\[ok\]|FAIL|passed|failed|Hz|metric|margin' "$log/$name.txt" | tail -60
  n=$(sed -nE 's/.*TESTS: ([0-9]+).*/\1/p' "$log/$name.txt" | tail -1)
  er=$(sed -nE 's/.*ERRORS: ([0-9]+).*/\1/p' "$log/$name.txt" | tail -1)
  fa=$(sed -nE 's/.*FAILURES: ([0-9]+).*/\1/p' "$log/$name.txt" | tail -1)
  n=${n:-0}; er=${er:-0}; fa=${fa:-0}
  bad=$((er + fa))
  if [ "$rc" -ne 0 ] || [ "$n" -eq 0 ] || [ "$bad" -gt 0 ]; then
    status=1; [ "$bad" -eq 0 ] && bad=1
    echo "rostest $name failed (exit $rc); its output:"; tail -60 "$log/$name.txt"
  fi
  passed=$((passed + n - (n < bad ? n : bad))); failed=$((failed + bad))
  stage_time "$name" $t0
  stop_if_failed
done
if [ "$skipped" -gt 0 ] && [ "${VT_ALLOW_SKIPS:-0}" != 1 ]; then
  echo "tests: $skipped skipped (listed above): a skip is a failure here (VT_ALLOW_SKIPS=1 allows it)"
  status=1
fi
# the bounds the rostests passed by under 10 % (demo_metrics.say_margin): tests to look at
# again (doc/testing.md); a list, not a failure
thin=$(grep -h 'thin margin' "$log"/*.test.txt 2>/dev/null | sed -E 's/.*thin margin: //')
echo "bounds passed by a thin margin (under 10 %): ${thin:-none}"
slowest=$(sort -rn "$log/times.txt" | head -8 | awk '{n=$1; $1=""; printf "%s%s %d s", (NR>1 ? ", " : ""), substr($0, 2), n}')
echo "slowest stages: $slowest"
echo "tests: $passed passed, $failed failed, $skipped skipped"
# the run's counts, for doc/testing.md (make test-doc): generated, never typed
mkdir -p "$ROOT/output"
{
  echo "Last \`make test\` of this checkout: **$passed passed, $failed failed, $skipped skipped**"
  echo "in $SECONDS s on $(date -u +%Y-%m-%d), $(nproc) cores$(git -C "$ROOT" diff --quiet 2>/dev/null || echo ', with changes not committed')."
  echo "The slowest stages: $slowest."
} > "$ROOT/output/tests.md"
exit $status
