"""Soundness: whatever the MILP accepts, the exact monitor and the verifier accept too.

``plan`` re-verifies every plan and reports a failure as status ``error``, so a random formula
that ever comes back ``error`` is an unsound encoding.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings

from autotamp.planner import SolveOptions, plan
from autotamp.stl.printer import to_text
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

from conftest import box, house_world
from strategies import formulas, team_formulas

ROOMS = ("kitchen", "bedroom", "living_room", "restroom2")
OPTIONS = SolveOptions(segments=4, time_limit=10, diagnose=False)
HOUSE = house_world(goal=None)


def two_robots() -> Scenario:
    regions = (
        Region("left", box(0.5, 1.5, 0.5, 3.5), "blue", "room"),
        Region("right", box(4.5, 5.5, 0.5, 3.5), "red", "room"),
        Region("middle", box(2.5, 3.5, 1.5, 2.5), "green", "room"),
        Region("pillar", box(2.8, 3.2, 3.0, 3.6), "black", "wall", obstacle=True),
    )
    agents = (Agent("a1", (0.5, 0.5), (0.1, 0.1), vmax=2.0), Agent("a2", (5.5, 3.5), (0.1, 0.1), vmax=2.0))
    return Scenario("two-robots", box(0, 6, 0, 4), regions, agents, horizon=8.0, settings=PlannerSettings(bloat=0.1))


TEAM = two_robots()


@settings(max_examples=80, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(formulas(ROOMS, max_leaves=7, max_bound=12.0))
def test_single_agent_plans_always_verify(formula):
    result = plan(HOUSE, formula, OPTIONS)
    assert result.status != "error", f"{to_text(formula)}: {result.message}"
    assert (result.status in ("optimal", "feasible")) == result.ok


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(formulas(("left", "right", "middle"), agents=("a1", "a2"), max_leaves=5, max_bound=6.0))
def test_multi_agent_plans_always_verify(formula):
    result = plan(TEAM, formula, OPTIONS)
    assert result.status != "error", f"{to_text(formula)}: {result.message}"


@settings(max_examples=30, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(team_formulas(("left", "right", "middle"), max_leaves=4, max_bound=6.0))
def test_team_plans_always_verify(formula):
    result = plan(TEAM, formula, OPTIONS)
    assert result.status != "error", f"{to_text(formula)}: {result.message}"
