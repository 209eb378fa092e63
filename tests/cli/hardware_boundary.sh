#!/usr/bin/env bash
# The hardware boundary end to end (issue: leggo on a real robot): iceoryx's
# RouDi, `leggo sim-driver` as the external drive driver and `leggo serve
# --plant shm` as the controller, driven over DDS by `leggo teleop`.
#   1. without RouDi, and without a driver: a clear error, exit 4
#   2. teleop walks the robot ≥ 1 m through the boundary; then the controller
#      is killed (-9): the driver's watchdog damps the joints within its
#      timeout (the profile's drive_watchdog.command_timeout, 10 ms), checked
#      once a period
#   3. with the shipped driver timeout (2 periods), the driver is killed (-9)
#      while the robot is served: serve e-stops within 3 periods of the
#      driver's last state, says why, and exits 3
#   4. the example driver (examples/driver) exchanges states and commands
#      with serve, and its watchdog trips once serve has gone
#   5. one driver and one controller per link: a second of either is
#      refused at once, naming the first
# Every process here uses this test's own link name (a default link is
# per user: another test run of the same user on this machine must not
# join it).
# Walking in step 2 runs with --driver-timeout 100 (0.125 s, its largest): a test machine
# has no real-time kernel, and a loaded VM stalls a process now and then
# (12.8 ms seen here with this test's four processes on two cores, 52 ms
# under the sanitizers with two simulations beside it) — the shipped 2
# periods would stop the walk at the first stall; step 3 measures the
# shipped setting.
# Usage: hardware_boundary.sh LEGGO SOURCE_DIR WORK_DIR
set -u
leggo=$1 src=$2 work=$3/hardware_boundary
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# shellcheck source=cli_lib.sh
source "$src/tests/cli/cli_lib.sh"
scenario_file=$src/scenarios/flat_tripod.yaml
domain=83  # every DDS test has its own domain
link=hardware-boundary-$$
period_ms=1.25
started=()
cleanup() { for p in "${started[@]}"; do kill -9 "$p" 2>/dev/null; done; }
trap cleanup EXIT
t0=$SECONDS
section() { echo "[$((SECONDS - t0)) s] $*"; }
# wait_for FILE PATTERN SECONDS: until FILE has a line matching PATTERN
wait_for() {
  local i
  for ((i = 0; i < $3 * 10; i++)); do grep -qE -- "$2" "$1" 2>/dev/null && return 0; sleep 0.1; done
  return 1
}
# le A B: A <= B for decimals
le() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a <= b) }'; }

# RouDi, the test's own; a restarted one's log is kept as roudi.N.log.
start_roudi() {
  iox-roudi -l warning >roudi.log 2>&1 &
  roudi_pid=$!
  started+=("$roudi_pid")
  wait_for roudi.log "RouDi is ready for clients" 30 || fail "iox-roudi did not come up: $(tail -3 roudi.log)"
}
# A process killed (-9) while it publishes can die holding its port's lock
# in shared memory; iceoryx 2.0's RouDi then hangs when it next touches that
# port — a peer leaving, or its own clean-up (iceoryx issues #779, #1711).
# CI met what this looks like once: after the driver was killed in step 3,
# the example driver and serve of step 4 both ran and never saw each other
# (not reproduced here: the kill must land inside a publish). So after each step
# that kills a process, RouDi is restarted (as a user would after a crash,
# docs/guide/hardware-driver.md); one that hangs on SIGINT is killed. The survivor
# can hang closing its port too (CI: sim-driver, after SIGINT, once serve had
# been killed): serve and sim-driver then end by themselves after 3 s with
# the status they meant (hardware::closeLinkWithin), which is what the exit
# checks below see.
restart_roudi() {
  [ -n "${roudi_pid:-}" ] || return 0  # not ours: left alone
  # RouDi, told to stop, asks every process it knows to end; one killed that
  # it has not yet noticed (its monitor takes 1.5 s, more on a loaded
  # machine) fails that request, and RouDi 2.0 then aborts: so first until
  # it has noticed.
  wait_for roudi.log "not responding .* removing it" 20 || echo "note: RouDi did not notice the killed process within 20 s"
  kill -INT "$roudi_pid"
  local i
  for ((i = 0; i < 50; i++)); do kill -0 "$roudi_pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$roudi_pid" 2>/dev/null; then
    echo "note: RouDi did not end on SIGINT within 5 s (hung on a killed process's port): killed"
    kill -9 "$roudi_pid"
  fi
  wait "$roudi_pid" 2>/dev/null
  roudi_runs=$((${roudi_runs:-0} + 1))
  mv roudi.log "roudi.$roudi_runs.log"
  start_roudi
}

