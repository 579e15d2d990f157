"""Every built-in scenario's reference task plans, and the plan verifies (slow: one plan each)."""

from __future__ import annotations

import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.world.files import list_scenarios, load_scenario

pytestmark = pytest.mark.slow

SEGMENTS = {
    "chip-env1": 26, "chip-env3": 30, "wall": 5, "wall-v2": 8, "wall-v3": 8, "overcooked": 6, "rover": 10, "rover-v3": 10,
}
"""A segment count that suffices, so the test does not spend its time on the search for one:
the key-door mazes need many (20 is too few on env1); agents that queue need room to wait."""

KNOWN_HARD = {"rover-v2": "no plan found in 240 s yet: the transmitters sit beyond the I's bars (issue 4)"}
"""Tasks the planner cannot plan yet: tried for a short time, reported as expected failures."""


@pytest.mark.parametrize(
    "name",
    [pytest.param(n, marks=pytest.mark.xfail(reason=KNOWN_HARD[n], strict=False)) if n in KNOWN_HARD else n for n in list_scenarios()],
)
def test_the_reference_task_plans_and_verifies(name):
    scenario = load_scenario(name)
    limit = 30 if name in KNOWN_HARD else 120
    options = SolveOptions(first_plan=True, time_limit=limit, diagnose=False, segments=SEGMENTS.get(name))
    result = plan(scenario, scenario.reference_spec, options)
    assert result.ok and result.verified, result.message
    assert result.status in ("optimal", "feasible")
    assert result.plan is not None and len(result.plan) == len(scenario.agents)
