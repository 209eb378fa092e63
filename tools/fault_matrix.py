#!/usr/bin/python3
"""The leg-failure matrix: every fault type on each leg, on flat ground and the course.

Usage: fault_matrix.py --out DIR [--leggo PATH] [--jobs N] [--seeds 1001-1010]
                       [--legs FL,ML,...] [--types limp,weak,...] [--terrains flat,course]

For each case it writes a scenario into DIR/scenarios/ (flat: the tripod at
1 Hz, 0.3 m/s for 45 s, from scenarios/flat_tripod.yaml; course:
scenarios/qualification_course.yaml as shipped, 0.3 m/s to its 25 m), with
one fault 6 s in, runs it on each seed with `leggo run` into
DIR/runs/NAME, and writes DIR/matrix.md (fault x leg x terrain -> detection
delay / speed retained, the median over the seeds, and how many seeds miss a
target) and DIR/summary.json with each run's verdict against the issue's
targets: detected within 0.5 s, no fall, at least 50 % of the speed before
for at least 10 m, at most 10 cm/m heading deviation. The realistic plant,
as the shipped scenarios have it. Each run's log.csv is removed once its
metrics are read (hundreds of logs would fill tens of gigabytes; `leggo run
DIR/scenarios/NAME.yaml` writes one again). Exit 0 when every run meets
every target, 1 when some do not, 2 on bad arguments (DIR must not exist or
be empty).
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys
import time

import yaml

import progress  # the batch's progress line, as leggo's (tools/progress.py, beside this)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
# The joint each type is injected on, and its own keys.
TYPES = {
    "limp": {"joint": "tibia"},
    "broken_linkage": {"joint": "tibia"},
    "locked": {"joint": "femur"},
    "weak": {"joint": "femur", "fraction": 0.3},
    "encoder_frozen": {"joint": "femur"},
    "encoder_noise": {"joint": "coxa", "noise": 0.05},
    "torque_bias": {"joint": "tibia", "bias": 10.0},
    "imu_dropout": {"duration": 2.0},
}
FAULT_AT = 6.0  # s: walking for 5 s at its speed
TARGETS = {"delay": 0.5, "retained": 0.5, "distance_after": 10.0, "deviation": 10.0}


def base_scenario(terrain):
    path = os.path.join(ROOT, "scenarios", "flat_tripod.yaml" if terrain == "flat" else "qualification_course.yaml")
    with open(path) as f:
        s = yaml.safe_load(f)
    # Paths in a scenario are relative to its file: make them absolute.
    for key in ("robot", "controller", "gaits", "plant"):
        if key in s:
            s[key] = os.path.normpath(os.path.join(os.path.dirname(path), s[key]))
    if terrain == "flat":
        s["command"] = [{"t": 0.0}, {"t": 1.0, "vx": 0.3}]
        s.pop("distance", None)
        s["duration"] = 45.0
    return s


def cases(args):
    for terrain in args.terrains:
        for t in args.types:
            for leg in ([None] if t == "imu_dropout" else args.legs):
                yield terrain, t, leg


def parse_seeds(text):
    """'1001-1010' or '1001,1003': the seeds, or None when the text is not that."""
    seeds = []
    try:
        for part in text.split(","):
            first, _, last = part.partition("-")
            seeds += range(int(first), int(last or first) + 1)
    except ValueError:
        return None
    return seeds if seeds and all(1 <= x for x in seeds) and len(seeds) <= 1000 else None


def run_one(args, terrain, t, leg, seed):
    name = f"{terrain}_{t}_{leg or 'imu'}" + (f"_s{seed}" if len(args.seeds) > 1 else "")
    s = base_scenario(terrain)
    s["name"] = name
    s["seed"] = seed
    fault = {"t": FAULT_AT, "type": t, **TYPES[t]}
    if leg:
        fault["leg"] = leg
    s["faults"] = [fault]
    scenario = os.path.join(args.out, "scenarios", name + ".yaml")
    with open(scenario, "w") as f:
        yaml.safe_dump(s, f, sort_keys=False)
    out = os.path.join(args.out, "runs", name)
    with open(out + ".txt", "w") as log:
        rc = subprocess.call([args.leggo, "run", scenario, "--out", out, "--quiet"], stdout=log, stderr=subprocess.STDOUT)
    metrics = os.path.join(out, "metrics.json")
    if not os.path.exists(metrics):
        return name, terrain, t, leg, {"error": f"leggo run exited {rc} without metrics: see {out}.txt"}
    with open(metrics) as f:
        m = json.load(f)
    if os.path.exists(os.path.join(out, "log.csv")):
        os.remove(os.path.join(out, "log.csv"))  # read through its metrics; see the module's docstring
    fault = m["faults"][0]
    r = {
        "detected": fault.get("detected", False),
        "delay": fault.get("detection_delay_s"),
        "detected_as": fault.get("detected_as"),
        "retained": fault.get("speed_retained"),
        "distance_after": fault.get("distance_after_m"),
        "deviation": fault.get("heading_deviation_cm_per_m"),
        "fell": m["fell"],
        "false_alarms": m["false_alarms"],
        "seed": seed,
    }
    r["meets"] = (r["detected"] and r["delay"] is not None and r["delay"] <= TARGETS["delay"] and not r["fell"]
                  and (r["retained"] or 0) >= TARGETS["retained"] and (r["distance_after"] or 0) >= TARGETS["distance_after"]
                  and (r["deviation"] if r["deviation"] is not None else 1e9) <= TARGETS["deviation"])
    return name, terrain, t, leg, r


def cell(r):
    if "error" in r:
        return "error"
    if not r["detected"]:
        return "not detected"
    text = "%.2f s / %d %%" % (r["delay"], round(100 * (r["retained"] or 0)))
    if r["fell"]:
        text += " fell"
    return text + ("" if r["meets"] else " ✗")


def cell_over_seeds(rs):
    """One run: as it went. Several seeds: the median delay and speed retained
    over the detected runs, and how many of the runs miss a target."""
    if len(rs) == 1:
        return cell(rs[0])
    done = [r for r in rs if "error" not in r]
    detected = [r for r in done if r["detected"] and r["delay"] is not None]
    missed = sum(1 for r in done if not r["meets"])
    text = ("not detected" if not detected else "%.2f s / %d %%" % (
        statistics.median(r["delay"] for r in detected),
        round(100 * statistics.median(r["retained"] or 0 for r in detected))))
    fell = sum(1 for r in done if r["fell"])
    text += f", {fell} fell" if fell else ""
    text += f" ({missed} of {len(done)} ✗)" if missed else ""
    return text + (f" ({len(rs) - len(done)} errors)" if len(done) < len(rs) else "")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True)
    p.add_argument("--leggo", default=os.path.join(ROOT, "build", "apps", "leggo", "leggo"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--seeds", default="1", help="seeds: 1001-1010 or 1001,1003 (default 1)")
    p.add_argument("--legs", default=",".join(LEGS))
    p.add_argument("--types", default=",".join(TYPES))
    p.add_argument("--terrains", default="flat,course")
    args = p.parse_args()
    args.legs = args.legs.split(",")
    args.types = args.types.split(",")
    args.terrains = args.terrains.split(",")
    seeds_text, args.seeds = args.seeds, parse_seeds(args.seeds)
    bad = ([] if args.seeds else [f"--seeds '{seeds_text}' (whole numbers from 1: 1001-1010 or 1001,1003)"]) + ([f"leg '{x}' (one of {', '.join(LEGS)})" for x in args.legs if x not in LEGS] +
           [f"type '{x}' (one of {', '.join(TYPES)})" for x in args.types if x not in TYPES] +
           [f"terrain '{x}' (flat or course)" for x in args.terrains if x not in ("flat", "course")])
    if bad or args.jobs < 1:
        print("fault_matrix.py: bad " + "; ".join(bad) if bad else "fault_matrix.py: --jobs must be at least 1",
              file=sys.stderr)
        sys.exit(2)
    if not os.access(args.leggo, os.X_OK):
        print(f"fault_matrix.py: no leggo binary at {args.leggo} (build first, or give --leggo)", file=sys.stderr)
        sys.exit(2)
    if os.path.exists(args.out) and os.listdir(args.out):
        print(f"fault_matrix.py: {args.out} exists and is not empty: give a new folder", file=sys.stderr)
        sys.exit(2)
    for sub in ("scenarios", "runs"):
        os.makedirs(os.path.join(args.out, sub), exist_ok=True)

    todo = [c + (seed,) for c in cases(args) for seed in args.seeds]
    started = time.monotonic()
    results = []
    shown = progress.Batch(len(todo))
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run_one, args, *c) for c in todo]
        for k, f in enumerate(concurrent.futures.as_completed(futures), 1):
            name, terrain, t, leg, r = f.result()
            results.append((name, terrain, t, leg, r))
            shown.say(k, f"{name}: {cell(r)}")

    wall = time.monotonic() - started
    by = {}
    for _, terrain, t, leg, r in results:
        by.setdefault((terrain, t, leg), []).append(r)
    lines = ["| fault (joint) | terrain | " + " | ".join(args.legs) + " |", "|---|---|" + "---|" * len(args.legs)]
    for t in args.types:
        for terrain in args.terrains:
            keys = ", ".join(f"{k} {v}" for k, v in TYPES[t].items() if k != "joint")
            label = f"{t} ({TYPES[t].get('joint', 'body')}{', ' + keys if keys else ''})"
            if t == "imu_dropout":
                lines.append(f"| {label} | {terrain} | {cell_over_seeds(by[(terrain, t, None)])} |" + " |" * (len(args.legs) - 1))
            else:
                lines.append(f"| {label} | {terrain} | " + " | ".join(cell_over_seeds(by[(terrain, t, leg)]) for leg in args.legs) + " |")
    met = sum(1 for *_, r in results if r.get("meets"))
    with open(os.path.join(args.out, "matrix.md"), "w") as f:
        f.write("Detection delay / speed after the fault as a share of before (✗: misses a target)"
                + (f"; over {len(args.seeds)} seeds, the medians of the detected runs and the runs that miss a "
                   "target" if len(args.seeds) > 1 else "") + "\n\n")
        f.write("\n".join(lines) + "\n\n")
        f.write(f"{met} of {len(results)} runs meet every target; {len(results)} runs in {wall / 60:.1f} min, "
                f"{args.jobs} at a time.\n")
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump({"targets": TARGETS, "runs": {name: r for name, *_, r in results}, "meet_every_target": met,
                   "runs_total": len(results), "seeds": args.seeds, "wall_s": round(wall, 1), "jobs": args.jobs}, f, indent=1)
    print("\n".join(lines))
    print(f"{met} of {len(results)} runs meet every target; {os.path.join(args.out, 'matrix.md')}")
    sys.exit(0 if met == len(results) else 1)


if __name__ == "__main__":
    main()