section "1. errors: no RouDi, no driver"
if [ -S /tmp/roudi ] && pgrep -x iox-roudi >/dev/null; then
  echo "a RouDi runs already on this machine: the no-RouDi check is skipped, that RouDi is used"
  roudi_pid=""
else
  expect 4 "RouDi is not running.*iox-roudi" "serve --plant shm without RouDi" \
    timeout 120 "$leggo" serve --sim "$scenario_file" --plant shm --duration 1 --domain $domain
  expect 4 "RouDi is not running" "sim-driver without RouDi" timeout 120 "$leggo" sim-driver "$scenario_file" --duration 1
  start_roudi
fi
expect 4 "no driver answered on link '$link'.*sim-driver" "serve --plant shm without a driver" \
  timeout 120 "$leggo" serve --sim "$scenario_file" --plant shm --link "$link" --driver-wait 1 --duration 1 --domain $domain

section "2. walk through the boundary; kill the controller"
# Background processes run bare (a `timeout` wrapper would take the kill
# meant for leggo): their --duration bounds them, the trap ends them.
"$leggo" sim-driver "$scenario_file" --link "$link" --duration 300 >driver_a.txt 2>&1 &
driver=$!
started+=("$driver")
"$leggo" serve --sim "$scenario_file" --plant shm --link "$link" --driver-timeout 100 --duration 240 \
  --domain $domain >serve_a.txt 2>&1 &
serve=$!
started+=("$serve")
# teleop listens 40 s: serve's start-up (controller tables, standing up) took
# 17 s under ASan on a loaded 2-core machine.
timeout 120 "$leggo" teleop --vx 0.3 --duration 40 --domain $domain >teleop.txt 2>&1
x=$(sed -nE 's/.*last odometry x ([-0-9.]+) m.*/\1/p' teleop.txt | tail -1)
if [ -z "$x" ]; then
  fail "teleop received no odometry: $(tail -3 teleop.txt) / serve: $(tail -5 serve_a.txt)"
elif ! le 1.0 "$x"; then
  fail "the robot walked only $x m through the shared-memory boundary: $(tail -8 serve_a.txt)"
else
  echo "walked $x m over DDS through the shared-memory boundary"
fi
grep -q "e-stop" serve_a.txt && fail "serve e-stopped while walking: $(grep e-stop serve_a.txt | head -2)"
kill -9 "$serve"
wait "$serve" 2>/dev/null
wait_for driver_a.txt "controller silent at" 30 || fail "the driver did not notice the controller's death: $(tail -3 driver_a.txt)"
kill -INT "$driver"
wait "$driver"
rc=$?
[ "$rc" -eq 0 ] || fail "sim-driver exited $rc after SIGINT: $(tail -3 driver_a.txt)"
# The kill is the last silence: a loaded machine can stall serve past the
# watchdog's 10 ms while it walks (a clean-clone run beside a build showed eight such trips, each
# followed by serve's next command) — those trips are the watchdog working.
silence=$(sed -nE 's/.*controller silent at [0-9.]+ s: drives damping, ([0-9.]+) ms after the last command.*/\1/p' driver_a.txt | tail -1)
before=$(sed -nE 's/.*controller silent at .*\(the check before: (-?[0-9.]+) ms\).*/\1/p' driver_a.txt | tail -1)
timeout_ms=$(sed -nE 's/.*drives damp after ([0-9.]+) ms without a command.*/\1/p' driver_a.txt | head -1)
if [ -z "$silence" ] || [ -z "$before" ] || [ -z "$timeout_ms" ]; then
  fail "no watchdog figures in the driver's output: $(cat driver_a.txt)"
