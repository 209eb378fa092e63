#!/usr/bin/python3
"""The control tick's cost and its pieces, measured on this machine: writes
DIR/table.md for docs/results/tick_cost.md (tools/results/tick_cost.yaml).

Runs `leggo bench tick` (the closed loop's whole six-leg tick on a kinematic
plant, with and without a command that changes direction every 100 ms) and
the Google Benchmark programs of build/bench/ (the Locomotion Engine's tick
and the exact limit search it replaces; the leg's kinematics and inverse
dynamics, written out against KDL's; the centroidal MPC's solve, alone and
beside a simulation, and its dense QP solver). Timings wander on a shared machine:
compare builds in one call.

Usage: tick_cost.py --out DIR [--jobs N] [--leggo LEGGO]
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MICROS = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}  # Google Benchmark's time units in µs


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        print(f"tick_cost.py: {' '.join(command)} exited {done.returncode}: {done.stderr[-400:]}", file=sys.stderr)
        sys.exit(1)
    return json.loads(done.stdout)


def shown(j, key):
    return f"{j[key]:.3g}" if key in j else "—"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=1, help="ignored: benchmarks run one at a time")
    ap.add_argument("--leggo", default=os.path.join(ROOT, "build", "apps", "leggo", "leggo"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    bench_dir = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(a.leggo)))), "bench")
    rows = ["| what | median (µs) | p99 (µs) | p99.9 (µs) | max (µs) | allocations per tick | SCHED_FIFO |",
            "|---|---|---|---|---|---|---|"]
    for label, extra in (("closed-loop tick, steady command", []), ("closed-loop tick, a new direction every 100 ms", ["--turning"])):
        j = run([a.leggo, "bench", "tick", "--json", *extra])
        with open(os.path.join(a.out, f"tick{'_turning' if extra else ''}.json"), "w") as f:
            json.dump(j, f, indent=1)
        rows.append(f"| {label} (`{' '.join(['leggo', 'bench', 'tick', *extra])}`) | {shown(j, 'median_us')} | "
                    f"{shown(j, 'p99_us')} | {shown(j, 'p999_us')} | {shown(j, 'max_us')} | "
                    f"{j['allocations_per_tick']:g} | {'yes' if j['sched_fifo'] else 'no'} |")
        if extra:
            rows.append(f"| of which the ticks that took a new command (thread CPU time in brackets) | "
                        f"{shown(j, 'change_median_us')} ({shown(j, 'change_cpu_median_us')}) | | | "
                        f"({shown(j, 'worst_change_cpu_us')}) | | |")
            rows.append(f"| and the ticks that did not | {shown(j, 'steady_median_us')} | | | | | |")
    rows += ["", "| benchmark | time per call (µs) | program |", "|---|---|---|"]
    for program in ("bench_locomotion", "bench_kinematics"):
        j = run([os.path.join(bench_dir, program), "--benchmark_format=json", "--benchmark_min_time=0.2"])
        with open(os.path.join(a.out, program + ".json"), "w") as f:
            json.dump(j, f, indent=1)
        for b in j["benchmarks"]:
            rows.append(f"| `{b['name']}` | {b['real_time'] * MICROS[b['time_unit']]:.3g} | `build/bench/{program}` |")
    rows += mpc_rows(a, bench_dir)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("\n".join(rows) + "\n")
    return 0


def mpc_rows(a, bench_dir):
    """The centroidal MPC's solve (build/bench/bench_centroidal_mpc), alone
    and beside a simulation (`leggo run` of the 200 m soak, started here and
    stopped when the benchmark is done), and the dense QP solver alone."""
    program = os.path.join(bench_dir, "bench_centroidal_mpc")
    rows = ["", "| centroidal MPC solve | unknowns | median (µs) | p99 (µs) | beside it |", "|---|---|---|---|---|"]
    for beside in (False, True):
        sim = None
        if beside:
            sim_out = os.path.join(a.out, "beside_run")
            sim = subprocess.Popen([a.leggo, "run", os.path.join(ROOT, "scenarios", "soak_200m.yaml"), "--seed", "1",
                                    "--out", sim_out, "--quiet", "--log", "none"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            j = run([program, "--benchmark_format=json"])
        finally:
            if sim is not None:
                sim.terminate()
                sim.wait()
        with open(os.path.join(a.out, f"bench_centroidal_mpc{'_beside_run' if beside else ''}.json"), "w") as f:
            json.dump(j, f, indent=1)
        for b in j["benchmarks"]:
            rows.append(f"| `{b['name']}` | {b['unknowns']:g} | {b['p50_us']:.3g} | {b['p99_us']:.3g} | "
                        f"{'`leggo run scenarios/soak_200m.yaml`' if beside else 'nothing'} |")
    j = run([os.path.join(bench_dir, "bench_dense_qp"), "--benchmark_format=json", "--benchmark_min_time=0.5"])
    with open(os.path.join(a.out, "bench_dense_qp.json"), "w") as f:
        json.dump(j, f, indent=1)
    rows += ["", "| dense QP solve (friction pyramids) | unknowns | active at the answer | time per call (µs) |",
             "|---|---|---|---|"]
    for b in j["benchmarks"]:
        rows.append(f"| `{b['name']}` | {b['unknowns']:g} | {b['active']:g} | {b['real_time'] * MICROS[b['time_unit']]:.3g} |")
    return rows


if __name__ == "__main__":
    sys.exit(main())
