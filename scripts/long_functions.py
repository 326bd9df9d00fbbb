#!/usr/bin/env python3
"""List the functions of the C++ sources longer than a limit (default 100 lines).

A function is a definition that starts at the left margin of a .cc or .h file (a free function,
a member defined out of class, a function template) and runs to its matching closing brace at
the left margin; its length counts every line from the first line of its signature to that
brace, comments and blank lines included. Bodies defined inside a class and lambdas count
toward what encloses them. Exit status 1 when any function is over the limit.

    python3 scripts/long_functions.py [--limit 100] [--exclude src/agents] [DIR ...]  # default: src
"""
import argparse
import pathlib
import re
import sys

# A line that may begin a definition: at the margin, not a comment, preprocessor line, label,
# namespace, class or a closing brace.
START = re.compile(r"^(?![\s#/}]|namespace\b|class\b|struct\b|enum\b|union\b|using\b|extern\b"
                   r"|public:|private:|protected:|typedef\b|static_assert\b)\S")


def strip_strings(line):
    """The line without string and character literals and // comments (braces in them do not
    count)."""
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def functions(path):
    """(name, first line, length) of each definition at the margin of `path`."""
    lines = path.read_text(errors="replace").splitlines()
    out = []
    i = 0
    while i < len(lines):
        if not START.match(lines[i]) or "(" not in lines[i] and not lines[i].rstrip().endswith(","):
            i += 1
            continue
        # The signature runs until a line that opens the body, or ends with ';' (a declaration).
        j = i
        while j < len(lines):
            code = strip_strings(lines[j]).rstrip()
            if "{" in code or code.endswith(";"):
                break
            j += 1
        if j >= len(lines) or "{" not in strip_strings(lines[j]) or "(" not in " ".join(lines[i:j + 1]):
            i = j + 1
            continue
        depth = 0
        k = j
        while k < len(lines):
            code = strip_strings(lines[k])
            depth += code.count("{") - code.count("}")
            if depth <= 0 and k >= j and "}" in code or depth <= 0 and code.count("{") and \
                    code.rstrip().endswith("}"):
                break
            k += 1
        name = re.sub(r"\s+", " ", " ".join(lines[i:j + 1]).split("(")[0]).strip()
        out.append((name.split(" ")[-1], i + 1, k - i + 1))
        i = k + 1
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="*", default=["src"])
    parser.add_argument("--limit", type=int, default=100)
    parser.add_argument("--exclude", action="append", default=[],
                        help="a directory to leave out (repeat)")
    parser.add_argument("--top", type=int, default=0, help="also print the N longest")
    a = parser.parse_args()
    found = []
    for d in a.dirs:
        for p in sorted(pathlib.Path(d).rglob("*")):
            if p.suffix not in (".cc", ".h", ".cpp") or any(
                    str(p).startswith(e.rstrip("/") + "/") for e in a.exclude):
                continue
            for name, line, length in functions(p):
                found.append((length, f"{p}:{line}", name))
    found.sort(reverse=True)
    over = [f for f in found if f[0] > a.limit]
    for length, where, name in over:
        print(f"{length:5d}  {where}  {name}")
    if a.top:
        print(f"-- the {a.top} longest:")
        for length, where, name in found[:a.top]:
            print(f"{length:5d}  {where}  {name}")
    print(f"{len(over)} function(s) over {a.limit} lines", file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
