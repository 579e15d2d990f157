"""Plain-English explanations: idiomatic readings of the common patterns, a literal one for the rest.

The tables give the exact English for each pattern on the built-in scenarios; the properties
check that explain is total and deterministic, that it names every region and robot a formula
names, and that it never drops a window's bound.
"""

from __future__ import annotations

import math
import re
from functools import cache

import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import REGIONS, formulas, team_formulas

import autotamp.stl
from autotamp.stl.ast import TRUE, Always, Enter, Eventually, Formula, Interval, NotEnter, Temporal, Until
from autotamp.stl.explain import explain
from autotamp.stl.parser import parse
from autotamp.stl.printer import format_number, to_text
from autotamp.world.files import load_scenario
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, Region, Scenario


@cache
def scenario(name: str) -> Scenario:
    return load_scenario(name)


def said(name: str, text: str) -> str:
    return explain(parse(text), scenario(name))


HOUSEWORLD = [
    # the brief's example, with the horizon written inf and as the scenario's 50 s
    (
        "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)",
        "Visit the cyan kitchen, then the pink bedroom; never enter the blue living room.",
    ),
    (
        "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)",
        "Visit the cyan kitchen, then the pink bedroom; never enter the blue living room.",
    ),
    # visit chains, with and without windows
    (
        "F (enter(kitchen) & F (enter(bedroom) & F enter(master_bedroom)))",
        "Visit the cyan kitchen, then the pink bedroom, then the green master bedroom.",
    ),
    ("F[0,10] enter(kitchen)", "Visit the cyan kitchen within 10 s."),
    (
        "F[0,10] (enter(kitchen) & F[0,5] enter(bedroom))",
        "Visit the cyan kitchen within 10 s, then the pink bedroom within 5 s after that.",
    ),
    (
        "F (enter(kitchen) & F[2,5] (enter(bedroom) & F enter(restroom)))",
        "Visit the cyan kitchen, then the pink bedroom between 2 and 5 s after that, then the yellow restroom.",
    ),
    ("F[2,8] enter(dining_room)", "Visit the purple dining room between 2 and 8 s."),
    ("F[3,inf] enter(dining_room)", "Visit the purple dining room after 3 s."),
    ("F[4,4] enter(dining_room)", "Visit the purple dining room at 4 s."),
    # stays
    ("F[0,inf] G[0,5] enter(bedroom)", "Stay in the pink bedroom for 5 s."),
    ("F[0,10] G[0,5] enter(bedroom)", "Reach the pink bedroom within 10 s and stay there for 5 s."),
    ("F G[0,inf] enter(master_bedroom)", "End in the green master bedroom and stay there."),
    ("F[0,20] G enter(master_bedroom)", "Reach the green master bedroom within 20 s and stay there until the end."),
    (
        "F (enter(kitchen) & F G[0,3] enter(bedroom))",
        "Visit the cyan kitchen, then stay in the pink bedroom for 3 s.",
    ),
    ("G enter(living_room)", "Stay in the blue living room the whole time."),
    ("G[0,10] enter(living_room)", "Stay in the blue living room during the first 10 s."),
    # avoidance
    ("G not_enter(living_room)", "Never enter the blue living room."),
    ("G (not_enter(living_room) & not_enter(kitchen))", "Never enter the blue living room or the cyan kitchen."),
    ("G[0,10] not_enter(kitchen)", "Do not enter the cyan kitchen during the first 10 s."),
    ("G[5,20] not_enter(kitchen)", "Do not enter the cyan kitchen between 5 and 20 s."),
    ("G[5,inf] not_enter(kitchen)", "Do not enter the cyan kitchen from 5 s on."),
    # until
    (
        "not_enter(bedroom) U enter(living_room)",
        "Do not enter the pink bedroom until you have visited the blue living room.",
    ),
    (
        "not_enter(bedroom) U (enter(living_room) & F enter(bedroom))",
        "Do not enter the pink bedroom until you have visited the blue living room, then visit the pink bedroom.",
    ),
    (
        "not_enter(bedroom) U[0,10] enter(living_room)",
        "Do not enter the pink bedroom until you have visited the blue living room within 10 s.",
    ),
    (
        "enter(kitchen) U enter(dining_room)",
        "Stay in the cyan kitchen until you reach the purple dining room.",
    ),
    # disjunctions and conjunctions of visits
    ("F (enter(kitchen) | enter(restroom2))", "Visit the cyan kitchen or the red restroom."),
    ("F enter(kitchen) | F enter(restroom2)", "Visit the cyan kitchen or the red restroom."),
    (
        "F[0,10] enter(kitchen) | F G[0,5] enter(bedroom)",
        "Either visit the cyan kitchen within 10 s, or stay in the pink bedroom for 5 s.",
    ),
    (
        "F enter(kitchen) & F enter(restroom2) & F enter(restroom)",
        "Visit the cyan kitchen, the red restroom and the yellow restroom (in any order).",
    ),
    (
        "F enter(kitchen) & G not_enter(living_room) & F enter(bedroom)",
        "Visit the cyan kitchen and the pink bedroom (in any order); never enter the blue living room.",
    ),
    (
        "F[0,5] enter(kitchen) & F[0,9] enter(bedroom)",
        "Visit the cyan kitchen within 5 s and the pink bedroom within 9 s (in any order).",
    ),
    (
        "F (enter(kitchen) & F enter(bedroom) & F enter(restroom))",
        "Visit the cyan kitchen, then the pink bedroom and the yellow restroom (in any order).",
    ),
    # recurring visits
    (
        "G F[0,4] (enter(kitchen) | enter(bedroom))",
        "Visit the cyan kitchen or the pink bedroom at least every 4 s.",
    ),
    (
        "G[0,20] F[0,4] enter(kitchen)",
        "Visit the cyan kitchen at least every 4 s during the first 20 s.",
    ),
    # constants and the start
    ("true", "Nothing is required (obstacles are always avoided)."),
    ("true & true", "Nothing is required (obstacles are always avoided)."),
    ("true & F enter(kitchen)", "Visit the cyan kitchen."),
    ("false", "This can never be satisfied (false)."),
    ("enter(kitchen)", "Start in the cyan kitchen."),
    ("not_enter(kitchen)", "Start outside the cyan kitchen."),
    # literal readings
    (
        "enter(kitchen) -> F enter(bedroom)",
        "If you start in the cyan kitchen, then you visit the pink bedroom.",
    ),
    (
        "G (enter(kitchen) -> F[0,5] enter(bedroom))",
        "At all times, if you are in the cyan kitchen, then you visit the pink bedroom within 5 s after that.",
    ),
    (
        "F (enter(kitchen) & F enter(bedroom)) -> G not_enter(living_room)",
        "If (you visit the cyan kitchen, then the pink bedroom), then you never enter the blue living room.",
    ),
    (
        "enter(kitchen) <-> G not_enter(bedroom)",
        "You start in the cyan kitchen if and only if you never enter the pink bedroom.",
    ),
    ("!F enter(bedroom)", "It is not the case that you visit the pink bedroom."),
    ("!enter(bedroom)", "You are not in the pink bedroom at the start."),
    ("!not_enter(bedroom)", "You are not outside the pink bedroom at the start."),
    (
        "!(F enter(kitchen) & F enter(bedroom))",
        "It is not the case that (you visit the cyan kitchen and the pink bedroom (in any order)).",
    ),
    (
        "F (enter(kitchen) & enter(bedroom))",
        "At some time, you are in the cyan kitchen and you are in the pink bedroom.",
    ),
    (
        "F[0,10] G not_enter(bedroom)",
        "At some time within 10 s, you never enter the pink bedroom from then on.",
    ),
    (
        "G[0,10] F[1,3] enter(kitchen)",
        "At all times during the first 10 s, you visit the cyan kitchen between 1 and 3 s after that.",
    ),
    (
        "(enter(kitchen) U enter(bedroom)) U enter(restroom)",
        "(You stay in the cyan kitchen until you reach the pink bedroom) until you are in the yellow restroom,"
        " which must happen eventually.",
    ),
    (
        "(enter(kitchen) | enter(bedroom)) U[0,8] enter(restroom)",
        "(You are in the cyan kitchen or you are in the pink bedroom) until you are in the yellow restroom,"
        " which must happen within 8 s.",
    ),
    (
        "F[0,0] enter(kitchen)",
        "Visit the cyan kitchen at the start.",
    ),
]

