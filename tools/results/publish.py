#!/usr/bin/python3
"""Writes one results page of docs/results/ from the runs that measure it.

Usage: publish.py SPEC.yaml [--leggo LEGGO] [--from CAMPAIGN_DIR] [--jobs N] [--out FILE.md] [--keep]

SPEC names either a campaign file and the metrics (keys of each run's
metrics.json) to tabulate (with `success: true`, also each cell's runs that
succeeded by the campaign's criteria, from its summary), or a script of tools/ that writes a Markdown
table into its --out folder (`script`, `table`, `seeds`, and `jobs: 1` for a
script that runs one thing at a time; e.g. the leg-failure matrix). publish.py runs `leggo campaign CAMPAIGN --out DIR` or the script
(or, with --from, reads a folder one wrote) and writes docs/results/NAME.md
(NAME: the spec's file name): for a campaign, per cell the median of each
metric over the seeds with its smallest and largest value; for a script,
its table; above it the provenance — the command that ran it, the commit,
the seeds, the machine and the date. The commit, machine and date are taken as the command starts
(and kept in the folder, publish_provenance.json, for --from); a tree with
uncommitted changes says so. The page is written beside its target and
renamed into place; nothing is written when a run did not finish. The
temporary folder the runs went into is removed once the page is written
(`--keep` keeps it); a failed publish keeps it and says where.

The numbers on the page are the runs' own: nothing is typed. The test
results.pages_name_commands checks that every table names a command that
exists.
"""
import argparse
import datetime
import json
import os
import platform
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def fail(message):
    print(f"publish.py: {message}", file=sys.stderr)
    sys.exit(2)


def metric(metrics, key):
    value = metrics
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    return value if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def commit():
    def git(*args):
        return subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True).stdout.strip()
    head = git("rev-parse", "--short=12", "HEAD") or "unknown"
    changed = [line.split(maxsplit=1)[1] for line in git("status", "--porcelain", "--untracked-files=no").splitlines()]
    if not changed:
        return head
    what = "documents only" if all(p.endswith(".md") for p in changed) else ", ".join(changed[:5])
    return f"{head} with uncommitted changes ({len(changed)} files: {what})"


def machine():
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "")
    except OSError:
        pass
    return f"{model or platform.processor() or 'unknown CPU'}, {os.cpu_count()} cores, {platform.system()} {platform.release()}"


def shown(name, value):
    return os.path.splitext(os.path.basename(value))[0] if name in ("scenario", "plant") else value


def number(v):
    return "—" if v is None else (f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}")


def successes(folder):
    """Per cell, the campaign summary's successes and their 95 % Wilson interval (summary.json)."""
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        fail(f"{folder}/summary.json: no campaign summary; nothing was written")
    return {c["cell"]: f"{c['successes']} of {c['finished']} [{number(c['ci95'][0])}, {number(c['ci95'][1])}]"
            for c in summary["cells"]}


def table(plan, folder, metrics, with_success=False):
    """Markdown rows: per cell, each metric's median [min, max] over its finished runs
    (with_success: and the runs that succeeded by the campaign's own criteria)."""
    names = [p["name"] for p in plan["parameters"]]
    succeeded = successes(folder) if with_success else {}
    head = names + ["runs", "fell", "stalled"] + (["succeeded [95 % interval]"] if with_success else []) \
        + [f"{m['label']}" + (f" ({m['unit']})" if m.get("unit") else "") for m in metrics]
    rows = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    cells = {}
    for run in plan["runs"]:
        cells.setdefault(run["cell"], (run["values"], []))[1].append(run)
    for cell, (values, runs) in cells.items():
        loaded = []
        for run in runs:
            path = os.path.join(run["folder"], "metrics.json")
            try:
                with open(path) as f:
                    m = json.load(f)
            except (OSError, ValueError):
                fail(f"{path}: no result (the run did not finish); nothing was written")
            if not m.get("complete", False):
                fail(f"{path}: the run was interrupted; nothing was written")
            loaded.append(m)
        row = [shown(n, v) for n, v in zip(names, values)]
        row += [str(len(loaded)), str(sum(1 for m in loaded if m.get("fell"))),
                str(sum(1 for m in loaded if m.get("stalled")))]
        if with_success:
            row.append(succeeded.get(cell, "—"))
        for spec in metrics:
            vals = [v for v in (metric(m, spec["key"]) for m in loaded) if v is not None]
            row.append("—" if not vals else
                       f"{number(statistics.median(vals))} [{number(min(vals))}, {number(max(vals))}]")
        rows.append("| " + " | ".join(row) + " |")
    return rows


PROVENANCE = "publish_provenance.json"  # in the folder: what ran, recorded as it started


def started_now():
    """The commit, machine and date as the command starts (a tree changed while
    it runs must not be credited with its numbers)."""
    return {"commit": commit(), "machine": machine(),
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "started": time.monotonic()}


def record(folder, started, jobs):
    """Kept in the folder once the command has filled it, for a later --from:
    what started_now() recorded, with the wall time since then."""
    done = {k: v for k, v in started.items() if k != "started"}
    done.update(wall_s=round(time.monotonic() - started["started"], 1), jobs=jobs)
    with open(os.path.join(folder, PROVENANCE), "w") as f:
        json.dump(done, f)


