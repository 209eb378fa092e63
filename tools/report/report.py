#!/usr/bin/python3
"""Figures and report.html from leggo run folders (log.csv, metrics.json, scenario.yaml).

Usage: report.py --out DIR RUN [RUN ...]

Makes the paper's figures (PNG and SVG) from the CSV logs, a table of our
metrics beside the paper's figure for each, the scenarios, and the video if a
run has one. One run gives that run's figures; a suite's runs give the
paper's whole evaluation. Written to DIR/report.html (via a .partial file).
"""
import argparse
import csv
import html
import json
import math
import os
import shutil
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
JOINTS = ["coxa", "femur", "tibia"]
# Paper, Table III.
PEAK = {"coxa": 80.0, "femur": 112.0, "tibia": 80.0}
CONTINUOUS = {"coxa": 21.0, "femur": 30.0, "tibia": 21.0}


class ReportError(Exception):
    """Bad input (a run folder that is not one): exit 2 with this message."""


class Run:
    def __init__(self, folder):
        self.folder = folder
        try:
            with open(os.path.join(folder, "metrics.json")) as f:
                self.metrics = json.load(f)
        except json.JSONDecodeError as e:
            raise ReportError(f"{folder}/metrics.json:{e.lineno}: not valid JSON ({e.msg})") from None
        if not isinstance(self.metrics, dict):
            raise ReportError(f"{folder}/metrics.json: not a JSON object")
        self.name = self.metrics.get("scenario", os.path.basename(folder.rstrip("/")))
        self.scenario_text = open(os.path.join(folder, "scenario.yaml")).read()
        self._columns = None

    def columns(self, wanted):
        """Columns of log.csv as lists of floats (read once, only those asked)."""
        if self._columns is None:
            self._columns = {}
        missing = [w for w in wanted if w not in self._columns]
        if missing:
            with open(os.path.join(self.folder, "log.csv"), newline="") as f:
                reader = csv.reader(f)
                header = next(reader)
                index = {name: i for i, name in enumerate(header)}
                for w in missing:
                    if w not in index:
                        raise ReportError(f"{self.folder}/log.csv has no column '{w}'")
                data = {w: [] for w in missing}
                for line, row in enumerate(reader, start=2):
                    try:
                        for w in missing:
                            data[w].append(float(row[index[w]]))
                    except (ValueError, IndexError):
                        raise ReportError(f"{self.folder}/log.csv:{line}: not a row of numbers") from None
            self._columns.update(data)
        return [self._columns[w] for w in wanted]

    def walking_start(self):
        t, vx, vy, wz = self.columns(["t", "cmd_vx", "cmd_vy", "cmd_wz"])
        for i in range(len(t)):
            if vx[i] or vy[i] or wz[i]:
                return t[i]
        return 0.0

    def scenario_value(self, key):
        for line in self.scenario_text.splitlines():
            if line.startswith(key + ":"):
                return line.split(":", 1)[1].strip()
        return ""


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110)
    plt.close(fig)
    return f"{name}.png"


def window(run, seconds=4.0, skip=3.0):
    """A few steady cycles, after the start; for a run too short for that,
    its last `seconds` (or all of it), so that a short run still plots."""
    (t,) = run.columns(["t"])
    if not t:
        raise ReportError(f"{run.folder}/log.csv has no rows")
    t0 = run.walking_start() + skip
    if t0 + seconds > t[-1]:
        t0 = max(t[0], t[-1] - seconds)
    return t0, t0 + seconds


def fig_tip_tracking(run, out, tag):
    t, cx, cz, ax_, az = run.columns(["t", "MR_cmd_x", "MR_cmd_z", "MR_tip_x", "MR_tip_z"])
    a, b = window(run)
    idx = [i for i in range(len(t)) if a <= t[i] <= b]
    fig, axes = plt.subplots(2, 1, figsize=(8, 5), sharex=True, constrained_layout=True)
    for axis, c, m, label in ((axes[0], cx, ax_, "x (forward)"), (axes[1], cz, az, "z (up)")):
        axis.plot([t[i] for i in idx], [c[i] for i in idx], label="commanded", linewidth=1.6)
        axis.plot([t[i] for i in idx], [m[i] for i in idx], label="actual", linewidth=1.2, linestyle="--")
        axis.set_ylabel(f"tip {label} [m]")
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right")
    axes[1].set_xlabel("time [s]")
    fig.suptitle(f"Commanded vs actual tip position, middle-right leg ({run.name})")
    return save(fig, out, f"tip_tracking_{tag}")


