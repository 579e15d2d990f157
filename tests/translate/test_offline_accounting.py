"""Accounting: a reading that lost what the instruction names is refused, each check alone and end to end."""

from __future__ import annotations

import pytest
from scenes import scenario

from autotamp.stl.parser import parse
from autotamp.translate.offline import TranslationError, translate
from autotamp.translate.offline.accounting import CHECKS, account
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import tokenise

# check name -> (scenario, instruction, a reading that fails only that check, a reading that passes)
CHECK_ROWS = {
    "every robot named has a part": ("wall", "Goal 1 is reached by agent a1 and goal 2 by a2.",
                                     "any(F[0,inf] enter(g1)) & F[0,inf] enter(g2, a2)",
                                     "F[0,inf] enter(g1, a1) & F[0,inf] enter(g2, a2)"),
    "no place twice in a row": ("houseworld", "Go to the kitchen or the dining room, then the bedroom.",
                                "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(dining_room)) & F[0,inf] enter(bedroom)",
                                "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
    "every place named is in the task": ("rover", "Some rover goes to every observation spot, then to a transmitter within 2 s.",
                                         "any(F[0,2] (enter(t1) | enter(t2)))",
                                         "any(F[0,inf] (enter(o1) & F[0,2] (enter(t1) | enter(t2))))"),
    "every time said bounds a window": ("houseworld", "Reach the kitchen within 10 seconds, then the dining room.",
                                        "F[0,inf] (enter(kitchen) & F[0,inf] enter(dining_room))",
                                        "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
    "several visits do not follow each of several places": (
        "chip-env1", "Reach goals 1 and 2 and take keys 1 and 2.",
        "F[0,inf] (enter(goal1) & F[0,inf] enter(key1) & F[0,inf] enter(key2)) & "
        "F[0,inf] (enter(goal2) & F[0,inf] enter(key1) & F[0,inf] enter(key2))",
        "F[0,inf] enter(goal1) & F[0,inf] enter(goal2) & F[0,inf] enter(key1) & F[0,inf] enter(key2)"),
    "every number said is in the task": ("houseworld", "Visit room 6, then room 3.",
                                         "F[0,inf] enter(exercise_room)",
                                         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(master_bedroom))"),
    "every stay is asked for": ("houseworld", "In the time of 10 seconds go to the kitchen.",
                                "F[0,inf] G[0,10] enter(kitchen)", "F[0,10] enter(kitchen)"),
}


def test_every_check_has_a_row() -> None:
    assert {check.name for check in CHECKS} == set(CHECK_ROWS)


@pytest.mark.parametrize("name", CHECK_ROWS)
def test_check_fails_alone_on_a_lossy_reading(name: str) -> None:
    world, instruction, lossy, faithful = CHECK_ROWS[name]
    scene = scene_of(scenario(world))
    tokens = tokenise(instruction, scene.lexicon)
    failing = [check.name for check in CHECKS if check.fails(tokens, parse(lossy), scene)]
    assert failing == [name]
    assert account(tokens, parse(faithful), scene) is None


@pytest.mark.parametrize(("world", "instruction", "robot"), [
    ("wall", "Goal 1 is to be reached by agent a1, goal 2 by a2, goal 3 by a3, and goal 4 by a4.", "a1"),
    ("overcooked", "Kindly have agent a1 fetch from the first ingredient station and agent a2 from the fourth.", "a1"),
])
def test_a_named_robot_is_never_dropped_silently(world: str, instruction: str, robot: str) -> None:
    """The reading gives the robot a part, or the refusal asks about it: never a plan without it."""
    try:
        translation = translate(instruction, scenario(world))
    except TranslationError as error:
        assert robot in str(error)
    else:
        assert {atom.agent for atom in translation.formula.atoms()} >= {robot}


def test_a_robot_of_an_every_robot_task_needs_no_part_of_its_own() -> None:
    scene = scene_of(scenario("wall"))
    tokens = tokenise("Every robot, robot 1 included, visits goal 1.", scene.lexicon)
    assert account(tokens, parse("all(F[0,inf] enter(g1))"), scene) is None


@pytest.mark.parametrize("instruction", [
    "Visit every room but the master bedroom, the bedroom and the restrooms.",
    "Tour every room that is neither a bedroom nor a restroom.",
    "Go to all rooms except the bedrooms; never enter the kitchen.",
])
def test_places_set_aside_need_no_part(instruction: str) -> None:
    """A place named after 'but', 'except' or a negation may be named to be left out."""
    scene = scene_of(scenario("houseworld"))
    tokens = tokenise(instruction, scene.lexicon)
    reading = "F[0,inf] enter(living_room) & F[0,inf] enter(dining_room) & G[0,inf] not_enter(kitchen)"
    check = next(c for c in CHECKS if c.name == "every place named is in the task")
    assert check.fails(tokens, parse(reading), scene) is None


def test_a_place_named_after_the_exception_ends_needs_a_part() -> None:
    """The exception ends at the next verb: 'but not the bedroom; visit the kitchen' must show the kitchen."""
    scene = scene_of(scenario("houseworld"))
    tokens = tokenise("Avoid every room but the bedroom; then visit the kitchen.", scene.lexicon)
    check = next(c for c in CHECKS if c.name == "every place named is in the task")
    assert check.fails(tokens, parse("G[0,inf] not_enter(living_room)"), scene) is not None


def test_a_time_said_in_minutes_is_matched_in_seconds() -> None:
    scene = scene_of(scenario("houseworld"))
    tokens = tokenise("Reach the kitchen within 2 minutes.", scene.lexicon)
    check = next(c for c in CHECKS if c.name == "every time said bounds a window")
    assert check.fails(tokens, parse("F[0,120] enter(kitchen)"), scene) is None
    assert check.fails(tokens, parse("F[0,2] enter(kitchen)"), scene) is not None


@pytest.mark.parametrize(("world", "instruction", "reading"), [
    ("houseworld", "Get to the kitchen by time 20.", "F[0,20] enter(kitchen)"),
    ("wall", "All four goals, each by some robot.", "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & "
                                                     "any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ("rover", "Each of the three rovers recharges every 4 s.", "all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
])
def test_numbers_that_are_times_counts_or_the_team_are_accounted(world: str, instruction: str, reading: str) -> None:
    scene = scene_of(scenario(world))
    tokens = tokenise(instruction, scene.lexicon)
    check = next(c for c in CHECKS if c.name == "every number said is in the task")
    assert check.fails(tokens, parse(reading), scene) is None


def test_one_visit_after_each_place_is_no_repeat() -> None:
    """'Each ingredient, then the cooking room' repeats one follow-up visit: that is what it means."""
    scene = scene_of(scenario("overcooked"))
    tokens = tokenise("Some robot takes each ingredient to the cooking room.", scene.lexicon)
    reading = " & ".join(f"any(F[0,inf] (enter(ingredients{i}) & F[0,inf] enter(cooking_room)))" for i in range(1, 5))
    check = next(c for c in CHECKS if c.name == "several visits do not follow each of several places")
    assert check.fails(tokens, parse(reading), scene) is None


def test_a_choice_then_one_of_its_places_is_twice_in_a_row() -> None:
    scene = scene_of(scenario("rover"))
    tokens = tokenise("Observe every spot, then a transmitter.", scene.lexicon)
    reading = "any(F[0,inf] (enter(o1) & F[0,inf] ((enter(o1) | enter(o2)) & F[0,2] enter(t1))))"
    check = next(c for c in CHECKS if c.name == "no place twice in a row")
    assert check.fails(tokens, parse(reading), scene) is not None