else
  # The watchdog must trip at its first check past the timeout: the check
  # before it was still within the timeout, the tripping one past it. How
  # long after the timeout that check came is the loop's scheduling: within
  # a period on a quiet machine, but a loaded 2-core CI runner has stalled
  # the loop 19 ms (its jitter line below), so that is reported, not failed.
  # (The watchdog trips past the timeout; at the printed microseconds a trip
  # a few nanoseconds past it reads as the timeout itself, as CI once saw.)
  if le "$timeout_ms" "$silence" && le "$before" "$timeout_ms"; then
    echo "the controller killed: the drives damped $silence ms after its last command (timeout $timeout_ms ms; the check before: $before ms)"
    limit=$(awk -v t="$timeout_ms" -v p=$period_ms 'BEGIN { print t + 2 * p }')
    le "$silence" "$limit" || echo "note: the loop checked $(awk -v s="$silence" -v b="$before" 'BEGIN { printf "%.2f", s - b }') ms after the check before (a stall of this machine; the period is $period_ms ms)"
  else
    fail "the drives damped $silence ms after the last command, the check before at $before ms; wanted the first check past the $timeout_ms ms timeout"
  fi
fi
grep -qE "round trip, state sent -> the command answering it received: p50 [0-9.]+ us, p99 [0-9.]+ us" driver_a.txt ||
  fail "no round-trip latency in the driver's summary: $(tail -8 driver_a.txt)"
grep -E "round trip|loop:" driver_a.txt

section "3. kill the driver: serve e-stops within 3 periods (shipped timeout)"
restart_roudi  # serve was killed in step 2
"$leggo" sim-driver "$scenario_file" --link "$link" --duration 300 >driver_b.txt 2>&1 &
driver=$!
started+=("$driver")
"$leggo" serve --sim "$scenario_file" --plant shm --link "$link" --duration 240 --domain $domain \
  >serve_b.txt 2>err_b.txt &
serve=$!
started+=("$serve")
wait_for driver_b.txt "controller connected" 180 || fail "serve never answered the driver: $(tail -3 serve_b.txt err_b.txt)"
sleep 2
kill -9 "$driver"
wait "$driver" 2>/dev/null
sleep 1  # serve notices within milliseconds; a second is plenty on a slow machine
grep -q "e-stop: driver silent" err_b.txt || fail "serve did not stop the robot: $(tail -3 serve_b.txt err_b.txt)"
# While the driver stays dead, rt/diagnostics keeps coming (once a second:
# it once sent one ERROR and then nothing) and calls the sensors stale (it
# once went on saying "imu: samples arriving"). teleop prints each status
# whose message changed; the stale ones count the seconds.
timeout 60 "$leggo" teleop --vx 0 --duration 4 --domain $domain >teleop_b.txt 2>&1
stale=$(grep -c "leggo: imu: stale: no state from the plant for" teleop_b.txt)
[ "$stale" -ge 3 ] || fail "rt/diagnostics said the IMU stale $stale times in 4 s, wanted a report each second: $(cat teleop_b.txt)"
grep -q "leggo: robot: e-stop: driver silent" teleop_b.txt || fail "rt/diagnostics did not say why the robot stopped: $(cat teleop_b.txt)"
grep -q "samples arriving" teleop_b.txt && fail "rt/diagnostics called a dead driver's IMU healthy: $(cat teleop_b.txt)"
kill -INT "$serve"
wait "$serve"
rc=$?
[ "$rc" -eq 3 ] || fail "serve exited $rc after its driver died, wanted 3 (safe stop): $(tail -3 err_b.txt)"
periods=$(sed -nE 's/.*driver lost: silent at the end; that silence was noticed [0-9.]+ ms \(([0-9.]+) periods\).*/\1/p' serve_b.txt)
if [ -z "$periods" ]; then
  fail "serve did not report the driver lost: $(cat serve_b.txt)"
elif le "$periods" 3; then
  echo "the driver killed: serve stopped the robot $periods periods after its last state"
else
  fail "serve noticed the dead driver $periods periods after its last state, wanted at most 3"
fi
grep -q "leggo: robot: e-stop: driver silent" serve_b.txt || fail "the diagnostics do not say why the robot stopped"

section "4. the example driver (the template in docs/guide/hardware-driver.md) against serve"
restart_roudi  # the driver was killed in step 3
example=$(dirname "$leggo")/../../examples/driver/leggo-example-driver
# It runs until told to stop (serve took over 20 s to start on a loaded
# machine, and the example, then given 20 s, ended before serve did).
"$example" --link "$link" --duration 600 >example.txt 2>&1 &
driver=$!
started+=("$driver")
wait_for example.txt "leggo-example-driver: link" 30 || fail "the example driver did not start: $(cat example.txt)"
# Its fake drives are no robot: the state machine stops it (a joint out of
# range) as it should; the link is what is checked here.
timeout 120 "$leggo" serve --sim "$scenario_file" --plant shm --link "$link" --driver-timeout 40 --duration 2 \
  --domain $domain >serve_c.txt 2>&1
