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
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verdicts  # noqa: E402  the two questions' rules

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
JOINTS = ["coxa", "femur", "tibia"]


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
        try:
            self.scenario = yaml.safe_load(self.scenario_text) or {}
        except yaml.YAMLError as e:
            raise ReportError(f"{folder}/scenario.yaml: not valid YAML ({e})") from None
        if not isinstance(self.scenario, dict):
            raise ReportError(f"{folder}/scenario.yaml: not a mapping")
        self._columns = None

    def log_names(self):
        """The log's column names, from log.csv or else log.h5 (`leggo run --log hdf5`)."""
        csv_path = os.path.join(self.folder, "log.csv")
        if os.path.exists(csv_path):
            with open(csv_path, newline="") as f:
                return next(csv.reader(f))
        import h5py  # Debian's python3-h5py; only runs logged as HDF5 need it
        with h5py.File(os.path.join(self.folder, "log.h5"), "r") as h5:
            return [n.decode() if isinstance(n, bytes) else n for n in h5.attrs["columns"]]

    def columns(self, wanted):
        """Columns of the log as lists of floats (read once, only those asked):
        log.csv, or log.h5 in a run that has no CSV."""
        if self._columns is None:
            self._columns = {}
        missing = [w for w in wanted if w not in self._columns]
        if missing and not os.path.exists(os.path.join(self.folder, "log.csv")):
            import h5py
            with h5py.File(os.path.join(self.folder, "log.h5"), "r") as h5:
                for w in missing:
                    if w not in h5:
                        raise ReportError(f"{self.folder}/log.h5 has no column '{w}'")
                    self._columns[w] = [float(v) for v in h5[w][:]]
            missing = []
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


def number(x, digits):
    """A metric for a title: metrics.json writes null where one is undefined
    (a drift per metre of a run too short to walk one)."""
    return "—" if x is None else f"{x:.{digits}f}"


def who(run):
    """A run in a figure's title: its name and configuration."""
    return f"{run.name}, {variant_label(variant_of(run))}"


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110, bbox_inches="tight")  # nothing cut at the edges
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
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    axes[1].set_xlabel("time [s]")
    fig.suptitle(f"Commanded vs actual tip position, middle-right leg\n({who(run)})")
    return save(fig, out, f"tip_tracking_{tag}")


def fig_torques(run, out, tag, ratings):
    """Every joint of one leg of each type (front, middle, rear; right side)."""
    a, b = window(run, seconds=3.0)
    fig, axes = plt.subplots(3, 3, figsize=(11, 7.5), sharex=True, constrained_layout=True)
    for col, leg in enumerate(("FR", "MR", "RR")):
        for row, joint in enumerate(JOINTS):
            axis = axes[row][col]
            t, tau = run.columns(["t", f"{leg}_{joint}_tau"])
            idx = [i for i in range(len(t)) if a <= t[i] <= b]
            axis.plot([t[i] for i in idx], [tau[i] for i in idx], label="applied torque")
            cont, peak = ratings[joint]["continuous"], ratings[joint]["peak"]
            for sign in (1, -1):
                axis.axhline(sign * cont, color="tab:orange", linestyle="--", label="continuous rating" if sign > 0 else None)
                axis.axhline(sign * peak, color="tab:red", linestyle=":", label="peak rating" if sign > 0 else None)
            axis.set_ylim(-1.1 * peak, 1.1 * peak)
            axis.grid(True, alpha=0.3)
            if col == 0:
                axis.set_ylabel(f"{joint} [N·m]")
            if row == 0:
                axis.set_title(f"{leg} leg")
            if row == 2:
                axis.set_xlabel("time [s]")
    handles, labels = axes[0][0].get_legend_handles_labels()
    axes[2][1].legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.35), ncol=3)
    fig.suptitle(f"Joint torques against the robot file's ratings ({who(run)})")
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
    axis.set_title(f"Body height deviation during walking ({who(run)})\n"
                   f"median peak-to-peak per gait cycle {1000 * run.metrics['body_height_p2p_m']:.1f} mm", fontsize=11)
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
    """The whole run, and a zoomed window of a few steady cycles."""
    t, forward, _ = body_velocity(run)
    (cmd,) = run.columns(["cmd_vx"])
    a, b = window(run, seconds=4.0)
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), constrained_layout=True)
    for axis, (lo, hi), title in ((axes[0], (t[0], t[-1]), "whole run"), (axes[1], (a, b), "zoomed: four seconds of steady walking")):
        idx = [i for i in range(len(t)) if lo <= t[i] <= hi]
        axis.plot([t[i] for i in idx], [forward[i] for i in idx], label="body (ground truth)", linewidth=0.8)
        axis.plot([t[i] for i in idx], [cmd[i] for i in idx], label="commanded", linewidth=1.6)
        axis.set_xlabel("time [s]")
        axis.set_ylabel("velocity along x [m/s]")
        axis.set_title(title, fontsize=10)
        axis.grid(True, alpha=0.3)
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.suptitle(f"Velocity tracking along x ({who(run)})")
    return save(fig, out, f"velocity_{tag}")


def fig_lateral(panels, out, title):
    """One panel per configuration: [(configuration label, [(run, label)])]."""
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.6 * len(panels) + 0.6), sharex=True, sharey=True,
                             constrained_layout=True, squeeze=False)
    for axis, (name, runs) in zip(axes[:, 0], panels):
        for run, label in runs:
            t, _, lateral = body_velocity(run)
            a, b = window(run, seconds=6.0)
            idx = [i for i in range(len(t)) if a <= t[i] <= b]
            axis.plot([t[i] - a for i in idx], [lateral[i] for i in idx],
                      label=f"{label}: RMS {run.metrics['lateral_velocity_rms_mps']:.3f} m/s")
        axis.set_title(name, fontsize=10)
        axis.set_ylabel("lateral velocity [m/s]")
        axis.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
        axis.grid(True, alpha=0.3)
    axes[-1, 0].set_xlabel("time [s] (six seconds of steady walking)")
    fig.suptitle(title)
    return save(fig, out, "lateral_velocity")


