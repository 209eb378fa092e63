#!/usr/bin/env bash
# tools/fault_phases.py: bad arguments refused (exit 2, nothing run), and a
# tiny sweep — a weakened femur struck at two phases of the gait on one
# seed — tabulated with its delays, misses and whether the drive was ever
# asked for more than it had left.
# Usage: fault_phases.sh LEGGO SOURCE_DIR WORK_DIR
set -u
leggo=$1 src=$2 work=$3/fault_phases
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
tool="$src/tools/fault_phases.py"

for bad in "--phases 0" "--seeds a,b" "--types limpy" "--legs XX" "--jobs 0"; do
  # shellcheck disable=SC2086
  /usr/bin/python3 "$tool" --out bad --leggo "$leggo" $bad >out.txt 2>&1; rc=$?
  [ "$rc" -eq 2 ] || fail "$bad: exit $rc, wanted 2 ($(tail -2 out.txt))"
  grep -q "fault_phases.py: bad" out.txt || fail "$bad: no message naming it: $(cat out.txt)"
done
[ ! -e bad/runs ] || fail "a refused sweep ran something"

timeout 600 /usr/bin/python3 "$tool" --out sweep --leggo "$leggo" --types weak --legs FL --phases 2 --seeds 1001 \
  >sweep.txt 2>&1 || fail "the sweep: exit $? ($(tail -3 sweep.txt))"
grep -q '^| weak | FL | 2 |' sweep/phases.md || fail "no row of 2 runs for weak FL: $(cat sweep/phases.md)"
/usr/bin/python3 - sweep/summary.json <<'PY' || fail "summary.json does not account for both runs"
import json, sys
s = json.load(open(sys.argv[1]))
case = s["cases"]["weak_FL"]
assert s["runs"] == 2 and case["runs"] == 2, s
assert case["judged"] + case["undetectable"] == 2, case
assert 0 <= case["missed"] <= case["judged"], case
PY
[ -s sweep/runs/weak_FL_p1_s1001/metrics.json ] || fail "the second phase did not run"
grep -q '"t": 6.5' sweep/scenarios/weak_FL_p1_s1001.yaml || grep -q 't: 6.5' sweep/scenarios/weak_FL_p1_s1001.yaml ||
  fail "the second phase is not struck half a cycle later: $(grep -A2 faults sweep/scenarios/weak_FL_p1_s1001.yaml)"

if [ "$failures" -eq 0 ]; then echo "fault_phases: all checks passed"; else echo "fault_phases: $failures checks failed"; exit 1; fi