received=$(sed -nE 's/.*since the loop began: ([0-9]+) states received.*/\1/p' serve_c.txt)
[ -n "$received" ] && [ "$received" -ge 1000 ] || fail "serve took ${received:-no} states from the example driver: $(tail -5 serve_c.txt)"
sleep 1
kill -INT "$driver"
wait "$driver"
# Damping once serve has gone (a loaded machine can also stall serve past
# the 10 ms now and then while it runs: more trips, each the watchdog working).
grep -qE "[0-9]+ commands received \(0 lost\); watchdog tripped [1-9][0-9]* times, damping at the end" example.txt ||
  fail "the example driver's summary: $(cat example.txt)"
grep "leggo-example-driver: [0-9]" example.txt

section "4b. the serve loop as a program of its own (examples/serve_robot), no scenario, no simulator"
restart_roudi
"$leggo" sim-driver "$scenario_file" --link "$link" --duration 300 >driver_e.txt 2>&1 &
driver=$!
started+=("$driver")
wait_for driver_e.txt "link '$link'" 60 || fail "sim-driver did not start: $(cat driver_e.txt)"
robot_program=$(dirname "$leggo")/../../examples/serve_robot/leggo-serve-robot
timeout 120 "$robot_program" "$src/config/robots/bruce.yaml" "$src/config/controller.yaml" "$src/config/gaits.yaml" \
  --link "$link" --driver-timeout 100 --duration 4 --domain $domain >serve_e.txt 2>&1
rc=$?
[ "$rc" -eq 0 ] || fail "leggo-serve-robot exited $rc: $(tail -5 serve_e.txt)"
received=$(sed -nE 's/.*since the loop began: ([0-9]+) states received.*/\1/p' serve_e.txt)
[ -n "$received" ] && [ "$received" -ge 1000 ] || fail "leggo-serve-robot took ${received:-no} states: $(tail -5 serve_e.txt)"
grep -qE "state (standing_up|standing)," serve_e.txt || fail "leggo-serve-robot did not stand: $(head -3 serve_e.txt)"
kill -INT "$driver"
wait "$driver"
grep "leggo-serve-robot: " serve_e.txt | head -1

section "5. one driver, one controller per link"
# Two drivers on one link used to run side by side: both answered every
# command, and serve counted their interleaved sequences as thousands of
# restarts without saying why. Now the second is refused, naming the first.
"$leggo" sim-driver "$scenario_file" --link "$link" --duration 300 >driver_d.txt 2>&1 &
driver=$!
started+=("$driver")
wait_for driver_d.txt "link '$link'" 60 || fail "sim-driver did not start: $(cat driver_d.txt)"
expect 4 "link '$link' already has a driver: PID $driver \(leggo-sim-driver.*this driver \(leggo-example-driver, PID [0-9]+\) is refused" \
  "a second driver on the link" timeout 60 "$example" --link "$link" --duration 5
"$leggo" serve --sim "$scenario_file" --plant shm --link "$link" --driver-timeout 100 --duration 120 \
  --domain $domain >serve_d.txt 2>&1 &
serve=$!
started+=("$serve")
wait_for driver_d.txt "controller connected" 180 || fail "serve never answered the driver: $(tail -3 serve_d.txt)"
expect 4 "link '$link' is already served by a controller: PID $serve \(leggo-serve" "a second controller on the link" \
  timeout 120 "$leggo" serve --sim "$scenario_file" --plant shm --link "$link" --driver-wait 1 --duration 1 --domain $domain
kill -INT "$serve"
wait "$serve"
kill -INT "$driver"
wait "$driver"
grep -q " 0 driver restarts" serve_d.txt || fail "the first serve saw driver restarts beside a refused second driver: $(grep restarts serve_d.txt)"

if [ -n "${roudi_pid:-}" ]; then
  kill -INT "$roudi_pid"
  wait "$roudi_pid" 2>/dev/null
fi
section "done"
if [ "$failures" -eq 0 ]; then
  echo "hardware boundary: all checks passed"
else
  echo "hardware boundary: $failures checks failed"
  exit 1
fi