def fig_sweep(sweeps, out):
    """Per variant: commanded, limited (after the command limiter) and walked speed."""
    from matplotlib.lines import Line2D
    fig, axis = plt.subplots(figsize=(9, 4.5), constrained_layout=True)
    top = max(r.metrics["commanded_speed_mps"] for runs in sweeps.values() for r in runs)
    axis.plot([0, top * 1.05], [0, top * 1.05], color="0.7", linestyle="--")
    colours = ("tab:blue", "tab:green", "tab:purple", "tab:brown", "tab:olive")
    for (variant, runs), colour in zip(sweeps.items(), colours):
        runs = sorted(runs, key=lambda r: r.metrics["commanded_speed_mps"])
        axis.plot([r.metrics["commanded_speed_mps"] for r in runs],
                  [r.metrics.get("limited_speed_mps", float("nan")) for r in runs], color=colour, linestyle=":")
        for walked, marker in ((True, "o"), (False, "x")):
            chosen = [r for r in runs if stable(r) == walked]
            axis.scatter([r.metrics["commanded_speed_mps"] for r in chosen], [r.metrics["mean_speed_mps"] for r in chosen],
                         color=colour, marker=marker)
    variants = [Line2D([], [], color=c, linewidth=6) for c in colours[:len(sweeps)]]
    first = axis.legend(variants, [variant_label(v) for v in sweeps], loc="upper left", bbox_to_anchor=(1.01, 1.0),
                        fontsize=8, title="configuration", title_fontsize=8)
    axis.add_artist(first)
    meaning = [Line2D([], [], color="k", marker="o", linestyle=""), Line2D([], [], color="k", marker="x", linestyle=""),
               Line2D([], [], color="k", linestyle=":"), Line2D([], [], color="0.7", linestyle="--")]
    axis.legend(meaning, [f"walked the distance at ≥ {WALKED_SHARE:.0%} of the command",
                          "fell, stopped short or walked slower", "the command after the limiter", "walked = commanded"],
                loc="lower left", bbox_to_anchor=(1.01, 0.0), fontsize=8)
    axis.set_xlabel("commanded speed [m/s]")
    axis.set_ylabel("speed [m/s]")
    axis.set_title("Speed sweep, tripod, flat ground")
    axis.grid(True, alpha=0.3)
    return save(fig, out, "speed_sweep")


def fig_estimation(run, out, tag):
    """The state estimate (what the controller sees) against the simulator's truth."""
    t, x, y, ex, ey, vx, evx = run.columns(["t", "body_x", "body_y", "est_x", "est_y", "body_vx", "est_vx"])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    axes[0].plot(x, y, label="ground truth", linewidth=1.5)
    axes[0].plot(ex, ey, label="estimate", linewidth=1.0, linestyle="--")
    axes[0].set_xlabel("x [m]")
    axes[0].set_ylabel("y [m] (its own scale)")
    axes[0].set_title("body path", fontsize=10)
    axes[0].legend(loc="best")
    axes[0].grid(True, alpha=0.3)
    a, b = window(run, seconds=4.0)
    idx = [i for i in range(len(t)) if a <= t[i] <= b]
    axes[1].plot([t[i] for i in idx], [evx[i] for i in idx], label="estimate", linewidth=0.7, color="tab:orange", alpha=0.7)
    axes[1].plot([t[i] for i in idx], [vx[i] for i in idx], label="ground truth", linewidth=1.4, color="tab:blue")
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("world velocity along x [m/s]")
    axes[1].set_title("velocity, four seconds of steady walking", fontsize=10)
    axes[1].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    axes[1].grid(True, alpha=0.3)
    se = run.metrics.get("state_estimation", {})
    fig.suptitle(f"State estimate against ground truth ({who(run)})\ndrift "
                 f"{number(se.get('translation_drift_percent'), 2)} % of distance, velocity RMSE "
                 f"{number(se.get('velocity_rmse_mps'), 3)} m/s")
    return save(fig, out, f"estimation_{tag}")


def fig_contact(run, out, tag):
    """The contact detector's foot force and contact (from the SEA torques) against MuJoCo's."""
    t, fn, fn_est, c, c_est = run.columns(["t", "MR_fn", "MR_fn_est", "MR_contact", "MR_contact_est"])
    a, b = window(run, seconds=3.0)
    idx = [i for i in range(len(t)) if a <= t[i] <= b]
    fig, axes = plt.subplots(2, 1, figsize=(9, 5), sharex=True, constrained_layout=True)
    axes[0].plot([t[i] for i in idx], [fn[i] for i in idx], label="MuJoCo contact force")
    axes[0].plot([t[i] for i in idx], [fn_est[i] for i in idx], label="estimated from SEA torques", linestyle="--")
    axes[0].set_ylabel("normal force [N]")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    axes[0].grid(True, alpha=0.3)
    axes[1].step([t[i] for i in idx], [c[i] for i in idx], where="post", label="MuJoCo contact")
    axes[1].step([t[i] for i in idx], [0.9 * c_est[i] for i in idx], where="post", label="detected (drawn at 0.9)")
    axes[1].set_ylabel("in contact")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    axes[1].grid(True, alpha=0.3)
    cd = run.metrics.get("contact_detection", {})
    fig.suptitle(f"Touchdown detection, middle-right leg ({who(run)})\nF1 {number(cd.get('f1'), 3)}, "
                 f"touchdown delay median {number((cd.get('touchdown_delay_ms') or {}).get('median'), 1)} ms")
    return save(fig, out, f"contact_{tag}")


