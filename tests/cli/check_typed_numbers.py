#!/usr/bin/python3
"""Numbers typed into the prose of README.md, docs/guide and docs/design
that nothing generated backs: a number counts as backed when it appears on
a results page (docs/results, written by the command that measured it), in
the generated reference (docs/reference, checked against the loaders) or in
a configuration file (each number there has its unit and source), or when
it is a single digit; numbers inside code (`…` and fenced blocks: commands,
keys, file names) and link targets are not prose. The match is by value, so
a typed figure that happens to equal a backed one passes: this finds typed
figures, it does not prove a backed one right.

The design notes still carry the development runs they were written from.
Until they are rewritten as reasoning that links results, the test is a
ratchet: each document may hold at most its count in
tests/cli/typed_numbers_baseline.json, and fails when it holds more (a newly
typed figure: put it on a results page instead). `--update` rewrites the
baseline from the documents as they are, for a change that removes some.

Usage: check_typed_numbers.py REPO_ROOT [--update]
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
    return re.sub(r"\]\([^)]*\)", "]", text)


def main():
    root = sys.argv[1]
    update = "--update" in sys.argv[2:]
    backed = set()
    for pattern in ("docs/results/*.md", "docs/reference/*.md", "config/**/*.yaml"):
        for path in glob.glob(os.path.join(root, pattern), recursive=True):
            backed |= values(open(path, encoding="utf-8").read())
    docs = ["README.md"] + sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs/guide/*.md"))) \
        + sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs/design/*.md")))
    counts, examples = {}, {}
    for doc in docs:
        typed = [n for n in NUMBER.findall(prose(open(os.path.join(root, doc), encoding="utf-8").read()))
                 if n.replace("−", "-").lstrip("-") not in backed and not re.fullmatch(r"\d", n)]
        counts[doc] = len(typed)
        examples[doc] = typed[:5]
    baseline_path = os.path.join(root, "tests", "cli", "typed_numbers_baseline.json")
    if update:
        with open(baseline_path, "w") as f:
            json.dump(counts, f, indent=1, sort_keys=True)
            f.write("\n")
        print(f"baseline written: {sum(counts.values())} typed numbers in {len(counts)} documents")
        return 0
    baseline = json.load(open(baseline_path))
    problems = []
    for doc, n in counts.items():
        allowed = baseline.get(doc, 0)
        if n > allowed:
            problems.append(f"{doc}: {n} typed numbers, {allowed} allowed (e.g. {', '.join(examples[doc])}): "
                            "put measured figures on a results page (docs/results) and link it")
    for p in problems:
        print("FAIL:", p)
    total, allowed_total = sum(counts.values()), sum(baseline.values())
    print(f"{total} typed numbers in {len(docs)} documents (the baseline allows {allowed_total}); "
          f"{len(problems)} documents over their baseline")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
