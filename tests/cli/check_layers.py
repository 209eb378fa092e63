#!/usr/bin/python3
"""The dependency rule of docs/ARCHITECTURE.md, checked on the sources: a
layer's files (src/LAYER/ and include/leggo/LAYER/) include leggo headers
only of the layers it may use, and the core layers include no MuJoCo, DDS,
iceoryx, YAML, HDF5 or stream/file header. The include lines are read
directly (not through CMake, whose target links allow more than the rule).

Usage: check_layers.py REPO_ROOT
"""
import os
import re
import sys

# Each layer and the layers it may include (transitively allowed ones are
# listed too: a layer may use anything below it). The order is the
# architecture's, top (core) to bottom.
ALLOWED = {
    "model": set(),
    "plant": set(),
    "diagnostics": set(),
    "io": set(),
    "ros": set(),
    "gait": {"model"},
    "trajectory": {"model", "gait"},
    "locomotion": {"model", "gait", "trajectory"},
    "control": {"model", "gait", "trajectory", "locomotion", "plant"},
    "config": {"model", "gait", "trajectory", "locomotion", "plant", "control"},
    "sim": {"model", "gait", "trajectory", "locomotion", "plant", "control", "config", "io", "diagnostics"},
    "experiment": {"model", "gait", "trajectory", "locomotion", "plant", "control", "config", "io", "diagnostics",
                   "sim", "ros"},
    "hardware": {"model", "plant", "io"},
    "runtime": {"model", "gait", "trajectory", "locomotion", "plant", "control", "config", "io", "diagnostics",
                "hardware", "ros"},
}
CORE = ["model", "gait", "trajectory", "locomotion", "plant", "control"]
# Headers the core never includes: simulators, middleware, files, parsers, logging.
FORBIDDEN_IN_CORE = re.compile(r"#include\s*[<\"](mujoco|fastdds|fastrtps|fastcdr|iceoryx|yaml-cpp|hdf5|H5|"
                               r"fstream|iostream|filesystem|cstdio|spdlog|fmt/)")
INCLUDE = re.compile(r'#include\s*"leggo/([a-z_]+)/')


def files_of(root, layer):
    for base in (os.path.join(root, "src", layer), os.path.join(root, "include", "leggo", layer)):
        if os.path.isdir(base):
            for name in sorted(os.listdir(base)):
                if name.endswith((".cpp", ".hpp")):
                    yield os.path.join(base, name)


def main():
    root = sys.argv[1]
    problems = []
    layers_on_disk = {d for d in os.listdir(os.path.join(root, "src")) if os.path.isdir(os.path.join(root, "src", d))}
    layers_on_disk |= {d for d in os.listdir(os.path.join(root, "include", "leggo"))
                       if os.path.isdir(os.path.join(root, "include", "leggo", d))}
    for layer in sorted(layers_on_disk - set(ALLOWED)):
        problems.append(f"layer '{layer}' is not in the rule: add it to ALLOWED and to docs/ARCHITECTURE.md")
    checked = 0
    for layer, allowed in ALLOWED.items():
        for path in files_of(root, layer):
            checked += 1
            text = open(path).read()
            rel = os.path.relpath(path, root)
            for used in sorted(set(INCLUDE.findall(text)) - {layer} - allowed):
                problems.append(f"{rel}: the {layer} layer includes leggo/{used}/, which it may not use")
            if layer in CORE:
                for m in FORBIDDEN_IN_CORE.finditer(text):
                    problems.append(f"{rel}: a core layer includes {m.group(0)[9:]}")
    for p in problems:
        print("FAIL:", p)
    print(f"{checked} files of {len(ALLOWED)} layers checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
