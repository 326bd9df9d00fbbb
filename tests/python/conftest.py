"""Shared helpers of the Python package's tests (run by ctest: tests/python/CMakeLists.txt).

ctest sets GARCIA_ARENA (the arena binary), GARCIA_SOURCE_DIR and PYTHONPATH (the build tree's
python/ directory). Each test file has its own block of ports (see CMakeLists.txt), so ctest -j
runs the files side by side.
"""

import os
import subprocess

import pytest

ARENA = os.environ.get("GARCIA_ARENA", "")
SOURCE_DIR = os.environ.get("GARCIA_SOURCE_DIR", "")


def scenario_path(name):
    """A shipped scenario file (scenarios/<name>)."""
    return os.path.join(SOURCE_DIR, "scenarios", name)


def with_ports(scenario, udp_port):
    """The scenario dict on UDP port `udp_port` and TCP port `udp_port + 1`."""
    scenario["network"]["udp_port"] = udp_port
    scenario["network"]["tcp_port"] = udp_port + 1
    return scenario


def arena(*args, cwd=None):
    """Runs the arena binary; returns (exit status, stdout, stderr)."""
    p = subprocess.run([ARENA, *args], cwd=cwd, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def cli_error(stderr):
    """The message the command line printed: its `arena: error: <message>` line (a bad scenario
    or option, exit 1), else its `arena: <message>` line (a command's own error, e.g. exit 2)."""
    lines = stderr.splitlines()
    for prefix in ("arena: error: ", "arena: "):
        for line in lines:
            if line.startswith(prefix):
                return line[len(prefix):]
    pytest.fail("no 'arena:' line in:\n" + stderr)


@pytest.fixture(autouse=True, scope="session")
def _environment():
    assert ARENA and os.access(ARENA, os.X_OK), "GARCIA_ARENA must name the arena binary"
    assert SOURCE_DIR and os.path.isdir(SOURCE_DIR), "GARCIA_SOURCE_DIR must name the source tree"
    import garcia_arena

    garcia_arena.set_log_level("warn")
