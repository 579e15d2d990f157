"""Every back end gives the same answers on the same model; optional ones fail softly."""

from __future__ import annotations

import importlib.util

import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.planner.backends import SolverOptions, backend
from autotamp.planner.model import ModelBuilder

from conftest import house_world

SPEC = "F[0,50] enter(kitchen) & F[0,50] enter(bedroom) & G[0,50] not_enter(living_room)"


def installed(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


SOLVERS = [
    "highs",
    pytest.param("scip", marks=pytest.mark.skipif(not installed("pyscipopt"), reason="pyscipopt not installed")),
    pytest.param("gurobi", marks=pytest.mark.skipif(not installed("gurobipy"), reason="gurobipy not installed")),
]


@pytest.mark.parametrize("name", SOLVERS)
def test_backends_agree_on_a_small_plan(name):
    result = plan(house_world(), SPEC, SolveOptions(solver=name))
    reference = plan(house_world(), SPEC)
    assert result.ok and result.solver.name == name
    assert result.plan.end_time == pytest.approx(reference.plan.end_time, rel=1e-4)


@pytest.mark.parametrize("name", SOLVERS)
def test_backends_report_infeasible_models(name):
    b = ModelBuilder()
    x, y = b.binary(), b.binary()
    b.at_least(x + y, 1.5)
    b.at_most(x + y, 1.2)
    assert backend(name).solve(b.build(), SolverOptions()).status == "infeasible"


@pytest.mark.skipif(installed("gurobipy"), reason="gurobipy is installed")
def test_missing_gurobi_is_an_error_with_the_fix():
    result = plan(house_world(), SPEC, SolveOptions(solver="gurobi"))
    assert result.status == "error" and "pip install" in result.message


@pytest.mark.skipif(not installed("gurobipy"), reason="gurobipy not installed")
def test_gurobi_size_limited_licence_is_an_error_not_a_crash():
    b = ModelBuilder()
    xs = [b.binary() for _ in range(2500)]
    for x in xs:
        b.at_most(x, 0.5)
    result = backend("gurobi").solve(b.build(), SolverOptions())
    assert result.status in ("error", "optimal")  # a full licence would solve it
    if result.status == "error":
        assert "licence" in result.message and "--solver highs" in result.message
