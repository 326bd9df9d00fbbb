"""examples/python/compare_allocators.py runs its sweep and prints one table row per allocator
with the episodes it ran. Ports 26130-26199."""

import os
import subprocess
import sys

SCRIPT = os.path.join(os.environ.get("GARCIA_SOURCE_DIR", ""), "examples", "python",
                      "compare_allocators.py")


def test_compare_allocators_prints_a_row_per_allocator(tmp_path):
    p = subprocess.run([sys.executable, SCRIPT, "--seeds", "2", "--base-port", "26130", "--out",
                        str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0] == "open-6x6, 3 robots, 4 targets, seeds 1..2"
    assert lines[1].split()[:3] == ["allocator", "episodes", "completed"]
    table = {line.split()[0]: line.split()[1:] for line in lines[3:]}
    assert set(table) == {"hungarian", "py-nearest-first"}
    for name, cells in table.items():
        episodes, completed, reached, gap = int(cells[0]), int(cells[1]), float(cells[2]), float(
            cells[3])
        assert episodes == 2 and 0 <= completed <= 2 and 0 <= reached <= 100
        assert gap >= -1e-9
        # Every episode wrote its result directory.
        for seed in (1, 2):
            assert (tmp_path / f"{name}-seed{seed}" / "result.json").is_file()
    assert float(table["hungarian"][3]) <= float(table["py-nearest-first"][3]) + 1e-9
