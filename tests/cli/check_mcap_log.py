#!/usr/bin/python3
"""log.mcap against log.csv (issue 35): what Foxglove's own readers decoded
from the MCAP (tests/mcap/read_mcap.mjs: @mcap/core through the summary and
chunk indexes, @foxglove/rosmsg2-serialization with the definitions the
file embeds) holds every channel leggo writes, one message per 8 ticks
(100 Hz) on the state channels, and every value equals the log row of the
same time within log.csv's 6 decimals.

Usage: check_mcap_log.py RUN_DIR DECODED.jsonl
"""
import csv
import json
import math
import os
import sys

LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
JOINTS = ["coxa", "femur", "tibia"]
TOL = 5.01e-7  # half the last of log.csv's 6 decimals

run, decoded = sys.argv[1], sys.argv[2]
with open(os.path.join(run, "log.csv"), newline="") as f:
    reader = csv.reader(f)
    header = next(reader)
    rows = {row[0]: dict(zip(header, map(float, row))) for row in reader}
problems, compared = [], 0


def near(what, got, want):
    global compared
    compared += 1
    if not (abs(got - want) <= TOL):
        problems.append(f"{what}: {got!r} in the MCAP, {want!r} in log.csv")


def yaw(q):
    return math.atan2(2 * (q["w"] * q["z"] + q["x"] * q["y"]), 1 - 2 * (q["y"] ** 2 + q["z"] ** 2))


counts, summary = {}, None
with open(decoded) as f:
    for line in f:
        item = json.loads(line)
        if "summary" in item:
            summary = item["summary"]
            continue
        topic, m = item["topic"], item["message"]
        counts[topic] = counts.get(topic, 0) + 1
        t = int(item["log_time_ns"]) / 1e9
        row = rows.get(f"{t:.6f}")
        if row is None:
            problems.append(f"{topic} at {t:.6f} s: no log.csv row of that time")
            continue
        at = f"{topic} at {t:.6f} s"
        if "header" in m:
            stamp = m["header"]["stamp"]
            near(f"{at}: header stamp", stamp["sec"] + stamp["nanosec"] / 1e9, t)
        if topic == "/joint_states":
            names = [f"{leg}_{j}_joint" for leg in LEGS for j in JOINTS]
            if m["name"] != names:
                problems.append(f"{at}: joint names {m['name'][:3]}..., wanted the URDF's {names[:3]}...")
            for k, name in enumerate(f"{leg}_{j}" for leg in LEGS for j in JOINTS):
                near(f"{at}: {name} position", m["position"][k], row[f"{name}_q"])
                near(f"{at}: {name} velocity", m["velocity"][k], row[f"{name}_qd"])
                near(f"{at}: {name} effort", m["effort"][k], row[f"{name}_tau"])
        elif topic == "/imu":
            for axis in "wxyz":
                near(f"{at}: orientation {axis}", m["orientation"][axis], row[f"imu_q{axis}"])
            for axis in "xyz":
                near(f"{at}: angular velocity {axis}", m["angular_velocity"][axis], row[f"imu_g{axis}"])
                near(f"{at}: acceleration {axis}", m["linear_acceleration"][axis], row[f"imu_a{axis}"])
        elif topic == "/odom":
            for axis in "xyz":
                near(f"{at}: position {axis}", m["pose"]["pose"]["position"][axis], row[f"est_{axis}"])
                near(f"{at}: velocity {axis}", m["twist"]["twist"]["linear"][axis], row[f"est_v{axis}"])
            near(f"{at}: yaw", yaw(m["pose"]["pose"]["orientation"]), row["est_yaw"])
        elif topic == "/ground_truth/odom":
            for axis in "xyz":
                near(f"{at}: position {axis}", m["pose"]["pose"]["position"][axis], row[f"body_{axis}"])
                near(f"{at}: velocity {axis}", m["twist"]["twist"]["linear"][axis], row[f"body_v{axis}"])
                near(f"{at}: rate {axis}", m["twist"]["twist"]["angular"][axis], row[f"body_w{axis}"])
            for axis in "wxyz":
                near(f"{at}: orientation {axis}", m["pose"]["pose"]["orientation"][axis], row[f"body_q{axis}"])
        elif topic == "/tf":
            tf = m["transforms"][0]
            if (tf["header"]["frame_id"], tf["child_frame_id"]) != ("odom", "base_link"):
                problems.append(f"{at}: a transform {tf['header']['frame_id']} -> {tf['child_frame_id']}")
            for axis in "xyz":
                near(f"{at}: translation {axis}", tf["transform"]["translation"][axis], row[f"est_{axis}"])
        elif topic == "/cmd_vel":
            near(f"{at}: vx", m["linear"]["x"], row["cmd_vx"])
            near(f"{at}: vy", m["linear"]["y"], row["cmd_vy"])
            near(f"{at}: wz", m["angular"]["z"], row["cmd_wz"])
        elif topic == "/foot_contacts":
            if m["name"] != LEGS:
                problems.append(f"{at}: feet {m['name']}")
            for k, leg in enumerate(LEGS):
                near(f"{at}: {leg} contact", float(m["contact"][k]), row[f"{leg}_contact_est"])
                near(f"{at}: {leg} force", m["normal_force"][k], row[f"{leg}_fn_est"])
                near(f"{at}: {leg} contact (truth)", float(m["contact_truth"][k]), row[f"{leg}_contact"])
                near(f"{at}: {leg} force (truth)", m["normal_force_truth"][k], row[f"{leg}_fn"])
        elif topic == "/diagnostics":
            if [s["name"] for s in m["status"]] != [f"leggo: leg {leg}" for leg in LEGS]:
                problems.append(f"{at}: statuses {[s['name'] for s in m['status']]}")
        elif topic == "/tf_static":
            if len(m["transforms"]) != 7:
                problems.append(f"{at}: {len(m['transforms'])} fixed frames, wanted 7 (imu and six tips)")
        else:
            problems.append(f"{at}: a topic leggo does not write")

ticks = len(rows)
wanted = {topic: (ticks + 7) // 8 for topic in
          ["/tf", "/joint_states", "/imu", "/odom", "/ground_truth/odom", "/cmd_vel", "/foot_contacts"]}
wanted["/tf_static"] = 1
last_t = max(float(t) for t in rows)
wanted["/diagnostics"] = int(last_t) + 1  # 1 Hz from the first tick
for topic, n in wanted.items():
    if abs(counts.get(topic, 0) - n) > (1 if topic == "/diagnostics" else 0):
        problems.append(f"{topic}: {counts.get(topic, 0)} messages, wanted {n} for {ticks} ticks")
if summary is None or summary["channels"] != 9 or summary["messages"] != sum(counts.values()):
    problems.append(f"the reader's summary {summary} against {sum(counts.values())} messages")
print(f"{sum(counts.values())} messages on {len(counts)} channels, {compared} values compared with log.csv"
      f" ({ticks} rows); {summary['chunks'] if summary else 0} chunks")
for p in problems[:20]:
    print("FAIL:", p)
if len(problems) > 20:
    print(f"FAIL: ... and {len(problems) - 20} more")
sys.exit(1 if problems else 0)