# --- Which controller and plant a run used -----------------------------------

# The report's columns, in this order when present (others after them).
KNOWN_VARIANTS = [("paper", "realistic"), ("closed_loop", "realistic"), ("paper", "ideal")]
VARIANT_LABELS = {("paper", "realistic"): "paper's controller, realistic plant",
                  ("closed_loop", "realistic"): "closed loop, realistic plant",
                  ("paper", "ideal"): "paper's controller, ideal plant (baseline)"}


def variant_of(run):
    plant = run.metrics.get("plant")
    return (run.metrics.get("controller_mode", "paper"), plant["profile"] if plant else "ideal")


def variant_label(variant):
    return VARIANT_LABELS.get(variant, f"{variant[0]}, {variant[1]} plant")


def is_paper_controller(variant):
    return variant[0] == "paper"


# --- Targets from the scenario, ratings from the robot file ------------------

def target_distance(run):
    d = run.scenario.get("distance")
    return float(d) if d is not None else None


def reached_target(run):
    """The run's own target: its scenario's distance along the commanded path
    (metrics.json's target_reached; older runs: the straight-line distance
    within 1 %), no fall, no stall, not interrupted. A run with no distance
    target counts when it ran its duration."""
    m = run.metrics
    if m["fell"] or not m["complete"] or m.get("stalled"):
        return False
    if "target_reached" in m:  # progress along the commanded path
        return bool(m["target_reached"])
    d = target_distance(run)
    return d is None or d <= 0 or m["distance_m"] >= 0.99 * d


# A sweep point walked its command when it walked its whole distance and at
# least this share of the commanded speed (the limiter's cut counts against it).
WALKED_SHARE = 0.95


def stable(run):
    return reached_target(run) and run.metrics["mean_speed_mps"] >= WALKED_SHARE * run.metrics["commanded_speed_mps"]


def robot_ratings(run):
    path = run.scenario.get("robot")
    if not path:
        raise ReportError(f"{run.folder}/scenario.yaml names no robot file (the torque ratings come from it)")
    if not os.path.isabs(path):
        path = os.path.join(run.folder, path)
    try:
        with open(path) as f:
            robot = yaml.safe_load(f)
    except OSError:
        raise ReportError(f"{run.folder}/scenario.yaml names the robot file {path}, which cannot be read "
                          "(the torque ratings come from it)") from None
    joints = find_joints(robot)
    if joints is None:
        raise ReportError(f"{path}: no joints with peak_torque and continuous_torque")
    return {j: {"peak": float(joints[j]["peak_torque"]), "continuous": float(joints[j]["continuous_torque"])}
            for j in JOINTS}


def find_joints(node):
    if isinstance(node, dict):
        if all(isinstance(node.get(j), dict) and "peak_torque" in node[j] and "continuous_torque" in node[j]
               for j in JOINTS):
            return node
        for v in node.values():
            found = find_joints(v)
            if found is not None:
                return found
    return None


# --- The two tables: does the simulation reproduce the hardware, does the ----
# --- closed loop improve on the paper's controller (tools/report/verdicts.py) -

class Row:
    """One figure of the paper, for question 1. `value` gives one number per
    run (`ratio`: the row computes its own interval; `single`: one number
    from all runs, no interval); `paper` is the paper's range [lo, hi] (None:
    open), or with `count` the paper's (successes, trials); `differs` says
    where our measurement is not the paper's."""

    def __init__(self, what, group, paper_text, paper, value, unit="", digits=3, kind="mean", differs=""):
        self.what, self.group, self.paper_text, self.paper = what, group, paper_text, paper
        self.value, self.unit, self.digits, self.kind, self.differs = value, unit, digits, kind, differs


def interval_text(lo, hi, digits):
    return f"[{lo:.{digits}f}, {hi:.{digits}f}]"


def paper_range(row):
    """The range question 1 compares against: a count's Wilson interval, else the paper's [lo, hi]."""
    if row.kind == "count":
        return verdicts.wilson_interval(*row.paper)
    return row.paper


def cell_for(row, runs, judged):
    """{text, mean, n, lo, hi, verdict} of one column of question 1's table
    (`judged`: the paper's controller on the realistic plant gets a verdict,
    a baseline only its value)."""
    if not runs:
        return None
    if row.kind == "single":
        x = row.value(runs)
        if x is None:
            return None
        return {"text": f"{x:.{row.digits}f} (one sweep)", "mean": x, "n": len(runs), "lo": None, "hi": None,
                "verdict": "not decided: one sweep, no interval" if judged and row.paper else ""}
    if row.kind == "ratio":
        x, (lo, hi), n = row.value(runs)
        if x is None:
            return None
    elif row.kind == "count":
        values = [row.value(r) for r in runs]
        n, k = len(values), int(sum(values))
        x = k / n
        lo, hi = verdicts.wilson_interval(k, n)
    else:
        values = [v for v in (row.value(r) for r in runs) if v is not None]  # None: not measured in that run
        if not values:
            return None
        n, x = len(values), statistics.fmean(values)
        lo, hi = verdicts.bootstrap_interval(values)
    if row.kind == "count":
        text = f"{k} of {n}, rate interval {interval_text(lo, hi, 2)}"
    else:
        text = f"{x:.{row.digits}f}, 95 % interval {interval_text(lo, hi, row.digits)} (N {n})"
    verdict = ""
    if judged and row.paper is not None:
        verdict = (f"not decided: {n} run(s), a verdict takes {verdicts.MIN_SAMPLES}" if n < verdicts.MIN_SAMPLES
                   else verdicts.reproduces((lo, hi), paper_range(row)))
    return {"text": text, "mean": x, "n": n, "lo": lo, "hi": hi, "verdict": verdict}


