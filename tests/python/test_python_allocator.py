"""Allocators written in Python: register_allocator(name, f) drives real robots to their targets
(every robot calls f, one at a time), and an exception or a wrong answer in f ends that robot's
round with a recorded error naming it, without crashing or hanging the process.
Ports 26110-26119."""

import threading
import time

import numpy as np
import pytest

import garcia_arena as ga
from conftest import scenario_path, with_ports

PORT = 26110


def nearest_first(costs):
    """Greedy: repeatedly give the cheapest remaining (robot, target) pair."""
    n, m = costs.shape
    out = [-1] * n
    c = costs.astype(float).copy()
    for _ in range(min(n, m)):
        i, j = np.unravel_index(np.argmin(c), c.shape)
        out[i] = int(j)
        c[i, :] = np.inf
        c[:, j] = np.inf
    return out


def episode(allocator, port):
    s = with_ports(ga.load_scenario(scenario_path("thesis-figure-24.json")), port)
    s["allocator"]["name"] = allocator
    return ga.run(s)


def test_a_python_allocator_drives_real_robots_to_their_targets():
    calls = []
    inside = threading.Lock()
    overlaps = []

    def f(costs):
        # One robot at a time, even while f itself lets the GIL go (time.sleep).
        if not inside.acquire(blocking=False):
            overlaps.append(threading.get_ident())
            return nearest_first(costs)
        try:
            calls.append((threading.get_ident(), costs.copy()))
            time.sleep(0.02)
            return np.array(nearest_first(costs), dtype=np.int64)  # NumPy integers are fine
        finally:
            inside.release()

    ga.register_allocator("py-nearest-first", f, "greedy, in Python")
    try:
        assert any(a["name"] == "py-nearest-first" and a["source"] == "in-process"
                   for a in ga.list_allocators())
        run = episode("py-nearest-first", PORT)
    finally:
        assert ga.unregister_allocator("py-nearest-first")
    r = run.result
    assert run.outcome == "completed", run.summary
    assert r["scenario"]["allocator"]["name"] == "py-nearest-first"
    assert r["agreement"] is True and r["valid"] is True
    assert r["reached"] == {"robots": 3, "of": 3}
    # Every robot called f on the whole team's matrix, from its own thread, never two at once.
    assert overlaps == []
    assert len(calls) == 3 and len({tid for tid, _ in calls}) == 3
    for _, costs in calls:
        assert costs.shape == (3, 4) and costs.dtype == np.float64
    # Matrix rows are the robots in address order: robot i (127.0.0.10 + i) is row i.
    expected = nearest_first(calls[0][1])
    assert [a["target"] for a in r["assignment"]] == expected
    reach = r["scenario"]["reach_radius_m"]
    for robot in r["robots"]:
        assert robot["target"] == expected[robot["index"]]
        assert robot["reached"] is True
        assert robot["distance_to_target_m"] <= reach
        last = run.trajectories[run.trajectories[:, 1] == robot["index"]][-1]
        pose = robot["final_pose"]
        assert np.hypot(last[2] - pose["x"], last[3] - pose["y"]) < 0.01


def raises_value_error(costs):
    raise ValueError("no plan today")


@pytest.mark.parametrize(
    "f, message",
    [
        (raises_value_error, "python allocator 'py-bad' raised ValueError: no plan today"),
        (lambda c: [0, 1], "python allocator 'py-bad' returned 2 entries for 3 robots"),
        (lambda c: [0, 1, 4], "python allocator 'py-bad' gave robot 2 target 4, outside -1..3"),
        (lambda c: [2, 1, 2], "python allocator 'py-bad' gave target 2 to robots 0 and 2"),
        (lambda c: [0, 1.5, 2], "python allocator 'py-bad' returned a float for robot 1"),
        (lambda c: None, "python allocator 'py-bad' returned a NoneType, not a sequence"),
    ],
    ids=["exception", "wrong-length", "out-of-range", "duplicate", "float", "none"],
)
def test_a_failing_python_allocator_ends_the_round_with_a_recorded_error(f, message):
    ga.register_allocator("py-bad", f)
    try:
        run = episode("py-bad", PORT + 2)
    finally:
        ga.unregister_allocator("py-bad")
    assert run.outcome == "no_decision", run.summary
    assert run.exit_code == 6
    for robot in run.result["robots"]:
        assert robot["decision_outcome"] == "failed"
        assert robot["decision_detail"].startswith(message), robot["decision_detail"]
    # The process goes on: the next episode, with a good allocator, completes.
    ga.register_allocator("py-good", nearest_first)
    try:
        assert episode("py-good", PORT + 4).outcome == "completed"
    finally:
        ga.unregister_allocator("py-good")


def test_allocate_runs_a_python_allocator_and_registration_is_checked():
    ga.register_allocator("py-first", nearest_first)
    try:
        m = np.array([[1.0, 5.0], [2.0, 1.5], [9.0, 9.0]])
        got = ga.allocate("py-first", m, tiebreak=False)
        assert got["assignment"] == [0, 1, -1] and got["valid"] is True
        assert got["cost"] == pytest.approx(2.5)
        with pytest.raises(ValueError, match="already registered"):
            ga.register_allocator("py-first", nearest_first)
    finally:
        ga.unregister_allocator("py-first")
    with pytest.raises(ValueError, match="'hungarian' is a built-in allocator"):
        ga.register_allocator("hungarian", nearest_first)
    with pytest.raises(TypeError, match="must be callable"):
        ga.register_allocator("py-x", 42)
    assert not ga.unregister_allocator("py-never")
    ga.register_allocator("py-p", nearest_first)
    try:
        with pytest.raises(ValueError, match="python allocator 'py-p' takes no parameters"):
            ga.allocate("py-p", np.ones((2, 2)), params={"beta": "1"})
    finally:
        ga.unregister_allocator("py-p")
