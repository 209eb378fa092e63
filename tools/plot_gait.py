#!/usr/bin/python3
"""Plot `leggo gait` output: tip paths per leg (side and top views) and the gait diagram.

Usage: plot_gait.py TRAJECTORY.csv OUT.png
The CSV has one row per tick and leg: t,leg,signal,x,y,z,vx,vy,vz,ax,ay,az
(body frame, SI). Written to OUT.png.partial first, then renamed.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
COLOURS = {"FL": "tab:blue", "ML": "tab:orange", "RL": "tab:green",
           "FR": "tab:red", "MR": "tab:purple", "RR": "tab:brown"}
SIGNAL_COLOURS = {"stance": "0.25", "liftoff": "tab:orange", "midswing": "tab:green",
                  "touchdown": "tab:blue"}


def load(path):
    data = {leg: {"t": [], "signal": [], "x": [], "y": [], "z": []} for leg in LEGS}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            d = data[row["leg"]]
            d["t"].append(float(row["t"]))
            d["signal"].append(row["signal"])
            for k in ("x", "y", "z"):
                d[k].append(float(row[k]))
    return data


def spans(times, signals):
    """(start, length, signal) runs of equal signal."""
    out, start = [], 0
    for i in range(1, len(signals) + 1):
        if i == len(signals) or signals[i] != signals[start]:
            end = times[i] if i < len(times) else times[-1]
            out.append((times[start], end - times[start], signals[start]))
            start = i
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    data = load(sys.argv[1])
    fig = plt.figure(figsize=(13, 9), constrained_layout=True)
    grid = fig.add_gridspec(3, 2, height_ratios=[1.2, 1.2, 1.0])

    side = fig.add_subplot(grid[0, :])
    for leg in LEGS:
        d = data[leg]
        side.plot(d["x"], d["z"], color=COLOURS[leg], label=leg, linewidth=1.2)
    side.set_xlabel("x, forward [m]")
    side.set_ylabel("z, up [m]")
    side.set_title("Tip paths, side view (body frame)")
    side.legend(ncol=6, loc="upper center")
    side.grid(True, alpha=0.3)

    top = fig.add_subplot(grid[1, 0])
    for leg in LEGS:
        d = data[leg]
        top.plot(d["x"], d["y"], color=COLOURS[leg], linewidth=1.2)
    top.set_xlabel("x, forward [m]")
    top.set_ylabel("y, left [m]")
    top.set_title("Tip paths, top view")
    top.set_aspect("equal", adjustable="datalim")
    top.grid(True, alpha=0.3)

    height = fig.add_subplot(grid[1, 1])
    for leg in LEGS:
        d = data[leg]
        height.plot(d["t"], d["z"], color=COLOURS[leg], linewidth=1.0, label=leg)
    height.set_xlabel("time [s]")
    height.set_ylabel("z [m]")
    height.set_title("Tip height over time")
    height.grid(True, alpha=0.3)

    diagram = fig.add_subplot(grid[2, :])
    for row, leg in enumerate(LEGS):
        d = data[leg]
        for start, length, signal in spans(d["t"], d["signal"]):
            diagram.broken_barh([(start, length)], (row - 0.4, 0.8),
                                facecolors=SIGNAL_COLOURS.get(signal, "red"))
    diagram.set_yticks(range(len(LEGS)))
    diagram.set_yticklabels(LEGS)
    diagram.invert_yaxis()
    diagram.set_xlabel("time [s]")
    diagram.set_title("Gait diagram (dark: stance; orange, green, blue: liftoff, midswing, touchdown)")
    fig.suptitle(os.path.basename(sys.argv[1]))

    partial = sys.argv[2] + ".partial"
    fig.savefig(partial, dpi=110, format="png")
    os.replace(partial, sys.argv[2])


if __name__ == "__main__":
    main()
