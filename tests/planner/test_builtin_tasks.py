"""Every built-in scenario's reference task plans, and the plan verifies (slow: one plan each)."""

from __future__ import annotations

import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.world.files import list_scenarios, load_scenario

pytestmark = pytest.mark.slow

SEGMENTS = {
    "wall": 5, "wall-v2": 8, "wall-v3": 8, "overcooked": 6,
    "rover": 10, "rover-v2": 10, "rover-v3": 10,
}
"""A segment count that suffices, so the test does not spend its time on the search for one:
agents that queue need room to wait.  The key-door mazes get none: their first plan comes from
the cell graph (:mod:`autotamp.planner.route`) with the segments it needs."""

@pytest.mark.parametrize("name", list_scenarios())
def test_the_reference_task_plans_and_verifies(name):
    scenario = load_scenario(name)
    options = SolveOptions(first_plan=True, time_limit=120, diagnose=False, segments=SEGMENTS.get(name))
    result = plan(scenario, scenario.reference_spec, options)
    assert result.ok and result.verified, result.message
    assert result.status in ("optimal", "feasible")
    assert result.plan is not None and len(result.plan) == len(scenario.agents)
