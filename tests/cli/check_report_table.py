#!/usr/bin/python3
"""Recompute report.html's two tables from the runs' metrics.json files and
check every cell that can be recomputed: its mean, its N, that its interval
holds its mean, and that its verdict is the one its own printed interval and
the paper's range (question 1) or the threshold (question 2) give by the
rule written under the table. No cell may call a simulated controller
better than the paper.

Usage: check_report_table.py REPORT_HTML RUN_FOLDER [RUN_FOLDER ...]

Independent of tools/report/report.py: the columns are found from each run's
controller_mode and plant profile, the rows from the run names, the pairs
from the seeds, and the rules restated here from the report's text. The
bootstrap itself is not redone (its resampling is report.py's): what is
checked is that the interval is consistent with the values and the verdict
with the interval.
"""
import json
import math
import os
import statistics
import sys
from html.parser import HTMLParser

COLUMN_NAMES = {("paper", "realistic"): "paper's controller, realistic plant",
                ("paper", "ideal"): "paper's controller, ideal plant (baseline)"}


class Tables(HTMLParser):
    """The cells of each <table id=…>: per row, (text, attrs) per cell."""

    def __init__(self):
        super().__init__()
        self.table, self.tables, self.cell, self.attrs = None, {}, None, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table" and attrs.get("id"):
            self.table = attrs["id"]
            self.tables[self.table] = []
        elif self.table and tag == "tr":
            self.tables[self.table].append([])
        elif self.table and tag in ("td", "th"):
            self.cell, self.attrs = [], attrs

    def handle_endtag(self, tag):
        if self.table and tag in ("td", "th") and self.cell is not None:
            self.tables[self.table][-1].append(("".join(self.cell).strip(), self.attrs))
            self.cell = None
        elif tag == "table":
            self.table = None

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
    column = (m.get("controller_mode", "paper"), m["plant"]["profile"] if "plant" in m else "ideal")
    reached = (not m["fell"]) and m["complete"] and not m.get("stalled") and m.get("target_reached", True)
    return column, experiment(m["scenario"]), m, reached


def wilson(k, n, z=1.959964):
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def reproduces(lo, hi, p_lo, p_hi):
    """The rule under question 1's table, restated."""
    if (p_lo is None or lo >= p_lo) and (p_hi is None or hi <= p_hi):
        return "reproduced"
    if p_hi is not None and lo > p_hi:
        return "not reproduced (above)"
    if p_lo is not None and hi < p_lo:
        return "not reproduced (below)"
    return "inconclusive"


def improves(lo, hi, threshold, higher):
    """The rule under question 2's table, restated."""
    if lo > threshold:
        return "better" if higher else "worse"
    if hi < -threshold:
        return "worse" if higher else "better"
    if -threshold <= lo and hi <= threshold:
        return "no difference"
    return "inconclusive"