OTHER_SCENARIOS = [
    (
        "chip-env1",
        "F[0,50] enter(goal1) & F[0,50] enter(goal2) & not_enter(door1) U[0,50] enter(key1)"
        " & not_enter(door3) U[0,50] enter(key3)",
        "Visit goal 1 and goal 2 (in any order); do not enter door 1 until you have visited key 1;"
        " do not enter door 3 until you have visited key 3.",
    ),
    (
        "chip-env1",
        "F (enter(key2) & F enter(goal1)) & G not_enter(wall5)",
        "Visit key 2, then goal 1; never enter wall 5.",
    ),
    (
        "rover",
        "any(F[0,10] (enter(o1) & F[0,2] (enter(t1) | enter(t2)))) & all(G[0,10] F[0,4] (enter(c1) | enter(c2)))",
        "Some robot visits observation spot 1, then transmitter 1 or transmitter 2 within 2 s after that;"
        " every robot visits charging station 1 or charging station 2 at least every 4 s.",
    ),
    (
        "rover",
        "F enter(o1, a2) & F enter(o2, a2) & G not_enter(t1, a1)",
        "Robot a2 visits observation spot 1 and observation spot 2 (in any order);"
        " robot a1 never enters transmitter 1.",
    ),
    (
        "rover",
        "not_enter(t1, a3) U (enter(o3, a3) & F[0,2] enter(t1, a3))",
        "Robot a3 does not enter transmitter 1 until it has visited observation spot 3,"
        " then visits transmitter 1 within 2 s after that.",
    ),
    (
        "rover",
        "any(F enter(o1) & G not_enter(t1))",
        "Some robot visits observation spot 1, and also never enters transmitter 1.",
    ),
    (
        "rover",
        "any(G (enter(o1) -> F[0,2] enter(t1)))",
        "For some robot, at all times, if it is in observation spot 1,"
        " then it visits transmitter 1 within 2 s after that.",
    ),
    (
        "rover",
        "F (enter(o1, a1) & F enter(o2, a2))",
        "At some time, robot a1 is in observation spot 1 and robot a2 visits observation spot 2 afterwards.",
    ),
    (
        "rover",
        "enter(o1, a1) -> G not_enter(o1, a2)",
        "If robot a1 starts in observation spot 1, then robot a2 never enters observation spot 1.",
    ),
    (
        "wall",
        "any(F[0,5] G[0,5] enter(g1)) & any(F[0,5] G[0,5] enter(g2))",
        "Some robot ends in goal 1 and stays there; some robot ends in goal 2 and stays there.",
    ),
    (
        "wall",
        "all(F[0,3] G[0,1] (enter(g1) | enter(g2)))",
        "For every robot, at some time within 3 s, at all times for 1 s after that,"
        " it is in goal 1 or it is in goal 2.",
    ),
    ("wall", "F[0,4] enter(g4, a4)", "Robot a4 visits goal 4 within 4 s."),
]


