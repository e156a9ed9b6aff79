#!/usr/bin/env bash
# Every test: pytest (unit tests without a master, node tests with a private master),
# then each rostest. Ends with one line "tests: N passed, N failed".
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
passed=0; failed=0; status=0
log=$(mktemp -d)

echo "== pytest"
./env.sh python -m pytest -q -rfE 2>&1 | tee "$log/pytest.txt"
rc=${PIPESTATUS[0]}
line=$(grep -E '[0-9]+ (passed|failed)' "$log/pytest.txt" | tail -1)
p=$(sed -nE 's/.* ([0-9]+) passed.*/\1/p; s/^([0-9]+) passed.*/\1/p' <<<"$line" | head -1)
f=$(sed -nE 's/.* ([0-9]+) failed.*/\1/p; s/^([0-9]+) failed.*/\1/p' <<<"$line" | head -1)
e=$(sed -nE 's/.* ([0-9]+) errors?.*/\1/p' <<<"$line" | head -1)
passed=$((passed + ${p:-0})); failed=$((failed + ${f:-0} + ${e:-0}))
if [ "$rc" -ne 0 ]; then status=1; [ -z "$line" ] && failed=$((failed + 1)); fi

for t in test/rostest/*.test; do
  name=$(basename "$t")
  echo "== rostest $name"
  ./env.sh rostest --text vision_tracking "$name" > "$log/$name.txt" 2>&1
  rc=$?
  grep -E 'SUMMARY|RESULT|TESTS:|ERRORS:|FAILURES:|\[ok\]|FAIL|passed|failed|Hz|metric' "$log/$name.txt" | tail -40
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
done
rm -rf "$log"
echo "tests: $passed passed, $failed failed"
exit $status
