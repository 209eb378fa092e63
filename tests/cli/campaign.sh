#!/usr/bin/env bash
# `leggo campaign`: a small campaign run locally and on a single-node Slurm
# cluster that this test starts (munged, slurmctld, slurmd) and stops; the
# two give identical metrics run by run and the same summary. Then its bad
# input: each refused with the file, key and line.
# Usage: campaign.sh LEGGO SOURCE_DIR WORK_DIR
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
leggo=$(realpath "$1") src=$(realpath "$2") work=$(realpath "$3")/campaign
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$here/cli_lib.sh"
source "$here/slurm_cluster.sh"
trap slurm_stop EXIT

# 2 speeds × 2 controllers × 2 seeds, a metre each on flat ground. The
# scenario is named relative to the campaign file (resumed below by its full path).
cat > tiny.yaml <<YAML
name: tiny
scenario: $(realpath --relative-to="$work" "$src/scenarios/flat_tripod.yaml")
seeds: 2
distance: 1.0   # m
duration: 8.0   # s
grid:
  speed: [0.3, 0.5]               # m/s
  controller: [paper, closed_loop]
YAML

timeout 900 "$leggo" campaign tiny.yaml --out local --jobs 2 > local.txt 2>&1 || fail "local campaign: exit $? ($(tail -3 local.txt))"
grep -q "8 of 8 finished runs succeeded" local.txt || fail "local campaign: not every run walked ($(tail -12 local.txt))"
for f in summary.json campaign.html boxes.png; do [ -s "local/$f" ] || fail "local campaign: no $f"; done

