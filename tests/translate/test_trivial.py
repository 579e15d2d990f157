"""The triviality check on built-in scenarios: no visit asked, or already true where the robots start."""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import formulas, team_formulas

from autotamp.stl.check import check
from autotamp.stl.monitor import satisfies
from autotamp.stl.parser import parse
from autotamp.stl.transform import resolve_horizon
from autotamp.translate.trivial import _standing_still, _surely_false_at_start, trivial_reason
from autotamp.world.files import load_scenario
from autotamp.world.model import Scenario

NO_VISIT = "asks for no visit at all"
AT_REST = "already true where the"
ROOMS = ("kitchen", "restroom2", "master_bedroom", "bedroom", "living_room", "exercise_room", "restroom",
         "dining_room")

# (scenario, STL, the message's key phrase or None for a real task).  houseworld and chip-env1 start
# the robot outside every region; rover starts a1 and a2 in charger c1, a3 in c2; wall starts four
# robots below the goals.  houseworld's robot must end at a goal: a trivial formula stays trivial.
CASES = [
    # pure avoidances
    ("houseworld", "G[0,50] not_enter(kitchen)", NO_VISIT),
    ("houseworld", "G[0,inf] (" + " & ".join(f"not_enter({room})" for room in ROOMS) + ")", NO_VISIT),
    ("chip-env1", "G[0,50] (not_enter(door1) & not_enter(door2))", NO_VISIT),
    ("rover", "all(G[0,10] not_enter(o1))", NO_VISIT),
    ("wall", "G[0,5] not_enter(g1, a1) & all(G[0,5] not_enter(g4))", NO_VISIT),
    ("houseworld", "!F[0,50] enter(kitchen)", NO_VISIT),
    ("houseworld", "F[0,50] enter(kitchen) -> F[0,50] not_enter(bedroom)", NO_VISIT),
    # true, also behind a disjunction
    ("houseworld", "true", NO_VISIT),
    ("wall", "any(F[0,5] enter(g1)) | true", NO_VISIT),
    # already true wherever the robots start
    ("houseworld", "F[0,50] enter(kitchen) | G[0,inf] not_enter(bedroom)", AT_REST),
    ("houseworld", "F[0,50] enter(kitchen) -> F[0,50] enter(bedroom)", AT_REST),
    ("houseworld", "G[0,50] not_enter(kitchen) <-> G[0,50] not_enter(bedroom)", AT_REST),
    # real tasks, also those the scenario's starts happen to meet (the rovers start on chargers)
    ("rover", "F[0,10] enter(c1, a1)", None),
    ("rover", "any(F[0,10] enter(c1))", None),
    ("rover", "all(F[0,10] (enter(c1) | enter(c2)))", None),
    ("rover", "all(G[0,10] F[0,4] (enter(c1) | enter(c2)))", None),
    ("houseworld", "F[0,50] enter(kitchen)", None),
    ("houseworld", "F[0,5] enter(kitchen) & G[0,50] not_enter(bedroom)", None),
    ("houseworld", "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)", None),
    ("houseworld", "not_enter(kitchen) U[0,50] enter(bedroom)", None),
    ("houseworld", "G[0,50] (enter(kitchen) -> F[0,5] enter(bedroom)) & F[0,50] enter(kitchen)", None),
    ("houseworld", "!G[0,50] not_enter(kitchen)", None),
    ("chip-env1", "not_enter(door1) U[0,50] enter(key1) & F[0,50] enter(goal1)", None),
    ("rover", "all(F[0,10] enter(c1))", None),
    ("rover", "any(F[0,10] enter(o1)) & all(G[0,10] F[0,4] (enter(c1) | enter(c2)))", None),
    ("rover", "F[0,10] not_enter(c1, a1)", None),  # leaving the start region needs motion
    ("wall", "any(F[0,5] G[0,5] enter(g1)) & all(F[0,5] G[0,5] (enter(g1) | enter(g2) | enter(g3) | enter(g4)))", None),
    ("wall", "F[0,5] enter(g2, a2) & any(F[0,5] enter(g3))", None),
]


