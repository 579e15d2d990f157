"""The solver-neutral model layer and the HiGHS back end on small MILPs with known answers."""

from __future__ import annotations

import numpy as np
import pytest

from autotamp.planner.backends import BackendUnavailable, SolverOptions, backend
from autotamp.planner.model import Expr, ModelBuilder


def solve(builder: ModelBuilder):
    return backend("highs").solve(builder.build(), SolverOptions(time_limit=10))


def test_implies_switches_a_row_on_and_off():
    b = ModelBuilder()
    x = b.continuous(0.0, 10.0)
    on = b.binary()
    b.implies(on, -x, -3.0)  # on => x >= 3
    b.at_least(on, 1.0)
    b.minimise(x)
    result = solve(b)
    assert result.status == "optimal"
    assert result.objective == pytest.approx(3.0)


def test_implies_drops_rows_the_bounds_decide():
    b = ModelBuilder()
    x = b.continuous(0.0, 1.0)
    flag = b.binary()
    b.implies(flag, x, 5.0)  # always true: no row
    assert b.num_rows == 0
    b.implies(flag, -x, -5.0)  # never true: the flag is forbidden
    assert b.num_rows == 1
    b.minimise(-flag)
    assert solve(b).objective == pytest.approx(0.0)


def test_big_m_comes_from_the_bounds():
    b = ModelBuilder()
    x = b.continuous(0.0, 4.0)
    on = b.binary()
    b.implies(on, x, 1.0)
    model = b.build()
    # x + M on <= 1 + M with M = ub(x) - 1 = 3
    assert sorted(model.value.tolist()) == [1.0, 3.0]
    assert model.row_upper.tolist() == [4.0]


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_choice_uses_n_minus_1_binaries_and_picks_exactly_one(n):
    b = ModelBuilder()
    branches = b.choice(Expr(const=1.0), n)
    assert b.num_binaries == n - 1
    costs = np.arange(n, 0, -1, dtype=float)  # the last branch is the cheapest
    for branch, cost in zip(branches, costs):
        b.minimise(branch, cost)
    result = solve(b)
    values = [branch.value(result.x) for branch in branches]
    assert values == pytest.approx([0.0] * (n - 1) + [1.0])


def test_choice_of_nothing_forbids_its_activation():
    b = ModelBuilder()
    active = b.binary()
    assert b.choice(active, 0) == []
    b.minimise(-active)
    assert solve(b).objective == pytest.approx(0.0)


def test_contradiction_makes_the_model_infeasible_without_a_solve():
    b = ModelBuilder()
    b.at_least(Expr(const=0.0), 1.0, why="zero is not one")
    result = solve(b)
    assert result.status == "infeasible"
    assert "zero is not one" in result.message


def test_infeasible_milp_is_reported_as_such():
    b = ModelBuilder()
    x = b.binary()
    y = b.binary()
    b.at_least(x + y, 1.5)
    b.at_most(x + y, 1.2)
    assert solve(b).status == "infeasible"


def test_fixing_the_integers_leaves_an_lp_with_the_same_optimum():
    b = ModelBuilder()
    x = b.continuous(0.0, 10.0)
    pick = b.choice(1.0, 2)
    b.implies(pick[0], -x, -2.0)
    b.implies(pick[1], -x, -4.0)
    b.minimise(x)
    model = b.build()
    result = backend("highs").solve(model, SolverOptions())
    lp = model.with_integers_fixed(result.x)
    assert not lp.integer.any()
    assert backend("highs").solve(lp, SolverOptions()).objective == pytest.approx(result.objective)
    assert model.max_violation(result.x) < 1e-9


def test_warm_start_is_accepted():
    b = ModelBuilder()
    x = b.continuous(0.0, 10.0)
    pick = b.choice(1.0, 2)
    b.implies(pick[0], -x, -2.0)
    b.implies(pick[1], -x, -4.0)
    b.minimise(x)
    model = b.build()
    start = np.array([4.0, 0.0])
    result = backend("highs").solve(model, SolverOptions(warm_start=start))
    assert result.status == "optimal" and result.objective == pytest.approx(2.0)


def test_unknown_backend_names_the_choices():
    with pytest.raises(BackendUnavailable, match="highs, gurobi, scip"):
        backend("cplex")
