#!/usr/bin/env bash
# Bad input on the command line and in files ends in exit 2 (or 1 for a
# system failure) with a message, never a crash, a traceback, a hang or a
# silently wrong value (issue 16's reproducers).
# Usage: bad_input.sh LEGGO SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
leggo=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/bad_input
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$here/cli_lib.sh"

scenario s 1.5 > s.yaml

expect 2 "seed" "--seed -1" "$leggo" run s.yaml --seed -1 --out r
expect 2 "seed" "--seed 1.5" "$leggo" run s.yaml --seed 1.5 --out r
expect 2 "seed" "--seed 2^32" "$leggo" run s.yaml --seed 4294967296 --out r
expect 2 "mode" "--mode open_loop" "$leggo" run s.yaml --mode open_loop --out r
sed 's/^duration: 1.5/duration: 1.5\nseed: 1.5/' s.yaml > seed.yaml
expect 2 "seed.yaml:11: key 'seed'" "seed: 1.5 in a scenario" "$leggo" run seed.yaml --out r
expect 2 "plant-seed" "--plant-seed -1" "$leggo" run s.yaml --plant-seed -1 --out r
# IMU noise in a scenario whose plant models its IMU from the datasheet.
printf 'noise: {imu_gyro: 0.001}\n' | cat s.yaml - > imu_noise.yaml
expect 2 "imu_noise.yaml:[0-9]+: key 'noise.imu_\*'.*models its IMU itself" "noise.imu_gyro on the datasheet IMU" \
  "$leggo" run imu_noise.yaml --out r
# A μ whose draws the plant cannot keep within what a scenario may ask for.
sed 's/^terrain: {type: flat}/terrain: {type: flat, friction: 4.5}/' s.yaml > mu.yaml
expect 2 "mu.yaml:[0-9]+: key 'terrain.friction'.*cannot be honoured.*ground_friction" "μ 4.5 on the realistic plant" \
  "$leggo" run mu.yaml --out r
# The lidar's height scan (plant height_scan): a rate above the control
# rate, a grid of no rays or of more than a scan holds.
printf 'plant_overrides: {height_scan.rate: 1000, height_scan.latency: 0}\n' | cat s.yaml - > scan_rate.yaml
expect 2 "key 'height_scan.rate': 1000 Hz is above the control rate" "height_scan.rate 1000 Hz" "$leggo" run scan_rate.yaml --out r
printf 'plant_overrides: {height_scan.rows: 0}\n' | cat s.yaml - > scan_rows.yaml
expect 2 "scan_rows.yaml:[0-9]+: key 'plant_overrides.height_scan.rows'" "height_scan.rows 0" "$leggo" run scan_rows.yaml --out r
printf 'plant_overrides: {height_scan.rows: 64, height_scan.columns: 64}\n' | cat s.yaml - > scan_many.yaml
expect 2 "key 'plant_overrides.height_scan.columns'.*more than a scan" "a 64 x 64 scan" "$leggo" run scan_many.yaml --out r
expect 2 "terrain-seed" "--terrain-seed 2^32" "$leggo" run s.yaml --terrain-seed 4294967296 --out r
sed 's/^duration: 1.5/duration: 1.5\nterrain_seed: x/' s.yaml > seed.yaml
expect 2 "seed.yaml:11: key 'terrain_seed'" "terrain_seed: x in a scenario" "$leggo" run seed.yaml --out r
[ ! -e r ] || fail "a rejected run left a folder"
# A command faster than the gait can walk is said at load, with the limit (the run goes on, cut).
sed 's/vx: 0.3/vx: 9/' s.yaml > fast.yaml
expect 0 "the command at t = 0.000 s asks for 9.000 m/s; tripod walks at most [0-9.]+ m/s" "vx: 9 in a scenario" \
  "$leggo" run fast.yaml --out fast_run