@pytest.fixture(scope="module")
def worlds() -> dict[str, Scenario]:
    return {name: load_scenario(name) for name in ("houseworld", "chip-env1", "rover", "wall")}


def reason(text: str, world: Scenario) -> str | None:
    result = check(text, world.region_names, world.agent_names)
    assert result.valid, result.errors
    return trivial_reason(result.formula, world)


@pytest.mark.parametrize(("name", "text", "expected"), CASES, ids=[f"{c[0]}: {c[1][:50]}" for c in CASES])
def test_trivial_reason(worlds: dict[str, Scenario], name: str, text: str, expected: str | None) -> None:
    found = reason(text, worlds[name])
    if expected is None:
        assert found is None
    else:
        assert found is not None and expected in found and found.endswith("?") and "\n" not in found


def test_messages_ask_a_question(worlds: dict[str, Scenario]) -> None:
    assert reason("G[0,50] not_enter(kitchen)", worlds["houseworld"]) == (
        "the STL asks for no visit at all (it only avoids places): which place should the robot go to?"
    )
    assert reason("true", worlds["houseworld"]) == (
        "the STL asks for no visit at all (it names no place): which place should the robot go to?"
    )
    assert reason("any(F[0,10] enter(c1)) | all(G[0,10] not_enter(o1))", worlds["rover"]) == (
        "the STL is already true where the robots start (a1 in c1, a2 in c1, a3 in c2) and anywhere else, "
        "so they need not move: did you mean to visit a place?"
    )


def test_a_visit_of_the_start_room_is_a_real_task(worlds: dict[str, Scenario]) -> None:
    house = worlds["houseworld"]
    in_kitchen = house.with_starts([house.region("kitchen").shape.center])
    assert reason("F[0,50] enter(kitchen)", in_kitchen) is None
    assert reason("F[0,50] enter(kitchen) | G[0,50] not_enter(bedroom)", in_kitchen) == (
        "the STL is already true where the robot starts (robot in kitchen) and anywhere else, so it need not move: "
        "did you mean to visit a place?"
    )


def test_without_starts_only_the_no_visit_test_runs(worlds: dict[str, Scenario]) -> None:
    house = worlds["houseworld"]
    unplaced = replace(house, agents=tuple(replace(agent, start=()) for agent in house.agents))
    assert NO_VISIT in reason("G[0,50] not_enter(kitchen)", unplaced)
    assert reason("F[0,50] enter(kitchen) | G[0,50] not_enter(bedroom)", unplaced) is None


HOUSE = load_scenario("houseworld")
TEAM = load_scenario("rover")


@pytest.mark.parametrize("world", [HOUSE, TEAM], ids=["houseworld", "rover"])
@settings(max_examples=200, deadline=None)
@given(data=st.data())
def test_the_shortcut_before_the_monitor_is_sound(world: Scenario, data: st.DataObject) -> None:
    """Where the shortcut says 'false for robots at rest', the exact monitor agrees."""
    strategy = team_formulas if world.is_multi_agent else formulas
    formula = resolve_horizon(data.draw(strategy(world.region_names, max_leaves=5, constants=False)), world.horizon)
    if _surely_false_at_start(formula, world):
        assert not satisfies(formula, _standing_still(world), world)


def test_the_shortcut_sees_a_visit_of_an_unvisited_room() -> None:
    formula = resolve_horizon(parse("F[0,inf] enter(kitchen) & G[0,inf] not_enter(living_room)"), HOUSE.horizon)
    assert _surely_false_at_start(formula, HOUSE)
    assert not _surely_false_at_start(resolve_horizon(parse("G[0,inf] not_enter(kitchen)"), HOUSE.horizon), HOUSE)
