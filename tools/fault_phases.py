#!/usr/bin/python3
"""Faults at every phase of the gait: the leg-failure matrix's cases, each
struck at several phases of a gait cycle and on several seeds.

Usage: fault_phases.py --out DIR [--leggo PATH] [--jobs N] [--phases 8]
                       [--seeds 1001,1002,1003] [--legs FL,...] [--types limp,...]

One fault time per case (tools/fault_matrix.py) hides how a detection
depends on where in its step the leg is when the fault strikes: a weakened
drive is found only when a stance asks more than it still has. Here each
case of the flat matrix (the tripod at 1 Hz, 0.3 m/s, 45 s, the realistic
plant) is struck at `--phases` times spread over one gait cycle from 6 s on,
on each seed. DIR/phases.md tabulates per case: the runs, the detection
delay's median, 95th percentile and largest over the detected runs, the
share of runs that miss the 0.5 s target (undetected, or later) with its
95 % Wilson interval, the share of detections naming the right joint, the
reasons named, and the median speed retained. A weakened drive that no
stance asked for more than it still had (read from the run's log: the
joint's commanded torque against the weakened share of its peak) cannot be
detected by design: such runs are counted apart, not as misses. Each run's
log.csv is read and removed (a thousand logs would fill tens of gigabytes;
`leggo run DIR/scenarios/NAME.yaml` writes one again). DIR/summary.json
holds the same table cell by cell, with the wall time. Exit 0; 1 when a run
gave no result; 2 on bad arguments (DIR must not exist or be empty).
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import statistics
import signal
import subprocess
import sys
import threading
import time

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "report"))
import fault_matrix as matrix  # noqa: E402  the cases, the base scenario and the targets
import progress  # noqa: E402  the batch's progress line, as leggo's
from verdicts import wilson_interval as wilson  # noqa: E402  the report's interval of a rate

CYCLE = 1.0  # s: the flat matrix walks the tripod at 1 Hz
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT, signal.SIGUSR1, signal.SIGUSR2)


class Runs:
    """The `leggo run` processes under way, so that a stop signal to this
    script reaches them too (each then stops and keeps its folder, marked
    complete: false) and no further one starts: `leggo suite` passes its
    stop signals to this process only."""

    def __init__(self):
        self.lock = threading.Lock()
        self.running = set()
        self.signal = 0

    def stop(self, signo, _frame=None):
        with self.lock:
            self.signal = signo
            for proc in self.running:
                proc.send_signal(signo)

    def call(self, argv, log):
        """The run's exit status; None when a stop signal came first."""
        with self.lock:
            if self.signal:
                return None
            proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT)
            self.running.add(proc)
        rc = proc.wait()
        with self.lock:
            self.running.discard(proc)
        return rc


RUNS = Runs()


def femur_peak():
    with open(os.path.join(matrix.ROOT, "config", "robots", "bruce.yaml")) as f:
        robot = yaml.safe_load(f)
    return float(robot["legs"]["joints"]["femur"]["peak_torque"])