rm -rf fast_run
# A gait asked to walk at a frequency where it cannot at all (the wave's lift
# alone past the joints' envelope at 1 Hz, the paper's controller keeping
# it): refused at load, with the frequency it walks up to.
sed 's/^gait: tripod/gait: wave/' s.yaml > wave.yaml
expect 2 "key 'step_frequency': wave cannot walk at 1.000 Hz: .* it walks up to [0-9.]+ Hz" \
  "the wave at 1 Hz, paper's controller" "$leggo" run wave.yaml --mode paper --out wave_run
[ ! -e wave_run ] || fail "a refused run left a folder"

# Paths (issue 32): refused at load with the file, line and key.
path_scenario() {  # path_scenario FILE 'POINTS' [EXTRA LINE]
  grep -v -e '^command:' -e '^  - {t: 0.0, vx: 0.3}' s.yaml > "$1"
  printf 'path:\n  speed: 0.3\n  points: [%s]\n%s\n' "$2" "${3:-}" >> "$1"
}
path_scenario one_point.yaml '{x: 1, y: 0}'
expect 2 "one_point.yaml:[0-9]+: key 'path.points'.*at least 2 points" "a path of one point" "$leggo" run one_point.yaml --out r
path_scenario repeated.yaml '{x: 0, y: 0}, {x: 1, y: 0}, {x: 1, y: 0}'
expect 2 "repeated.yaml:[0-9]+: key 'path.points\[2\].x'.*repeats the point before" "a repeated point" \
  "$leggo" run repeated.yaml --out r
path_scenario nan.yaml '{x: 0, y: 0}, {x: .nan, y: 1}'
expect 2 "nan.yaml:[0-9]+: key 'path.points\[1\].x'" "a NaN in a path" "$leggo" run nan.yaml --out r
path_scenario heading.yaml '{x: 0, y: 0}, {x: 1, y: 0, heading: 270}'
expect 2 "heading.yaml:[0-9]+: key 'path.points\[1\].heading'.*\[-180, 180\]" "a heading of 270 deg" \
  "$leggo" run heading.yaml --out r
path_scenario both.yaml '{x: 0, y: 0}, {x: 1, y: 0}' 'command: [{t: 0, vx: 0.3}]'
expect 2 "both.yaml:[0-9]+: key 'command'.*a command or a path, not both" "a command and a path" "$leggo" run both.yaml --out r
path_scenario distance.yaml '{x: 0, y: 0}, {x: 1, y: 0}' 'distance: 5'
expect 2 "distance.yaml:[0-9]+: key 'distance'.*ends at its goal" "a distance on a path" "$leggo" run distance.yaml --out r
[ ! -e r ] || fail "a refused path run left a folder"
# A goal out of reach in the duration: the run ends, says so, exits 7.
path_scenario far.yaml '{x: 0, y: 0}, {x: 20, y: 0}'
expect 7 "the path's goal was not reached \([0-9.]+ m from it" "a goal 20 m off in 1.5 s" "$leggo" run far.yaml --out far_run
rm -rf far_run
# A command that does not exist is named, with the nearest one; `help` is one.
expect 2 "no command 'runn'; did you mean 'run'\\?" "leggo runn" "$leggo" runn s.yaml
expect 2 "no command 'plott'; did you mean 'plot'" "leggo plott" "$leggo" plott
expect 2 "leggo help: no command 'nope'" "leggo help nope" "$leggo" help nope
"$leggo" help run > help.txt && grep -q "run one simulated experiment" help.txt || fail "leggo help run does not show run's help"
"$leggo" help > help.txt && grep -q "SUBCOMMAND" help.txt || fail "leggo help does not show the command list"
expect 2 "finite" "--frequency nan" "$leggo" gait --vx 0.3 --frequency nan --csv g.csv
expect 2 "finite" "gait --vx inf" "$leggo" gait --vx inf --csv g.csv
expect 2 "finite" "teleop --vx nan" "$leggo" teleop --vx nan --duration 1
expect 2 "finite" "teleop --duration nan" "$leggo" teleop --vx 0.1 --duration nan
# No robot on the domain (85: no test serves on it): commands into the void fail.
expect 4 "no robot answered" "teleop without a robot" "$leggo" teleop --vx 0.1 --duration 1 --domain 85
expect 2 "finite" "serve --duration nan" "$leggo" serve --sim s.yaml --duration nan
expect 2 "not a regular file" "--robot /dev/zero" "$leggo" model --robot /dev/zero
mkfifo fifo
expect 2 "not a regular file" "--robot FIFO" "$leggo" model --robot fifo
printf 'name: x\n---\nname: y\n' > two.yaml
expect 2 "second YAML document" "two documents" "$leggo" model --robot two.yaml

