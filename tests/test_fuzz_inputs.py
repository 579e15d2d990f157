"""Mutated scenario and plan files end in the loader's own one-line error, never a traceback or a false success."""

from __future__ import annotations

import copy
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from autotamp.trajectory import Plan, Trajectory
from fuzz_strategies import (
    PlanCase,
    ScenarioInput,
    breaks_house_task,
    builtin_scenarios,
    houseworld_case,
    plan_outcome,
    plan_texts,
    scenario_inputs,
    scenario_outcome,
)

FUZZ = settings(
    max_examples=300, deadline=None, database=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
ORIGINALS = builtin_scenarios()


@pytest.fixture(scope="module")
def case() -> PlanCase:
    return houseworld_case()


@FUZZ
@given(item=scenario_inputs(ORIGINALS))
def test_mutated_scenario_files_load_or_get_one_line(item: ScenarioInput, tmp_path: Path) -> None:
    outcome, message = scenario_outcome(item, tmp_path)
    assert outcome in ("accepted", "rejected"), message


@FUZZ
@given(data=st.data())
def test_mutated_plan_files_load_or_get_one_line_and_never_verify_wrongly(
    data: st.DataObject, case: PlanCase, tmp_path: Path
) -> None:
    outcome, message = plan_outcome(data.draw(plan_texts(case.data)), case, tmp_path)
    assert outcome in ("accepted", "rejected"), message


def _moved(plan: Plan, row: int, values: list[float]) -> Plan:
    waypoints: list[Any] = plan.trajectories[0].waypoints()
    waypoints[row] = values
    return replace(plan, trajectories=(Trajectory.from_waypoints(plan.agents[0], waypoints),))


def test_the_independent_check_passes_the_plan_and_catches_a_skipped_kitchen(case: PlanCase) -> None:
    assert not breaks_house_task(case.plan, case.scenario)
    assert breaks_house_task(_moved(case.plan, 1, [2.16, 1.3, -1.3]), case.scenario)


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda d: d.update(agents=[]), "status optimal needs a plan"),
        (lambda d: d.update(agents=[[0, 1]]), "agents[0]: must be an object"),
        (lambda d: d["agents"][0].update(name=3), "agents[0].name"),
        (lambda d: d["solver"].update(segments=float("inf")), "solver.segments"),
        (lambda d: d["agents"][0]["waypoints"][1].__setitem__(1, 1e308), "agents[0].waypoints[1][1]"),
        (lambda d: d.update(robustnes=1), "did you mean 'robustness'"),
    ],
)
def test_known_plan_crashes_are_one_line_errors(case: PlanCase, tmp_path: Path, edit: Any, problem: str) -> None:
    data = copy.deepcopy(case.data)
    edit(data)
    outcome, message = plan_outcome(json.dumps(data), case, tmp_path)
    assert outcome == "rejected" and problem in message and "plan.json" in message


@pytest.mark.parametrize(
    "text, problem",
    [
        ("name: a\nextends: houseworld\nregions: 1.5\n", "regions: must be a list of entries"),
        ("name: a\nextends: houseworld\nagents: true\n", "agents: must be a list of entries"),
        ("name: a\nextends: houseworld\nworkspace: [-1e308, 1e308, -1.5, 1.5]\n", "workspace[0]"),
    ],
)
def test_known_scenario_crashes_are_one_line_errors(tmp_path: Path, text: str, problem: str) -> None:
    outcome, message = scenario_outcome(ScenarioInput(".yaml", text), tmp_path)
    assert outcome == "rejected" and problem in message, message