def lateral_ratio(groups, variant):
    def fn(_runs):
        at_1 = [r.metrics["lateral_velocity_rms_mps"] for r in groups.get((variant, "flat"), [])]
        at_075 = [r.metrics["lateral_velocity_rms_mps"] for r in groups.get((variant, "flat_075"), [])]
        if not at_1 or not at_075 or statistics.fmean(at_1) <= 0:
            return None, (None, None), 0
        x = statistics.fmean(at_075) / statistics.fmean(at_1)
        if len(at_1) < 2 or len(at_075) < 2:
            return x, (x, x), min(len(at_1), len(at_075))
        return x, verdicts.bootstrap_ratio_interval(at_075, at_1), min(len(at_1), len(at_075))
    return fn


def best_stable_speed(runs):
    return max((r.metrics["commanded_speed_mps"] for r in runs if stable(r)), default=0.0)


def first_value(groups, key, fn, default):
    for (variant, k), runs in groups.items():
        if k == key and runs:
            return fn(runs[0])
    return default


def hz(f):
    """1.0 as "1.0", 0.75 as "0.75": as the paper writes step frequencies."""
    return f"{float(f):.1f}" if float(f) == round(float(f), 1) else f"{float(f):g}"


TRUTH = "ours: MuJoCo's truth; the paper's: the robot's own estimate (SLAM payload, kinematics)"


def reproduction_rows(groups, ratings):
    """Question 1's rows: every figure of the paper's evaluation."""
    cmd = first_value(groups, "flat", lambda r: round(r.metrics["commanded_speed_mps"], 3), 0.5)
    dist = first_value(groups, "flat", lambda r: target_distance(r) or 0.0, 20.0)
    freq = first_value(groups, "flat", lambda r: r.scenario.get("step_frequency", 1.0), 1.0)
    t_dist = first_value(groups, "tunnel_amble", lambda r: target_distance(r) or 0.0, 15.0)
    c_dist = first_value(groups, "qualification_course", lambda r: target_distance(r) or 0.0, 25.0)
    rows = [
        Row(f"Tripod {hz(freq)} Hz, {cmd:g} m/s commanded, {dist:g} m flat: runs that walked the distance",
            "flat", "5 of 5", (5, 5), lambda r: float(reached_target(r)), kind="count"),
        Row("  mean speed [m/s]", "flat", f"below the {cmd:g} m/s command (Fig. 12): [—, {cmd:g}]",
            (None, cmd), lambda r: r.metrics["mean_speed_mps"], differs=TRUTH),
        Row("  body height peak-to-peak per gait cycle [m]", "flat", "[0.02, 0.03]",
            (0.02, 0.03), lambda r: r.metrics["body_height_p2p_m"], digits=4, differs=TRUTH),
        Row("  the same, through the simulated SLAM payload, as the paper measured it [m]", "flat", "[0.02, 0.03]",
            (0.02, 0.03), lambda r: r.metrics.get("body_height_p2p_slam_m"), digits=4,
            differs="both through a SLAM pose filter; ours is simulated with an assumed noise "
                    "(config/plants/realistic.yaml, slam), which sets much of this figure"),
        Row("  lateral velocity RMS [m/s]", "flat", "(Fig. 13, no number given)", None,
            lambda r: r.metrics["lateral_velocity_rms_mps"], digits=4, differs=TRUTH),
    ]
    for joint in JOINTS:
        cont, peak = ratings[joint]["continuous"], ratings[joint]["peak"]
        if joint == "femur":
            text, rng = f"above its continuous rating, below its peak in stance: [{cont:g}, {peak:g}]", (cont, peak)
        else:
            text, rng = f"below its continuous rating: [0, {cont:g}]", (0.0, cont)
        rows.append(Row(f"  {joint} torque, peak over the run [N·m]", "flat", text, rng,
                        (lambda j: lambda r: r.metrics["joint_torque_peak_nm"][j])(joint), digits=1,
                        differs="ours: the simulated SEA's; the paper's: the drives' measured torque"))
    rows += [
        Row("  tip tracking RMS, all legs [m]", "flat", "(Fig. 10c, no number given)", None,
            lambda r: r.metrics["tip_tracking_rms_m"], digits=4),
        Row(f"Qualification course: runs that walked its {c_dist:g} m", "qualification_course", "completed: 1 of 1",
            (1, 1), lambda r: float(reached_target(r)), kind="count",
            differs="ours: a synthetic course of rock, dirt and grass; the paper's: the real one"),
        Row(f"Tunnel, amble: runs that walked {t_dist:g} m", "tunnel_amble", f"{t_dist:g} m, then a tibia linkage failed: 1 of 1",
            (1, 1), lambda r: float(reached_target(r)), kind="count",
            differs="ours: a synthetic tunnel; the paper's: the real mine"),
        Row("  mean speed in the tunnel [m/s]", "tunnel_amble", "0.283 (±5 %): [0.269, 0.297]",
            (0.283 * 0.95, 0.283 * 1.05), lambda r: r.metrics["mean_speed_mps"],
            differs="ours: a synthetic tunnel and MuJoCo's truth; the paper's: the real mine, SLAM"),
        Row("Simulation test, amble: mean speed [m/s]", "amble_sim", "(Fig. 10a, no number given)", None,
            lambda r: r.metrics["mean_speed_mps"]),
        Row("Lateral velocity RMS, 0.75 Hz over 1.0 Hz (ratio of the means over seeds)", "flat_075",
            "above 1: larger at 0.75 Hz (resonance, Fig. 13): [1, —]", (1.0, None), None, digits=2, kind="ratio",
            differs="ours: at equal command, which the paper's controller walks slower at 0.75 Hz"),
    ]
    s_dist = first_value(groups, "sweep", lambda r: target_distance(r) or 0.0, 20.0)
    rows.append(Row(f"Highest commanded speed walked for {s_dist:g} m (≥ {WALKED_SHARE:.0%} of it), tripod [m/s]",
                    "sweep", "0.5", (0.5, 0.5), best_stable_speed, digits=2, kind="single"))
    return rows


