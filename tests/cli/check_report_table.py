#!/usr/bin/python3
"""Recompute report.html's table of metrics from the runs' metrics.json files
and check every recomputed cell: its mean, its N and its verdict.

Usage: check_report_table.py REPORT_HTML RUN_FOLDER [RUN_FOLDER ...]

Independent of tools/report/report.py: the columns are found from each run's
controller_mode and plant profile, the rows from the run names, and the
verdict rule is the one written under the report's table.
"""
import json
import os
import statistics
import sys
from html.parser import HTMLParser

COLUMN_NAMES = {("paper", "realistic"): "paper's controller, realistic plant",
                ("closed_loop", "realistic"): "closed loop, realistic plant",
                ("paper", "ideal"): "paper's controller, ideal plant (baseline)"}


class Table(HTMLParser):
    """The cells of <table id='metrics'>: header texts and, per row, (text, attrs) per cell."""

    def __init__(self):
        super().__init__()
        self.inside, self.rows, self.cell, self.attrs = False, [], None, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table" and attrs.get("id") == "metrics":
            self.inside = True
        elif self.inside and tag == "tr":
            self.rows.append([])
        elif self.inside and tag in ("td", "th"):
            self.cell, self.attrs = [], attrs

    def handle_endtag(self, tag):
        if self.inside and tag in ("td", "th") and self.cell is not None:
            self.rows[-1].append(("".join(self.cell).strip(), self.attrs))
            self.cell = None
        elif tag == "table":
            self.inside = False

    def handle_data(self, data):
        if self.cell is not None:
            self.cell.append(data)


def experiment(name):
    if name.startswith("sweep_"):
        return "sweep"
    if name.startswith("flat_tripod_0.75hz"):
        return "flat_075"
    if name.startswith("flat_tripod"):
        return "flat"
    return name


def load(folder):
    m = json.load(open(os.path.join(folder, "metrics.json")))
    distance = None
    for line in open(os.path.join(folder, "scenario.yaml")):
        if line.startswith("distance:"):
            distance = float(line.split(":", 1)[1])
    reached = (not m["fell"]) and m["complete"] and (not distance or m["distance_m"] >= 0.99 * distance)
    column = (m.get("controller_mode", "paper"), m["plant"]["profile"] if "plant" in m else "ideal")
    return column, experiment(m["scenario"]), m, reached


def main():
    report, folders = sys.argv[1], sys.argv[2:]
    table = Table()
    table.feed(open(report).read())
    if not table.rows:
        sys.exit(f"{report}: no table with id 'metrics'")
    header = [text for text, _ in table.rows[0]]
    rows = table.rows[1:]
    runs = {}
    for folder in folders:
        column, key, m, reached = load(folder)
        runs.setdefault((column, key), []).append((m, reached))
    problems, checked = [], 0

    def cell(label, column):
        name = COLUMN_NAMES[column]
        if name not in header:
            problems.append(f"no column '{name}' although runs of it were given")
            return None
        matches = [cells for cells in rows if cells[0][0].strip().startswith(label)]
        if len(matches) != 1:
            problems.append(f"{len(matches)} rows begin '{label}', not one")
            return None
        return matches[0][header.index(name)]

    def expect(label, column, mean, n, verdict):
        nonlocal checked
        c = cell(label, column)
        if c is None:
            return
        text, attrs = c
        checked += 1
        if "data-mean" not in attrs:
            problems.append(f"row '{label}', {COLUMN_NAMES[column]}: no value ('{text}')")
            return
        if abs(float(attrs["data-mean"]) - mean) > 1e-9 * max(1.0, abs(mean)) or int(attrs["data-n"]) != n:
            problems.append(f"row '{label}', {COLUMN_NAMES[column]}: report says mean {attrs['data-mean']} "
                            f"N {attrs['data-n']}, metrics.json give {mean!r} N {n}")
        if verdict and not text.endswith(verdict):
            problems.append(f"row '{label}', {COLUMN_NAMES[column]}: verdict should be '{verdict}': '{text}'")

    for column in {c for c, _ in runs}:
        paper_controller = column[0] == "paper"
        flat = runs.get((column, "flat"), [])
        if flat:
            n = len(flat)
            expect("Tripod", column, statistics.fmean(float(r) for _, r in flat), n,
                   "reproduced" if all(r for _, r in flat) else "not reproduced (below)")
            speed = statistics.fmean(m["mean_speed_mps"] for m, _ in flat)
            command = round(flat[0][0]["commanded_speed_mps"], 3)
            if not paper_controller and abs(speed - command) <= 0.03 * command:
                v = "better than the paper"
            else:
                v = "reproduced" if speed <= command else "not reproduced (above)"
            expect("mean speed [m/s]", column, speed, n, v)
            p2p = statistics.fmean(m["body_height_p2p_m"] for m, _ in flat)
            if not paper_controller and p2p < 0.02:
                v = "better than the paper"
            else:
                v = "reproduced" if 0.02 <= p2p <= 0.03 else "not reproduced (below)" if p2p < 0.02 else "not reproduced (above)"
            expect("body height peak-to-peak", column, p2p, n, v)
            expect("femur torque", column, statistics.fmean(m["joint_torque_peak_nm"]["femur"] for m, _ in flat), n, None)
        slow = runs.get((column, "flat_075"), [])
        if flat and slow:
            a = statistics.fmean(m["lateral_velocity_rms_mps"] for m, _ in flat)
            b = statistics.fmean(m["lateral_velocity_rms_mps"] for m, _ in slow)
            if not paper_controller and b / a <= 1.0:
                v = "better than the paper"
            else:
                v = "reproduced" if b / a >= 1.0 else "not reproduced (below)"
            expect("Lateral velocity RMS, 0.75 Hz over 1.0 Hz", column, b / a, len(slow), v)
    if problems:
        sys.exit("\n".join(problems))
    if checked == 0:
        sys.exit("no cell of the report's table could be recomputed from these runs")
    print(f"{checked} cells of the report's table recomputed from metrics.json: all agree")


if __name__ == "__main__":
    main()
