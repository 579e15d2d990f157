"""A shared follow-up ('..., and afterwards each goes to the cooking room') said once for each robot."""

from __future__ import annotations

import pytest
from scenes import scenario

from autotamp.translate.offline import translate
from autotamp.translate.offline.distribution import distribute
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import tokenise

EACH_THEN = ("F[0,inf] (enter(ingredients1, a1) & F[0,inf] enter(cooking_room, a1)) & "
             "F[0,inf] (enter(ingredients4, a2) & F[0,inf] enter(cooking_room, a2))")

FOLLOW_UPS = [
    "Robot 1 gets ingredient 1, robot 2 gets ingredient 4, and afterwards each one goes to the cooking room.",
    "robot 1 should get ingredient 1 and robot 2 should get ingredient 4, and after picking up they each head to the cooking room",
    "Ingredient 1 is to be collected by robot 1 and ingredient 4 by robot 2; each robot must then proceed to the cooking room.",
    "a1 gets ingredient 1 and a2 gets ingredient 4, and after that you both go to the cooking room",
    "Robot 1 fetches ingredient 1 and robot 2 fetches ingredient 4; then both robots go to the cooking room.",
]


@pytest.mark.parametrize("instruction", FOLLOW_UPS, ids=[f[:40] for f in FOLLOW_UPS])
def test_each_robot_goes_on_from_its_own_visit(instruction: str) -> None:
    assert translate(instruction, scenario("overcooked")).text == EACH_THEN


@pytest.mark.parametrize(("name", "instruction"), [
    ("overcooked", "Robot 1 fetches ingredient 1 and robot 2 fetches ingredient 4; each robot goes to the cooking room."),
    ("overcooked", "Visit ingredient 1, and then each robot goes to the cooking room."),
    ("overcooked", "Robot 1 and robot 2 fetch ingredient 1, then each goes to the cooking room."),
    ("houseworld", "Go to the kitchen, then each goes to the bedroom."),
])
def test_tokens_without_a_follow_up_for_two_robots_are_left_as_they_are(name: str, instruction: str) -> None:
    """No 'then' (a separate team task), no robot list, two robots in one clause, one robot in the scene."""
    scene = scene_of(scenario(name))
    tokens = tokenise(instruction, scene.lexicon)
    assert distribute(tokens, scene) == tokens
