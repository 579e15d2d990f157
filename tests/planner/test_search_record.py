"""The search's own values: one :class:`Budget`, one :class:`PlanStatus`, an :class:`Attempt` per solver call."""

from __future__ import annotations

import dataclasses
import json
import time

import pytest

from autotamp.planner import Attempt, Budget, PlanResult, PlanStatus, Shares, SolveOptions, load_plan_json, plan
from autotamp.planner.backends import SolverResult
from autotamp.planner.status import STATUSES

from conftest import house_world, wall_world

SPEC = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"


# -- budget -----------------------------------------------------------------------------------
def test_a_budget_counts_down_from_its_start():
    budget = Budget(10.0, first=2.0, started=time.perf_counter() - 1.0)
    assert budget.deadline() == pytest.approx(budget.started + 10.0)
    assert budget.first_deadline() == pytest.approx(budget.started + 2.0)
    assert 8.5 < budget.remaining() <= 9.0
    assert 0.5 < budget.first_remaining() <= 1.0


def test_a_spent_budget_has_nothing_left_and_a_first_plan_is_never_due_after_the_end():
    budget = Budget(1.0, first=5.0, started=time.perf_counter() - 2.0)
    assert budget.remaining() == 0.0 and budget.first_remaining() == 0.0
    assert budget.first_deadline() == budget.deadline()


def test_a_part_is_a_share_of_the_time_left_starting_now():
    budget = Budget(10.0, diagnosis=7.0, shares=Shares(short_try=0.5), started=time.perf_counter() - 6.0)
    step = budget.part(0.5, budget.shares.short_try)
    assert step.total == pytest.approx(2.0, abs=0.05) and step.first == pytest.approx(2.0, abs=0.05)
    assert step.deadline() <= budget.deadline() and step.shares == budget.shares
    assert budget.until_first(0.5).total == pytest.approx(2.0, abs=0.05)
    assert budget.diagnosing().total == 7.0 and budget.diagnosing().remaining() > 6.9


def test_budgets_are_frozen_values():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Budget(1.0).total = 2.0  # type: ignore[misc]
    assert SolveOptions(time_limit=5, diagnosis_time_limit=3).budget().total == 5
    assert SolveOptions(time_limit=5, diagnosis_time_limit=3).budget().diagnosis == 3


# -- status -----------------------------------------------------------------------------------
def test_the_status_is_its_text_everywhere():
    assert PlanStatus.OPTIMAL == "optimal" and STATUSES == ("optimal", "feasible", "infeasible", "timeout", "error")
    assert json.dumps({"status": PlanStatus.TIMEOUT}) == '{"status": "timeout"}'
    assert f"{PlanStatus.FEASIBLE}" == "feasible"
    assert PlanStatus.OPTIMAL.found and PlanStatus.FEASIBLE.found and not PlanStatus.TIMEOUT.found


def test_every_layer_gives_the_one_status_type():
    assert isinstance(SolverResult("feasible").status, PlanStatus)
    assert isinstance(PlanResult("timeout", "", "s", "true").status, PlanStatus)
    result = plan(house_world(), SPEC)
    assert result.status is PlanStatus.OPTIMAL
    assert all(isinstance(attempt.status, PlanStatus) for attempt in result.attempts)
    with pytest.raises(ValueError, match="is not one of optimal, feasible"):
        PlanResult("done", "", "s", "true")  # type: ignore[arg-type]


def test_plan_files_keep_the_plain_status_text_and_old_files_load(tmp_path):
    result = plan(house_world(), SPEC)
    data = result.to_json()
    assert type(data["status"]) is str and data["status"] == "optimal"
    old = tmp_path / "old.json"
    old.write_text(json.dumps(data))
    assert load_plan_json(old).status is PlanStatus.OPTIMAL
    assert load_plan_json(old) == result


# -- attempts ---------------------------------------------------------------------------------
def test_every_solver_call_is_an_immutable_attempt():
    result = plan(house_world(), SPEC)
    assert result.attempts and all(isinstance(a, Attempt) for a in result.attempts)
    first = result.attempts[0]
    assert first.encoding == "all agents" and first.segments == result.solver.segments and first.time_limit > 0
    assert first.binaries > 0 and first.seconds >= 0 and first.objective is not None
    assert any(a.encoding == "polish" for a in result.attempts)
    assert sum(a.seconds for a in result.attempts) == pytest.approx(result.stats["solve_s"])
    with pytest.raises(dataclasses.FrozenInstanceError):
        first.status = PlanStatus.ERROR  # type: ignore[misc]


def test_attempts_name_the_agent_a_stage_plans():
    options = SolveOptions(first_plan=True, time_limit=30, diagnose=False, discrete=False)  # the MILP's stages
    result = plan(wall_world(), "any(F[0,5] enter(g1)) & any(F[0,5] enter(g4))", options)
    assert result.ok
    encodings = {a.encoding for a in result.attempts}
    assert encodings & {"all agents", "agent a1", "agent a2", "agent a3", "agent a4"}
    assert sum(a.seconds for a in result.attempts) == pytest.approx(result.stats["solve_s"])