@pytest.mark.parametrize(("text", "expected"), HOUSEWORLD, ids=[text for text, _ in HOUSEWORLD])
def test_houseworld_patterns(text: str, expected: str) -> None:
    assert said("houseworld", text) == expected


@pytest.mark.parametrize(
    ("name", "text", "expected"), OTHER_SCENARIOS, ids=[f"{name}: {text}" for name, text, _ in OTHER_SCENARIOS]
)
def test_other_scenarios(name: str, text: str, expected: str) -> None:
    assert said(name, text) == expected


REGION_NAMES = [
    ("houseworld", "master_bedroom", "the green master bedroom"),
    ("houseworld", "restroom", "the yellow restroom"),
    ("houseworld", "restroom2", "the red restroom"),
    ("houseworld", "living_room", "the blue living room"),
    ("houseworld", "wall1", "the black left wall"),
    ("chip-env1", "key2", "key 2"),
    ("chip-env1", "door3", "door 3"),
    ("chip-env1", "goal1", "goal 1"),
    ("rover", "c1", "charging station 1"),
    ("wall", "g3", "goal 3"),
    ("overcooked", "cooking_room", "the red cooking room"),
    ("drone-window", "pad2", "landing pad 2"),
    ("houseworld", "secret_lab", "secret lab"),  # unknown to the scenario: its name, spaced
]


@pytest.mark.parametrize(("name", "region", "expected"), REGION_NAMES)
def test_region_names(name: str, region: str, expected: str) -> None:
    agent = None if len(scenario(name).agents) == 1 else scenario(name).agent_names[0]
    assert explain(Eventually(Interval(0, math.inf), Enter(region, agent)), scenario(name)).count(expected) == 1


