#!/usr/bin/python3
"""Numbers typed into the prose of README.md, docs/guide and docs/design
that nothing generated or checked backs. A number counts as backed when it
appears on a results page (docs/results, written by the command that
measured it), in the generated reference (docs/reference, checked against
the loaders and `leggo model`), in a configuration or scenario file (each
number there has its unit and source), or in
tests/cli/typed_numbers_checked.yaml with the test that holds it (the named
file must exist and contain the number); or when it is a single digit.
Not prose: code (`…` and fenced blocks: commands, keys, file names), link
targets, IP addresses, issue numbers (#779) and a citation's year
("(IJRR 2020)"). The match is by value, so a typed figure that happens to
equal a backed one passes: this finds typed figures, it does not prove a
backed one right.

Every document must hold none; tests/cli/typed_numbers_baseline.json, the
ratchet the design notes were held to while they were rewritten, is gone.

Usage: check_typed_numbers.py REPO_ROOT
"""
import glob
import json
import os
import re
import sys

NUMBER = re.compile(r"(?<![\w.])[−-]?\d+(?:\.\d+)?(?!\w)")


def values(text):
    return {n.replace("−", "-").lstrip("-") for n in NUMBER.findall(text)}


def prose(text):
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    text = re.sub(r"\]\([^)]*\)", "]", text)
    text = re.sub(r"\b\d{1,3}(?:\.\d{1,3}){3}\b", "", text)   # an IP address
    text = re.sub(r"#\d+", "", text)                           # an issue number
    return re.sub(r"\(([A-Z][\w.&\- ]*?) (?:19|20)\d\d\)", r"(\1)", text)  # (IJRR 2020), (Hartley et al. 2020)


def checked_numbers(root):
    """The numbers typed_numbers_checked.yaml vouches for, each verified in the file that holds it."""
    import yaml
    path = os.path.join(root, "tests", "cli", "typed_numbers_checked.yaml")
    numbers, problems = set(), []
    for entry in yaml.safe_load(open(path, encoding="utf-8")) or []:
        number, by = str(entry["number"]), entry["by"]
        target = os.path.join(root, by)
        if not os.path.isfile(target):
            problems.append(f"typed_numbers_checked.yaml: {number}: {by} does not exist")
        elif number not in values(open(target, encoding="utf-8").read()):
            problems.append(f"typed_numbers_checked.yaml: {number}: {by} does not hold it")
        else:
            numbers.add(number)
    return numbers, problems


def main():
    root = sys.argv[1]
    backed = set()
    for pattern in ("docs/results/*.md", "docs/reference/*.md", "config/**/*.yaml", "scenarios/**/*.yaml"):
        for path in glob.glob(os.path.join(root, pattern), recursive=True):
            backed |= values(open(path, encoding="utf-8").read())
    checked, problems = checked_numbers(root)
    backed |= checked
    docs = ["README.md"] + sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs/guide/*.md"))) \
        + sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs/design/*.md")))
    total = 0
    for doc in docs:
        for i, line in enumerate(prose(open(os.path.join(root, doc), encoding="utf-8").read()).splitlines(), 1):
            typed = [n for n in NUMBER.findall(line)
                     if n.replace("−", "-").lstrip("-") not in backed and not re.fullmatch(r"\d", n)]
            total += len(typed)
            if typed:
                problems.append(f"{doc}: {', '.join(typed)} in \"{line.strip()[:100]}\": put the measured figure "
                                "on a results page (docs/results) and link it, or name the test that checks it "
                                "in tests/cli/typed_numbers_checked.yaml")
    for p in problems:
        print("FAIL:", p)
    print(f"{total} typed numbers in {len(docs)} documents")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
