"""``first_plan``: stop at the first plan that verifies, and never call it optimal unless proven."""

from __future__ import annotations

from dataclasses import replace

from autotamp.planner import SolveOptions, plan
from autotamp.planner.backends import SolverOptions, SolverResult, backend
from autotamp.planner.model import Model

import autotamp.planner.solve as solve_module

from conftest import house_world, wall_world

THREE_ROOMS = "F[0,50] (enter(kitchen) & F[0,50] (enter(bedroom) & F[0,50] enter(restroom))) & G[0,50] not_enter(living_room)"


class _Counting:
    """HiGHS, with every call recorded and every answer reported as not proven (gap 50%)."""

    name = "counting"

    def __init__(self) -> None:
        self.inner = backend("highs")
        self.calls: list[SolverOptions] = []

    def solve(self, model: Model, options: SolverOptions) -> SolverResult:
        self.calls.append(options)
        result = self.inner.solve(model, options)
        if result.status == "optimal" and model.integer.any():
            return replace(result, status="feasible", gap=0.5)
        return result


def _with_counting(monkeypatch) -> _Counting:
    counting = _Counting()
    monkeypatch.setattr(solve_module, "backend", lambda name: counting)
    return counting


def test_first_plan_stops_after_one_solve_and_reports_feasible(monkeypatch):
    # The MILP's own first plan (the discrete one from the cell graph is tested in test_discrete.py).
    counting = _with_counting(monkeypatch)
    result = plan(house_world(), THREE_ROOMS, SolveOptions(segments=8, first_plan=True, diagnose=False, discrete=False))
    assert result.ok and result.verified
    assert result.status == "feasible"
    assert "first plan" in result.message
    milp_calls = [c for c in counting.calls if c.mip_gap >= 1.0]
    assert len(milp_calls) == 1


def test_without_first_plan_the_search_goes_on_improving(monkeypatch):
    counting = _with_counting(monkeypatch)
    result = plan(house_world(), THREE_ROOMS, SolveOptions(segments=8, time_limit=3, diagnose=False))
    assert result.ok and result.status == "feasible"
    assert any(c.mip_gap < 1.0 for c in counting.calls)


def test_a_first_plan_the_solver_proves_optimal_is_optimal():
    # Straight to the goal: an LP, so the first plan is proven optimal.
    result = plan(house_world(), "true", SolveOptions(first_plan=True, diagnose=False))
    assert result.status == "optimal" and result.verified and result.solver.gap == 0.0


def test_first_plan_keeps_agents_clear_of_each_other():
    result = plan(wall_world(), "any(F[0,5] enter(g1)) & any(F[0,5] enter(g4))", SolveOptions(first_plan=True, time_limit=30, diagnose=False))
    assert result.ok and result.verified
