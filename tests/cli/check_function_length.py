#!/usr/bin/python3
"""No function in src/, include/, apps/ or examples/ is longer than 80 lines
(from its opening brace to its closing one, comments and blank lines
included: what a reader scrolls through). Functions are found by brace
matching on the sources with comments and string literals blanked: a brace
at namespace or class scope whose text before it ends like a signature
(`)`, `) const`, `) override`, an initialiser list) opens a function; lambdas
and blocks inside count towards the function around them.

Usage: check_function_length.py REPO_ROOT [LIMIT]
"""
import os
import re
import sys

SCOPE = re.compile(r"\b(namespace|class|struct|union|enum)\b[^;(){}]*$|extern\s+\"C\"\s*$")
SIGNATURE = re.compile(r"\)\s*(const|noexcept|override|final|mutable|&|&&|->\s*[\w:<>,\s*&]+|\s)*$|"
                       r"\)\s*:\s*.*$", re.S)
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|return|sizeof)\s*(\(.*)?$", re.S)


def blank(text):
    """Comments and literals replaced by spaces, newlines kept (line numbers hold)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i)); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j])); i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j])); i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c); i = j + 1
        else:
            out.append(c); i += 1
    return "".join(out)


def functions(text):
    """(brace line, closing line, signature line) of each function body."""
    code = blank(text)
    code = re.sub(r"^[ \t]*#.*$", lambda m: " " * len(m.group(0)), code, flags=re.M)
    stack, start, found = [], 0, []  # stack: (kind, brace line, signature line)
    for i, c in enumerate(code):
        if c in ";{}":
            head = code[start:i]
            if c == "{":
                text_before = " ".join(head.split())
                outer_scopes = all(k == "scope" for k, _, _ in stack)
                if SCOPE.search(text_before) and outer_scopes:
                    kind = "scope"
                elif outer_scopes and SIGNATURE.search(text_before) and not CONTROL.search(text_before) \
                        and not text_before.endswith("= {"):
                    kind = "function"
                else:
                    kind = "block"
                lead = len(head) - len(head.lstrip())  # the signature's first line, not the brace's
                stack.append((kind, code.count("\n", 0, i) + 1, code.count("\n", 0, start + lead) + 1))
            elif c == "}" and stack:
                kind, line, signature = stack.pop()
                if kind == "function":
                    found.append((line, code.count("\n", 0, i) + 1, signature))
            start = i + 1
    return found


def main():
    root = sys.argv[1]
    limit = int(sys.argv[2]) if len(sys.argv) > 2 else 80
    problems, count = [], 0
    for top in ("src", "include", "apps", "examples"):
        for base, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if not name.endswith((".cpp", ".hpp")):
                    continue
                path = os.path.join(base, name)
                text = open(path, encoding="utf-8").read()
                for first, last, at in functions(text):
                    count += 1
                    length = last - first + 1
                    if length > limit:
                        signature = text.splitlines()[at - 1].strip()
                        problems.append(f"{os.path.relpath(path, root)}:{at}: {length} lines: {signature[:90]}")
    for p in sorted(problems):
        print("FAIL:", p)
    print(f"{count} functions checked, {len(problems)} over {limit} lines")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
