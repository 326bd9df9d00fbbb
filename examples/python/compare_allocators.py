#!/usr/bin/env python3
"""A small allocator sweep from Python, then a comparison table.

Two allocators (by default the built-in `hungarian` and `py-nearest-first`, a greedy allocator
written below in Python and registered with garcia_arena.register_allocator) each run the same
episodes: on a generated open arena, robots and targets on random cells drawn from each seed.

    PYTHONPATH=build/python python3 examples/python/compare_allocators.py --seeds 5

Episode k listens on UDP port base+2k and TCP port base+2k+1 (--base-port), so no two episodes
of the sweep share a port; with --out DIR each episode also writes its result directory
DIR/<allocator>-seed<seed>/ as `arena run --out` does.
"""

import argparse
import os
import random
import statistics
import sys

import numpy as np

import garcia_arena as ga


def nearest_first(costs):
    """Greedy: give the cheapest remaining (robot, target) pair, until robots or targets run out."""
    c = np.array(costs, dtype=float)
    out = [-1] * c.shape[0]
    for _ in range(min(c.shape)):
        i, j = np.unravel_index(np.argmin(c), c.shape)
        out[i] = int(j)
        c[i, :] = np.inf
        c[:, j] = np.inf
    return out


def scenario(arena, rows, cols, robots, targets, seed):
    """The default scenario on `arena` with robots and targets on distinct random cells."""
    rng = random.Random(seed)
    cells = rng.sample([(r, c) for r in range(rows) for c in range(cols)], robots + targets)
    s = ga.default_scenario()
    s["name"] = f"{arena}-seed{seed}"
    s["arena"] = arena
    s["seed"] = seed
    s["robots"] = [{"row": r, "col": c, "facing": "N"} for r, c in cells[:robots]]
    s["targets"] = [{"row": r, "col": c} for r, c in cells[robots:]]
    return s


def mean(values):
    return statistics.fmean(values) if values else float("nan")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--allocators", nargs="+", default=["hungarian", "py-nearest-first"])
    p.add_argument("--seeds", type=int, default=5, help="seeds 1..N per allocator")
    p.add_argument("--rows", type=int, default=6, help="arena open-RxC: rows")
    p.add_argument("--cols", type=int, default=6, help="arena open-RxC: columns")
    p.add_argument("--robots", type=int, default=3)
    p.add_argument("--targets", type=int, default=4)
    p.add_argument("--base-port", type=int, default=31000)
    p.add_argument("--out", help="write each episode's result directory under here")
    a = p.parse_args()

    ga.set_log_level("warn")
    ga.register_allocator("py-nearest-first", nearest_first, "greedy nearest pair first (Python)")
    arena = f"open-{a.rows}x{a.cols}"
    rows = []  # one per episode
    k = 0
    for allocator in a.allocators:
        for seed in range(1, a.seeds + 1):
            s = scenario(arena, a.rows, a.cols, a.robots, a.targets, seed)
            s["allocator"]["name"] = allocator
            s["network"]["udp_port"] = a.base_port + 2 * k
            s["network"]["tcp_port"] = a.base_port + 2 * k + 1
            k += 1
            out = os.path.join(a.out, f"{allocator}-seed{seed}") if a.out else None
            r = ga.run(s, out=out).result
            rows.append({
                "allocator": allocator,
                "completed": r["outcome"] == "completed",
                "reached": r["reached"]["robots"],
                "of": r["reached"]["of"],
                "gap": r["cost"]["gap_m"],
                "decision": r["decision"]["sim_time_s"],
                "messages": r["messages"]["total"],
                "wall": r["wall_time_s"],
            })
            print(f"{allocator} seed {seed}: {r['outcome']}", file=sys.stderr)

    head = (f"{'allocator':<20} {'episodes':>8} {'completed':>9} {'reached %':>9} "
            f"{'cost gap m':>10} {'decision s':>10} {'messages':>9} {'wall s':>7}")
    print(f"{arena}, {a.robots} robots, {a.targets} targets, seeds 1..{a.seeds}")
    print(head)
    print("-" * len(head))
    for allocator in a.allocators:
        mine = [x for x in rows if x["allocator"] == allocator]
        reached = 100.0 * sum(x["reached"] for x in mine) / max(1, sum(x["of"] for x in mine))
        gaps = [x["gap"] for x in mine if x["gap"] is not None]
        print(f"{allocator:<20} {len(mine):>8} {sum(x['completed'] for x in mine):>9} "
              f"{reached:>9.1f} {mean(gaps):>10.3f} {mean([x['decision'] for x in mine]):>10.3f} "
              f"{mean([x['messages'] for x in mine]):>9.1f} {mean([x['wall'] for x in mine]):>7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
