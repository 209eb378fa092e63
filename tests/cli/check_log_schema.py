#!/usr/bin/python3
"""Check a run's log.csv header against the column line documented in the
guide's `log.csv` section (an independent statement of the schema: the
test fails if either the code or the documentation changes alone), and the
run's log_columns.json beside it: the same names in the same order, each
with the unit the README's prose gives its kind of column (restated here).

usage: check_log_schema.py docs/guide/running-scenarios.md log.csv
"""
import itertools
import json
import os
import re
import sys

LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
JOINTS = [f"{leg}_{j}" for leg in LEGS for j in ("coxa", "femur", "tibia")]


def documented(readme):
    text = open(readme, encoding="utf-8").read()
    section = re.split(r"^#+ `log\.csv`", text, maxsplit=1, flags=re.M)[1]
    block = re.search(r"```\n(.*?)\n```", section, re.S)
    if not block:
        sys.exit("README: no column line in the log.csv section")
    return block.group(1).split()


def expand(token):
    # A leading L_ or J_ runs over legs or joints; each {a,b} group in place.
    heads = [""]
    if token.startswith("L_"):
        heads, token = [leg + "_" for leg in LEGS], token[2:]
    elif token.startswith("J_"):
        heads, token = [j + "_" for j in JOINTS], token[2:]
    parts = re.split(r"(\{[^}]*\})", token)
    choices = [p[1:-1].split(",") if p.startswith("{") else [p] for p in parts]
    return [h + "".join(c) for h in heads for c in itertools.product(*choices)]


def main():
    readme, log = sys.argv[1], sys.argv[2]
    expected = [c for token in documented(readme) for c in expand(token)]
    with open(log, encoding="utf-8") as f:
        actual = f.readline().strip().split(",")
    if actual != expected:
        for i, (a, e) in enumerate(itertools.zip_longest(actual, expected)):
            if a != e:
                sys.exit(f"column {i}: log.csv has {a!r}, README documents {e!r} "
                         f"({len(actual)} columns vs {len(expected)})")
    print(f"log.csv header matches the README's {len(expected)} documented columns")
    sidecar = os.path.join(os.path.dirname(log), "log_columns.json")
    with open(sidecar, encoding="utf-8") as f:
        columns = json.load(f)["columns"]
    names = [c["name"] for c in columns]
    if names != actual:
        sys.exit(f"log_columns.json lists {len(names)} columns, not the header's {len(actual)} in order")
    for c in columns:
        want = unit_of(c["name"])
        if c["unit"] != want:
            sys.exit(f"log_columns.json: {c['name']} has unit {c['unit']!r}, expected {want!r}")
        if not c["meaning"]:
            sys.exit(f"log_columns.json: {c['name']} has no meaning")
    print(f"log_columns.json: {len(columns)} columns, each with its unit")


def unit_of(name):
    """The unit of a column, from the README's description of its kind."""
    rules = [
        (r"t", "s"), (r"step_frequency", "Hz"), (r"(est|slam|map)_yaw", "rad"), (r"step_found", "m"), (r"electrical_power", "W"),
        (r"(cmd|twist)_(vx|vy)", "m/s"), (r"(cmd|twist)_wz", "rad/s"),
        (r"[A-Z]{2}_(cmd|tip)_[xyz]", "m"), (r"[A-Z]{2}_\w+_(tau_cmd|tau)", "N·m"),
        (r"[A-Z]{2}_\w+_q", "rad"), (r"[A-Z]{2}_\w+_qd", "rad/s"),
        (r"(body|est|slam|map)_[xyz]", "m"), (r"(body|est)_v[xyz]", "m/s"), (r"body_w[xyz]", "rad/s"),
        (r"imu_g[xyz]", "rad/s"), (r"imu_a[xyz]", "m/s²"), (r"[A-Z]{2}_(fn|fn_est)", "N"),
    ]
    for pattern, unit in rules:
        if re.fullmatch(pattern, name):
            return unit
    return ""  # signals, quaternions, flags, codes and ratios


if __name__ == "__main__":
    main()
