#!/usr/bin/env bash
# `leggo run`, `gait` and `model` never destroy what they did not create
# (issue 16's reproducers, each checked on the file system afterwards):
# foreign --out targets, escaping names, trailing slashes, SIGTERM/SIGHUP/
# SIGINT over a complete run, a full disk, and output files over devices,
# symbolic links and FIFOs.
# Usage: data_safety.sh LEGGO SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
leggo=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/data_safety
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$here/cli_lib.sh"
# Every command runs under a time limit, so a hang fails as the step that
# hung (exit 124) rather than as the whole test's timeout.
expect_rc() {  # expect_rc WANT WHAT CMD...
  local want=$1 what=$2; shift 2
  timeout 90 "$@" >out.txt 2>err.txt; local rc=$?
  [ "$rc" -eq "$want" ] || fail "$what: exit $rc, wanted $want ($(cat err.txt))"
}
# Where the time goes, for a slow or loaded machine's log.
section() { echo "[${SECONDS} s] $*"; }

scenario short 0.5 > short.yaml
scenario long 60 > long.yaml

section "foreign --out targets"
# A regular file and a foreign folder as --out: refused, untouched.
echo precious > afile
expect_rc 2 "--out over a regular file" "$leggo" run short.yaml --out afile
[ "$(cat afile)" = precious ] || fail "--out deleted a regular file"
grep -q "not a folder" err.txt || fail "no clear message for --out afile: $(cat err.txt)"
mkdir victim && echo mine > victim/data.txt
expect_rc 2 "--out over a foreign folder" "$leggo" run short.yaml --out victim
[ "$(cat victim/data.txt)" = mine ] || fail "--out deleted a foreign folder"
expect_rc 2 "--log mcap over a foreign folder" "$leggo" run short.yaml --out victim --log mcap
[ "$(cat victim/data.txt)" = mine ] && [ ! -e victim/log.mcap ] || fail "--log mcap wrote into a foreign folder"
mkfifo apipe
expect_rc 2 "--log mcap, --out a FIFO" "$leggo" run short.yaml --out apipe --log mcap
[ -p apipe ] || fail "--out apipe --log mcap replaced the FIFO"
mkdir victim2.partial && echo mine > victim2.partial/x
expect_rc 2 "foreign D.partial" "$leggo" run short.yaml --out victim2
[ -f victim2.partial/x ] || fail "a foreign D.partial was deleted"

# A scenario name that climbs out of runs/.
mkdir -p runs other && echo mine > other/keep.txt
sed 's/^name: short/name: ..\/other/' short.yaml > escape.yaml
expect_rc 2 "an escaping scenario name" "$leggo" run escape.yaml
[ -f other/keep.txt ] || fail "name: ../other deleted a folder"
grep -q "key 'name'" err.txt || fail "no key named for name: ../other: $(cat err.txt)"

# A trailing slash names the folder; the run is published there.
expect_rc 0 "--out D/" "$leggo" run short.yaml --out D/
grep -q '"complete": true' D/metrics.json || fail "--out D/ did not publish D"
[ ! -e D.partial ] || fail "--out D/ left D.partial"

# Signals over a complete run: the complete run stays, the partial one is
# beside it and the message says where.
section "signals"
for sig in TERM HUP INT; do
  cp -r D keep
  # The previous signal's partial run (checked already) goes, so that the
  # wait below sees this run's log and not the last one's.
  rm -rf D.partial
  timeout 120 "$leggo" run long.yaml --out D >out.txt 2>err.txt &
  pid=$!
  # Wait until the run is under way (its staging folder has a log); a slow
  # or loaded machine may take several seconds to set the run up.
  for _ in $(seq 600); do [ -s D.partial/log.csv ] && break; sleep 0.1; done
  sleep 0.5
  kill -s "$sig" "$pid"
  wait "$pid"; rc=$?
  case $sig in TERM) want=143 ;; HUP) want=129 ;; INT) want=130 ;; esac
  # (A background job of a script starts with SIGINT ignored; leggo installs
  # its own handler, so SIGINT reaches it all the same.)
  [ "$rc" -eq "$want" ] || fail "SIG$sig: exit $rc, wanted $want ($(cat err.txt))"
  diff -r keep D >/dev/null || fail "SIG$sig replaced the complete run in D"
  grep -q '"complete": false' D.partial/metrics.json || fail "SIG$sig left no partial run in D.partial"
  grep -q "D.partial" err.txt || fail "SIG$sig did not say where the partial run is: $(cat err.txt)"
  rm -rf keep
done