# Interrupted (issue 37, case 6): SIGTERM to the campaign alone. It passes
# the signal to its running run, waits for it, exits 143, and its summary
# says incomplete and scores only the finished runs (it used to score every
# unfinished run as a failure, exit 0). --resume runs only the rest; the
# summary then equals the uninterrupted one.
stop_campaign() {  # stop_campaign OUT SIGNAL WANTED_EXIT: start tiny.yaml into OUT, signal it after its first run
  "$leggo" campaign tiny.yaml --out "$1" --jobs 1 > "$1.out" 2>&1 &
  local parent=$! rc
  for _ in $(seq 1200); do grep -q "\[1/8\]" "$1.out" && break; sleep 0.05; done
  kill -s "$2" "$parent"
  wait "$parent"; rc=$?
  [ "$rc" -eq "$3" ] || fail "a campaign sent SIG$2 exited $rc, wanted $3 ($(tail -5 "$1.out"))"
}
stop_campaign stopped TERM 143
grep -q "Terminated: starting no further run" stopped.out || fail "the campaign did not say it stops: $(tail -5 stopped.out)"
grep -q "interrupted by Terminated; the campaign is incomplete" stopped.out || fail "no word of an incomplete campaign"
grep -qE "incomplete: [0-9]+ of 8 runs not finished \([0-9]+ not run" stopped.out || fail "the summary does not say incomplete: $(tail -8 stopped.out)"
pgrep -f "run $work/stopped/scenarios" >/dev/null && fail "a run of the stopped campaign is still running"
grep -q "interrupted by Terminated" stopped/runs/*/seed*.txt || fail "the running run did not get the SIGTERM"
expect 5 "incomplete: [0-9]+ of 8 runs not finished" "--summarize on an interrupted campaign" \
  "$leggo" campaign tiny.yaml --out stopped --summarize
# Resumed by full paths where it was started by relative ones: the same plan.
timeout 900 "$leggo" campaign "$work/tiny.yaml" --out "$work/stopped" --resume --jobs 2 > resumed.txt 2>&1 ||
  fail "--resume: exit $? ($(tail -5 resumed.txt))"
grep -qE "resuming $work/stopped: [1-7] of 8 runs finished, [1-7] to run" resumed.txt || fail "--resume: $(head -3 resumed.txt)"
grep -q "8 of 8 finished runs succeeded" resumed.txt || fail "--resume did not finish the campaign: $(tail -10 resumed.txt)"
same_summary() {  # same_summary A B: the same cells, runs and successes
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
a, b = (json.load(open(f"{d}/summary.json")) for d in sys.argv[1:3])
key = lambda s: [(c["cell"], c["runs"], c["finished"], c["successes"]) for c in s["cells"]] + [s["complete"]]
sys.exit(0 if key(a) == key(b) else 1)
PY
}
same_summary local stopped || fail "the resumed campaign's summary differs from the uninterrupted one's"
sed 's/^seeds: 2/seeds: 3/' tiny.yaml > tiny3.yaml
expect 2 "cannot resume stopped: its campaign .*the campaign file plans it now" \
  "--resume with a changed plan" "$leggo" campaign tiny3.yaml --out stopped --resume
# A second interrupted campaign, for the Slurm cluster to resume.
stop_campaign stopped_for_slurm INT 130
expect 2 "holds no planned campaign" "--resume of nothing" "$leggo" campaign tiny.yaml --out nowhere --resume

if slurm_start "$work/cluster"; then
  timeout 900 "$leggo" campaign tiny.yaml --out stopped_for_slurm --resume --slurm --wait > slurm_resume.txt 2>&1 ||
    fail "--resume on Slurm: exit $? ($(tail -5 slurm_resume.txt))"
  same_summary local stopped_for_slurm || fail "the campaign resumed on Slurm differs from the uninterrupted one"
  # Without logs on Slurm (--log none, handed to each run), with them locally.
  timeout 900 "$leggo" campaign tiny.yaml --out slurm --slurm --wait --log none > slurm.txt 2>&1 ||
    fail "Slurm campaign: exit $? ($(tail -5 slurm.txt))"
  cat slurm.txt
  grep -q "submitted to Slurm as array job" slurm.txt || fail "Slurm campaign: no array job"
  slurm_stop
  ls slurm/runs/*/seed*/log.csv slurm/runs/*/seed*/log_columns.json >/dev/null 2>&1 &&
    fail "--log none: a Slurm run wrote a log"
  ls local/runs/*/seed*/log.csv >/dev/null 2>&1 || fail "the local campaign's runs wrote no log.csv"
  # Run by run, the same metrics (the wall-clock ones aside), and the same
  # summary: logging or not changes nothing a run measures.
  /usr/bin/python3 - local slurm <<'PY' || fail "local and Slurm campaigns differ"
import json, sys
local, slurm = sys.argv[1], sys.argv[2]
plan = json.load(open(f"{local}/plan.json"))
timing = {"wall_time_s", "real_time_factor", "outside_step_share"}
differ = 0
for run in plan["runs"]:
    rel = run["folder"].split(f"/{local}/", 1)[1]
    a = json.load(open(f"{local}/{rel}/metrics.json"))
    b = json.load(open(f"{slurm}/{rel}/metrics.json"))
    for key in sorted(set(a) | set(b)):
        if key in timing or key == "plant":
            continue
        if a.get(key) != b.get(key):
            print(f"{rel}: {key} {a.get(key)} locally, {b.get(key)} on Slurm"); differ += 1
    if {k: v for k, v in a["plant"].items() if k != "source"} != {k: v for k, v in b["plant"].items() if k != "source"}:
        print(f"{rel}: the plants differ"); differ += 1
sa, sb = json.load(open(f"{local}/summary.json")), json.load(open(f"{slurm}/summary.json"))
if [(c["cell"], c["successes"]) for c in sa["cells"]] != [(c["cell"], c["successes"]) for c in sb["cells"]]:
    print("the summaries differ"); differ += 1
print(f"{len(plan['runs'])} runs compared, {differ} differences")
sys.exit(1 if differ else 0)
PY
else
  fail "could not start the single-node Slurm cluster"
fi