def fig_torques(run, out, tag):
    a, b = window(run, seconds=3.0)
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True, constrained_layout=True)
    for axis, joint in zip(axes, JOINTS):
        t, tau = run.columns(["t", f"MR_{joint}_tau"])
        idx = [i for i in range(len(t)) if a <= t[i] <= b]
        axis.plot([t[i] for i in idx], [tau[i] for i in idx], label=f"MR {joint} torque")
        for sign in (1, -1):
            axis.axhline(sign * CONTINUOUS[joint], color="tab:orange", linestyle="--",
                         label="continuous" if sign > 0 else None)
            axis.axhline(sign * PEAK[joint], color="tab:red", linestyle=":", label="peak" if sign > 0 else None)
        axis.set_ylabel(f"{joint} [N·m]")
        axis.grid(True, alpha=0.3)
        axis.legend(loc="upper right", fontsize=8)
    axes[2].set_xlabel("time [s]")
    fig.suptitle(f"Joint torques against their continuous and peak limits ({run.name})")
    return save(fig, out, f"torques_{tag}")


def fig_body_height(run, out, tag):
    t, z = run.columns(["t", "body_z"])
    a, b = window(run, seconds=5.0)
    idx = [i for i in range(len(t)) if a <= t[i] <= b]
    mean = statistics.fmean(z[i] for i in idx) if idx else 0.0
    fig, axis = plt.subplots(figsize=(8, 3.5), constrained_layout=True)
    axis.plot([t[i] for i in idx], [1000 * (z[i] - mean) for i in idx])
    axis.set_xlabel("time [s]")
    axis.set_ylabel("body height deviation [mm]")
    axis.set_title(f"Body height deviation during walking ({run.name}); "
                   f"median peak-to-peak per cycle {1000 * run.metrics['body_height_p2p_m']:.1f} mm")
    axis.grid(True, alpha=0.3)
    return save(fig, out, f"body_height_{tag}")


def body_velocity(run):
    t, vx, vy, qw, qx, qy, qz = run.columns(["t", "body_vx", "body_vy", "body_qw", "body_qx", "body_qy", "body_qz"])
    forward, lateral = [], []
    for i in range(len(t)):
        yaw = math.atan2(2 * (qw[i] * qz[i] + qx[i] * qy[i]), 1 - 2 * (qy[i] ** 2 + qz[i] ** 2))
        c, s = math.cos(yaw), math.sin(yaw)
        forward.append(c * vx[i] + s * vy[i])
        lateral.append(-s * vx[i] + c * vy[i])
    return t, forward, lateral


def fig_velocity(run, out, tag):
    t, forward, _ = body_velocity(run)
    (cmd,) = run.columns(["cmd_vx"])
    fig, axis = plt.subplots(figsize=(8, 3.5), constrained_layout=True)
    axis.plot(t, forward, label="body (ground truth)", linewidth=0.8)
    axis.plot(t, cmd, label="commanded", linewidth=1.6)
    axis.set_xlabel("time [s]")
    axis.set_ylabel("velocity along x [m/s]")
    axis.set_title(f"Velocity tracking along x ({run.name})")
    axis.legend(loc="lower right")
    axis.grid(True, alpha=0.3)
    return save(fig, out, f"velocity_{tag}")


def fig_lateral(runs, out):
    fig, axis = plt.subplots(figsize=(8, 3.5), constrained_layout=True)
    for run, label in runs:
        t, _, lateral = body_velocity(run)
        a, b = window(run, seconds=6.0)
        idx = [i for i in range(len(t)) if a <= t[i] <= b]
        axis.plot([t[i] - a for i in idx], [lateral[i] for i in idx],
                  label=f"{label}: RMS {run.metrics['lateral_velocity_rms_mps']:.3f} m/s")
    axis.set_xlabel("time [s]")
    axis.set_ylabel("lateral velocity [m/s]")
    axis.set_title("Lateral velocity, tripod at 0.5 m/s: 0.75 Hz against 1.0 Hz")
    axis.legend(loc="upper right")
    axis.grid(True, alpha=0.3)
    return save(fig, out, "lateral_velocity")


