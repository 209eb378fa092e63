#!/usr/bin/python3
"""`leggo describe` lists every key its loaders read, checked against the
loaders' source, not against describe's own output: every string-literal key
passed to a Section getter (number, numberOr, integer, text, boolean,
vector3, section, list, numbers, texts, values, overrides) in a loader's file must appear in
`leggo describe KIND --json` as the last part of some key; and every key
describe lists must be read by some getter call of that file (or of the
helper it calls). A key added to a loader and to no example file fails here.

Usage: check_describe.py LEGGO REPO_ROOT
"""
import json
import os
import re
import subprocess
import sys

# Which sources read which file kind (helpers shared by several: both).
SOURCES = {
    "controller": ["src/config/controller_loader.cpp"],
    "robot": ["src/config/robot_loader.cpp"],
    "gaits": ["src/config/gait_loader.cpp"],
    "plant": ["src/sim/plant_loader.cpp"],
    "scenario": ["src/experiment/scenario.cpp", "src/experiment/scenario_path.cpp", "src/config/controller_loader.cpp"],
}
GETTER = re.compile(r"\.(?:number|numberOr|integer|text|boolean|vector3|section|list|numbers|texts|values|overrides)\(\s*\"([a-z_0-9]+)\""
                    r"|\b(?:resolve|readEstimatorFilter)\(\s*\w+\s*,\s*\"([a-z_0-9]+)\"")
# A key read through a helper that names it inside (readControllerMode reads "mode").
HELPER_KEYS = {"controller": {"mode"}, "scenario": {"mode"}}


def keys_read(path):
    return {a or b for a, b in GETTER.findall(open(path).read())}
# Keys named by variables: the joint, leg and row names, and the gait names.
NAMED = {"coxa", "femur", "tibia", "FL", "ML", "RL", "FR", "MR", "RR", "front", "middle", "rear", "GAIT"}


def main():
    leggo, root = sys.argv[1], sys.argv[2]
    problems = []
    for kind, sources in SOURCES.items():
        out = subprocess.run([leggo, "describe", kind, "--json"], capture_output=True, text=True, timeout=120)
        if out.returncode != 0:
            problems.append(f"leggo describe {kind} exited {out.returncode}: {out.stderr.strip()}")
            continue
        described = [k["key"] for k in json.loads(out.stdout)]
        last_parts = {re.sub(r"\[\]$", "", k.split(".")[-1]) for k in described}
        read = set(HELPER_KEYS.get(kind, set()))
        for src in sources:
            read |= keys_read(os.path.join(root, src))
        own = set()
        for src in sources[:1]:
            own |= keys_read(os.path.join(root, src))
        own |= HELPER_KEYS.get(kind, set())
        for key in sorted(own - last_parts):
            problems.append(f"{kind}: {sources[0]} reads '{key}', which `leggo describe {kind}` does not list "
                            "(no example file sets it: add it to the one describe loads)")
        for key in described:
            parts = [re.sub(r"\[\]$", "", p) for p in key.split(".")]
            unknown = [p for p in parts if p not in read and p not in NAMED]
            if unknown:
                problems.append(f"{kind}: describe lists '{key}', but no getter in {', '.join(sources)} reads "
                                f"'{unknown[0]}'")
        print(f"describe {kind}: {len(described)} keys; the loader's source reads {len(own)} distinct names")
    for p in problems:
        print("FAIL:", p)
    print(f"{len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