def test_regions_without_a_function_are_named_by_colour_and_name() -> None:
    box = Polytope.box([0, 0], [1, 1])
    world = Scenario(
        name="flat",
        workspace=Polytope.box([0, 0], [4, 4]),
        regions=(Region("kitchen", box, colour="cyan"), Region("pantry_2", box, colour="")),
        agents=(Agent("robot", (2.0, 2.0), (0.1, 0.1), vmax=1.0),),
        horizon=10,
    )
    formula = parse("F (enter(kitchen) & F enter(pantry_2))")
    assert explain(formula, world) == "Visit the cyan kitchen, then the pantry 2."


def test_explain_is_exported() -> None:
    assert autotamp.stl.explain is explain
    assert "explain" in autotamp.stl.__all__


# -- properties -----------------------------------------------------------------------------------

ROVER_REGIONS = ("o1", "t2", "c1", "wall9")
NAMES = {
    "kitchen": "the cyan kitchen",
    "bedroom": "the pink bedroom",
    "living_room": "the blue living room",
    "restroom2": "the red restroom",
    "o1": "observation spot 1",
    "t2": "transmitter 2",
    "c1": "charging station 1",
    "wall9": "wall 9",
}
assert set(REGIONS) <= set(NAMES)

single_agent = formulas(max_leaves=10)
multi_agent = formulas(ROVER_REGIONS, ("a1", "a2", "a3"), max_leaves=10) | team_formulas(ROVER_REGIONS, max_leaves=10)
any_world = st.one_of(
    single_agent.map(lambda f: (f, "houseworld")),
    multi_agent.map(lambda f: (f, "rover")),
)


def well_formed(sentence: str) -> bool:
    """One capitalised sentence with a full stop, balanced parentheses and no template left over."""
    depth = 0
    for char in sentence:
        depth += {"(": 1, ")": -1}.get(char, 0)
        if depth < 0:
            return False
    return (
        depth == 0
        and sentence.endswith(".")
        and sentence.lstrip("(")[:1].isupper()
        and "  " not in sentence
        and "{" not in sentence
        and " ," not in sentence
    )


@given(any_world)
def test_total_and_deterministic(case: tuple[Formula, str]) -> None:
    formula, name = case
    first = explain(formula, scenario(name))
    assert isinstance(first, str) and well_formed(first), first
    assert explain(formula, scenario(name)) == first
    # an equal tree built anew (through the text form) and a freshly loaded scenario read the same
    assert explain(parse(to_text(formula)), load_scenario(name)) == first


@given(any_world)
def test_every_region_and_robot_named_is_said(case: tuple[Formula, str]) -> None:
    formula, name = case
    sentence = explain(formula, scenario(name))
    for atom in formula.atoms():
        assert NAMES[atom.region] in sentence, (to_text(formula), sentence)
        if atom.agent is not None:
            assert re.search(rf"\b[Rr]obot {atom.agent}\b", sentence), (to_text(formula), sentence)


def windows(formula: Formula) -> list[Interval]:
    return [node.interval for node in formula.walk() if isinstance(node, (Temporal, Until))]


@given(any_world)
def test_no_bound_is_dropped(case: tuple[Formula, str]) -> None:
    """Every bound that matters is said: a finite end before the horizon and a start after 0."""
    formula, name = case
    sentence = explain(formula, scenario(name))
    for window in windows(formula):
        if 0 < window.hi < scenario(name).horizon:
            assert re.search(rf"\b{re.escape(format_number(window.hi))} s\b", sentence), (to_text(formula), sentence)
        if window.lo > 0:
            assert re.search(rf"\b{re.escape(format_number(window.lo))} (s|and)\b", sentence), (
                to_text(formula),
                sentence,
            )


def test_a_bound_past_the_horizon_is_unsaid_but_one_before_it_is_not() -> None:
    near = Always(Interval(0, 49), NotEnter("kitchen"))
    assert explain(near, scenario("houseworld")) == "Do not enter the cyan kitchen during the first 49 s."
    for hi in (50, 70, math.inf):
        far = Always(Interval(0, hi), NotEnter("kitchen"))
        assert explain(far, scenario("houseworld")) == "Never enter the cyan kitchen."


def test_true_conjuncts_are_dropped_but_nothing_else() -> None:
    formula = parse("true & G not_enter(kitchen) & true")
    assert explain(formula, scenario("houseworld")) == "Never enter the cyan kitchen."
    assert explain(TRUE, scenario("rover")) == "Nothing is required (obstacles are always avoided)."
