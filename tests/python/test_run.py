"""run(): a Python episode equals the command line's on the same scenario and seed (wall-clock
fields aside), its trajectories array matches trajectories.csv, out=None writes nothing.
Ports 26100-26109."""

import json
import os

import numpy as np

import garcia_arena as ga
from conftest import arena, scenario_path, with_ports

PORT = 26100


def test_python_episode_equals_the_cli_on_the_same_scenario_and_seed(tmp_path):
    path = scenario_path("thesis-figure-24.json")
    cli_out = tmp_path / "cli"
    code, _, err = arena("run", path, "--seed", "3", "--out", str(cli_out), "--udp-port",
                         str(PORT), "--tcp-port", str(PORT + 1), "--quiet")
    assert code == 0, err
    cli = json.loads((cli_out / "result.json").read_text())

    s = with_ports(ga.load_scenario(path), PORT)
    s["seed"] = 3
    py_out = tmp_path / "py"
    run = ga.run(s, out=str(py_out))
    written = json.loads((py_out / "result.json").read_text())

    assert run.outcome == "completed" and run.exit_code == 0
    assert run.result == written  # .result is result.json
    assert ga.without_run_dependent(run.result) == ga.without_run_dependent(cli)
    assert run.result["scenario"]["outputs"]["dir"] == str(py_out)
    assert run.out == str(py_out)
    for name in ("trajectories.csv", "messages.jsonl", "paths.png"):
        assert (py_out / name).stat().st_size > 0, name
    assert run.summary.startswith("completed: 3 robots, 4 targets, reached 3 of 3")


def test_trajectories_array_is_trajectories_csv(tmp_path):
    s = with_ports(ga.load_scenario(scenario_path("thesis-figure-24.json")), PORT + 2)
    run = ga.run(s, out=str(tmp_path))
    assert ga.TRAJECTORY_COLUMNS == ("t", "robot", "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw")
    header = (tmp_path / "trajectories.csv").read_text().splitlines()[0]
    assert header == ",".join(ga.TRAJECTORY_COLUMNS)
    csv = np.loadtxt(tmp_path / "trajectories.csv", delimiter=",", skiprows=1)
    t = run.trajectories
    assert t.dtype == np.float64 and t.shape == csv.shape and t.shape[1] == 8
    assert np.allclose(t, csv, atol=1e-4)  # the file rounds to 4-5 decimals
    # Every robot is sampled, and its last sample is its final ground-truth pose.
    assert sorted(set(t[:, 1].astype(int))) == [0, 1, 2]
    for robot in run.result["robots"]:
        mine = t[t[:, 1] == robot["index"]]
        assert np.all(np.diff(mine[:, 0]) > 0)
        final = robot["final_pose"]
        assert np.allclose(mine[-1, 2:4], [final["x"], final["y"]], atol=0.01)  # stopped at the end


def test_run_without_out_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    s = with_ports(ga.default_scenario(), PORT + 4)
    run = ga.run(s)
    assert run.outcome == "completed", run.summary
    assert run.out is None
    assert os.listdir(tmp_path) == []
    assert run.result["scenario"]["outputs"]["messages"] is False
    assert run.result["messages"]["total"] > 0  # counted all the same
    assert run.trajectories.shape[0] > 0


def test_load_scenario_gives_the_full_form_and_check_scenario_keeps_it():
    s = ga.load_scenario(scenario_path("thesis-figure-24.json"))
    schema = json.load(open(os.path.join(os.environ["GARCIA_SOURCE_DIR"], "schemas",
                                         "scenario.schema.json")))
    # every field written out, but the mission block, events, physics tiles and the radio: written only
    # when a scenario sets them (a one-shot, one-model scenario keeps its form)
    assert set(s) == set(schema["properties"]) - {"mission", "events", "physics", "radio"}
    tiled = dict(s, physics={"tiles": "2x2", "threads": 2})
    assert ga.check_scenario(tiled)["physics"] == {"tiles": "2x2", "threads": 2}
    m = ga.load_scenario(scenario_path("mission-12-tasks.json"))
    assert m["mission"]["replan"] == "on-idle" and "appear_s" in m["targets"][-1]
    assert ga.check_scenario(m) == m
    assert ga.check_scenario(s) == s
    assert ga.check_scenario(scenario_path("thesis-figure-24.json")) == s
    d = ga.default_scenario()
    assert d["name"] == "thesis-figure-24" and len(d["robots"]) == 3 and len(d["targets"]) == 4


def test_numpy_numbers_in_a_scenario_dict_are_taken_as_numbers():
    s = ga.load_scenario(scenario_path("thesis-figure-24.json"))
    s["seed"] = np.uint64(9)
    s["reach_radius_m"] = np.float32(0.25)
    s["targets"][0] = {"row": np.int64(2), "col": np.int32(3)}
    checked = ga.check_scenario(s)
    assert checked["seed"] == 9 and checked["reach_radius_m"] == 0.25
    assert checked["targets"][0] == {"row": 2, "col": 3}


def test_run_takes_the_control_key_through_the_scenario(tmp_path):
    """network.control_key_file in a scenario dict (relative: to the working directory) keys
    the run: control auth require, nothing refused, the robots drive as unkeyed ones.
    Ports 34500-34503 (the control-auth block)."""
    key = tmp_path / "team.key"
    key.write_text("k1 " + "5a" * 32 + "\n")
    plain = ga.run(with_ports(ga.default_scenario(), 34500))
    s = with_ports(ga.default_scenario(), 34502)
    s["network"]["control_key_file"] = str(key)
    keyed = ga.run(s)
    assert keyed.outcome == "completed", keyed.summary
    auth = keyed.result["messages"]["auth"]
    assert auth == {"mode": "require", "refused": 0, "refused_by": {}, "untagged": 0}
    assert "auth" not in plain.result["messages"]
    assert keyed.result["scenario"]["network"]["control_key_file"] == str(key)
    assert np.array_equal(keyed.trajectories, plain.trajectories)
    s["network"]["control_key_file"] = str(tmp_path / "missing.key")
    try:
        ga.run(s)
        assert False, "a missing key file must fail"
    except ValueError as e:
        assert "cannot be read" in str(e)