def asked_beyond(out, leg, joint, fault_t, limit):
    """Whether the joint's commanded torque exceeded `limit` after the fault (from log.csv)."""
    column = f"{leg}_{joint}_tau_cmd"
    with open(os.path.join(out, "log.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if float(row["t"]) >= fault_t and abs(float(row[column])) > limit:
                return True
    return False


def run_one(args, t, leg, phase, seed, peak):
    fault_t = matrix.FAULT_AT + phase * CYCLE / args.phases
    name = f"{t}_{leg or 'imu'}_p{phase}_s{seed}"
    s = matrix.base_scenario("flat")
    s["name"] = name
    s["seed"] = seed
    fault = {"t": round(fault_t, 6), "type": t, **matrix.TYPES[t]}
    if leg:
        fault["leg"] = leg
    s["faults"] = [fault]
    scenario = os.path.join(args.out, "scenarios", name + ".yaml")
    with open(scenario, "w") as f:
        yaml.safe_dump(s, f, sort_keys=False)
    out = os.path.join(args.out, "runs", name)
    with open(out + ".txt", "w") as log:
        if RUNS.call([args.leggo, "run", scenario, "--out", out, "--quiet"], log) is None:
            return (t, leg), {"error": "not run: stopped by a signal"}
    try:
        with open(os.path.join(out, "metrics.json")) as f:
            m = json.load(f)
    except (OSError, ValueError):
        return (t, leg), {"error": f"no metrics: see {out}.txt"}
    if not m.get("complete", True):
        return (t, leg), {"error": f"interrupted: see {out}.txt"}
    r = m["faults"][0]
    weak_beyond = None
    if t == "weak":
        limit = matrix.TYPES[t]["fraction"] * peak
        weak_beyond = asked_beyond(out, leg, matrix.TYPES[t]["joint"], fault_t, limit)
    # The log is read: a thousand runs' logs would fill tens of gigabytes.
    # `leggo run DIR/scenarios/NAME.yaml` writes one again.
    os.remove(os.path.join(out, "log.csv"))
    result = {"detected": r.get("detected", False), "delay": r.get("detection_delay_s"),
              "reason": r.get("detected_as"), "joint": r.get("detected_joint"), "retained": r.get("speed_retained"),
              "fell": m["fell"], "phase": phase, "seed": seed}
    if weak_beyond is not None:
        result["asked_beyond"] = weak_beyond
    return (t, leg), result


def quantile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, max(0, math.ceil(q * len(v)) - 1))]


