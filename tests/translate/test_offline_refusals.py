"""The offline translator refuses, naming the words, rather than guess."""

from __future__ import annotations

import pytest
from scenes import scenario

from autotamp.translate.offline import TranslationError, translate

REFUSALS = [
    ("houseworld", "juggle the plates then go to the kitchen", "could not understand 'juggle': what should the robot do"),
    ("houseworld", "Go to the kitchen then fly to the moon.", "could not understand 'moon' after 'the': which place is it?"),
    ("houseworld", "Stay in the kitchen for five seconds and sing", "could not understand 'sing'"),
    ("houseworld", "Go to the bathroom.", "'the bathroom' could mean restroom2 or restroom"),
    ("houseworld", "Go to the blue room.", "'the blue room' could mean living_room or exercise_room"),
    ("houseworld", "Go to the orange room.", "no region matches 'the orange room'; the regions are kitchen"),
    ("houseworld", "Go to the kitchen by time 10 then to the bedroom by time 20.", "a time of day after an earlier visit"),
    ("houseworld", "until the kitchen", "'until the kitchen' has no clause it applies to"),
    ("houseworld", "   ", "the instruction is empty"),
    ("houseworld", "Visit three rooms.", "'three rooms' means 3 regions but 8 match"),
    ("overcooked", "Robot 3 goes to ingredients 1.", "'robot 3': this scenario has robots a1, a2"),
    ("chip-env2", "Visit both goals.", "'both goals' means 2 regions but 4 match"),
    ("wall", "Some robot must reach the largest goal.", "g1, g2, g3, g4 are the same size"),
    ("houseworld", "Except for the kitchen, avoid the gym.", "'except for the kitchen' excepts from nothing"),
    ("houseworld", "Never go to the kitchen for more than 5 seconds.", "a longest stay cannot be said yet"),
    ("rover", "No rover may go more than 4 seconds.", "say where the robot must keep coming back to"),
    ("houseworld", "Go to the bedroom, then the gym, then the kitchen (not before).", "say 'do not enter Y until X'"),
    ("houseworld", "Visit room n.", "could not understand 'n'"),
    ("houseworld", "Go to the nice room.", "could not understand 'nice'"),
    ("houseworld", "Visit the gym, except the kitchen.", "leaves out nothing"),
    ("houseworld", "Avoid the kitchen.", "asks for no visit at all (it only avoids places): which place"),
    ("chip-env1", "Never touch a wall.", "asks for no visit at all (it names no place)"),
    ("houseworld", "Visit the living room, and never go into the living room.",
     "asks both to visit living_room and never to enter it"),
    ("chip-env2", "Visit goal 1 and door 1.", "inside door1, which is too small to hold the robot"),
]


@pytest.mark.parametrize(("name", "instruction", "message"), REFUSALS, ids=[r[1][:40] for r in REFUSALS])
def test_refuses_naming_the_problem(name: str, instruction: str, message: str) -> None:
    with pytest.raises(TranslationError) as caught:
        translate(instruction, scenario(name))
    assert message in str(caught.value)
    assert "\n" not in str(caught.value)


def test_translation_error_is_a_value_error() -> None:
    assert issubclass(TranslationError, ValueError)