def main():
    report, folders = sys.argv[1], sys.argv[2:]
    parsed = Tables()
    parsed.feed(open(report).read())
    for name in ("reproduce",):
        if name not in parsed.tables:
            sys.exit(f"{report}: no table with id '{name}'")
    if "better than the paper" in open(report).read():
        sys.exit(f"{report}: a cell calls a simulated controller better than the paper")
    runs = {}
    for folder in folders:
        column, key, m, reached = load(folder)
        runs.setdefault((column, key), []).append((m, reached))
    problems, checked = [], 0

    rows = parsed.tables["reproduce"]
    header = [text for text, _ in rows[0]]

    def cell(label, column):
        name = COLUMN_NAMES[column]
        if name not in header:
            problems.append(f"no column '{name}' although runs of it were given")
            return None
        matches = [cells for cells in rows[1:] if cells[0][0].strip().startswith(label)]
        if len(matches) != 1:
            problems.append(f"{len(matches)} rows begin '{label}', not one")
            return None
        return matches[0][header.index(name)]

    def expect(label, column, values, paper, count=False):
        """values: per run; paper: the range [lo, hi], or (k, n) for a count."""
        nonlocal checked
        c = cell(label, column)
        if c is None:
            return
        text, attrs = c
        checked += 1
        n = len(values)
        mean = statistics.fmean(values)
        if "data-mean" not in attrs:
            problems.append(f"row '{label}', {COLUMN_NAMES[column]}: no value ('{text}')")
            return
        if abs(float(attrs["data-mean"]) - mean) > 1e-9 * max(1.0, abs(mean)) or int(attrs["data-n"]) != n:
            problems.append(f"row '{label}', {COLUMN_NAMES[column]}: report says mean {attrs['data-mean']} "
                            f"N {attrs['data-n']}, metrics.json give {mean!r} N {n}")
        lo, hi = float(attrs["data-lo"]), float(attrs["data-hi"])
        if count:
            want = wilson(int(round(sum(values))), n)
            if abs(lo - want[0]) > 1e-9 or abs(hi - want[1]) > 1e-9:
                problems.append(f"row '{label}': rate interval [{lo}, {hi}], Wilson gives {want}")
        elif not (min(values) - 1e-12 <= lo <= mean + 1e-12 and mean - 1e-12 <= hi <= max(values) + 1e-12):
            problems.append(f"row '{label}': interval [{lo}, {hi}] does not hold the mean {mean} within the values")
        if column != ("paper", "realistic"):
            if "reproduced" in text or "inconclusive" in text or "not decided" in text:
                problems.append(f"row '{label}': the baseline {COLUMN_NAMES[column]} has a verdict: '{text}'")
            return
        p_lo, p_hi = wilson(*paper) if count else paper
        verdict = f"not decided: {n} run(s), a verdict takes 10" if n < 10 else reproduces(lo, hi, p_lo, p_hi)
        if not text.endswith(verdict):
            problems.append(f"row '{label}': verdict should be '{verdict}': '{text}'")

    for column in {c for c, _ in runs if c[0] == "paper"}:
        flat = runs.get((column, "flat"), [])
        if flat:
            command = round(flat[0][0]["commanded_speed_mps"], 3)
            expect("Tripod", column, [float(r) for _, r in flat], (5, 5), count=True)
            expect("mean speed [m/s]", column, [m["mean_speed_mps"] for m, _ in flat], (None, command))
            expect("body height peak-to-peak", column, [m["body_height_p2p_m"] for m, _ in flat], (0.02, 0.03))
            femur = [m["joint_torque_peak_nm"]["femur"] for m, _ in flat]
            c = cell("femur torque", column)
            if c and abs(float(c[1].get("data-mean", "nan")) - statistics.fmean(femur)) > 1e-9 * statistics.fmean(femur):
                problems.append("row 'femur torque': mean disagrees with metrics.json")

    # Question 2: closed loop − paper's controller, paired by seed.
    improve = parsed.tables.get("improve", [])
    paper_flat = {m["seed"]: m for m, _ in runs.get((("paper", "realistic"), "flat"), [])}
    closed_flat = {m["seed"]: m for m, _ in runs.get((("closed_loop", "realistic"), "flat"), [])}
    seeds = sorted(set(paper_flat) & set(closed_flat))
    if seeds and not improve:
        problems.append("both controllers ran flat seeds, but the report has no improvement table")
    for cells in improve[1:]:
        label = cells[0][0]
        attrs, threshold_attrs, verdict = cells[3][1], cells[4][1], cells[5][0]
        lo, hi, n = float(attrs["data-lo"]), float(attrs["data-hi"]), int(attrs["data-n"])
        diff, threshold = float(attrs["data-diff"]), float(threshold_attrs["data-threshold"])
        higher = "higher is better" in cells[4][0]
        checked += 1
        if not lo - 1e-12 <= diff <= hi + 1e-12:
            problems.append(f"improvement '{label}': interval [{lo}, {hi}] does not hold the mean difference {diff}")
        want = f"not decided: {n} pair(s), a verdict takes 10" if n < 10 else improves(lo, hi, threshold, higher)
        if verdict != want:
            problems.append(f"improvement '{label}': verdict '{verdict}', its interval and threshold give '{want}'")
        keys = {"mean speed [m/s]": "mean_speed_mps", "lateral velocity RMS [m/s]": "lateral_velocity_rms_mps",
                "body height peak-to-peak [m]": "body_height_p2p_m"}
        if label in keys and seeds:
            want_diff = statistics.fmean(closed_flat[s][keys[label]] - paper_flat[s][keys[label]] for s in seeds)
            if n != len(seeds) or abs(want_diff - diff) > 1e-9 * max(1.0, abs(want_diff)):
                problems.append(f"improvement '{label}': report says {diff} over {n} pairs, metrics.json give "
                                f"{want_diff} over {len(seeds)}")
    if problems:
        sys.exit("\n".join(problems))
    if checked == 0:
        sys.exit("no cell of the report's tables could be recomputed from these runs")
    print(f"{checked} cells of the report's tables recomputed from metrics.json: all agree")


if __name__ == "__main__":
    main()