def wall_text(started):
    if "wall_s" not in started:
        return []  # a folder recorded before wall times were
    at = "one at a time" if started["jobs"] == 1 else f"{started['jobs']} runs at a time"
    return [f"- wall time: {started['wall_s'] / 60:.1f} min, {at}"]


def provenance(folder, command, seeds, note):
    path = os.path.join(folder, PROVENANCE)
    try:
        with open(path) as f:
            started = json.load(f)
    except (OSError, ValueError):
        fail(f"{path}: missing — the folder was not run by publish.py, so what ran is not known")
    return [f"- command: `{command}`",
            f"- commit: {started['commit']}",
            f"- seeds: {seeds}",
            f"- machine: {started['machine']}",
            f"- date: {started['date']}"] + wall_text(started) + [f"- {note}", ""]


def seed_text(seeds):
    kind = "evaluation" if seeds[0] > 1000 else "development"
    return f"{seeds[0]}–{seeds[-1]} ({kind} seeds)" if len(seeds) > 1 else f"{seeds[0]} ({kind} seed)"


def campaign_section(spec, a, folder):
    campaign = os.path.relpath(os.path.join(ROOT, spec["campaign"]), ROOT)
    # The page reads each run's metrics.json only: no logs (a soak's log.csv alone is half a gigabyte).
    flags = ["--jobs", str(a.jobs), "--log", "none"]
    command = ["leggo", "campaign", campaign, "--out", "DIR", *flags]
    if not a.source:
        started = started_now()
        run = subprocess.run([a.leggo, "campaign", os.path.join(ROOT, campaign), "--out", folder, *flags], cwd=ROOT)
        if run.returncode != 0:
            fail(f"`{shlex.join(command)}` exited {run.returncode} (its folder: {folder}); nothing was written")
        record(folder, started, a.jobs)
    with open(os.path.join(folder, "plan.json")) as f:
        plan = json.load(f)
    seeds = sorted({r["seed"] for r in plan["runs"]})
    return (provenance(folder, shlex.join(command), seed_text(seeds),
                       "each cell: the median over the seeds [smallest, largest]")
            + table(plan, folder, spec["metrics"], spec.get("success", False)), f"{len(plan['runs'])} runs of {campaign}")


def script_section(spec, a, folder):
    words = shlex.split(spec["script"])
    jobs = spec.get("jobs", a.jobs)  # a script that runs one thing at a time says so (jobs: 1)
    flags = ["--jobs", str(jobs)]
    command = words + ["--out", "DIR", *flags]
    if not a.source:
        started = started_now()
        run = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, words[0]), *words[1:], "--out", folder, *flags,
                              "--leggo", a.leggo], cwd=ROOT)
        if run.returncode not in spec.get("exit_ok", [0]):
            fail(f"`{shlex.join(command)}` exited {run.returncode} (its folder: {folder}); nothing was written")
        record(folder, started, jobs)
    with open(os.path.join(folder, spec["table"])) as f:
        text = f.read().strip().splitlines()
    return (provenance(folder, shlex.join(command), spec["seeds"], spec.get("note", "as the script writes it")) + text,
            spec["script"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec")
    ap.add_argument("--leggo", default=os.path.join(ROOT, "build", "apps", "leggo", "leggo"))
    ap.add_argument("--from", dest="source", help="a folder the spec's command already wrote")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", help="the page (default: docs/results/NAME.md)")
    ap.add_argument("--keep", action="store_true",
                    help="keep the runs' folder (for --from); by default the folder publish.py made is removed "
                         "once the page is written (a campaign's logs take gigabytes)")
    a = ap.parse_args()
    with open(a.spec) as f:
        spec = yaml.safe_load(f)
    needed = ("title", "script", "table", "seeds") if "script" in spec else ("title", "campaign", "metrics")
    for key in needed:
        if key not in spec:
            fail(f"{a.spec}: no '{key}'")
    name = os.path.splitext(os.path.basename(a.spec))[0]
    out = a.out or os.path.join(ROOT, "docs", "results", name + ".md")
    folder = a.source or tempfile.mkdtemp(prefix=f"leggo-results-{name}-")
    section, what = (script_section if "script" in spec else campaign_section)(spec, a, folder)
    lines = [f"# {spec['title']}", "",
             "Generated by `tools/results/publish.py " + os.path.relpath(os.path.abspath(a.spec), ROOT) +
             "`; do not edit: run it again. Part of the [results](README.md).", ""]
    if spec.get("about"):
        lines += [spec["about"], ""]
    lines += [f"## {spec.get('section', 'Per cell')}", ""] + section + [""]
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(out), prefix="." + os.path.basename(out) + ".")
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, out)
    print(f"publish.py: {out} ({what})")
    if a.source is None and not a.keep:
        shutil.rmtree(folder, ignore_errors=True)  # made by this call, above; --from folders are the user's
    else:
        print(f"publish.py: the runs are in {folder} (publish.py SPEC --from {folder} writes the page again)")


if __name__ == "__main__":
    main()
