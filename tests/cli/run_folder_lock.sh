#!/usr/bin/env bash
# One run per folder (issue 37, case 2): two `leggo run` into the same --out
# at once. Before the lock, the first published complete: true over a
# log.csv with the second's rows spliced in (3 of 5 tries). Now the second
# exits 2 at once naming the first's PID, and the first's log is whole —
# checked ten times. A lock left by a run killed with -9 is taken over, and
# said so.
# Usage: run_folder_lock.sh LEGGO SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
leggo=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/run_folder_lock
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$here/cli_lib.sh"

# Long enough that the second run starts while the first still writes
# (10 s simulated: seconds of wall time even on a fast machine), short
# enough for ten tries.
scenario first 10 > first.yaml
scenario second 0.5 > second.yaml
rows=$((10 * 800 + 1))  # the header and one row per 800 Hz tick

wait_for_log() {  # until the first run's staging folder has a log under way
  for _ in $(seq 600); do [ -s "$1.partial/log.csv" ] && return 0; sleep 0.05; done
  return 1
}

conclusive=0
for try in $(seq 10); do
  rm -rf D D.partial
  "$leggo" run first.yaml --out D >first.out 2>first.err &  # not under timeout: $! must be leggo
  first=$!
  wait_for_log D || fail "try $try: the first run never started writing ($(cat first.err))"
  timeout 60 "$leggo" run second.yaml --out D >second.out 2>second.err; rc=$?
  still_running=no
  kill -0 "$first" 2>/dev/null && still_running=yes
  wait "$first"; first_rc=$?
  [ "$first_rc" -eq 0 ] || fail "try $try: the first run exited $first_rc ($(cat first.err))"
  if [ "$still_running" = no ] && [ "$rc" -eq 0 ]; then
    echo "try $try: the first run ended before the second started (inconclusive)"
    continue
  fi
  conclusive=$((conclusive + 1))
  [ "$rc" -eq 2 ] || fail "try $try: the second run into a folder being written exited $rc, wanted 2"
  grep -q "PID $first" second.err || fail "try $try: the refusal does not name the first run's PID $first: $(cat second.err)"
  # The first run's folder is whole: every line of log.csv has the header's
  # number of fields, and there is one per tick.
  lines=$(wc -l < D/log.csv)
  [ "$lines" -eq "$rows" ] || fail "try $try: log.csv has $lines lines, wanted $rows"
  bad=$(awk -F, 'NR == 1 { n = NF } NF != n { bad++ } END { print bad + 0 }' D/log.csv)
  [ "$bad" -eq 0 ] || fail "try $try: $bad lines of log.csv have the wrong number of fields"
  grep -q '"complete": true' D/metrics.json || fail "try $try: the first run did not publish complete: true"
  grep -q '"scenario": "first"' D/metrics.json || fail "try $try: D holds another run than the first"
  [ ! -e .D.lock ] || fail "try $try: the lock file outlived the run"
done
echo "$conclusive of 10 tries started the second run while the first was writing"
[ "$conclusive" -ge 5 ] || fail "only $conclusive conclusive tries: the machine is too fast for this test's first run"

# A run killed with -9 cannot remove its lock file; the next run takes it
# over (the kernel released the lock itself) and says whose it was.
rm -rf D D.partial
"$leggo" run first.yaml --out D >first.out 2>first.err &
first=$!
wait_for_log D || fail "the run to be killed never started writing"
kill -9 "$first"; wait "$first" 2>/dev/null
[ -f .D.lock ] || fail "no lock file left by the killed run"
timeout 60 "$leggo" run second.yaml --out D >second.out 2>second.err; rc=$?
[ "$rc" -eq 0 ] || fail "a run after a killed one exited $rc ($(cat second.err))"
grep -q "took over the lock .* left by PID $first" second.err || fail "no word of the lock taken over: $(cat second.err)"
grep -q '"complete": true' D/metrics.json || fail "the run after a killed one did not publish"
[ ! -e .D.lock ] || fail "the lock file outlived the run that took it over"

if [ "$failures" -eq 0 ]; then echo "run folder lock: all checks passed"; exit 0; fi
echo "run folder lock: $failures checks failed"; exit 1
