"""Starts and goals: the start check and the model apply the scenario's one boundary rule.

A box at a given point may touch an obstacle (grown by the bloat) or the workspace border, never
reach into it: :meth:`Scenario.touched` and :meth:`Scenario.fits` say so, the start check
reports the rest, and the model accepts exactly the points the check lets through.
"""

from __future__ import annotations

import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.planner.build import EncodingSettings, PlanModel
from autotamp.world.files import load_scenario
from autotamp.world.model import TOUCH_TOL

from conftest import house_world

FIRST = SolveOptions(time_limit=30, first_plan=True)
WALL1_TOUCH_X = -1.345
"""Where the house robot (extent 0.055, bloat 0.05) touches wall1 (x up to -1.45) from the right."""


def test_a_start_that_exactly_touches_a_bloated_wall_is_planned():
    chip = load_scenario("chip-env2").with_starts([(3.5, 4.4)])
    assert chip.touched(chip.agents[0].name, (3.5, 4.4)) is None
    assert chip.reach(chip.agents[0].name, (3.5, 4.4), "wall10") == pytest.approx(0.0, abs=TOUCH_TOL)
    result = plan(chip, "F[0,50] enter(goal4)", FIRST)
    assert result.status in ("optimal", "feasible"), result.message
    assert result.verified


def test_a_start_that_reaches_into_a_bloated_wall_says_which_and_how_far():
    chip = load_scenario("chip-env2").with_starts([(3.5, 4.3995)])
    result = plan(chip, "F[0,50] enter(goal4)", FIRST)
    assert result.status == "error"
    assert "\n" not in result.message
    assert "start (3.5, 4.3995) reaches 0.0005 into obstacle wall10" in result.message
    assert "move it at least that far out" in result.message


@pytest.mark.parametrize("offset", [-1e-3, -1e-9, 0.0, 5e-10, 2e-9, 1e-6, 1e-3])
@pytest.mark.parametrize("end", ["start", "goal"])
def test_the_check_and_the_model_agree_at_the_boundary(offset: float, end: str):
    point = (WALL1_TOUCH_X - offset, 0.0)  # offset > 0: into wall1
    scenario = house_world(start=point if end == "start" else (0.0, 0.0), goal=point if end == "goal" else None)
    clear = scenario.touched("robot", point) is None
    model = PlanModel(scenario, [], EncodingSettings(segments=3))
    assert clear == (model.builder.contradiction is None)
    assert clear == (offset <= TOUCH_TOL)

