#!/usr/bin/python3
"""`leggo describe metrics` against a real run's metrics.json: a 3 s run with
an injected fault, its metrics.json flattened here (objects to dotted keys,
per-joint objects and number lists kept whole, lists of objects as key[]),
must hold no key that describe does not list, and every listed key that is
not marked "(when …)" must be there. So neither the metrics code nor the
table can change alone.

Usage: check_describe_metrics.py LEGGO REPO_ROOT
"""
import json
import os
import subprocess
import sys
import tempfile

JOINTS = {"coxa", "femur", "tibia"}
WHOLE = {"limited_by"}  # objects keyed by what varies (the limiter's name): one key


def flatten(value, prefix, out):
    if isinstance(value, dict) and set(value) != JOINTS and prefix not in WHOLE:
        for k, v in value.items():
            flatten(v, f"{prefix}.{k}" if prefix else k, out)
    elif isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
        out.add(prefix)
        for v in value:
            flatten(v, prefix + "[]", out)
    else:
        out.add(prefix)


def main():
    leggo, root = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="leggo-describe-metrics-")
    scenario = os.path.join(work, "s.yaml")
    with open(scenario, "w") as f:
        f.write(f"name: s\nrobot: {root}/config/robots/bruce.yaml\ncontroller: {root}/config/controller.yaml\n"
                f"gaits: {root}/config/gaits.yaml\nterrain: {{type: flat}}\ngait: tripod\nstep_frequency: 1.0\n"
                "command:\n  - {t: 0.0, vx: 0.3}\nduration: 3\n"
                "faults:\n  - {t: 1.5, type: limp, leg: RL, joint: tibia}\n")
    run = subprocess.run([leggo, "run", scenario, "--out", os.path.join(work, "run")], capture_output=True, text=True,
                         timeout=300)
    if run.returncode not in (0, 3):
        sys.exit(f"the run exited {run.returncode}: {run.stderr[-400:]}")
    with open(os.path.join(work, "run", "metrics.json")) as f:
        actual = set()
        flatten(json.load(f), "", actual)
    out = subprocess.run([leggo, "describe", "metrics", "--json"], capture_output=True, text=True, timeout=60)
    docs = json.loads(out.stdout)
    listed = {d["key"] for d in docs}
    required = {d["key"] for d in docs if "(when" not in d["meaning"]}
    problems = [f"metrics.json has '{k}', which `leggo describe metrics` does not list" for k in sorted(actual - listed)]
    problems += [f"`leggo describe metrics` lists '{k}', which a run's metrics.json does not have"
                 for k in sorted(required - actual)]
    for p in problems:
        print("FAIL:", p)
    print(f"{len(actual)} keys in a run's metrics.json, {len(listed)} described; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