# A plant profile out of its range names its file, line and key; so does a
# terrain feature.
sed 's/^  bits: 14 .*/  bits: 4/' "$src/config/plants/realistic.yaml" > plant.yaml
{ cat s.yaml; echo "plant: plant.yaml"; } > with_plant.yaml
expect 2 "plant.yaml:[0-9]+: key 'encoder.bits'" "a 4-bit encoder" "$leggo" run with_plant.yaml --out r
sed 's/^terrain: {type: flat}/terrain: {type: flat, features: [{type: ramp, at: 3, length: 2, angle: 60}]}/' s.yaml > steep.yaml
expect 2 "steep.yaml:[0-9]+: key 'terrain.features\[0\].angle'" "a 60 deg ramp" "$leggo" run steep.yaml --out r
[ ! -e r ] || fail "a rejected run left a folder"

# Numbers that meant nothing (issue 37, case 4): each was accepted and ran,
# exit 0 or a "fall" at t = 0.004 s. Now exit 2 at the key, before any run.
sed 's/^  linear_acceleration: 1.0 /  linear_acceleration: 1e-320 /' "$src/config/controller.yaml" > creep.yaml
sed "s|^controller: .*|controller: $work/creep.yaml|" s.yaml > creep_scenario.yaml
expect 2 "creep.yaml:[0-9]+: key 'locomotion.linear_acceleration'.*denormal" "linear_acceleration: 1e-320" \
  "$leggo" run creep_scenario.yaml --out r
{ cat s.yaml; echo "fall: {tilt: 1e-320}"; } > tilt.yaml
expect 2 "tilt.yaml:[0-9]+: key 'fall.tilt'" "fall.tilt: 1e-320" "$leggo" run tilt.yaml --out r
{ cat s.yaml; echo "payload: 30"; } > heavy.yaml
expect 2 "heavy.yaml:[0-9]+: key 'payload'.*payload_max is 5 kg" "a 30 kg payload on a 5 kg robot" "$leggo" run heavy.yaml --out r
sed 's/^step_frequency: 1.0/step_frequency: "1.0"/' s.yaml > quoted.yaml
expect 2 "quoted.yaml:[0-9]+: key 'step_frequency'.*without quotes" "a quoted number" "$leggo" run quoted.yaml --out r
{ cat s.yaml; printf 'faults:\n  - {t: 0.5, type: limp, leg: FL, joint: femur}\n  - {t: 0.5, type: locked, leg: FL, joint: femur}\n'; } > two_faults.yaml
expect 2 "two_faults.yaml:[0-9]+: key 'faults\[1\].type'.*same drive" "limp and locked on one joint" \
  "$leggo" run two_faults.yaml --out r
[ ! -e r ] || fail "a rejected run left a folder"