# Several scenarios as a grid parameter: each cell is one of them.
cat > two.yaml <<YAML
name: two
seeds: 1
distance: 0.5   # m
duration: 6.0   # s
grid:
  scenario: [$src/scenarios/flat_tripod.yaml, $src/scenarios/rough_terrain.yaml]
  controller: [closed_loop]
YAML
timeout 900 "$leggo" campaign two.yaml --out two --jobs 2 > two.txt 2>&1 || fail "two-scenario campaign: exit $? ($(tail -3 two.txt))"
grep -q "scenario=flat_tripod,controller=closed_loop" two.txt && grep -q "scenario=rough_terrain,controller=closed_loop" two.txt \
  || fail "two-scenario campaign: not one cell per scenario ($(tail -6 two.txt))"
grep -q "2 of 2 finished runs succeeded" two.txt || fail "two-scenario campaign: ($(tail -6 two.txt))"

# Evaluation seeds and the estimator as a parameter: first_seed 1001 runs
# seed 1001 (into seed1001), each cell with its filter in its scenario.
cat > eval.yaml <<YAML
name: eval
scenario: $src/scenarios/flat_tripod.yaml
seeds: 1
first_seed: 1001
distance: 0.3   # m
duration: 5.0   # s
grid:
  estimator: [linear_kf, invariant_ekf]
YAML
timeout 900 "$leggo" campaign eval.yaml --out eval --jobs 2 > eval.txt 2>&1 || fail "evaluation-seed campaign: exit $? ($(tail -3 eval.txt))"
for f in linear_kf invariant_ekf; do
  [ -s "eval/runs/estimator=$f/seed1001/metrics.json" ] || fail "no run of estimator=$f on seed 1001: $(ls eval/runs/*)"
  grep -q "^estimator: $f" "eval/scenarios/estimator=${f}_seed1001.yaml" || fail "the $f cell's scenario does not name its filter"
  grep -q '"state_estimator_filter": "'$f'"' "eval/runs/estimator=$f/seed1001/metrics.json" || fail "the $f cell did not run $f"
done

# A controller key and a plant key as parameters (controller.KEY,
# plant.KEY): each cell's scenario sets them over the files, and the
# commanded foot's travel in z (FL_cmd_z in the log, not the controller's
# own parameter) grows by at least the swing heights' difference (0.08 m;
# measured 0.106: the swing also meets its foothold still moving down).
cat > keys.yaml <<YAML
name: keys
scenario: $src/scenarios/flat_tripod.yaml
seeds: 1
distance: 0.3   # m
duration: 4.0   # s
grid:
  controller.locomotion.swing_height: [0.06, 0.14]
  plant.joint_friction.coulomb: [2]
YAML
timeout 900 "$leggo" campaign keys.yaml --out keys --jobs 2 > keys.txt 2>&1 || fail "key campaign: exit $? ($(tail -3 keys.txt))"
for h in 0.06 0.14; do
  cell="controller.locomotion.swing_height=$h,plant.joint_friction.coulomb=2"
  grep -q "^  locomotion.swing_height: $h" "keys/runs/$cell/seed1/scenario.yaml" || fail "the run of $cell does not carry its swing height"
  grep -q "^  joint_friction.coulomb: 2" "keys/runs/$cell/seed1/scenario.yaml" || fail "the run of $cell does not carry its friction"
done
/usr/bin/python3 - keys/runs <<'PY' || fail "the swing heights did not reach the walk"
import csv, sys
def lift(h):
    rows = list(csv.DictReader(open(f"{sys.argv[1]}/controller.locomotion.swing_height={h},plant.joint_friction.coulomb=2/seed1/log.csv")))
    z = [float(r["FL_cmd_z"]) for r in rows]
    return max(z) - min(z)