def reproduction_table(groups, variants, ratings):
    """[(row, {variant: cell or None})]: the paper's controller judged, the ideal plant as a baseline."""
    out = []
    for row in reproduction_rows(groups, ratings):
        cells = {}
        for variant in variants:
            if not is_paper_controller(variant):
                continue  # question 2 compares the others with the paper's controller, not with the robot
            if row.kind == "ratio":
                row.value = lateral_ratio(groups, variant)
            cells[variant] = cell_for(row, groups.get((variant, row.group), []), variant == PAPER_ON_REALISTIC)
        out.append((row, cells))
    return out


PAPER_ON_REALISTIC = ("paper", "realistic")
CLOSED_ON_REALISTIC = ("closed_loop", "realistic")

# Question 2: (label, experiment, metric, higher is better, practical
# threshold in the metric's unit, digits). The thresholds are assumed: the
# smallest difference that would change how a user judges the walk.
COMPARISONS = [
    ("walked the distance (share of runs)", "flat", lambda r: float(reached_target(r)), True, 0.2, 2),
    ("mean speed [m/s]", "flat", lambda r: r.metrics["mean_speed_mps"], True, 0.02, 3),  # 4 % of the 0.5 m/s command
    ("body height peak-to-peak [m]", "flat", lambda r: r.metrics["body_height_p2p_m"], False, 0.002, 4),  # 2 mm
    ("lateral velocity RMS [m/s]", "flat", lambda r: r.metrics["lateral_velocity_rms_mps"], False, 0.005, 4),
    ("tip tracking RMS [m]", "flat", lambda r: r.metrics["tip_tracking_rms_m"], False, 0.002, 4),
    ("cross-track max [m]", "flat", lambda r: r.metrics.get("cross_track_max_m", 0.0), False, 0.05, 3),  # 5 cm
    ("|heading change| [°]", "flat", lambda r: abs(r.metrics.get("heading_change_deg", 0.0)), False, 1.0, 2),
    ("cost of transport", "flat", lambda r: r.metrics.get("cost_of_transport", 0.0), False, 0.05, 3),
    ("lateral velocity RMS at 0.75 Hz [m/s]", "flat_075", lambda r: r.metrics["lateral_velocity_rms_mps"], False, 0.005, 4),
    ("mean speed in the tunnel [m/s]", "tunnel_amble", lambda r: r.metrics["mean_speed_mps"], True, 0.02, 3),
    ("course: progress along the commanded path [m]", "qualification_course",
     lambda r: r.metrics.get("progress_m", r.metrics["distance_m"]), True, 0.5, 2),
]


def paired(groups, key, value):
    """[(paper's, closed loop's)] per seed both ran."""
    by_seed = {}
    for variant, slot in ((PAPER_ON_REALISTIC, 0), (CLOSED_ON_REALISTIC, 1)):
        for r in groups.get((variant, key), []):
            by_seed.setdefault(r.metrics.get("seed"), [None, None])[slot] = value(r)
    return [tuple(v) for _, v in sorted(by_seed.items(), key=lambda kv: str(kv[0])) if None not in v]


def improvement_table(groups):
    """Question 2's rows: {label, paper, closed, diff, lo, hi, n, threshold, better_side, verdict}."""
    out = []
    for label, key, value, higher, threshold, digits in COMPARISONS:
        pairs = paired(groups, key, value)
        if not pairs:
            continue
        diffs = [c - p for p, c in pairs]
        lo, hi = verdicts.bootstrap_interval(diffs)
        n = len(pairs)
        verdict = (f"not decided: {n} pair(s), a verdict takes {verdicts.MIN_SAMPLES}" if n < verdicts.MIN_SAMPLES
                   else verdicts.improves((lo, hi), threshold, higher))
        out.append({"label": label, "paper": statistics.fmean(p for p, _ in pairs),
                    "closed": statistics.fmean(c for _, c in pairs), "diff": statistics.fmean(diffs), "lo": lo,
                    "hi": hi, "n": len(pairs), "threshold": threshold, "higher": higher, "digits": digits,
                    "verdict": verdict})
    return out


REPRODUCE_RULE = (
    "Does the simulation reproduce the hardware? Only the paper's controller on the realistic plant is judged: "
    "its mean over the runs (seeds) with a 95 % bootstrap interval (a success count: its rate with the 95 % "
    "Wilson interval, against the Wilson interval of the paper's own count) against the paper's range. "
    "<i>reproduced</i> when the interval lies inside the range, <i>not reproduced</i> (above or below) when it "
    "lies wholly outside, <i>inconclusive</i> when it straddles an end of it; fewer than ten runs, or one "
    "sweep, are not decided. The ideal plant is shown as the baseline, without a verdict. The last column says where our "
    "measurement is not the paper's. A run walked its distance when its progress along the commanded path "
    "reached the scenario's distance, without a fall or a stall.")
IMPROVE_RULE = (
    "Does the closed loop improve on the paper's controller? The two on the same realistic plant and the same "
    "seeds: per seed the closed loop's value minus the paper's controller's, their mean with a 95 % bootstrap "
    "interval. <i>better</i> (or <i>worse</i>) when the whole interval lies past the row's practical threshold on "
    "that side, <i>no difference</i> when it lies within ±threshold, <i>inconclusive</i> otherwise; fewer "
    "than ten pairs are not decided. Nothing here compares a simulated controller with the hardware's figures.")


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
        groups.setdefault((variant_of(r), key), []).append(r)
    return groups


