#!/usr/bin/python3
"""The progress display of a batch (issue 35): a 60-run campaign on a
terminal (under `script`, which gives it a pseudo-terminal) shows, half way
through, an ETA that is the pace so far applied to the runs left; off a
terminal every run's line carries elapsed, ETA and pace; with --quiet, none
(on a campaign of 4).

Why the ETA is checked against the time already taken, on this test's own
clock, and not against the time the second half then took: the 60 runs are
alike, so on a steady machine the two agree (within 25 %, the issue's bound,
when measured alone). But ctest runs this beside other tests whose load
starts and stops mid-campaign; CI once saw the second half take 26 s after a
15 s ETA. The time it took is printed, and not asserted.

Usage: check_progress_eta.py LEGGO REPO_ROOT WORK_DIR
"""
import os
import re
import shutil
import subprocess
import sys
import time

leggo, root, work = sys.argv[1], sys.argv[2], os.path.join(sys.argv[3], "progress_eta")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)
for name, seeds in (("sixty", 60), ("four", 4)):
    with open(f"{name}.yaml", "w") as f:
        f.write(f"name: {name}\nscenario: {root}/scenarios/flat_tripod.yaml\nseeds: {seeds}\n"
                "distance: 0.6   # m\nduration: 4.0   # s\ngrid:\n  controller: [closed_loop]\n")
problems = []

# On a terminal: read what `script` relays, as it comes, with the time it came.
proc = subprocess.Popen(["script", "-q", "-e", "-c", f"{leggo} campaign sixty.yaml --out tty --jobs 2", "/dev/null"],
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
started = time.monotonic()
seen, half_at, eta, end_at = b"", None, None, None
while True:
    chunk = os.read(proc.stdout.fileno(), 4096)
    if not chunk:
        break
    now = time.monotonic()
    seen += chunk
    if half_at is None:
        m = re.search(rb"\[30/60\] [#-]+ +50 %  elapsed \S+  ETA (\d+):(\d\d)", seen)
        if m:
            half_at, eta = now, 60 * int(m.group(1)) + int(m.group(2))
    if end_at is None and re.search(rb"\[60/60\] [#-]+ 100 %", seen):
        end_at = now
rc = proc.wait()
text = seen.decode(errors="replace")
if rc != 0:
    problems.append(f"the campaign on a terminal exited {rc}: {text[-600:]}")
elif half_at is None or end_at is None:
    problems.append(f"no status line at 30 of 60 or at 60 of 60 runs: {text[-600:]!r}")
else:
    taken, real = half_at - started, end_at - half_at
    print(f"half way: ETA {eta} s after {taken:.1f} s taken; the rest took {real:.1f} s")
    # Half the runs done, so the pace so far forecasts as long again. The
    # slack covers whole-second rounding and the start before the first run.
    if abs(eta - taken) > 2 + 0.1 * taken:
        problems.append(f"the ETA half way ({eta} s) is not the {taken:.1f} s the first half took")

# Off a terminal: plain lines, each with the figures.
p = subprocess.run([leggo, "campaign", "four.yaml", "--out", "lines", "--jobs", "2"], capture_output=True, text=True)
lines = [l for l in p.stdout.splitlines() if re.match(r"  \[\d+/4\] ", l)]
if p.returncode != 0 or len(lines) != 4 or "\r" in p.stdout or "\033" in p.stdout:
    problems.append(f"off a terminal: exit {p.returncode}, {len(lines)} run lines of 4, or terminal codes in it")
elif not all(re.search(r" ok   \(elapsed \d+:\d\d  ETA (\d+:\d\d|--:--)  \d+\.\d runs/min\)$", l) for l in lines):
    problems.append(f"a run line without its figures: {next(l for l in lines if 'ETA' not in l)!r}")

# --quiet: no run lines, the summary still.
p = subprocess.run([leggo, "campaign", "four.yaml", "--out", "quiet", "--jobs", "2", "--quiet"],
                   capture_output=True, text=True)
if p.returncode != 0 or re.search(r"\[\d+/4\]", p.stdout + p.stderr) or "summary:" not in p.stdout:
    problems.append(f"--quiet: exit {p.returncode}: {(p.stdout + p.stderr)[-400:]}")

for problem in problems:
    print("FAIL:", problem)
if not problems:
    shutil.rmtree(work, ignore_errors=True)
    print("progress: all checks passed")
sys.exit(1 if problems else 0)
