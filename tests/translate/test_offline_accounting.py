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
                                "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(dining_room))",
                                "F[0,inf] ((enter(kitchen) | enter(dining_room)) & F[0,inf] enter(bedroom))"),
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