low, high = lift("0.06"), lift("0.14")
print(f"FL commanded lift: {low:.3f} m and {high:.3f} m")
sys.exit(0 if 0.08 <= high - low <= 0.15 else 1)
PY
sed 's/^  controller.locomotion.swing_height: .*/  controller.locomotion.swing_height: [0.06, 5]/' keys.yaml > bad_key_value.yaml
expect 2 "bad_key_value.yaml.*key 'grid.controller.locomotion.swing_height'.*overriding" "a swing height out of range" "$leggo" campaign bad_key_value.yaml --out b
sed 's/^  plant.joint_friction.coulomb: .*/  plant.joint_frction.coulomb: [2]/' keys.yaml > bad_key.yaml
expect 2 "bad_key.yaml.*key 'grid.plant.joint_frction.coulomb'.*no section 'joint_frction'" "a plant key not in the profile" "$leggo" campaign bad_key.yaml --out b

# Named variants, one cell each (a one-at-a-time study): `{}` is the files
# as they are.
cat > variants.yaml <<YAML
name: variants
scenario: $src/scenarios/flat_tripod.yaml
seeds: 1
distance: 0.3   # m
duration: 4.0   # s
grid:
  variant:
    shipped: {}
    stiff_spring: {plant.actuator.spring_stiffness: 300000}
YAML
timeout 900 "$leggo" campaign variants.yaml --out variants --jobs 2 > variants.txt 2>&1 || fail "variant campaign: exit $? ($(tail -3 variants.txt))"
grep -q "^  actuator.spring_stiffness: 300000" variants/runs/variant=stiff_spring/seed1/scenario.yaml || fail "the stiff_spring run does not carry its spring"
grep -q "overrides" variants/runs/variant=shipped/seed1/scenario.yaml && fail "the shipped variant sets something"
sed 's/stiff_spring: {plant/stiff_spring: {plnt/' variants.yaml > bad_variant.yaml
expect 2 "bad_variant.yaml:[0-9]+: key 'grid.variant.stiff_spring.plnt.actuator.spring_stiffness'.*controller.KEY or plant.KEY" "a variant key of neither file" "$leggo" campaign bad_variant.yaml --out b

# Bad input.
sed 's/^  speed: .*/  sped: [0.3]/' tiny.yaml > bad1.yaml
expect 2 "bad1.yaml:[0-9]+: key 'grid.sped'.*not a campaign parameter" "an unknown parameter" "$leggo" campaign bad1.yaml --out b
sed 's/^  speed: .*/  speed: [0.3, -1]/' tiny.yaml > bad2.yaml
expect 2 "bad2.yaml:[0-9]+: key 'grid.speed\[1\]'" "a negative speed" "$leggo" campaign bad2.yaml --out b
sed 's/^  speed: .*/  rock_height: [0.05]/' tiny.yaml > bad3.yaml
expect 2 "key 'grid.rock_height'.*no rocks" "rocks on flat ground" "$leggo" campaign bad3.yaml --out b
sed 's/^  controller: .*/  controller: [paper, open]/' tiny.yaml > bad4.yaml
expect 2 "key 'grid.controller'.*paper or closed_loop" "an unknown controller mode" "$leggo" campaign bad4.yaml --out b
# The robot varied on fixed ground: terrain_seed fixed per cell, the seeds
# vary the sensor noise and the plant. Each run's metrics say which it drew.
sed 's/^  estimator: .*/  terrain_seed: [1005]/; s/^seeds: 1/seeds: 2/' eval.yaml > fixed_ground.yaml
timeout 900 "$leggo" campaign fixed_ground.yaml --out fixed_ground --jobs 2 > fixed_ground.txt 2>&1 ||
  fail "a terrain_seed campaign: exit $? ($(tail -3 fixed_ground.txt))"
for seed in 1001 1002; do
  m="fixed_ground/runs/terrain_seed=1005/seed$seed/metrics.json"
  python3 -c "import json,sys; m=json.load(open('$m')); sys.exit(0 if (m['seed'], m['plant_seed'], m['terrain_seed'], m['seed_set']) == ($seed, $seed, 1005, 'evaluation') else 1)" ||
    fail "seed $seed of the terrain_seed campaign drew $(grep -o '"[a-z_]*seed[a-z_]*": [^,]*' "$m" | tr '\n' ' ')"