def fig_sweep(runs, out):
    speeds = [r.metrics["commanded_speed_mps"] for r in runs]
    means = [r.metrics["mean_speed_mps"] for r in runs]
    fell = [r.metrics["fell"] for r in runs]
    fig, axis = plt.subplots(figsize=(6, 4), constrained_layout=True)
    axis.plot([0, max(speeds) * 1.05], [0, max(speeds) * 1.05], color="0.7", linestyle="--", label="ideal")
    axis.scatter([s for s, f in zip(speeds, fell) if not f], [m for m, f in zip(means, fell) if not f],
                 label="walked 20 m", color="tab:green")
    axis.scatter([s for s, f in zip(speeds, fell) if f], [m for m, f in zip(means, fell) if f],
                 label="fell", color="tab:red", marker="x")
    axis.set_xlabel("commanded speed [m/s]")
    axis.set_ylabel("mean speed [m/s]")
    axis.set_title("Speed sweep, tripod")
    axis.legend()
    axis.grid(True, alpha=0.3)
    return save(fig, out, "speed_sweep")


def stable(run):
    m = run.metrics
    # Walked the whole 20 m without a fall, at the commanded speed within 10 %.
    return (not m["fell"]) and m["complete"] and m["distance_m"] >= 19.9 and \
        m["mean_speed_mps"] >= 0.9 * m["commanded_speed_mps"]


NOT_RUN = "not in these runs (leggo suite paper runs it)"


def table_rows(groups):
    """(what, paper, ours, difference) for every figure of the paper's evaluation."""
    rows = []
    flat = groups.get("flat", [])
    ok = sum(1 for r in flat if not r.metrics["fell"] and r.metrics["distance_m"] >= 19.9)
    rows.append(("Tripod 1.0 Hz, 0.5 m/s commanded, 20 m flat: runs completed", "5 of 5",
                 f"{ok} of {len(flat)}" if flat else NOT_RUN, ""))
    if flat:
        speeds = [r.metrics["mean_speed_mps"] for r in flat]
        mean = statistics.fmean(speeds)
        rows.append(("  mean speed [m/s]", "below 0.5, oscillating (Fig. 12)", f"{mean:.3f}", f"{mean - 0.5:+.3f} vs commanded"))
        p2p = statistics.fmean(r.metrics["body_height_p2p_m"] for r in flat)
        rows.append(("  body height peak-to-peak per cycle [m]", "0.02–0.03", f"{p2p:.4f}", f"{p2p - 0.025:+.4f} vs 0.025"))
        for joint in JOINTS:
            peak = max(r.metrics["joint_torque_peak_nm"][joint] for r in flat)
            rms = statistics.fmean(r.metrics["joint_torque_rms_nm"][joint] for r in flat)
            claim = ("above continuous (30), below peak (112) in stance" if joint == "femur"
                     else f"below continuous ({CONTINUOUS[joint]:.0f})")
            rows.append((f"  {joint} torque: peak / RMS [N·m]", claim, f"{peak:.1f} / {rms:.1f}",
                         f"peak {peak / PEAK[joint]:.0%} of rated peak, RMS {rms / CONTINUOUS[joint]:.0%} of continuous"))
        rows.append(("  tip tracking RMS, all legs [m]", "(Fig. 10c, no number given)",
                     f"{statistics.fmean(r.metrics['tip_tracking_rms_m'] for r in flat):.4f}", ""))
    for key, what, paper in (("qualification_course", "Qualification course, 25 m of rock, dirt, grass at 0.3 m/s", "completed"),
                             ("tunnel_amble", "Tunnel, amble 0.75 Hz at 0.3 m/s: mean speed over 15 m [m/s]", "0.283"),
                             ("amble_sim", "Simulation test, amble 0.25 m/s: mean speed [m/s] (Fig. 10a)", "—")):
        found = groups.get(key, [])
        if not found:
            rows.append((what, paper, NOT_RUN, ""))
        for r in found:
            m = r.metrics
            if paper == "completed":
                ours = f"{'fell after' if m['fell'] else 'completed,'} {m['distance_m']:.1f} m at {m['mean_speed_mps']:.3f} m/s"
                rows.append((what, paper, ours, ""))
            else:
                diff = f"{m['mean_speed_mps'] - float(paper):+.3f}" if paper[0].isdigit() else ""
                rows.append((what, paper, f"{m['mean_speed_mps']:.3f}" + (" (fell)" if m["fell"] else ""), diff))
    if groups.get("flat") and groups.get("flat_075"):
        # Means over the seeds run (the figure below shows the first of each).
        at_1 = statistics.fmean(r.metrics["lateral_velocity_rms_mps"] for r in groups["flat"])
        at_075 = statistics.fmean(r.metrics["lateral_velocity_rms_mps"] for r in groups["flat_075"])
        rows.append(("Lateral velocity RMS, 0.75 Hz against 1.0 Hz [m/s]", "larger at 0.75 Hz (resonance, Fig. 13)",
                     f"{at_075:.4f} against {at_1:.4f}", f"ratio {at_075 / at_1:.2f}" if at_1 > 0 else ""))
    else:
        rows.append(("Lateral velocity RMS, 0.75 Hz against 1.0 Hz [m/s]", "larger at 0.75 Hz (resonance, Fig. 13)", NOT_RUN, ""))
    sweep = groups.get("sweep", [])
    if sweep:
        best = max((r.metrics["commanded_speed_mps"] for r in sweep if stable(r)), default=0.0)
        rows.append(("Highest commanded speed walked stably for 20 m, tripod [m/s]", "0.5", f"{best:.2f}", f"{best - 0.5:+.2f}"))
    else:
        rows.append(("Highest commanded speed walked stably for 20 m, tripod [m/s]", "0.5", NOT_RUN, ""))
    return rows


