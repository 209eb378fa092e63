#!/usr/bin/python3
"""The README's `leggo` commands against the binary: each one's subcommand
exists, every option it names is one the subcommand takes (from its own
--help), every input file it names (a .yaml or .py path in the repository)
exists, and the commands of its code blocks without placeholders that
finish in seconds run and exit 0 (the ones in running text may name an
option alone: they are checked, not run). Placeholders (SCENARIO, FILE, N, ...) are upper case, as the
README writes them.

Usage: check_readme_commands.py LEGGO README REPO_ROOT
"""
import re
import subprocess
import sys

# Placeholder-free commands quick enough to run here (the rest are run by
# their own CLI tests: run, report, suite, campaign, serve, view).
QUICK = ("model", "bench")


def commands(readme):
    """(command, runnable): code-block lines are whole commands, prose spans mentions."""
    text = open(readme).read()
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


def main():
    leggo, readme, root = sys.argv[1:4]
    problems = []
    checked = ran = 0
    for cmd, runnable in commands(readme):
        words = cmd.split()[1:]
        if not words or not re.fullmatch(r"[a-z]+(-[a-z]+)*", words[0]):
            problems.append(f"'{cmd}': no subcommand")
            continue
        sub = words[:2] if words[0] == "bench" and len(words) > 1 and re.fullmatch(r"[a-z]+", words[1]) else words[:1]
        rc, text = help_text(leggo, sub)
        if rc != 0:
            problems.append(f"'{cmd}': `leggo {' '.join(sub)} --help` exited {rc}")
            continue
        for option in re.findall(r"--[a-z][a-z-]*", cmd):
            if option != "--help" and not re.search(re.escape(option) + r"\b", text):
                problems.append(f"'{cmd}': `leggo {' '.join(sub)}` has no option {option}")
        for path in re.findall(r"(?<![\w~/.])((?:[\w.-]+/)+[\w.-]+\.(?:yaml|py))\b", cmd):
            if not (root and __import__("os").path.exists(__import__("os").path.join(root, path))):
                problems.append(f"'{cmd}': no file {path} in the repository")
        checked += 1
        placeholder = re.search(r"\b[A-Z][A-Z_.]*\b|\[|\||/--", " ".join(words))
        if runnable and words[0] in QUICK and not placeholder:
            p = subprocess.run([leggo, *words], capture_output=True, text=True, timeout=120, cwd=root)
            ran += 1
            if p.returncode != 0:
                problems.append(f"'{cmd}': exited {p.returncode}: {(p.stdout + p.stderr)[-300:]}")
    for p in problems:
        print("README:", p)
    print(f"{checked} README commands checked against `--help`, {ran} run; {len(problems)} problems")
    sys.exit(1 if problems or checked < 10 else 0)


if __name__ == "__main__":
    main()
