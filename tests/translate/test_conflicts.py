"""The conflict check: two parts of an STL that cannot both hold, named with a question; sound by the monitor."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autotamp.planner import SolveOptions, plan
from autotamp.stl.ast import UNBOUNDED, Always, And, Enter, Eventually, Formula, NotEnter, Or, Until
from autotamp.stl.monitor import satisfies
from autotamp.stl.parser import parse
from autotamp.trajectory import Plan, Trajectory
from autotamp.translate.conflicts import conflict_reason
from autotamp.world.files import load_scenario

from strategies import REGIONS, formulas, intervals

BOTH = "both to visit"
SMALL = "too small"
OBSTACLE = "obstacles no robot may touch"
ENDS = "until the end"

# (scenario, STL, the message's key phrase or None where no conflict may be reported)
CASES = [
    # a visit and a whole-run avoidance of the same place, however the visit is reached
    ("houseworld", "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room)) & G[0,inf] not_enter(living_room)", BOTH),
    ("houseworld", "G[0,inf] (not_enter(kitchen) & not_enter(bedroom)) & F[0,10] G[0,2] enter(bedroom)", BOTH),
    ("houseworld", "not_enter(bedroom) U[0,inf] enter(kitchen) & G[0,inf] not_enter(kitchen)", BOTH),
    ("houseworld", "F[0,inf] (enter(kitchen) & enter(living_room) | enter(living_room)) & G[0,inf] not_enter(living_room)", BOTH),
    ("wall", "any(F[0,inf] enter(g1)) & all(G[0,inf] not_enter(g1))", BOTH),
    ("wall", "F[0,inf] enter(g1, a1) & all(G[0,inf] not_enter(g1))", BOTH),
    ("wall", "all(F[0,inf] enter(g2)) & G[0,inf] not_enter(g2, a3)", BOTH),
    # a place to be inside that is an obstacle, or cannot hold the robot (chip doors are thinner than it)
    ("wall", "any(F[0,inf] enter(g1)) & any(F[0,inf] (enter(wall1) | enter(wall2)))", OBSTACLE),
    ("chip-env2", "F[0,inf] enter(goal1) & F[0,inf] enter(door1)", SMALL),
    # two places to stay in until the end that do not overlap
    ("houseworld", "F[0,inf] G[0,inf] enter(kitchen) & F[0,inf] G[0,inf] enter(bedroom)", ENDS),
    ("wall", "any(F[0,inf] (enter(g1) & F[0,inf] G[0,inf] enter(g1) & F[0,inf] G[0,inf] enter(g2)))", ENDS),
    ("houseworld", "F[0,20] (G[0,inf] enter(kitchen) & G[5,inf] enter(bedroom))", ENDS),
    # no conflict: an avoidance that ends, a choice, another robot, a visit before the avoidance starts
    ("houseworld", "F[0,inf] enter(living_room) & G[0,10] not_enter(living_room)", None),
    ("houseworld", "F[0,inf] (enter(kitchen) | enter(living_room)) & G[0,inf] not_enter(living_room)", None),
    ("houseworld", "not_enter(living_room) U[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))", None),
    ("houseworld", "F[0,inf] enter(living_room) & F[0,5] G[0,inf] not_enter(living_room)", None),
    ("houseworld", "F[0,inf] G[0,10] enter(kitchen) & F[0,inf] G[0,inf] enter(bedroom)", None),
    ("wall", "F[0,inf] enter(g1, a1) & G[0,inf] not_enter(g1, a2)", None),
    ("wall", "any(F[0,inf] G[0,inf] enter(g1)) & any(F[0,inf] G[0,inf] enter(g2))", None),
    ("wall", "any(F[0,inf] enter(g1)) & G[0,inf] not_enter(g1, a1)", None),
    ("chip-env2", "not_enter(door1) U[0,inf] enter(key1) & F[0,inf] enter(goal1)", None),
]


@pytest.mark.parametrize(("name", "text", "phrase"), CASES, ids=[f"{c[0]}:{c[1][:48]}" for c in CASES])
def test_conflicts_are_named_with_a_question(name: str, text: str, phrase: str | None) -> None:
    reason = conflict_reason(parse(text), load_scenario(name))
    if phrase is None:
        assert reason is None
    else:
        assert reason is not None and phrase in reason and reason.endswith("?")


@pytest.mark.parametrize(("name", "text"), [(c[0], c[1]) for c in CASES if c[2] is not None and c[0] == "houseworld"])
def test_a_reported_conflict_has_no_plan(name: str, text: str) -> None:
    result = plan(load_scenario(name), parse(text), SolveOptions(time_limit=20, diagnose=False))
    assert result.plan is None and result.status == "infeasible"


HOUSE = load_scenario("houseworld")
CENTRES = {name: tuple(float(v) for v in HOUSE.region(name).shape.center) for name in REGIONS}


@st.composite
def tours(draw: st.DrawFn) -> Plan:
    """The robot driving through some of the rooms' centres and staying in the last one."""
    stops = draw(st.lists(st.sampled_from(REGIONS), min_size=1, max_size=4))
    times, points, t = [0.0], [HOUSE.agents[0].start], 0.0
    for room in stops:
        t += draw(st.sampled_from((2.0, 4.0, 8.0)))
        times.append(t)
        points.append(CENTRES[room])
    return Plan((Trajectory(HOUSE.agents[0].name, tuple(times), tuple(points)),))


ROOM = st.sampled_from(REGIONS)
WINDOW = intervals(max_bound=20.0)
TASK_PARTS = st.one_of(
    st.builds(lambda i, r: Eventually(i, Enter(r)), WINDOW, ROOM),
    st.builds(lambda i, r, q: Eventually(i, Or((Enter(r), Enter(q)))), WINDOW, ROOM, ROOM),
    st.builds(lambda r: Always(UNBOUNDED, NotEnter(r)), ROOM),
    st.builds(lambda i, r: Always(i, NotEnter(r)), WINDOW, ROOM),
    st.builds(lambda i, j, r: Eventually(i, Always(j, Enter(r))), WINDOW, WINDOW, ROOM),
    st.builds(lambda r, i, q: Until(NotEnter(r), i, Enter(q)), ROOM, WINDOW, ROOM),
    st.builds(lambda i, r, j, q: Eventually(i, And((Enter(r), Eventually(j, Enter(q))))), WINDOW, ROOM, WINDOW, ROOM),
)
"""Parts shaped like the tasks translations produce, where the facts the check reads occur often."""


@settings(max_examples=1000, deadline=None)
@given(tours(), st.lists(TASK_PARTS | formulas(max_leaves=4, constants=False), min_size=1, max_size=4))
def test_no_conflict_is_reported_for_a_formula_some_trajectory_meets(tour: Plan, parts: list[Formula]) -> None:
    """Soundness: whatever a trajectory satisfies, the check calls no conflict (checked by the exact monitor)."""
    formula = And(tuple(parts)) if len(parts) > 1 else parts[0]
    if satisfies(formula, tour, HOUSE):
        assert conflict_reason(formula, HOUSE) is None
