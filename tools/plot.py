#!/usr/bin/python3
"""Figures of one run folder: what `leggo plot` runs (see its --help).

Usage: plot.py RUN --out DIR --context FILE [--format png|svg|both]
               [--since S] [--until S] [COLUMN ...]

Without columns, the standard figures (path.*, joints.*, joint_speeds.*,
foot_forces.*, estimate.*, sea_torques.*); with columns, columns.*: each
column against time, in its unit from log_columns.json. The context file
(written by `leggo plot`) holds the ground height under the path and each
joint's limits, ratings and speed envelope. Every legend sits beside its
axes, off the data; DIR/plots.json lists each figure with its axes' labels
and whether a legend covers any data (never). Each figure is written to a
temporary file and renamed, so a failed plot leaves the old one. Exit 0;
2 for bad input (a column the log lacks, with the nearest names).
"""
import argparse
import difflib
import json
import math
import os
import sys

import matplotlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "report"))
from report import Run, ReportError, LEGS, JOINTS  # noqa: E402  the log reader the report uses

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LEG_COLOURS = dict(zip(LEGS, ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"]))


class Figures:
    """Saves figures atomically and records what each shows (plots.json)."""

    def __init__(self, out, formats):
        self.out, self.formats, self.index = out, formats, []

    def save(self, fig, name, what):
        fig.tight_layout()
        axes = []
        renderer = fig.canvas.get_renderer()
        for ax in fig.axes:
            if not ax.get_xlabel() and not ax.get_ylabel():
                continue  # a colour bar's own axes are labelled by their ylabel; others are empty
            legend = ax.get_legend()
            covers = False
            if legend is not None:
                covers = bool(legend.get_window_extent(renderer).overlaps(ax.get_window_extent(renderer)))
            axes.append({"xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(), "legend": legend is not None,
                         "legend_covers_axes": covers})
        files = []
        for fmt in self.formats:
            path = os.path.join(self.out, f"{name}.{fmt}")
            tmp = os.path.join(self.out, f".{name}.{fmt}.partial")
            fig.savefig(tmp, dpi=110, format=fmt, bbox_inches="tight")
            os.replace(tmp, path)
            files.append(os.path.basename(path))
        plt.close(fig)
        self.index.append({"figure": name, "shows": what, "files": files, "axes": axes})

    def write_index(self):
        tmp = os.path.join(self.out, ".plots.json.partial")
        with open(tmp, "w") as f:
            json.dump({"figures": self.index}, f, indent=2)
        os.replace(tmp, os.path.join(self.out, "plots.json"))


def legend_beside(ax, markerscale=1.0):
    """The legend right of the axes, so it never covers a curve."""
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=8, frameon=False,
              markerscale=markerscale)


class Window:
    """The rows between --since and --until."""

    def __init__(self, run, since, until):
        (self.t,) = run.columns(["t"])
        self.keep = [i for i, t in enumerate(self.t) if since <= t <= until]
        if not self.keep:
            raise ReportError(f"{run.folder}/log.csv has no rows between {since} s and {until} s")
        self.run = run

    def __call__(self, *names):
        cols = self.run.columns(list(names))
        return [[c[i] for i in self.keep] for c in cols]

    def time(self):
        return [self.t[i] for i in self.keep]


def mark_faults(axes, w):
    """A grey line at each injected fault's time (the scenario's faults), labelled on the first axes."""
    times = [float(f["t"]) for f in (w.run.scenario.get("faults") or []) if isinstance(f, dict) and "t" in f]
    for k, ax in enumerate(axes):
        for n, t in enumerate(times):
            ax.axvline(t, color="grey", lw=1.0, ls="-.", label="fault injected" if k == 0 and n == 0 else None)


def yaw_of(qw, qx, qy, qz):
    return [math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) for w, x, y, z in zip(qw, qx, qy, qz)]


def unwrap(angles):
    out, offset = [], 0.0
    for k, a in enumerate(angles):
        if k:
            d = a - angles[k - 1]
            offset -= 2 * math.pi * round(d / (2 * math.pi))
        out.append(a + offset)
    return out


