"""``margin`` and ``objective``: room from every boundary a real robot can track, checked by the monitor."""

from __future__ import annotations

import math

import pytest

import autotamp.verify
from autotamp.planner import SolveOptions, plan
from autotamp.verify import Verification
from autotamp.world.files import load_scenario

README_SPEC = "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"
"""What the offline translator reads in the README's instruction (tests/cli check the whole run)."""


@pytest.fixture(scope="module")
def house():
    return load_scenario("houseworld")


def test_a_margin_is_kept_by_the_verified_plan(house):
    result = plan(house, README_SPEC, SolveOptions(margin=0.05))
    assert result.ok and result.status == "optimal"
    assert result.robustness >= 0.05 - 1e-6
    assert "robustness 0.05 (margin 0.05 asked)" in result.message


def test_the_default_margin_hugs_the_boundaries_and_says_nothing_of_it(house):
    result = plan(house, README_SPEC)
    assert result.ok and result.robustness == pytest.approx(1e-3)
    assert "margin" not in result.message


def test_the_robustness_objective_is_at_least_as_robust_as_the_time_objective(house):
    fastest = plan(house, README_SPEC, SolveOptions(margin=0.05))
    robust = plan(house, README_SPEC, SolveOptions(margin=0.05, objective="robustness"))
    assert robust.ok and robust.status == "optimal" and "most robust plan" in robust.message
    assert robust.robustness >= fastest.robustness
    # More segments than the first count with a plan: the kitchen's half-width less the robot's.
    assert robust.robustness == pytest.approx(0.2 - 0.055, abs=1e-6)
    assert robust.plan.end_time >= fastest.plan.end_time


def test_the_robustness_objective_stops_at_the_first_plan_when_asked(house):
    result = plan(house, README_SPEC, SolveOptions(objective="robustness", first_plan=True))
    assert result.ok and result.robustness > 1e-3
    assert len(result.stats["tries"]) == 1


@pytest.mark.parametrize("margin", [-0.1, 0.0, math.nan, math.inf])
def test_a_margin_that_no_plan_can_keep_is_a_one_line_error(house, margin):
    result = plan(house, README_SPEC, SolveOptions(margin=margin))
    assert result.status == "error" and "margin" in result.message and "e.g. 0.05" in result.message
    assert "\n" not in result.message


def test_an_unknown_objective_is_a_one_line_error(house):
    result = plan(house, README_SPEC, SolveOptions(objective="speed"))  # type: ignore[arg-type]
    assert result.status == "error" and "time, robustness" in result.message and "\n" not in result.message


def test_a_margin_wider_than_a_room_allows_is_diagnosed_as_the_margin(house):
    # The kitchen is 0.4 m wide and the robot 0.11 m: no point of it is 0.3 m inside.
    result = plan(house, "F[0,50] enter(kitchen)", SolveOptions(margin=0.3, segments=4))
    assert result.status == "infeasible"
    assert "margin 0.3" in result.diagnosis.limits


def test_a_plan_under_the_margin_asked_for_is_never_a_success(house, monkeypatch):
    def just_short(plan_, scenario, spec=None):
        return Verification(0.04)

    monkeypatch.setattr(autotamp.verify, "verify_plan", just_short)
    result = plan(house, README_SPEC, SolveOptions(margin=0.05))
    assert result.status == "error" and not result.ok
    assert "robustness 0.04 is under the margin 0.05" in result.message
