"""Bad input raises a Python exception with the message the command line prints
(`arena: error: <message>`, or `arena: <message>` for `arena allocate`). Ports 26120-26129 (the runs here fail before they bind)."""

import json

import numpy as np
import pytest

import garcia_arena as ga
from conftest import arena, cli_error, scenario_path, with_ports

PORT = 26120


def write(path, doc):
    path.write_text(json.dumps(doc))
    return str(path)


def base():
    return with_ports(ga.load_scenario(scenario_path("thesis-figure-24.json")), PORT)


def cli_run_error(path, tmp_path):
    code, _, err = arena("run", path, "--quiet", "--out", str(tmp_path / "cli"))
    assert code == 1, err
    return cli_error(err)


@pytest.mark.parametrize(
    "edit",
    [
        lambda s: s["targets"][1].update(row=10),  # outside the 10 x 8 map
        lambda s: s["robots"][1].update(row=s["robots"][0]["row"], col=s["robots"][0]["col"]),
        lambda s: s["allocator"].update(name="telepathy"),  # unknown allocator
        lambda s: s["network"].update(loss=1.5),  # not a probability
        lambda s: s.update(clock={"mode": "sometimes", "rtf": 1.0}),
        lambda s: s.update(robtos=[]),  # unknown field
    ],
    ids=["target-outside", "shared-cell", "unknown-allocator", "loss", "clock", "unknown-field"],
)
def test_a_bad_scenario_raises_value_error_with_the_cli_message(edit, tmp_path):
    s = base()
    edit(s)
    path = write(tmp_path / "bad.json", s)
    expected = cli_run_error(path, tmp_path)
    # A path: the very message, "(in <file>)" included when the JSON itself is wrong.
    with pytest.raises(ValueError) as by_path:
        ga.run(path)
    assert str(by_path.value) == expected
    # A dict: the same message, without the file.
    with pytest.raises(ValueError) as by_dict:
        ga.run(s)
    assert str(by_dict.value) in (expected, expected.replace(" (in " + path + ")", ""))
    with pytest.raises(ValueError) as checked:
        ga.check_scenario(s)
    assert str(checked.value) == str(by_dict.value)


def test_load_scenario_reports_what_the_cli_reports(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{"robots": [ ')
    expected = cli_run_error(str(broken), tmp_path)
    with pytest.raises(ValueError) as e:
        ga.load_scenario(str(broken))
    assert str(e.value) == expected
    missing = str(tmp_path / "missing.json")
    code, _, err = arena("run", missing, "--quiet")
    with pytest.raises(Exception) as e:
        ga.load_scenario(missing)
    assert str(e.value) == cli_error(err)
    with pytest.raises(TypeError):
        ga.run(42)
    with pytest.raises(TypeError, match="is not JSON"):
        ga.run({"robots": {1, 2}})


def test_allocate_errors_are_the_cli_errors(tmp_path):
    csv = tmp_path / "c.csv"
    csv.write_text("1,2\n3,4\n")
    code, _, err = arena("allocate", "--allocator", "telepathy", "--costs", str(csv))
    assert code == 2
    with pytest.raises(ValueError) as e:
        ga.allocate("telepathy", np.array([[1.0, 2.0], [3.0, 4.0]]))
    assert str(e.value) == cli_error(err)
    code, _, err = arena("allocate", "--allocator", "hungarian", "--costs", str(csv), "--param",
                         "beta=2")
    assert code == 2
    with pytest.raises(ValueError) as e:
        ga.allocate("hungarian", np.array([[1.0, 2.0], [3.0, 4.0]]), params={"beta": "2"})
    assert str(e.value) == cli_error(err)
    with pytest.raises(ValueError, match="2-D matrix"):
        ga.allocate("hungarian", np.array([1.0, 2.0]))
    with pytest.raises(ValueError, match="cost of robot 0 to target 1"):
        ga.allocate("hungarian", np.array([[1.0, np.nan], [3.0, 4.0]]))
    with pytest.raises(ValueError, match="'sometimes' is not debug"):
        ga.set_log_level("sometimes")
