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

# 2 speeds × 2 controllers × 2 seeds, a metre each on flat ground.
cat > tiny.yaml <<YAML
name: tiny
scenario: $src/scenarios/flat_tripod.yaml
seeds: 2
distance: 1.0   # m
duration: 8.0   # s
grid:
  speed: [0.3, 0.5]               # m/s
  controller: [paper, closed_loop]
YAML

timeout 900 "$leggo" campaign tiny.yaml --out local --jobs 2 > local.txt 2>&1 || fail "local campaign: exit $? ($(tail -3 local.txt))"
grep -q "8 of 8 runs succeeded" local.txt || fail "local campaign: not every run walked ($(tail -12 local.txt))"
for f in summary.json campaign.html boxes.png; do [ -s "local/$f" ] || fail "local campaign: no $f"; done

if slurm_start "$work/cluster"; then
  timeout 900 "$leggo" campaign tiny.yaml --out slurm --slurm --wait > slurm.txt 2>&1 || fail "Slurm campaign: exit $? ($(tail -5 slurm.txt))"
  cat slurm.txt
  grep -q "submitted to Slurm as array job" slurm.txt || fail "Slurm campaign: no array job"
  slurm_stop
  # Run by run, the same metrics (the wall-clock ones aside), and the same summary.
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
grep -q "2 of 2 runs succeeded" two.txt || fail "two-scenario campaign: ($(tail -6 two.txt))"

# Bad input.
sed 's/^  speed: .*/  sped: [0.3]/' tiny.yaml > bad1.yaml
expect 2 "bad1.yaml:[0-9]+: key 'grid.sped'.*not a campaign parameter" "an unknown parameter" "$leggo" campaign bad1.yaml --out b
sed 's/^  speed: .*/  speed: [0.3, -1]/' tiny.yaml > bad2.yaml
expect 2 "bad2.yaml:[0-9]+: key 'grid.speed\[1\]'" "a negative speed" "$leggo" campaign bad2.yaml --out b
sed 's/^  speed: .*/  rock_height: [0.05]/' tiny.yaml > bad3.yaml
expect 2 "key 'grid.rock_height'.*no rocks" "rocks on flat ground" "$leggo" campaign bad3.yaml --out b
sed 's/^  controller: .*/  controller: [paper, open]/' tiny.yaml > bad4.yaml
expect 2 "key 'grid.controller'.*paper or closed_loop" "an unknown controller mode" "$leggo" campaign bad4.yaml --out b
sed 's/^  speed: .*/  step_frequency: [9.0]/' tiny.yaml > bad5.yaml
expect 2 "bad5.yaml.*key 'grid'.*step_frequency=9" "a frequency the controller refuses" "$leggo" campaign bad5.yaml --out b
sed 's/^grid:/grid:\n  scenario: [a.yaml]/' tiny.yaml > bad6.yaml
expect 2 "bad6.yaml:[0-9]+: key 'grid.scenario'.*not both" "scenarios at the top and in the grid" "$leggo" campaign bad6.yaml --out b
expect 2 "--wait goes with --slurm" "--wait alone" "$leggo" campaign tiny.yaml --wait --out b
expect 2 "not a partition name" "a partition with a quote" "$leggo" campaign tiny.yaml --slurm --partition "a'b" --out b
[ ! -e b/runs ] || fail "a refused campaign started runs"

if [ "$failures" -eq 0 ]; then echo "campaign: all checks passed"; else echo "campaign: $failures checks failed"; exit 1; fi