def fig_path(w, context, figures):
    grid = context["terrain"]
    nx, ny, cell, x0, y0 = grid["nx"], grid["ny"], grid["cell"], grid["x0"], grid["y0"]
    z = [grid["z"][j * nx:(j + 1) * nx] for j in range(ny)]
    x, y, ex, ey, sv, sx, sy = w("body_x", "body_y", "est_x", "est_y", "slam_valid", "slam_x", "slam_y")
    # Metres equal on both axes: the figure takes the path's proportions.
    fig, ax = plt.subplots(figsize=(11, min(9.0, 2.6 + 8.5 * ny / nx)))
    extent = [x0 - cell / 2, x0 + (nx - 0.5) * cell, y0 - cell / 2, y0 + (ny - 0.5) * cell]
    image = ax.imshow(z, origin="lower", extent=extent, cmap="terrain", aspect="equal", interpolation="nearest")
    bar = fig.colorbar(image, ax=ax, orientation="horizontal", fraction=0.06, pad=0.18, aspect=50)
    bar.set_label("ground height (m)")
    path = (w.run.scenario.get("path") or {}).get("points") or []
    if path:  # what the scenario asked to walk, under the rest
        ax.plot([p["x"] for p in path], [p["y"] for p in path], color="#ff7f0e", lw=5.0, alpha=0.5,
                marker="o", ms=7, label="the scenario's path")
    ax.plot(x, y, color="black", lw=1.6, label="body, truth")
    ax.plot(ex, ey, color="#d62728", lw=1.2, ls="--", label="body, estimate (odometry)")
    if "map_x" in w.run.log_names():
        mx, my = w("map_x", "map_y")
        # The map pose, where pose corrections moved it off the odometry.
        if any(math.hypot(a - c, b - d) > 0.01 for a, b, c, d in zip(mx, my, ex, ey)):
            ax.plot(mx, my, color="#9467bd", lw=1.2, ls="-.", label="body, estimate in the map")
    slam = [(a, b) for v, a, b in zip(sv, sx, sy) if v > 0.5]
    if slam:
        ax.plot([p[0] for p in slam], [p[1] for p in slam], color="#1f77b4", lw=1.0, ls=":", label="SLAM pose")
    ax.plot(x[:1], y[:1], "o", color="black", label="start")
    ax.plot(x[-1:], y[-1:], "s", color="black", label="end")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{w.run.name}: the path over the terrain")
    legend_beside(ax)
    figures.save(fig, "path", "the body's path (truth, estimate, SLAM; the scenario's path, the map pose) over the ground's height map")


def fig_joints(w, context, figures):
    t = w.time()
    fig, axes = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    for ax, joint in zip(axes, JOINTS):
        for leg in LEGS:
            (q,) = w(f"{leg}_{joint}_q")
            ax.plot(t, q, lw=0.9, color=LEG_COLOURS[leg], label=leg)
        limits = context["legs"][0]["joints"][joint]
        for bound, text in ((limits["min"], "limit"), (limits["max"], None)):
            ax.axhline(bound, color="black", ls="--", lw=1.0, label=text)
        ax.set_ylabel(f"{joint} angle (rad)")
    mark_faults(axes, w)
    for ax in axes:
        legend_beside(ax)
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(f"{w.run.name}: joint angles against their limits")
    figures.save(fig, "joints", "each joint's angle, every leg, with its position limits")


def fig_joint_speeds(w, context, figures):
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    for ax, joint in zip(axes, JOINTS):
        for leg in LEGS:
            q, qd = w(f"{leg}_{joint}_q", f"{leg}_{joint}_qd")
            ax.plot(q, [abs(v) for v in qd], ".", ms=1.0, alpha=0.4, color=LEG_COLOURS[leg], label=leg)
        env = context["legs"][0]["joints"][joint]
        ax.plot(env["envelope_q"], env["envelope_speed"], color="black", lw=1.5, label="envelope ω_max(q)")
        ax.set_xlabel(f"{joint} angle (rad)")
        ax.set_ylabel(f"|{joint} speed| (rad/s)")
        ax.set_title(joint)
    legend_beside(axes[-1], markerscale=8.0)
    fig.suptitle(f"{w.run.name}: joint speeds against the actuators' speed envelope")
    figures.save(fig, "joint_speeds", "each joint's speed against its angle, with the envelope v_max / r(q)")


def fig_foot_forces(w, figures):
    t = w.time()
    fig, axes = plt.subplots(6, 1, figsize=(10, 11), sharex=True)
    for ax, leg in zip(axes, LEGS):
        fn, est = w(f"{leg}_fn", f"{leg}_fn_est")
        ax.plot(t, est, color="#d62728", lw=1.2, alpha=0.8, label="estimate (from SEA torques)")
        ax.plot(t, fn, color="black", lw=0.7, label="truth (MuJoCo contact)")
        ax.set_ylabel(f"{leg} normal force (N)")
    mark_faults(axes, w)
    legend_beside(axes[0])
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(f"{w.run.name}: foot forces, truth and estimate")
    figures.save(fig, "foot_forces", "each foot's normal force: MuJoCo's contact and the controller's estimate")