def plant_of(run):
    plant = run.metrics.get("plant")
    return plant["profile"] if plant else "ideal (run before plant profiles)"


def observations(groups):
    """(observation of the real robot, reproduced: True/False/None, what we measured)."""
    out = []
    flat, flat_075 = groups.get("flat", []), groups.get("flat_075", [])
    if flat:
        p2p = statistics.fmean(r.metrics["body_height_p2p_m"] for r in flat)
        out.append(("body height 0.02–0.03 m peak-to-peak per cycle", 0.02 <= p2p <= 0.03, f"{p2p * 1000:.1f} mm"))
        speed = statistics.fmean(r.metrics["mean_speed_mps"] for r in flat)
        out.append(("mean speed below the 0.5 m/s command", speed < 0.5, f"{speed:.3f} m/s"))
        femur = statistics.fmean(r.metrics["joint_torque_rms_nm"]["femur"] for r in flat)
        out.append(("femur torque above its 30 N·m continuous rating", femur > CONTINUOUS["femur"], f"RMS {femur:.1f} N·m"))
    if flat and flat_075:
        at_1 = statistics.fmean(r.metrics["lateral_velocity_rms_mps"] for r in flat)
        at_075 = statistics.fmean(r.metrics["lateral_velocity_rms_mps"] for r in flat_075)
        out.append(("lateral velocity larger at 0.75 Hz than at 1.0 Hz", at_075 > at_1,
                    f"{at_075 * 1000:.0f} against {at_1 * 1000:.0f} mm/s"))
    return out


def group(runs):
    groups = {}
    for r in runs:
        name = r.name
        if name.startswith("sweep_"):
            key = "sweep"
        elif name.startswith("flat_tripod_0.75hz"):
            key = "flat_075"
        elif name.startswith("flat_tripod"):
            key = "flat"
        else:
            key = name
        groups.setdefault(key, []).append(r)
    return groups


def main():
    try:
        report()
    except ReportError as e:
        print(f"report: {e}", file=sys.stderr)
        sys.exit(2)
    except KeyError as e:
        print(f"report: a run folder's metrics.json lacks the key {e}", file=sys.stderr)
        sys.exit(2)
    except OSError as e:
        print(f"report: {e.filename}: {e.strerror}", file=sys.stderr)
        sys.exit(1)