# Signals that used to end a run silently (SIGQUIT, SIGUSR1: D.partial
# left, no message) stop it like the others, and SIGUSR2: 128 + the
# signal's number.
for sig in QUIT USR1 USR2; do
  rm -rf Q Q.partial
  "$leggo" run long.yaml --out Q >out.txt 2>err.txt &
  pid=$!
  for _ in $(seq 600); do [ -s Q.partial/log.csv ] && break; sleep 0.1; done
  kill -s "$sig" "$pid"
  wait "$pid"; rc=$?
  case $sig in QUIT) want=131 ;; USR1) want=138 ;; USR2) want=140 ;; esac
  [ "$rc" -eq "$want" ] || fail "SIG$sig: exit $rc, wanted $want ($(cat err.txt))"
  grep -q "interrupted by" err.txt || fail "SIG$sig ended the run without saying so: $(cat err.txt)"
  grep -q '"complete": false' Q/metrics.json || fail "SIG$sig: the run was not published marked complete: false"
done

section "signals to a suite"
# SIGTERM to the batch's parent alone: it starts no further run, passes the
# signal to the running one and waits for it (the child used to finish
# unreported), writes no report over part of a suite, and exits 143.
mkdir -p scenarios/three
printf 'name: three\nruns:\n  - {scenario: ../../long.yaml, seeds: 3}\n' > scenarios/three/suite.yaml
"$leggo" suite three --out suite_three --jobs 1 >suite.txt 2>&1 &
parent=$!
for _ in $(seq 600); do ls suite_three/runs/*.partial/log.csv >/dev/null 2>&1 && break; sleep 0.1; done
sleep 0.5
kill -TERM "$parent"
wait "$parent"; rc=$?
[ "$rc" -eq 143 ] || fail "a suite sent SIGTERM exited $rc, wanted 143 ($(tail -3 suite.txt))"
grep -q "interrupted by Terminated: 0 of 3 runs finished, no report written" suite.txt || fail "the suite's message: $(tail -4 suite.txt)"
pgrep -f "run (.*/)?suite_three/scenarios/" >/dev/null && fail "a run of the stopped suite is still running"
grep -q '"complete": false' suite_three/runs/long_seed1/metrics.json || fail "the suite's running run was not stopped and published"
[ ! -e suite_three/report.html ] || fail "a report was written over an interrupted suite"
[ ! -e suite_three/runs/long_seed2 ] || fail "the suite started a run after the signal"

section "signals to a suite's fault phases"
# The same while the suite's fault phases run (tools/fault_phases.py, one
# process with its own `leggo run`s): the script passes the signal on, the
# suite waits for it, writes no report and no fault table, exits 143.
mkdir -p scenarios/faults
printf 'name: faults\nruns:\n  - {scenario: ../../short.yaml}\nfault_phases: {legs: [RL], types: [limp], phases: 8, seeds: 1, first_seed: 1001}\n' \
  > scenarios/faults/suite.yaml
"$leggo" suite faults --out suite_faults --jobs 1 >faults.txt 2>&1 &
parent=$!
for _ in $(seq 900); do ls suite_faults/fault_phases/runs/*.partial/log.csv >/dev/null 2>&1 && break; sleep 0.1; done
sleep 0.3
kill -TERM "$parent"
wait "$parent"; rc=$?
[ "$rc" -eq 143 ] || fail "a suite sent SIGTERM in its fault phases exited $rc, wanted 143 ($(tail -3 faults.txt))"
grep -q "then the fault phases were stopped), no report written" faults.txt || fail "the suite's message: $(tail -4 faults.txt)"
pgrep -f "run (.*/)?suite_faults/fault_phases/scenarios/" >/dev/null && fail "a fault-phase run of the stopped suite is still running"
grep -lq '"complete": false' suite_faults/fault_phases/runs/*/metrics.json || fail "the running fault-phase run was not stopped and published"
[ ! -e suite_faults/report.html ] || fail "a report was written over an interrupted suite"
[ ! -e suite_faults/fault_phases/summary.json ] || fail "a fault table was written over interrupted fault phases"
[ "$(ls -d suite_faults/fault_phases/runs/*/ | wc -l)" -lt 8 ] || fail "the fault phases went on after the signal"
grep -q "then the fault phases (tools/fault_phases.py): 8 runs: 1 cases x 8 phases x 1 seeds" faults.txt ||
  fail "the suite did not say what its fault phases plan: $(head -3 faults.txt)"
