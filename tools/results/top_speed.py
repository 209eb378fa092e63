#!/usr/bin/python3
"""What sets the closed loop's top speed: writes DIR/table.md for
docs/results/top_speed.md (tools/results/top_speed.yaml).

First, the command limiter's walkable top speed for the tripod (what
`leggo model --json` reports, from the same workspace and joint-speed
envelope the limiter uses) with the shipped controller file and with one
value changed at a time: the swing height (the swing's lift), the share of
the envelope a step may use (speed_margin) and the share of the workspace
(stride_margin). Then the 20 m flat walk at 1.4 m/s
(scenarios/fast_walk.yaml, its command raised) on the realistic plant with
the shipped controller, a lower swing, and the lower swing without the
stumble reflex, seed by seed: whether the speed the limiter would allow is
walked, and within the joints' envelope.

Usage: top_speed.py --out DIR [--seeds 1,2] [--jobs N] [--leggo LEGGO]
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# (label, section, key, value): one value of config/controller.yaml changed.
MODEL_VARIANTS = [
    ("as shipped", None, None, None),
    ("swing_height 0.08 m", "locomotion", "swing_height", 0.08),
    ("swing_height 0.06 m", "locomotion", "swing_height", 0.06),
    ("swing_height 0.05 m", "locomotion", "swing_height", 0.05),
    ("speed_margin 1.0", "locomotion", "speed_margin", 1.0),
    ("stride_margin 1.0", "locomotion", "stride_margin", 1.0),
]
RUN_SPEED = 1.4   # m/s, the paper's kinematic top speed
# (label, controller overrides) walked at RUN_SPEED: the shipped controller,
# a lower swing, and the lower swing without the stumble reflex.
RUN_VARIANTS = [
    ("shipped", {}),
    ("swing 0.05 m", {"locomotion.swing_height": 0.05}),
    ("swing 0.05 m, no stumble reflex", {"locomotion.swing_height": 0.05, "terrain_adaptation.stumble_raise": 0.0}),
]


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        print(f"top_speed.py: {' '.join(command)} exited {done.returncode}: {done.stderr[-400:]}", file=sys.stderr)
        sys.exit(1)
    return done.stdout


def controller_variant(out, section, key, value):
    path = os.path.join(ROOT, "config", "controller.yaml")
    if section is None:
        return path
    with open(path) as f:
        c = yaml.safe_load(f)
    c[section][key] = value
    variant = os.path.join(out, f"controller_{key}_{value}.yaml")
    with open(variant, "w") as f:
        yaml.safe_dump(c, f)
    return variant


def model_rows(a):
    rows = ["| controller file | walkable top speed, tripod, closed loop (m/s) | at step frequency (Hz) | "
            "kinematic top speed, stride alone (m/s) |", "|---|---|---|---|"]
    for label, section, key, value in MODEL_VARIANTS:
        j = json.loads(run([a.leggo, "model", "--json", "--controller", controller_variant(a.out, section, key, value)]))
        walk = j["walkable_top_speed"]["tripod"]["closed_loop"]
        rows.append(f"| {label} | {walk['speed_mps']:.3f} | {walk['frequency_hz']:.2f} | {j['kinematic_top_speed_mps']:.3f} |")
    return rows


def scenario_variant(out, index):
    with open(os.path.join(ROOT, "scenarios", "fast_walk.yaml")) as f:
        s = yaml.safe_load(f)
    for key in ("robot", "controller", "gaits", "plant"):
        s[key] = os.path.normpath(os.path.join(ROOT, "scenarios", s[key]))
    s["command"] = [dict(c, vx=RUN_SPEED) if "vx" in c else c for c in s["command"]]
    if RUN_VARIANTS[index][1]:
        s["controller_overrides"] = RUN_VARIANTS[index][1]
    path = os.path.join(out, f"fast_walk_{RUN_SPEED}_variant{index}.yaml")
    with open(path, "w") as f:
        yaml.safe_dump(s, f)
    return path


def walk(a, scenario, seed, name):
    folder = os.path.join(a.out, name)
    run([a.leggo, "run", scenario, "--seed", str(seed), "--out", folder, "--quiet", "--log", "none"])
    with open(os.path.join(folder, "metrics.json")) as f:
        return json.load(f)


def run_rows(a):
    seeds = [int(s) for s in a.seeds.split(",")]
    cases = [(index, seed) for index in range(len(RUN_VARIANTS)) for seed in seeds]
    scenarios = [scenario_variant(a.out, index) for index in range(len(RUN_VARIANTS))]
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        metrics = list(pool.map(lambda c: walk(a, scenarios[c[0]], c[1], f"run_variant{c[0]}_{c[1]}"), cases))
    rows = ["", f"| controller | seed | walked speed (m/s), {RUN_SPEED} m/s commanded | fell | stumbles | "
            "of them with nothing to stumble on (false alarms) | share of time limited by joint speed | "
            "largest step found (m) | coxa p99 / envelope | femur p99 / envelope | tibia p99 / envelope |",
            "|---|---|---|---|---|---|---|---|---|---|---|"]
    for (index, seed), m in zip(cases, metrics):
        s = m["stumble_detection"]
        p99 = m["joint_speed"]["envelope_p99"]
        rows.append(f"| {RUN_VARIANTS[index][0]} | {seed} | {m['mean_speed_mps']:.3f} | "
                    f"{'yes' if m['fell'] else 'no'} | {m['stumbles']} | {s['false_alarms']} | "
                    f"{m['limited_by'].get('joint_speed', 0.0):.2f} | {m['step_found_peak_m']:.3f} | "
                    f"{p99['coxa']:.2f} | {p99['femur']:.2f} | {p99['tibia']:.2f} |")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", default="1,2", help="development seeds: this is a diagnosis")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--leggo", default=os.path.join(ROOT, "build", "apps", "leggo", "leggo"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = model_rows(a) + run_rows(a)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(rows) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