def fig_estimate(w, figures):
    t = w.time()
    x, y, z, qw, qx, qy, qz = w("body_x", "body_y", "body_z", "body_qw", "body_qx", "body_qy", "body_qz")
    ex, ey, ez, eyaw = w("est_x", "est_y", "est_z", "est_yaw")
    truth_yaw = [math.degrees(a) for a in unwrap(yaw_of(qw, qx, qy, qz))]
    est_yaw = [math.degrees(a) for a in unwrap(eyaw)]
    fig, axes = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    for ax, truth, est, label in ((axes[0], x, ex, "x (m)"), (axes[1], y, ey, "y (m)"), (axes[2], z, ez, "z (m)"),
                                  (axes[3], truth_yaw, est_yaw, "yaw (deg)")):
        ax.plot(t, truth, color="black", lw=1.0, label="truth")
        ax.plot(t, est, color="#d62728", lw=1.0, ls="--", label="estimate")
        ax.set_ylabel(label)
    mark_faults(axes, w)
    legend_beside(axes[0])
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(f"{w.run.name}: the state estimate against the truth")
    figures.save(fig, "estimate", "the estimator's body position and yaw against the simulator's truth")


def fig_sea(w, context, figures):
    t = w.time()
    fig, axes = plt.subplots(6, 3, figsize=(13, 12), sharex=True)
    for row, leg in enumerate(LEGS):
        for col, joint in enumerate(JOINTS):
            ax = axes[row][col]
            cmd, tau = w(f"{leg}_{joint}_tau_cmd", f"{leg}_{joint}_tau")
            ax.plot(t, cmd, color="#1f77b4", lw=0.8, label="commanded")
            ax.plot(t, tau, color="black", lw=0.8, ls="--", label="SEA spring (measured)")
            peak = context["legs"][row]["joints"][joint]["peak_torque"]
            ax.axhline(peak, color="#d62728", lw=0.8, ls=":", label="peak rating")
            ax.axhline(-peak, color="#d62728", lw=0.8, ls=":")
            ax.set_ylabel(f"{leg} {joint} (N·m)", fontsize=8)
            ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    labelled = axes[0][-1]  # the one whose legend is drawn
    mark_faults([labelled] + [ax for row in axes for ax in row if ax is not labelled], w)
    legend_beside(axes[0][-1])
    fig.suptitle(f"{w.run.name}: joint torques, commanded and through the series-elastic springs")
    figures.save(fig, "sea_torques", "each joint's commanded torque and its SEA spring torque, with the peak rating")


def fig_columns(w, names, units, figures):
    t = w.time()
    fig, axes = plt.subplots(len(names), 1, figsize=(10, 2.2 + 1.8 * len(names)), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        (values,) = w(name)
        ax.plot(t, values, lw=0.9, label=name)
        unit = units.get(name, {}).get("unit", "")
        ax.set_ylabel(f"{name} ({unit})" if unit else name)
    mark_faults(axes[:, 0], w)
    for ax in axes[:, 0]:
        legend_beside(ax)
    axes[-1, 0].set_xlabel("time (s)")
    axes[0, 0].set_title(w.run.name)
    figures.save(fig, "columns", "the columns asked for, against time: " + ", ".join(names))


def column_units(run):
    path = os.path.join(run.folder, "log_columns.json")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {c["name"]: c for c in json.load(f).get("columns", [])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("columns", nargs="*")
    ap.add_argument("--out", required=True)
    ap.add_argument("--context", required=True)
    ap.add_argument("--format", default="png", choices=["png", "svg", "both"])
    ap.add_argument("--since", type=float, default=0.0)
    ap.add_argument("--until", type=float, default=math.inf)
    a = ap.parse_intermixed_args()
    formats = ["png", "svg"] if a.format == "both" else [a.format]
    try:
        run = Run(a.run)
        names = run.log_names()
        unknown = [c for c in a.columns if c not in names]
        if unknown:
            hints = []
            for c in unknown:
                near = difflib.get_close_matches(c, names, n=3, cutoff=0.6)
                hints.append(f"'{c}'" + (f" (did you mean {', '.join(near)}?)" if near else ""))
            raise ReportError(f"{a.run}/log.csv has no column {'; no column '.join(hints)} "
                              f"(its {len(names)} columns: {a.run}/log_columns.json)")
        with open(a.context) as f:
            context = json.load(f)
        window = Window(run, a.since, a.until)
        figures = Figures(a.out, formats)
        if a.columns:
            fig_columns(window, a.columns, column_units(run), figures)
        else:
            fig_path(window, context, figures)
            fig_joints(window, context, figures)
            fig_joint_speeds(window, context, figures)
            fig_foot_forces(window, figures)
            fig_estimate(window, figures)
            fig_sea(window, context, figures)
        figures.write_index()
    except ReportError as e:
        print(f"leggo plot: {e}", file=sys.stderr)
        return 2
    for item in figures.index:
        print(f"{item['figure']}: {', '.join(os.path.join(a.out, f) for f in item['files'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
