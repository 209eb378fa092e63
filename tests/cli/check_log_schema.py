#!/usr/bin/python3
"""Check a run's log.csv header against the column line documented in the
README's `log.csv` section (an independent statement of the schema: the
test fails if either the code or the documentation changes alone).

usage: check_log_schema.py README.md log.csv
"""
import itertools
import re
import sys

LEGS = ["FL", "ML", "RL", "FR", "MR", "RR"]
JOINTS = [f"{leg}_{j}" for leg in LEGS for j in ("coxa", "femur", "tibia")]


def documented(readme):
    text = open(readme, encoding="utf-8").read()
    section = text.split("### `log.csv`", 1)[1]
    block = re.search(r"```\n(.*?)\n```", section, re.S)
    if not block:
        sys.exit("README: no column line in the log.csv section")
    return block.group(1).split()


def expand(token):
    # A leading L_ or J_ runs over legs or joints; each {a,b} group in place.
    heads = [""]
    if token.startswith("L_"):
        heads, token = [leg + "_" for leg in LEGS], token[2:]
    elif token.startswith("J_"):
        heads, token = [j + "_" for j in JOINTS], token[2:]
    parts = re.split(r"(\{[^}]*\})", token)
    choices = [p[1:-1].split(",") if p.startswith("{") else [p] for p in parts]
    return [h + "".join(c) for h in heads for c in itertools.product(*choices)]


def main():
    readme, log = sys.argv[1], sys.argv[2]
    expected = [c for token in documented(readme) for c in expand(token)]
    with open(log, encoding="utf-8") as f:
        actual = f.readline().strip().split(",")
    if actual != expected:
        for i, (a, e) in enumerate(itertools.zip_longest(actual, expected)):
            if a != e:
                sys.exit(f"column {i}: log.csv has {a!r}, README documents {e!r} "
                         f"({len(actual)} columns vs {len(expected)})")
    print(f"log.csv header matches the README's {len(expected)} documented columns")


if __name__ == "__main__":
    main()