def ordered_variants(runs):
    present = {variant_of(r) for r in runs}
    return [v for v in KNOWN_VARIANTS if v in present] + sorted(present - set(KNOWN_VARIANTS))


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


def seed_sets_text(runs):
    """Which seeds the runs drew: development (1-999) or evaluation (1001 and up)."""
    seeds = sorted({int(r.metrics["seed"]) for r in runs if "seed" in r.metrics})
    dev = [x for x in seeds if x < 1000]
    ev = [x for x in seeds if x > 1000]
    parts = []
    if ev:
        parts.append(f"evaluation seeds {ev[0]}–{ev[-1]}" if len(ev) > 1 else f"evaluation seed {ev[0]}")
    if dev:
        parts.append(f"development seeds {dev[0]}–{dev[-1]} (tuned on: not acceptance figures)" if len(dev) > 1
                     else f"development seed {dev[0]} (tuned on: not an acceptance figure)")
    return ", ".join(parts) or "no seeds recorded"


def rtf_text(run):
    rtf = run.metrics["real_time_factor"]
    return f"{rtf:.1f} (with video rendering)" if os.path.exists(os.path.join(run.folder, "video.mp4")) else f"{rtf:.1f}"


# The joints' speed against their envelope (the drive's top speed at the
# joint's angle, `leggo model`): the sensors-and-limits target is a 99th
# percentile within it and a peak within 5 % of it, over the walking ticks.
ENVELOPE_P99, ENVELOPE_PEAK = 1.0, 1.05


def joint_speed_worst(run):
    """(p99, peak) over the envelope of the worst joint type, or None for a run without them."""
    js = run.metrics.get("joint_speed")
    if not js or not js.get("envelope_peak") or max(js["envelope_peak"].values()) <= 0.0:
        return None
    return max(js["envelope_p99"].values()), max(js["envelope_peak"].values())


def within_envelope(run):
    w = joint_speed_worst(run)
    return w is None or (w[0] <= ENVELOPE_P99 and w[1] <= ENVELOPE_PEAK)


def joint_speed_text(run):
    w = joint_speed_worst(run)
    if w is None:
        return "—"
    return f"{w[0]:.2f} · {w[1]:.2f}" + ("" if within_envelope(run) else " (past it)")


def joint_speed_summary(runs):
    scored = [r for r in runs if joint_speed_worst(r) is not None]
    within = [r for r in scored if within_envelope(r)]
    past = ", ".join(f"{r.name} ({variant_label(variant_of(r))})" for r in scored if not within_envelope(r))
    return (f"<p>Joint speeds: {len(within)} of {len(scored)} walks kept every joint's 99th percentile within "
            f"its envelope (the drive's top speed at the joint's angle, <code>leggo model</code>) and its peak "
            f"within {ENVELOPE_PEAK:g} times it" + (f"; past it: {html.escape(past)}" if past else "") + ".</p>")


def limited_by_text(run):
    by = run.metrics.get("limited_by", {})
    if not by:
        return "not limited"
    return ", ".join(f"{name.replace('_', ' ')} {share:.0%} of the time" for name, share in sorted(by.items()))