def row(t, leg, results):
    runs = [r for r in results if "error" not in r]
    undetectable = [r for r in runs if r.get("asked_beyond") is False and not r["detected"]]
    judged = [r for r in runs if r not in undetectable]
    detected = [r for r in judged if r["detected"] and r["delay"] is not None]
    delays = [r["delay"] for r in detected]
    missed = sum(1 for r in judged if not (r["detected"] and r["delay"] is not None and r["delay"] <= matrix.TARGETS["delay"]))
    lo, hi = wilson(missed, len(judged))
    joint = matrix.TYPES[t].get("joint")
    right = sum(1 for r in detected if joint is None or r["joint"] == joint)
    reasons = sorted({r["reason"] for r in detected if r["reason"]})
    retained = [r["retained"] for r in runs if r["retained"] is not None]
    cells = [t, leg or "—", str(len(runs)),
             "—" if not delays else f"{statistics.median(delays):.2f} / {quantile(delays, 0.95):.2f} / {max(delays):.2f}",
             f"{missed} of {len(judged)} [{lo:.2f}, {hi:.2f}]" if judged else "—",
             str(len(undetectable)) if t == "weak" else "—",
             f"{right} of {len(detected)}" if detected and joint else "—",
             ", ".join(reasons) or "—",
             f"{statistics.median(retained):.2f}" if retained else "—",
             str(sum(1 for r in runs if r["fell"]))]
    return "| " + " | ".join(cells) + " |", {"runs": len(runs), "missed": missed, "judged": len(judged),
                                              "undetectable": len(undetectable), "delays": delays}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True)
    p.add_argument("--leggo", default=os.path.join(matrix.ROOT, "build", "apps", "leggo", "leggo"))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--phases", type=int, default=8)
    p.add_argument("--seeds", default="1001,1002,1003")
    p.add_argument("--legs", default=",".join(matrix.LEGS))
    p.add_argument("--types", default=",".join(matrix.TYPES))
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--check", action="store_true",
                   help="only check the arguments (exit 0 or 2) and run nothing: what `leggo suite` asks first")
    args = p.parse_args()
    args.legs, args.types = args.legs.split(","), args.types.split(",")
    seeds = matrix.parse_seeds(args.seeds) or []
    bad = ([f"leg '{x}' (one of {', '.join(matrix.LEGS)})" for x in args.legs if x not in matrix.LEGS] +
           [f"type '{x}' (one of {', '.join(matrix.TYPES)})" for x in args.types if x not in matrix.TYPES] +
           ([] if seeds and all(s >= 1 for s in seeds) else [f"--seeds '{args.seeds}' (whole numbers from 1: 1001-1003 or 1001,1002)"]) +
           ([] if 1 <= args.phases <= 100 else [f"--phases {args.phases} (1 to 100)"]) +
           ([] if args.jobs >= 1 else [f"--jobs {args.jobs} (at least 1)"]))
    if bad:
        print("fault_phases.py: bad " + "; ".join(bad), file=sys.stderr)
        sys.exit(2)
    if not os.access(args.leggo, os.X_OK):
        print(f"fault_phases.py: no leggo binary at {args.leggo} (build first, or give --leggo)", file=sys.stderr)
        sys.exit(2)
    if os.path.exists(args.out) and os.listdir(args.out):
        print(f"fault_phases.py: {args.out} exists and is not empty: give a new folder", file=sys.stderr)
        sys.exit(2)
    todo = [(t, leg, k, s) for _, t, leg in matrix.cases(argparse.Namespace(terrains=["flat"], types=args.types, legs=args.legs))
            for k in range(args.phases) for s in seeds]
    cases = len({(t, leg) for t, leg, _, _ in todo})
    plan = f"{len(todo)} runs: {cases} cases x {args.phases} phases x {len(seeds)} seeds"
    if args.check:
        print(plan)
        return 0
    print(f"fault_phases.py: {plan}, {args.jobs} at a time", flush=True)
    for signo in STOP_SIGNALS:
        signal.signal(signo, RUNS.stop)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, STOP_SIGNALS)  # `leggo suite` starts its children with them blocked
    for sub in ("scenarios", "runs"):
        os.makedirs(os.path.join(args.out, sub), exist_ok=True)
    peak = femur_peak()
    started = time.monotonic()
    results = {}
    shown = progress.Batch(len(todo), args.quiet)
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run_one, args, t, leg, k, s, peak) for t, leg, k, s in todo]
        for n, f in enumerate(concurrent.futures.as_completed(futures), 1):
            key, r = f.result()
            results.setdefault(key, []).append(r)
            if not RUNS.signal:  # the rest, not started, end at once: no pace to show
                shown.say(n, "runs done", every=20)
    wall = time.monotonic() - started
    if RUNS.signal:
        done = sum(1 for rs in results.values() for r in rs if "error" not in r)
        print(f"fault_phases.py: interrupted by {signal.strsignal(RUNS.signal)}: {done} of {len(todo)} runs finished, "
              f"no table written (the runs are in {os.path.join(args.out, 'runs')})", file=sys.stderr)
        return 128 + RUNS.signal
    head = ("| fault | leg | runs | delay median / p95 / max (s) | missed 0.5 s [95 % interval] | "
            "weak, never asked beyond it | right joint | reasons named | speed retained (median) | fell |")
    lines = [head, "|" + "---|" * (head.count("|") - 1)]
    summary = {}
    for t in args.types:
        for leg in ([None] if t == "imu_dropout" else args.legs):
            line, s = row(t, leg, results.get((t, leg), []))
            lines.append(line)
            summary[f"{t}_{leg or 'imu'}"] = s
    total_missed = sum(s["missed"] for s in summary.values())
    total_judged = sum(s["judged"] for s in summary.values())
    total = (f"{total_missed} of {total_judged} runs miss the 0.5 s target over {args.phases} phases × "
             f"{len(seeds)} seeds; weak-drive runs never asked beyond what was left are counted apart. "
             f"{len(todo)} runs in {wall / 60:.1f} min, {args.jobs} at a time.")
    with open(os.path.join(args.out, "phases.md"), "w") as f:
        f.write("\n".join(lines) + "\n\n" + total + "\n")
    # The table again, cell by cell, for the suite's report (tools/report/report.py).
    table = {"header": [c.strip() for c in head.strip("|").split("|")],
             "rows": [[c.strip() for c in line.strip("|").split("|")] for line in lines[2:]], "total": total}
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump({"phases": args.phases, "seeds": seeds, "cases": summary, "runs": len(todo),
                   "wall_s": round(wall, 1), "jobs": args.jobs, "first_fault_s": matrix.FAULT_AT,
                   "cycle_s": CYCLE, "table": table}, f, indent=1)
    print("\n".join(lines))
    print(f"{total_missed} of {total_judged} runs miss the 0.5 s target; {os.path.join(args.out, 'phases.md')}")
    errors = [(key, r["error"]) for key, rs in results.items() for r in rs if "error" in r]
    if errors:
        print(f"fault_phases.py: {len(errors)} runs gave no result (the first: {errors[0][1]}); "
              "the table counts only the others", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
