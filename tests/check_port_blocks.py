#!/usr/bin/env python3
"""Checks the test suite's port table (tests/port_blocks.cmake) against the test files.

usage: check_port_blocks.py TABLE TESTS_DIR [--table-only] [--only FILE]

Fails (exit 1, naming file, line and port) when two blocks overlap, when a test file uses a
number in 20000-39999 outside its own blocks, or uses one without owning a block. Numbers that
are no ports are listed in the table with garcia_not_a_port. --table-only checks the table
alone; --only FILE scans one test file (relative to TESTS_DIR).
"""
import os
import re
import sys

LOW, HIGH = 20000, 39999  # the range the suite's ports come from
SOURCES = re.compile(r"\.(cc|h|py|sh)$")
NUMBER = re.compile(r"(?<![\w.])([23]\d{4})(?![\w.])")


def read_table(path):
    """(blocks, not_ports): [(owner, first, last, line)], {(file, number)}."""
    blocks, not_ports = [], set()
    for n, line in enumerate(open(path), 1):
        line = line.split("#", 1)[0]
        m = re.match(r"\s*garcia_port_block\(\s*(\S+)\s+(\d+)\s+(\d+)\s*\)", line)
        if m:
            blocks.append((m.group(1), int(m.group(2)), int(m.group(3)), n))
        m = re.match(r"\s*garcia_not_a_port\(\s*(\S+)\s+(\d+)\s", line)
        if m:
            not_ports.add((m.group(1), int(m.group(2))))
    return blocks, not_ports


def overlaps(blocks):
    out = []
    for i, (a, af, al, an) in enumerate(blocks):
        if af > al:
            out.append(f"line {an}: {a}: {af}-{al} is empty")
        for b, bf, bl, bn in blocks[:i]:
            if not (al < bf or af > bl):
                out.append(f"line {an}: ports {af}-{al} of {a} overlap {bf}-{bl} of {b} "
                           f"(line {bn}); give one of them a free block")
    return out


def scan(tests_dir, rel, blocks, not_ports):
    mine = [(f, l) for o, f, l, _ in blocks
            if o == rel or (o.endswith("/") and rel.startswith(o))]
    out = []
    with open(os.path.join(tests_dir, rel), errors="replace") as f:
        for n, line in enumerate(f, 1):
            for m in NUMBER.finditer(line):
                port = int(m.group(1))
                if not LOW <= port <= HIGH or (rel, port) in not_ports:
                    continue
                if not mine:
                    out.append(f"{rel}:{n}: port {port}, but {rel} owns no block in the table")
                elif not any(f <= port <= l for f, l in mine):
                    spans = ", ".join(f"{f}-{l}" for f, l in mine)
                    out.append(f"{rel}:{n}: port {port} is outside its block {spans}")
    return out


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    table, tests_dir = argv[1], argv[2]
    only = argv[argv.index("--only") + 1] if "--only" in argv else None
    blocks, not_ports = read_table(table)
    problems = overlaps(blocks)
    if "--table-only" not in argv:
        files = [only] if only else sorted(
            os.path.relpath(os.path.join(root, f), tests_dir)
            for root, _, names in os.walk(tests_dir) for f in names
            if SOURCES.search(f) and f != "check_port_blocks.py")
        for rel in files:
            problems += scan(tests_dir, rel, blocks, not_ports)
    for p in problems:
        print(f"port_blocks: {p}", file=sys.stderr)
    if not problems:
        print(f"port_blocks: {len(blocks)} blocks, no overlap, every port in its block")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