def read_fault_phases(folder):
    path = os.path.join(folder, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as err:
        raise ReportError(f"{path}: not a tools/fault_phases.py summary ({err})")
    if not isinstance(summary.get("table"), dict) or "wall_s" not in summary:
        raise ReportError(f"{path}: has no table or wall time (written by an older tools/fault_phases.py: run it again)")
    return summary


def fault_phases_html(summary):
    """The leg-failure cases struck at every phase of the gait: not a figure of
    the paper (its Bruce never lost a leg on purpose), the closed loop's own."""
    e = html.escape
    t = summary["table"]
    seeds = summary["seeds"]
    parts = ["<h2>Leg failures struck at every phase of the gait</h2>",
             f"<p>The closed loop on the realistic plant, the flat leg-failure walk of tools/fault_matrix.py: each "
             f"fault struck at {summary['phases']} phases of one {summary['cycle_s']:g} s gait cycle from "
             f"{summary['first_fault_s']:g} s on, on seeds "
             f"{seeds[0]}–{seeds[-1]}; {summary['runs']} runs in {summary['wall_s'] / 60:.1f} min, {summary['jobs']} at "
             "a time. Not a figure of the paper. The suite runs the legs and types its manifest names, "
             "<code>leggo suite paper --full-fault-sweep</code> every type on every leg (as "
             "<code>tools/results/publish.py tools/results/fault_phases.yaml</code> does for the results page).</p>",
             "<table id='fault_phases'><tr>" + "".join(f"<th>{e(h)}</th>" for h in t["header"]) + "</tr>"]
    for row in t["rows"]:
        parts.append("<tr>" + "".join(f"<td>{e(c)}</td>" for c in row) + "</tr>")
    parts.append(f"</table><p class='small'>{e(t['total'])} Misses: runs detected later than 0.5 s or not at all, "
                 "over the runs that could be detected, with the 95 % Wilson interval of that share. Delays: over "
                 "the detected runs.</p>")
    return "".join(parts)


def report():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--fault-phases", help="a tools/fault_phases.py folder: its table in the report too")
    parser.add_argument("runs", nargs="+")
    args = parser.parse_args()
    for folder in args.runs:
        for name in ("metrics.json", "scenario.yaml"):
            if not os.path.exists(os.path.join(folder, name)):
                raise ReportError(f"{folder} is not a run folder (no {name})")
        if not any(os.path.exists(os.path.join(folder, log)) for log in ("log.csv", "log.h5")):
            raise ReportError(f"{folder} has no log.csv or log.h5 to plot (run it again with --log csv or --log hdf5; "
                              "--log none keeps metrics.json only)")
    faults = read_fault_phases(args.fault_phases) if args.fault_phases else None
    os.makedirs(args.out, exist_ok=True)
    runs = [Run(f) for f in args.runs]
    groups = group(runs)
    variants = ordered_variants(runs)
    ratings = robot_ratings(runs[0])

    def first(key, variant_pref=variants):
        for v in variant_pref:
            if groups.get((v, key)):
                return groups[(v, key)][0]
        return None

    figures = []  # (title, file)
    main_run = first("flat") or runs[0]
    tag = lambda r: f"{r.name}_{variant_of(r)[0]}_{variant_of(r)[1]}"
    figures.append((f"Commanded vs actual tip position, middle-right leg ({variant_label(variant_of(main_run))})",
                    fig_tip_tracking(main_run, args.out, "main")))
    for key in ("amble_sim", "tunnel_amble"):
        r = first(key)
        if r:
            figures.append((f"Tip tracking, {r.name} ({variant_label(variant_of(r))})", fig_tip_tracking(r, args.out, tag(r))))
    figures.append((f"Joint torques against their ratings ({variant_label(variant_of(main_run))})",
                    fig_torques(main_run, args.out, "main", ratings)))
    body_runs = [first("flat", [v]) for v in variants if first("flat", [v])] or [main_run]
    for r in body_runs:
        figures.append((f"Body height deviation ({variant_label(variant_of(r))})", fig_body_height(r, args.out, tag(r))))
        figures.append((f"Velocity tracking along x ({variant_label(variant_of(r))})", fig_velocity(r, args.out, tag(r))))
    lateral = []
    for v in variants:
        pair = [(first(key, [v]), label) for key, label in (("flat_075", "0.75 Hz"), ("flat", "1.0 Hz"))]
        if all(r for r, _ in pair):
            lateral.append((variant_label(v), pair))
    if lateral:
        figures.append(("Lateral velocity, 0.75 Hz against 1.0 Hz (first seed of each)",
                        fig_lateral(lateral, args.out, "Lateral velocity, tripod at 0.5 m/s: 0.75 Hz against 1.0 Hz")))
    sweeps = {v: groups[(v, "sweep")] for v in variants if groups.get((v, "sweep"))}
    if sweeps:
        figures.append(("Speed sweep: commanded, limited and walked speed", fig_sweep(sweeps, args.out)))
    closed = [r for r in (first("flat", [v]) for v in variants if not is_paper_controller(v)) if r]
    estimated = closed or [r for r in runs if "state_estimation" in r.metrics]
    if estimated and "est_x" in estimated[0].log_names():
        r = estimated[0]
        figures.append((f"State estimate against ground truth ({variant_label(variant_of(r))})", fig_estimation(r, args.out, tag(r))))
        figures.append((f"Touchdown detection against MuJoCo's contacts ({variant_label(variant_of(r))})",
                        fig_contact(r, args.out, tag(r))))

    videos = []
    for r in runs:
        video = os.path.join(r.folder, "video.mp4")
        if os.path.exists(video):
            target = f"video_{tag(r)}.mp4"
            shutil.copyfile(video, os.path.join(args.out, target))
            videos.append((f"{r.name}, {variant_label(variant_of(r))}", target))

    rows = reproduction_table(groups, variants, ratings)
    comparisons = improvement_table(groups)
    e = html.escape
    parts = ["<!doctype html><html><head><meta charset='utf-8'><title>leggo report</title>",
             "<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}"
             "table{border-collapse:collapse;width:100%}td,th{border:1px solid #ccc;padding:4px 8px;text-align:left;"
             "vertical-align:top}th{background:#eee}img{max-width:100%}pre{background:#f6f6f6;padding:8px;"
             "overflow-x:auto}.v-reproduced{color:#0a6b2a}.v-better{color:#1b4fbf;font-weight:bold}"
             ".v-not{color:#b3261e}.small{font-size:85%;color:#555}td.sub{padding-left:2em}</style></head><body>",
             "<h1>leggo: Bruce in simulation against the paper</h1>",
             f"<p>{len(runs)} run(s) in {len(variants)} configuration(s): "
             f"{e('; '.join(variant_label(v) for v in variants))}; {e(seed_sets_text(runs))}.</p>",
             "<h2>Verdicts</h2><ul>"]
    judged = [c[PAPER_ON_REALISTIC]["verdict"] for _, c in rows if c.get(PAPER_ON_REALISTIC) and c[PAPER_ON_REALISTIC]["verdict"]]
    if judged:
        counts = {k: sum(1 for x in judged if x.startswith(k)) for k in ("reproduced", "not reproduced")}
        parts.append(f"<li>Does the simulation reproduce the hardware? Of {len(judged)} figures of the paper, "
                     f"{counts['reproduced']} reproduced, {counts['not reproduced']} not reproduced, "
                     f"{len(judged) - counts['reproduced'] - counts['not reproduced']} not decided by their interval</li>")
    if comparisons:
        tally = {k: sum(1 for c in comparisons if c["verdict"] == k) for k in ("better", "worse", "no difference")}
        parts.append(f"<li>Does the closed loop improve on the paper's controller? Of {len(comparisons)} paired "
                     f"comparisons, {tally['better']} better, {tally['worse']} worse, {tally['no difference']} no "
                     f"difference, {len(comparisons) - sum(tally.values())} inconclusive</li>")
    parts.append("</ul><h2>Does the simulation reproduce the hardware?</h2>"
                 "<table id='reproduce'><tr><th>figure</th><th>paper</th>")
    shown = [v for v in variants if is_paper_controller(v)]
    for v in shown:
        parts.append(f"<th>{e(variant_label(v))}</th>")
    parts.append("<th>where the measurements differ</th></tr>")
    for row, cells in rows:
        indent = " class='sub'" if row.what.startswith(" ") else ""  # a row under the experiment above it
        parts.append(f"<tr><td{indent}>{e(row.what.strip())}</td><td>{e(row.paper_text)}</td>")
        for v in shown:
            c = cells.get(v)
            if c is None:
                parts.append("<td class='small'>" + ("not measured on this plant" if groups.get((v, row.group))
                             else "not in these runs (leggo suite paper runs it)") + "</td>")
                continue
            cls = ("v-not" if c["verdict"].startswith("not reproduced") else
                   "v-reproduced" if c["verdict"] == "reproduced" else "small")
            bounds = "" if c["lo"] is None else f" data-lo='{c['lo']!r}' data-hi='{c['hi']!r}'"
            parts.append(f"<td data-mean='{c['mean']!r}' data-n='{c['n']}'{bounds}>{e(c['text'])}<br>"
                         f"<span class='{cls}'>{e(c['verdict'])}</span></td>")
        parts.append(f"<td class='small'>{e(row.differs)}</td></tr>")
    parts.append(f"</table><p class='small'>{REPRODUCE_RULE}</p>")
    if comparisons:
        parts.append("<h2>Does the closed loop improve on the paper's controller?</h2><table id='improve'><tr>"
                     "<th>figure</th><th>paper's controller</th><th>closed loop</th>"
                     "<th>closed loop − paper's, 95 % interval (pairs)</th><th>practical threshold</th><th>verdict</th></tr>")
        for c in comparisons:
            d = c["digits"]
            cls = "v-better" if c["verdict"] == "better" else "v-not" if c["verdict"] == "worse" else "small"
            side = "higher is better" if c["higher"] else "lower is better"
            parts.append(f"<tr><td>{e(c['label'])}</td><td>{c['paper']:.{d}f}</td><td>{c['closed']:.{d}f}</td>"
                         f"<td data-diff='{c['diff']!r}' data-lo='{c['lo']!r}' data-hi='{c['hi']!r}' data-n='{c['n']}'>"
                         f"{c['diff']:+.{d}f} {interval_text(c['lo'], c['hi'], d)} ({c['n']})</td>"
                         f"<td data-threshold='{c['threshold']!r}'>±{c['threshold']:g} ({side})</td>"
                         f"<td><span class='{cls}'>{e(c['verdict'])}</span></td></tr>")
        parts.append(f"</table><p class='small'>{IMPROVE_RULE}</p>")
    if faults:
        parts.append(fault_phases_html(faults))
    for v, sweep in sweeps.items():
        parts.append(f"<h3>Speed sweep, {e(variant_label(v))}</h3><table><tr><th>commanded [m/s]</th>"
                     "<th>after the limiter [m/s]</th><th>walked [m/s]</th><th>step frequency [Hz]</th>"
                     "<th>distance [m]</th><th>limited by</th><th>joint speed / envelope, p99 · peak</th>"
                     "<th>walked the command</th></tr>")
        for r in sorted(sweep, key=lambda r: r.metrics["commanded_speed_mps"]):
            m = r.metrics
            parts.append(f"<tr><td>{m['commanded_speed_mps']:.3f}</td><td>{m.get('limited_speed_mps', float('nan')):.3f}</td>"
                         f"<td>{m['mean_speed_mps']:.3f}</td><td>{float(r.scenario.get('step_frequency', 0.0)):.2f}</td>"
                         f"<td>{m['distance_m']:.2f}{' (fell)' if m['fell'] else ''}</td><td>{e(limited_by_text(r))}</td>"
                         f"<td>{e(joint_speed_text(r))}</td><td>{'yes' if stable(r) else 'no'}</td></tr>")
        parts.append("</table>")
    parts.append("<h2>Runs</h2>" + joint_speed_summary(runs) + "<table><tr><th>run</th><th>configuration</th>"
                 "<th>progress along the commanded path / target [m]</th><th>walked (straight line) [m]</th>"
                 "<th>mean speed [m/s]</th><th>commanded [m/s]</th><th>lateral RMS [m/s]</th><th>height p2p [m]</th>"
                 "<th>joint speed / envelope, p99 · peak</th><th>outcome</th><th>real-time factor</th></tr>")
    for r in runs:
        m = r.metrics
        d = target_distance(r)
        progress = m.get("progress_m")
        outcome = ("fell" if m["fell"] else "stalled" if m.get("stalled") else "interrupted" if not m["complete"]
                   else "reached its target" if reached_target(r) else "ended before its target")
        parts.append(f"<tr><td>{e(r.name)}</td><td>{e(variant_label(variant_of(r)))}</td>"
                     f"<td>{'—' if progress is None else f'{progress:.2f}'} / {d if d is not None else '—'}</td>"
                     f"<td>{m['distance_m']:.2f}</td><td>{m['mean_speed_mps']:.3f}</td>"
                     f"<td>{m['commanded_speed_mps']:.3f}</td><td>{m['lateral_velocity_rms_mps']:.4f}</td>"
                     f"<td>{m['body_height_p2p_m']:.4f}</td><td>{e(joint_speed_text(r))}</td><td>{e(outcome)}</td>"
                     f"<td>{e(rtf_text(r))}</td></tr>")
    parts.append("</table><p class='small'>Real-time factor: simulated over wall-clock time, on the machine "
                 "that ran the suite, with the other runs beside it; a run that renders video spends most of its "
                 "time rendering.</p><h2>Figures</h2>")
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
        parts.append(f"<details><summary>{e(r.name)}, {e(variant_label(variant_of(r)))}</summary>"
                     f"<pre>{e(r.scenario_text)}</pre></details>")
    parts.append("</body></html>\n")
    partial = os.path.join(args.out, "report.html.partial")
    with open(partial, "w") as f:
        f.write("".join(parts))
    os.replace(partial, os.path.join(args.out, "report.html"))
    print(os.path.join(args.out, "report.html"))


if __name__ == "__main__":
    main()