done
sed 's/^first_seed: 1001/first_seed: 1001\npurpose: evaluation/; s/^  estimator: .*/  plant_seed: [1003, 7]/' eval.yaml > eval_dev_plant.yaml
expect 2 "eval_dev_plant.yaml:[0-9]+: key 'grid.plant_seed'.*seed 7 is not an evaluation seed" \
  "an evaluation campaign with a development plant_seed" "$leggo" campaign eval_dev_plant.yaml --out b
sed 's/^  estimator: .*/  terrain_seed: [1.5]/' eval.yaml > bad_terrain_seed.yaml
expect 2 "key 'grid.terrain_seed'.*not a whole number" "a terrain_seed of 1.5" "$leggo" campaign bad_terrain_seed.yaml --out b
sed 's/^  estimator: .*/  estimator: [linear_kf, kalman]/' eval.yaml > bad_estimator.yaml
expect 2 "key 'grid.estimator'.*linear_kf or invariant_ekf" "an unknown estimator" "$leggo" campaign bad_estimator.yaml --out b
sed 's/^first_seed: 1001/first_seed: 0/' eval.yaml > bad_first_seed.yaml
expect 2 "bad_first_seed.yaml:[0-9]+: key 'first_seed'" "a first seed below 1" "$leggo" campaign bad_first_seed.yaml --out b
# A declared purpose holds a campaign to its seed set: no tuning may read an
# evaluation seed, no evaluation a development seed.
sed 's/^first_seed: 1001/first_seed: 998\npurpose: tuning/; s/^seeds: 1/seeds: 3/' eval.yaml > tune_on_eval.yaml
expect 2 "tune_on_eval.yaml:[0-9]+: key 'first_seed'.*seeds 998-1000 reach evaluation seeds, which no tuning may read" \
  "a tuning campaign on evaluation seeds" "$leggo" campaign tune_on_eval.yaml --out b
sed 's/^first_seed: 1001/first_seed: 3\npurpose: evaluation/' eval.yaml > eval_on_dev.yaml
expect 2 "eval_on_dev.yaml:[0-9]+: key 'first_seed'.*include development seeds; set first_seed: 1001" \
  "an evaluation campaign on development seeds" "$leggo" campaign eval_on_dev.yaml --out b
sed 's/^first_seed: 1001/first_seed: 1001\npurpose: testing/' eval.yaml > bad_purpose.yaml
expect 2 "bad_purpose.yaml:[0-9]+: key 'purpose'.*tuning or evaluation" "a purpose 'testing'" "$leggo" campaign bad_purpose.yaml --out b
sed 's/^  speed: .*/  step_frequency: [9.0]/' tiny.yaml > bad5.yaml
expect 2 "bad5.yaml.*key 'grid'.*step_frequency=9" "a frequency the controller refuses" "$leggo" campaign bad5.yaml --out b
sed 's/^grid:/grid:\n  scenario: [a.yaml]/' tiny.yaml > bad6.yaml
expect 2 "bad6.yaml:[0-9]+: key 'grid.scenario'.*not both" "scenarios at the top and in the grid" "$leggo" campaign bad6.yaml --out b
expect 2 "--wait goes with --slurm" "--wait alone" "$leggo" campaign tiny.yaml --wait --out b
expect 2 "'bad' is not a log kind" "--log with a kind no run writes" "$leggo" campaign tiny.yaml --log bad --out b
expect 2 "not a partition name" "a partition with a quote" "$leggo" campaign tiny.yaml --slurm --partition "a'b" --out b
[ ! -e b/runs ] || fail "a refused campaign started runs"

if [ "$failures" -eq 0 ]; then echo "campaign: all checks passed"; else echo "campaign: $failures checks failed"; exit 1; fi
