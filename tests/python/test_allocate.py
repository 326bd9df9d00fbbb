"""allocate() agrees with `arena allocate` on the same matrix and seed, for every built-in
allocator, and list_allocators() names what `arena allocate --list` names. No sockets."""

import json

import numpy as np
import pytest

import garcia_arena as ga
from conftest import arena, cli_error

BUILT_IN = [a["name"] for a in ga.list_allocators()
            if a["source"] == "built-in" and not a["kind"].startswith("routes")]
ROUTES = [a["name"] for a in ga.list_allocators() if a["kind"].startswith("routes")]


def write_csv(path, m):
    path.write_text("\n".join(",".join(repr(float(v)) for v in row) for row in m) + "\n")
    return str(path)


def test_list_allocators_matches_the_cli_listing():
    code, out, err = arena("allocate", "--list")
    assert code == 0, err
    names = [line.split()[0] for line in out.splitlines() if line.strip()]
    assert [a["name"] for a in ga.list_allocators()] == names
    assert "hungarian" in names and "column-decided" in names
    for a in ga.list_allocators():
        assert a["kind"] in ("centralized", "distributed, XPREF rounds", "distributed, BID rounds",
                             "routes, centralized")
    assert "ssi-auction" in ROUTES and "greedy-online" in ROUTES


@pytest.mark.parametrize("name", ROUTES)
def test_a_route_allocator_on_one_matrix_is_refused_with_a_reason(name):
    # routes need travel between tasks too: they run in missions (and `arena allocate
    # --task-costs`), not on a robots x targets matrix alone
    with pytest.raises(ValueError, match="plans routes"):
        ga.allocate(name, np.ones((3, 3)))


@pytest.mark.parametrize("name", BUILT_IN)
@pytest.mark.parametrize("shape", [(4, 4), (3, 6), (6, 3)])
def test_allocate_agrees_with_the_cli(name, shape, tmp_path):
    rng = np.random.default_rng(sum(shape) * 1009 + len(name))
    m = rng.uniform(0.5, 9.0, size=shape)
    csv = write_csv(tmp_path / "costs.csv", m)
    for seed, extra in ((5, []), (None, ["--no-tiebreak"])):
        args = ["allocate", "--allocator", name, "--costs", csv] + extra
        if seed is not None:
            args += ["--seed", str(seed)]
        code, out, err = arena(*args)
        assert code == 0, err
        cli = json.loads(out)
        py = ga.allocate(name, m, seed=seed or 1, tiebreak=seed is not None)
        assert py["solve_ms"] >= 0
        del cli["solve_ms"], py["solve_ms"]
        assert py == cli
        assert list(py) == list(cli)  # same fields, same order
        assert len(py["assignment"]) == shape[0]


def test_allocate_takes_any_numeric_matrix_layout():
    m = np.array([[4, 1, 3], [2, 0, 5], [3, 2, 2]])  # integers, converted
    a = ga.allocate("hungarian", m, tiebreak=False)
    assert a["assignment"] == [1, 0, 2] and a["cost"] == 5.0
    b = ga.allocate("hungarian", np.asfortranarray(m.T).T, tiebreak=False)  # not C-contiguous
    assert b["assignment"] == a["assignment"]
    assert ga.allocate("hungarian", m.tolist(), tiebreak=False)["assignment"] == [1, 0, 2]


def test_inf_is_a_forbidden_pair_as_for_scipy(tmp_path):
    # `arena allocate` and allocate() read +inf as scipy's linear_sum_assignment does: the
    # optimum over the allowed pairs, or "infeasible" when no full assignment is allowed.
    from scipy.optimize import linear_sum_assignment

    rng = np.random.default_rng(27)
    outcomes = {"feasible": 0, "infeasible": 0}
    for k in range(60):
        n, m = (int(x) for x in rng.integers(1, 7, size=2))
        c = rng.uniform(0.0, 10.0, size=(n, m))
        c[rng.uniform(size=(n, m)) < 0.45] = np.inf
        csv = write_csv(tmp_path / f"c{k}.csv", c)
        code, out, err = arena("allocate", "--allocator", "hungarian", "--costs", csv,
                               "--no-tiebreak")
        try:
            rows, cols = linear_sum_assignment(c)
        except ValueError as e:
            assert "infeasible" in str(e)
            assert code == 2 and cli_error(err).startswith("cost matrix is infeasible: "), err
            with pytest.raises(ValueError, match="cost matrix is infeasible"):
                ga.allocate("hungarian", c, tiebreak=False)
            outcomes["infeasible"] += 1
            continue
        assert code == 0, err
        got = json.loads(out)
        assert got["valid"] is True
        assert all(np.isfinite(c[i, j]) for i, j in enumerate(got["assignment"]) if j >= 0)
        assert got["cost"] == pytest.approx(float(c[rows, cols].sum()), abs=1e-9)
        assert ga.allocate("hungarian", c, tiebreak=False)["assignment"] == got["assignment"]
        outcomes["feasible"] += 1
    assert min(outcomes.values()) >= 8, outcomes
    # NaN and -inf stay errors, as scipy's "invalid numeric entries".
    for bad in (np.nan, -np.inf):
        c = np.array([[1.0, bad], [3.0, 4.0]])
        with pytest.raises(ValueError):
            linear_sum_assignment(c)
        code, _, err = arena("allocate", "--allocator", "hungarian", "--costs",
                             write_csv(tmp_path / "bad.csv", c))
        assert code == 2 and "is not a cost" in cli_error(err), err
        with pytest.raises(ValueError, match="cost of robot 0 to target 1 is"):
            ga.allocate("hungarian", c)