# A suite item's overrides are checked like scenario keys.
mkdir -p scenarios/escape
printf 'name: escape\nruns:\n  - {scenario: ../../s.yaml, name: ../victim}\n' > scenarios/escape/suite.yaml
expect 2 "suite.yaml:3: key 'runs\[0\].name'" "a suite run named ../victim" "$leggo" suite escape --out suite_escape
printf 'name: fast\nruns:\n  - {scenario: ../../s.yaml, step_frequency: 50}\n' > scenarios/escape/suite.yaml
expect 2 "key 'runs\[0\].step_frequency'" "a suite step frequency of 50 Hz" "$leggo" suite escape --out suite_escape
# A suite's variants: a mode, a plant file and a name are checked too.
printf 'name: v\nvariants:\n  - {name: a, mode: open_loop}\nruns:\n  - {scenario: ../../s.yaml}\n' > scenarios/escape/suite.yaml
expect 2 "suite.yaml:3: key 'variants\[0\].mode'" "a variant mode open_loop" "$leggo" suite escape --out suite_escape
printf 'name: v\nvariants:\n  - {name: a, plant: none.yaml}\nruns:\n  - {scenario: ../../s.yaml}\n' > scenarios/escape/suite.yaml
expect 2 "key 'variants\[0\].plant'.*no such plant profile" "a variant's missing plant file" "$leggo" suite escape --out suite_escape
printf 'name: v\nvariants:\n  - {name: a}\n  - {name: a}\nruns:\n  - {scenario: ../../s.yaml}\n' > scenarios/escape/suite.yaml
expect 2 "key 'variants\[1\].name'.*names two variants" "two variants of one name" "$leggo" suite escape --out suite_escape
# A suite's fault phases: what tools/fault_phases.py refuses is refused before any run starts.
printf 'name: f\nruns:\n  - {scenario: ../../s.yaml}\nfault_phases: {legs: [XL], phases: 8, seeds: 3, first_seed: 1001}\n' \
  > scenarios/escape/suite.yaml
expect 2 "suite.yaml:4: key 'fault_phases'.*bad leg 'XL'" "a fault-phase leg XL" "$leggo" suite escape --out suite_escape
printf 'name: f\nruns:\n  - {scenario: ../../s.yaml}\nfault_phases: {legs: [RL], phases: 0, seeds: 3, first_seed: 1001}\n' \
  > scenarios/escape/suite.yaml
expect 2 "key 'fault_phases.phases'" "fault phases: 0 phases" "$leggo" suite escape --out suite_escape
[ ! -e suite_escape/runs ] || fail "a rejected suite started runs"

# The report: a short run reports; unwritable folders fail with a message.
expect 0 "run folder" "a 1.5 s run" "$leggo" run s.yaml --out short
expect 0 "report.html" "report of a 1.5 s run" "$leggo" report short --out rep
grep -q "<img" rep/report.html || fail "the short run's report has no figures"
expect 2 "not a tools/fault_phases.py folder" "report --fault-phases of a run folder" \
  "$leggo" report short --out rep2 --fault-phases short
# A suite's fault phases end in its report: one row per case, as many runs as ran.
mkdir -p scenarios/faults
printf 'name: faults\nruns:\n  - {scenario: ../../s.yaml}\nfault_phases: {legs: [RL], types: [weak], phases: 2, seeds: 1, first_seed: 1001}\n' \
  > scenarios/faults/suite.yaml
expect 0 "report:" "a suite with fault phases" "$leggo" suite faults --out suite_faults --jobs 2
[ "$(ls -d suite_faults/fault_phases/runs/*/ | wc -l)" -eq 2 ] || fail "the suite's fault phases ran $(ls -d suite_faults/fault_phases/runs/*/ | wc -l) runs, wanted 2"
grep -q "<tr><td>weak</td><td>RL</td><td>2</td>" suite_faults/report.html || fail "the suite's report has no fault-phase row"
echo x > afile
expect 1 "cannot create" "report --out under a file" "$leggo" report short --out afile/rep
expect 1 "cannot" "suite --out under a file" "$leggo" suite paper --out afile/suite
mkdir mine && echo x > mine/thesis.tex
expect 2 "not empty" "report --out a foreign folder" "$leggo" report short --out mine
[ -f mine/thesis.tex ] && [ "$(ls mine)" = thesis.tex ] || fail "report wrote into a foreign folder"
echo '{"complete": tru' > broken.json && cp -r short broken && cp broken.json broken/metrics.json
expect 2 "metrics.json:1" "report of a broken metrics.json" "$leggo" report broken --out rep

if [ "$failures" -eq 0 ]; then echo "bad input: all checks passed"; exit 0; fi
echo "bad input: $failures checks failed"; exit 1
