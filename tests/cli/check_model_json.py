#!/usr/bin/python3
"""Check `leggo model --json` by recomputing its derived numbers from its
own inputs and from the robot file (not by matching key names):
 - total mass = body + 6 × leg = the robot file's mass.with_battery;
 - each leg's workspace length is the width of its x interval;
 - the stride is the shortest workspace;
 - tripod (duty factor 0.5): top speed = stride × step frequency / 0.5.

usage: leggo model --json --robot R | check_model_json.py R
"""
import json
import re
import sys


def fail(msg):
    sys.exit("leggo model --json: " + msg)


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def main():
    robot_text = open(sys.argv[1], encoding="utf-8").read()
    d = json.load(sys.stdin)
    if d.get("valid") is not True:
        fail("the shipped robot is not valid")
    m = d["mass_kg"]
    if not close(m["total"], m["body"] + 6 * m["leg"]):
        fail(f"total mass {m['total']} != body {m['body']} + 6 × leg {m['leg']}")
    total = re.search(r"^mass:\s*\n(?:[ \t]+.*\n)*?[ \t]+with_battery:\s*([0-9.]+)", robot_text, re.M)
    if not total:
        fail("no mass.with_battery in the robot file")
    if not close(m["total"], float(total.group(1))):
        fail(f"total mass {m['total']} is not the robot file's {total.group(1)}")
    lengths = d["workspace_length_m"]
    for leg, (lo, hi) in d["workspace_x_m"].items():
        if not close(lengths[leg], hi - lo, 1e-6):
            fail(f"{leg}: workspace length {lengths[leg]} != x interval width {hi - lo}")
    if not close(d["stride_m"], min(lengths.values()), 1e-9):
        fail(f"stride {d['stride_m']} is not the shortest workspace {min(lengths.values())}")
    v = d["stride_m"] * d["step_frequency_at_top_speed_hz"] / 0.5
    if not close(d["kinematic_top_speed_mps"], v, 1e-6):
        fail(f"top speed {d['kinematic_top_speed_mps']} != stride × f / duty = {v}")
    if not 0.1 < d["kinematic_top_speed_mps"] < 10.0:
        fail(f"top speed {d['kinematic_top_speed_mps']} m/s is implausible")
    print(f"ok: top speed {d['kinematic_top_speed_mps']:.3f} m/s = {d['stride_m']:.3f} m × "
          f"{d['step_frequency_at_top_speed_hz']:.3f} Hz / 0.5; mass {m['total']} kg")


if __name__ == "__main__":
    main()