def report():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("runs", nargs="+")
    args = parser.parse_args()
    for folder in args.runs:
        for name in ("metrics.json", "log.csv", "scenario.yaml"):
            if not os.path.exists(os.path.join(folder, name)):
                raise ReportError(f"{folder} is not a run folder (no {name})")
    os.makedirs(args.out, exist_ok=True)
    runs = [Run(f) for f in args.runs]
    groups = group(runs)

    figures = []  # (title, file)
    main_run = (groups.get("flat") or runs)[0]
    figures.append(("Commanded vs actual tip position, middle-right leg", fig_tip_tracking(main_run, args.out, "main")))
    for r in groups.get("amble_sim", []) + groups.get("tunnel_amble", []):
        figures.append((f"Tip tracking, {r.name}", fig_tip_tracking(r, args.out, r.name)))
    figures.append(("Joint torques against their limits", fig_torques(main_run, args.out, "main")))
    figures.append(("Body height deviation", fig_body_height(main_run, args.out, "main")))
    figures.append(("Velocity tracking along x", fig_velocity(main_run, args.out, "main")))
    if groups.get("flat") and groups.get("flat_075"):
        figures.append(("Lateral velocity, 0.75 Hz against 1.0 Hz",
                        fig_lateral([(groups["flat_075"][0], "0.75 Hz"), (groups["flat"][0], "1.0 Hz")], args.out)))
    if groups.get("sweep"):
        figures.append(("Speed sweep", fig_sweep(sorted(groups["sweep"], key=lambda r: r.metrics["commanded_speed_mps"]), args.out)))

    videos = []
    for r in runs:
        video = os.path.join(r.folder, "video.mp4")
        if os.path.exists(video):
            target = f"video_{r.name}.mp4"
            shutil.copyfile(video, os.path.join(args.out, target))
            videos.append((r.name, target))

    rows = table_rows(groups)
    e = html.escape
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>leggo report</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
             "table{border-collapse:collapse;width:100%}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;"
             "vertical-align:top}th{background:#eee}img{max-width:100%}pre{background:#f6f6f6;padding:8px;"
             "overflow-x:auto}</style></head><body>",
             "<h1>leggo: Bruce in simulation against the paper</h1>",
             f"<p>{len(runs)} run(s): {e(', '.join(r.name for r in runs))}.</p>",
             f"<p>Plant: {e(', '.join(sorted(set(plant_of(r) for r in runs))))} (README, \"Plant profiles\"). "
             "Which of the real robot's observations these runs reproduce:</p><ul>"]
    for what, ok, measured in observations(groups):
        parts.append(f"<li>{'reproduced' if ok else 'not reproduced'}: {e(what)} — ours {e(measured)}</li>")
    parts += ["</ul>",
             "<h2>Metrics beside the paper</h2><table><tr><th>figure</th><th>paper</th><th>ours</th><th>difference</th></tr>"]
    for what, paper, ours, diff in rows:
        parts.append(f"<tr><td>{e(what)}</td><td>{e(paper)}</td><td>{e(ours)}</td><td>{e(diff)}</td></tr>")
    parts.append("</table><h2>Runs</h2><table><tr><th>run</th><th>distance [m]</th><th>mean speed [m/s]</th>"
                 "<th>commanded [m/s]</th><th>lateral RMS [m/s]</th><th>height p2p [m]</th><th>fell</th>"
                 "<th>real-time factor</th><th>plant</th></tr>")
    for r in runs:
        m = r.metrics
        parts.append(f"<tr><td>{e(r.name)}</td><td>{m['distance_m']:.2f}</td><td>{m['mean_speed_mps']:.3f}</td>"
                     f"<td>{m['commanded_speed_mps']:.3f}</td><td>{m['lateral_velocity_rms_mps']:.4f}</td>"
                     f"<td>{m['body_height_p2p_m']:.4f}</td><td>{'yes' if m['fell'] else 'no'}</td>"
                     f"<td>{m['real_time_factor']:.1f}</td><td>{e(plant_of(r))}</td></tr>")
    parts.append("</table><h2>Figures</h2>")
    for title, name in figures:
        svg = name.replace(".png", ".svg")
        parts.append(f"<h3>{e(title)}</h3><p><img src='{e(name)}' alt='{e(title)}'><br>"
                     f"<a href='{e(svg)}'>SVG</a></p>")
    if videos:
        parts.append("<h2>Video</h2>")
        for name, file in videos:
            parts.append(f"<h3>{e(name)}</h3><video controls width='800' src='{e(file)}'></video>")
    parts.append("<h2>Scenarios</h2>")
    for r in runs:
        parts.append(f"<h3>{e(r.name)}</h3><pre>{e(r.scenario_text)}</pre>")
    parts.append("</body></html>\n")
    partial = os.path.join(args.out, "report.html.partial")
    with open(partial, "w") as f:
        f.write("".join(parts))
    os.replace(partial, os.path.join(args.out, "report.html"))
    print(os.path.join(args.out, "report.html"))


if __name__ == "__main__":
    main()
