#!/usr/bin/python3
"""A path run from outside (issue 32): path_bends walked with the plant's
SLAM at 2 Hz fused in, and its path_following metrics recomputed here from
log.csv and scenario.yaml — the cross-track error of MuJoCo's body against
the path's polyline from the path's start (RMS and largest), the distance
from the goal at the end and whether that is within the goal tolerance —
an implementation independent of the C++ one. Also: the corrections were
fused (metrics localization), the map pose columns are there, and a goal
out of reach ends the run with exit 7.

Usage: check_path_run.py LEGGO SOURCE_DIR WORK_DIR
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import yaml

leggo, src, work = sys.argv[1], sys.argv[2], os.path.join(sys.argv[3], "path_run")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
problems = []

scenario = yaml.safe_load(open(os.path.join(src, "scenarios", "path_bends.yaml")))
for key in ("robot", "controller", "gaits", "plant"):
    scenario[key] = os.path.normpath(os.path.join(src, "scenarios", scenario[key]))
scenario["controller_overrides"] = {"localization.enabled": True}
scenario["plant_overrides"] = {"slam.rate": 2, "slam.latency": 0.2}
with open(os.path.join(work, "bends.yaml"), "w") as f:
    yaml.safe_dump(scenario, f)

run = subprocess.run([leggo, "run", "bends.yaml", "--out", "bends", "--seed", "1001", "--quiet"], cwd=work,
                     capture_output=True, text=True)
folder = os.path.join(work, "bends")
if run.returncode != 0:
    sys.exit(f"FAIL: path_bends with SLAM exited {run.returncode}: {run.stderr[-600:]}")
metrics = json.load(open(os.path.join(folder, "metrics.json")))
resolved = yaml.safe_load(open(os.path.join(folder, "scenario.yaml")))
path = resolved["path"]
points = [(p["x"], p["y"]) for p in path["points"]]


def distance_to_path(x, y):
    best = math.inf
    for (ax, ay), (bx, by) in zip(points, points[1:]):
        dx, dy = bx - ax, by - ay
        u = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(x - (ax + u * dx), y - (ay + u * dy)))
    return best


with open(os.path.join(folder, "log.csv"), newline="") as f:
    rows = [r for r in csv.DictReader(f) if float(r["t"]) >= path["start"]]
errors = [distance_to_path(float(r["body_x"]), float(r["body_y"])) for r in rows]
rms, worst = math.sqrt(sum(e * e for e in errors) / len(errors)), max(errors)
goal = points[-1]
goal_error = math.hypot(float(rows[-1]["body_x"]) - goal[0], float(rows[-1]["body_y"]) - goal[1])
pf = metrics["path_following"]
for name, mine, theirs in (("cross_track_rms_m", rms, pf["cross_track_rms_m"]),
                           ("cross_track_max_m", worst, pf["cross_track_max_m"]),
                           ("goal_error_m", goal_error, pf["goal_error_m"])):
    if abs(mine - theirs) > 1e-5:
        problems.append(f"{name}: {theirs} in metrics.json, {mine} from log.csv")
if pf["goal_reached"] != (goal_error <= path["goal_tolerance"]) or metrics["target_reached"] != pf["goal_reached"]:
    problems.append(f"goal_reached {pf['goal_reached']}, target_reached {metrics['target_reached']}, "
                    f"but {goal_error:.3f} m from the goal against {path['goal_tolerance']}")
if not pf["goal_reached"]:
    problems.append(f"the goal was not reached with the SLAM fused ({goal_error:.3f} m from it)")
fused = metrics.get("localization", {}).get("corrections", {}).get("fused", 0)
# 2 Hz over the walk (about 50 s), less the dropouts: some 90; at least half.
if fused < 0.5 * 2 * (float(rows[-1]["t"]) - path["start"]):
    problems.append(f"only {fused} corrections fused at 2 Hz over {rows[-1]['t']} s")
if "map_x" not in rows[0] or "map_yaw" not in rows[0]:
    problems.append("log.csv has no map_x or map_yaw")
print(f"path_bends with SLAM: cross-track {rms:.3f} m RMS, {worst:.3f} m max, goal {goal_error:.3f} m; "
      f"{fused} corrections fused")

# A goal out of reach in the duration: exit 7, said so, the folder marked.
scenario["duration"] = 3.0
with open(os.path.join(work, "short.yaml"), "w") as f:
    yaml.safe_dump(scenario, f)
short = subprocess.run([leggo, "run", "short.yaml", "--out", "short", "--quiet"], cwd=work, capture_output=True,
                       text=True)
if short.returncode != 7 or "the path's goal was not reached" not in short.stderr:
    problems.append(f"a goal out of reach: exit {short.returncode}, {short.stderr[-300:]!r}")
elif json.load(open(os.path.join(work, "short", "metrics.json")))["target_reached"]:
    problems.append("a goal out of reach: target_reached true")

for p in problems:
    print("FAIL:", p)
if not problems:
    shutil.rmtree(work, ignore_errors=True)
    print("path run: all checks passed")
sys.exit(1 if problems else 0)