# --full-fault-sweep: every type on every leg, the manifest's phases and
# seeds kept (the plan is said before any run; the suite is stopped then).
"$leggo" suite faults --out suite_full --jobs 1 --full-fault-sweep >full.txt 2>&1 &
parent=$!
for _ in $(seq 600); do grep -q "then the fault phases" full.txt && break; sleep 0.1; done
kill -TERM "$parent"
wait "$parent"
grep -q "then the fault phases, the full sweep (tools/fault_phases.py): 344 runs: 43 cases x 8 phases x 1 seeds" full.txt ||
  fail "--full-fault-sweep did not plan every type on every leg: $(head -3 full.txt)"

section "standard output"
expect_rc 1 "leggo model > /dev/full" sh -c "\"$leggo\" model > /dev/full"
grep -q "cannot write standard output" err.txt || fail "leggo model > /dev/full: no message ($(cat err.txt))"

section "interrupted publish"
# An interrupted publish (a kill between its two renames): the next run
# restores the previous folder first.
mv D D.old
expect_rc 0 "run after an interrupted publish" "$leggo" run short.yaml --out D
grep -q "restored" err.txt || fail "no note about restoring D from D.old: $(cat err.txt)"
[ ! -e D.old ] || fail "D.old left behind"

section "full disk"
# A full disk: non-zero exit, a message naming the file, the old run intact.
mkdir full
trap 'umount "$work/full" 2>/dev/null' EXIT
if mount -t tmpfs -o size=1m tmpfs full 2>/dev/null; then
  how="a 1 MiB tmpfs"
  scenario tiny 0.05 > tiny.yaml
  scenario fill 3 > fill.yaml  # a ~3 MB log
  expect_rc 0 "a tiny run on the small disk" "$leggo" run tiny.yaml --out full/D
  cp -r full/D keep
  # Each log kind, and a video beside the log: exit 1 (not a signal: HDF5
  # once crashed in its exit handler, 139), a message naming the file, the
  # previous run intact, nothing left behind.
  for kind in "--log csv" "--log hdf5" "--log both" "--log mcap" "--log csv,hdf5,mcap" "--log csv --video"; do
    # shellcheck disable=SC2086
    expect_rc 1 "a run that fills the disk ($kind)" "$leggo" run fill.yaml --out full/D $kind
    grep -q "No space left on device" err.txt || fail "full disk ($kind): unclear message: $(cat err.txt)"
    grep -q "nothing was published" err.txt || fail "full disk ($kind): no word that nothing was published: $(cat err.txt)"
    diff -r keep full/D >/dev/null || fail "full disk ($kind): the previous run folder changed"
    [ ! -e full/D.partial ] || fail "full disk ($kind): D.partial left behind"
    [ ! -e full/.D.lock ] || fail "full disk ($kind): the folder's lock left behind"
  done
  umount full
  rm -rf keep
else
  # Without mount rights: a file size limit gives the same failed writes.
  how="ulimit -f"
  cp -r D keep
  (trap '' XFSZ; ulimit -f 128; timeout 90 "$leggo" run short.yaml --out D >out.txt 2>err.txt); rc=$?
  [ "$rc" -eq 1 ] || fail "file size limit: exit $rc ($(cat err.txt))"
  grep -q "cannot write" err.txt || fail "file size limit: unclear message: $(cat err.txt)"
  diff -r keep D >/dev/null || fail "file size limit: the previous run folder changed"
  rm -rf keep
fi
echo "full disk checked with $how"

section "output files"
# Output files: never over a device, a symbolic link, a FIFO or a folder.
expect_rc 2 "--csv /dev/full" "$leggo" gait --vx 0.3 --cycles 1 --csv /dev/full
[ -c /dev/full ] || fail "/dev/full is no longer a device"
echo target > target && ln -s target link && mkfifo fifo
expect_rc 2 "--mjcf over a symbolic link" "$leggo" model --mjcf link
[ -L link ] && [ "$(cat target)" = target ] || fail "--mjcf replaced a symbolic link"
expect_rc 2 "--urdf over a FIFO" "$leggo" model --urdf fifo
[ -p fifo ] || fail "--urdf replaced a FIFO"
expect_rc 2 "--csv over a folder" "$leggo" gait --vx 0.3 --cycles 1 --csv victim
[ -f victim/data.txt ] || fail "--csv replaced a folder"
expect_rc 0 "--mjcf to a new file" "$leggo" model --mjcf model.xml
grep -q "<mujoco" model.xml || fail "--mjcf wrote no model"
ls -A | grep -q '^\.model' && fail "a temporary file was left beside model.xml"

section "done"
if [ "$failures" -eq 0 ]; then echo "data safety: all checks passed"; exit 0; fi
echo "data safety: $failures checks failed"; exit 1
