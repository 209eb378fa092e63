#!/usr/bin/python3
"""What the realistic plant's gyro alone allows over the 200 m soak, drawn
many times: writes DIR/table.md for docs/results/gyro_floor.md
(tools/results/gyro_floor.yaml).

No simulation of the robot: the gyro's error is drawn as the plant draws it
(src/sim/imu_model.cpp: a first-order Gauss–Markov bias of stationary spread
bias_instability / 0.6174 and correlation time bias_correlation_time, a
step per output period, plus white noise of the noise density over the
output rate; config/plants/realistic.yaml). The estimator is the gyro's
floor of metrics.json (state_estimation.gyro_floor_*): it takes the bias as
the mean of the error over the scenario's first stand, then from the first
command on integrates the error about the vertical with nothing to correct
it; the sideways error is the commanded speed times the sine of that
heading error, integrated. The turn-on bias drops out (the stand measures
it); scale and misalignment errors do nothing on a straight line.

Each draw is one robot walking the soak once; a campaign of --seeds draws
is one row of the second table, drawn --campaigns times. The per-seed floor
of the evaluation runs themselves is on docs/results/distance.md.

Usage: gyro_floor.py --out DIR [--bound M] [--draws N] [--seeds N] [--jobs N] [--leggo LEGGO]
"""
import argparse
import os
import sys

import numpy as np
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GAUSS_MARKOV_ALLAN_PEAK = 0.6174  # the Allan deviation's peak over σ (src/sim/imu_model.cpp)


def load(path):
    with open(os.path.join(ROOT, path)) as f:
        return yaml.safe_load(f)


def soak():
    """The soak's stand, speed and distance, from the scenario file."""
    s = load("scenarios/soak_200m.yaml")
    moving = [c for c in s["command"] if c.get("vx", 0.0) != 0.0]
    if not moving:
        sys.exit("gyro_floor.py: scenarios/soak_200m.yaml: no command moves the robot")
    return moving[0]["t"], moving[0]["vx"], s["distance"]


def draw(rng, draws, imu, stand, speed, distance):
    gyro = imu["gyro"]
    period = 1.0 / imu["rate"]
    sigma = gyro["bias_instability"] / GAUSS_MARKOV_ALLAN_PEAK
    a = np.exp(-period / gyro["bias_correlation_time"])
    kick = sigma * np.sqrt(1.0 - a * a)
    white = gyro["noise_density"] / np.sqrt(period)
    bias = sigma * rng.standard_normal(draws)
    stand_sum = np.zeros(draws)
    stand_n = int(round(stand / period))
    for _ in range(stand_n):
        bias = a * bias + kick * rng.standard_normal(draws)
        stand_sum += bias + white * rng.standard_normal(draws)
    measured = stand_sum / stand_n
    heading = np.zeros(draws)
    sideways = np.zeros(draws)
    heading_max = np.zeros(draws)
    sideways_max = np.zeros(draws)
    for _ in range(int(round(distance / speed / period))):
        bias = a * bias + kick * rng.standard_normal(draws)
        heading += (bias + white * rng.standard_normal(draws) - measured) * period
        sideways += speed * np.sin(heading) * period
        np.maximum(heading_max, np.abs(heading), out=heading_max)
        np.maximum(sideways_max, np.abs(sideways), out=sideways_max)
    return np.degrees(heading_max), sideways_max, 100.0 * np.abs(sideways) / distance


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--bound", type=float, default=2.0, help="m, the sideways error asked for (default 2)")
    ap.add_argument("--draws", type=int, default=5000, help="robots drawn (default 5000)")
    ap.add_argument("--seeds", type=int, default=10, help="runs per campaign (default 10)")
    ap.add_argument("--jobs", type=int, default=1, help="ignored: one process")
    ap.add_argument("--leggo", help="ignored: no simulation")
    a = ap.parse_args()
    if a.draws < a.seeds or a.seeds < 1 or a.bound <= 0.0:
        sys.exit("gyro_floor.py: --draws must be at least --seeds, --seeds at least 1, --bound above 0")
    imu = load("config/plants/realistic.yaml")["imu"]
    stand, speed, distance = soak()
    rng = np.random.default_rng(1)  # the draws' generator seed; not a scenario seed
    heading, sideways, drift = draw(rng, a.draws, imu, stand, speed, distance)
    q = (50, 90, 99)
    lines = [f"One robot, {a.draws} draws: {stand:g} s standing, then {distance:g} m at {speed:g} m/s.", "",
             "| per run | median | 90th percentile | 99th percentile |", "|---|---|---|---|"]
    for label, v in (("heading error max (°)", heading), ("sideways error max (m)", sideways),
                     ("sideways error at the end (% of distance)", drift)):
        lines.append(f"| {label} | " + " | ".join(f"{p:.3g}" for p in np.percentile(v, q)) + " |")
    campaigns = a.draws // a.seeds
    per = sideways[:campaigns * a.seeds].reshape(campaigns, a.seeds)
    ends = drift[:campaigns * a.seeds].reshape(campaigns, a.seeds)
    lines += ["", f"{campaigns} campaigns of {a.seeds} runs each (the draws above, in groups):", "",
              "| per campaign | value |", "|---|---|",
              f"| median over the campaigns of the campaign's median sideways error max (m) | {np.median(np.median(per, 1)):.3g} |",
              f"| median over the campaigns of the campaign's largest sideways error max (m) | {np.median(per.max(1)):.3g} |",
              f"| share of campaigns with every run's sideways error max within {a.bound:g} m | {np.mean(per.max(1) <= a.bound):.3g} |",
              f"| share of campaigns whose median sideways error max is within {a.bound:g} m | {np.mean(np.median(per, 1) <= a.bound):.3g} |",
              f"| share of campaigns whose median end error is within 1 % of the distance | {np.mean(np.median(ends, 1) <= 1.0):.3g} |"]
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
