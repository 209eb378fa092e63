#!/usr/bin/python3
"""The `leggo` commands of the README and the guides (docs/guide/*.md)
against the binary: each one's subcommand
exists, every option it names is one the subcommand takes (from its own
--help), every input file it names (a .yaml or .py path in the repository)
exists; and each synopsis of its code blocks is run as written, in its
shortest form (the optional [...] parts left out) with this repository's
files for its placeholders (SCENARIO, FILE, DIR, RUN, RUN..., NAME, V, OUT) and
cut short where it would run long (serve, view, teleop get a duration): it
must exit as the README says (0; teleop with no robot 4; sim-driver without
iceoryx's RouDi 4). The commands in running text may name an option alone:
they are checked, not run. What is not run here says why (the paper suite's
64 runs: the quickstart; Slurm and the shared-memory sequence: their own
tests).

Usage: check_readme_commands.py LEGGO REPO_ROOT DOC.md...
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

def commands(docs):
    """(command, runnable): code-block lines are whole commands, prose spans mentions."""
    text = "\n".join(open(d).read() for d in docs)
    found = {}
    prose = re.sub(r"```.*?```", "", text, flags=re.S)
    for span in re.findall(r"`(leggo [^`]+)`", prose):
        found[" ".join(span.split())] = False
    for block in re.findall(r"```[a-z]*\n(.*?)```", text, re.S):
        for line in block.splitlines():
            if line.strip().startswith("leggo "):
                found[line.split("#")[0].strip()] = True
    return sorted((c, run) for c, run in found.items() if c and "…" not in c)


def help_text(leggo, words, cache={}):
    key = tuple(words)
    if key not in cache:
        p = subprocess.run([leggo, *words, "--help"], capture_output=True, text=True, timeout=60)
        cache[key] = (p.returncode, p.stdout + p.stderr)
    return cache[key]


def command_problems(leggo, root, cmd):
    """What is wrong with a `leggo ...` command line as written, without
    running it: (problems, whether its subcommand exists). The subcommand
    must answer --help, every option it names must be in that help, and
    every .yaml or .py file it names must be in the repository."""
    words = cmd.split()[1:]
    sub = words[:2] if words[0] == "bench" and len(words) > 1 and re.fullmatch(r"[a-z]+", words[1]) else words[:1]
    rc, text = help_text(leggo, sub)
    if rc != 0:
        return [f"`leggo {' '.join(sub)} --help` exited {rc}"], False
    problems = [f"`leggo {' '.join(sub)}` has no option {option}" for option in re.findall(r"--[a-z][a-z-]*", cmd)
                if option != "--help" and not re.search(re.escape(option) + r"\b", text)]
    problems += [f"no file {path} in the repository"
                 for path in re.findall(r"(?<![\w~/.])((?:[\w.-]+/)*[\w.-]+\.(?:yaml|py))\b", cmd)
                 if not (root and os.path.exists(os.path.join(root, path)))]
    return problems, True


def short_variant(words, work, root):
    """(argv, wanted exit codes, what the output must say) for a synopsis, or
    (None, why) when it is not run here."""
    sub = words[0]
    line = " ".join(words)
    if sub == "suite":
        return None, "the paper suite (64 runs) is what ./scripts/quickstart runs"
    if sub == "campaign" and "scenarios/campaigns/" in line:
        return None, "a shipped campaign runs for minutes: cli.campaign runs a small one, and FILE here runs it"
    if "--slurm" in words:
        return None, "needs a Slurm cluster: cli.campaign starts one"
    if "--plant shm" in line or sub == "sim-driver" and line.endswith("&"):
        return None, "the shared-memory sequence: cli.hardware_boundary runs it"
    if line.endswith("&"):
        return None, "runs in the background beside another command: cli.serve_and_teleop_over_dds runs such a pair"
    if sub == "campaign":
        line = line.replace("[--out DIR]", "--out DIR")  # its summary reads the same folder
    minimal = re.sub(r"\[[^\]]*\]", " ", line).split()
    values = {
        "SCENARIO": os.path.join(root, "tests/data/scenarios/tunnel_short.yaml"),
        "FILE": os.path.join(root, "config/robots/bruce.yaml") if sub == "model" else os.path.join(work, "tiny_campaign.yaml"),
        "DIR": os.path.join(work, f"{sub}_out"),
        "RUN...": os.path.join(work, "runs", "tunnel_short"),
        "RUN": os.path.join(work, "runs", "tunnel_short"),
        "NAME": "tripod",
        "V": "0.3",
        "OUT": os.path.join(work, "gait.csv"),
    }
    argv = []
    for w in minimal:
        if re.fullmatch(r"[A-Z][A-Z_.]*", w) and w not in values:
            return None, f"no value for the placeholder {w}"
        argv.append(values.get(w, w))
    def cut(option, value):  # the option set to value, whether the README gave it or not
        if option in argv:
            argv[argv.index(option) + 1] = value
        else:
            argv.extend([option, value])

    wanted, says = (0,), ""
    if sub == "serve":
        cut("--duration", "2")
        cut("--domain", "84")
    elif sub == "view":
        cut("--seconds", "2")
        argv[:0] = ["xvfb-run", "-a", "LEGGO"]
    elif sub == "teleop":
        cut("--duration", "1")
        cut("--domain", "84")
        wanted, says = (4,), "no robot answered"
    elif sub == "sim-driver":
        cut("--duration", "1")
        cut("--link", "readme_check")  # never the hardware test's link, should a RouDi run
        wanted = (0, 4)
    return (argv, wanted, says), ""


def order(cmd):
    """Runs before what reads them: a run before report, a campaign before its summary and its resumption."""
    words = cmd.split()[1:]
    return ({"run": 0, "campaign": 1}.get(words[0], 2), "--summarize" in words or "--resume" in words, cmd)


def main():
    leggo, root, docs = sys.argv[1], sys.argv[2], sys.argv[3:]
    leggo, root = os.path.abspath(leggo), os.path.abspath(root)
    problems = []
    checked = ran = 0
    work = tempfile.mkdtemp(prefix="leggo-readme-")
    with open(os.path.join(work, "tiny_campaign.yaml"), "w") as f:
        f.write(f"name: tiny\nscenario: {root}/scenarios/flat_tripod.yaml\nseeds: 1\ndistance: 0.5\n"
                "duration: 6.0\ngrid:\n  speed: [0.3]\n")
    for cmd, runnable in sorted(commands(docs), key=lambda c: order(c[0])):
        words = cmd.split()[1:]
        if not words or not re.fullmatch(r"[a-z]+(-[a-z]+)*", words[0]):
            problems.append(f"'{cmd}': no subcommand")
            continue
        found, exists = command_problems(leggo, root, cmd)
        problems += [f"'{cmd}': {p}" for p in found]
        if not exists:
            continue
        checked += 1
        if not runnable:
            continue
        variant, why = short_variant(words, work, root)
        if variant is None:
            print(f"not run: '{cmd}': {why}")
            continue
        argv, wanted, says = variant
        argv = [leggo if a == "LEGGO" else a for a in argv]
        if argv[0] != "xvfb-run":
            argv = [leggo] + argv
        try:
            p = subprocess.run(argv, capture_output=True, text=True, timeout=600, cwd=work)
        except subprocess.TimeoutExpired:
            problems.append(f"'{cmd}': ran past 600 s as `{' '.join(argv)}`")
            continue
        ran += 1
        out = p.stdout + p.stderr
        shown = " ".join(a.replace(work, "$WORK").replace(root, "$REPO") for a in argv)
        if p.returncode not in wanted or (says and says not in out):
            problems.append(f"'{cmd}': `{shown}` exited {p.returncode} (wanted {wanted}): {out[-300:]}")
        elif words[0] == "sim-driver" and p.returncode == 4 and "RouDi is not running" not in out:
            problems.append(f"'{cmd}': `{shown}` exited 4 without saying RouDi is missing: {out[-300:]}")
        else:
            print(f"ran: `{shown}`: exit {p.returncode}")
    shutil.rmtree(work, ignore_errors=True)
    for p in problems:
        print("FAIL:", p)
    print(f"{checked} commands of {len(docs)} documents checked against `--help`, {ran} run; {len(problems)} problems")
    sys.exit(1 if problems or checked < 10 or ran < 8 else 0)


if __name__ == "__main__":
    main()
