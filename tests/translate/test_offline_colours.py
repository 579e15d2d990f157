"""Colour references of the offline translator end to end: colour words from data (modifiers,
'-hued', 'washed in', 'a shade near'), plural and counted colour references, and the refusals of
colours the scene does not have or that name several regions.

Rows are as in :mod:`test_offline_constructs`: an instruction and the exact STL it must become, or
``refuse:`` and a pattern the error matches (a ``.`` stands for a bracket).
"""

from __future__ import annotations

from itertools import combinations

import pytest
from construct_rows import C, H, O, R, W, Rows, check_row, parametrized
from scenes import FAMILIES, scenario

from autotamp.translate.offline import translate


def any_two(names: list[str]) -> str:
    """The STL of visiting any two of ``names``: a disjunction over the pairs."""
    return " | ".join(f"F[0,inf] enter({a}) & F[0,inf] enter({b})" for a, b in combinations(names, 2))


DOORS = [f"door{i}" for i in range(1, 6)]
SPOTS = [f"o{i}" for i in range(1, 5)]
GOALS = [f"g{i}" for i in range(1, 5)]

COLOURS: Rows = {
    "colour words from data": [
        (H, "Stay in the saffron-hued lavatory for 3 seconds.", "F[0,inf] G[0,3] enter(restroom)"),
        (H, "Never enter the jade-tinted chamber, and go to a room washed in vermilion.",
         "G[0,inf] not_enter(master_bedroom) & F[0,inf] enter(restroom2)"),
        (H, "Go to a shade near red, then the mint-coloured room.",
         "F[0,inf] (enter(restroom2) & F[0,inf] enter(master_bedroom))"),
        (H, "Visit the sea-foam room and the light pink room.",
         "F[0,inf] enter(master_bedroom) & F[0,inf] enter(bedroom)"),
        (C, "Go to a goldenrod key.", "F[0,inf] (enter(key1) | enter(key2) | enter(key3) | enter(key4) | enter(key5))"),
        (O, "Some robot must visit the ruby room.", "any(F[0,inf] enter(cooking_room))"),
        (R, "Some robot must visit every teal station.", "any(F[0,inf] enter(c1)) & any(F[0,inf] enter(c2))"),
        (W, "Some robot must reach each cerulean goal.",
         "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2)) & any(F[0,inf] enter(g3)) & any(F[0,inf] enter(g4))"),
    ],
    "plural colour references": [
        (H, "Go to the yellow ones.", "F[0,inf] enter(restroom)"),
        (H, "Visit the blue ones.", "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Avoid the kitchen and visit the blue ones.",
         "G[0,inf] not_enter(kitchen) & F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Visit the green room, then the yellow ones.",
         "F[0,inf] (enter(master_bedroom) & F[0,inf] enter(restroom))"),
        (H, "Visit the deep blue rooms.", "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (C, "Visit the yellow ones.", " & ".join(f"F[0,inf] enter(key{i})" for i in range(1, 6))),
        (O, "Some robot must visit the blue ones.", " & ".join(f"any(F[0,inf] enter(ingredients{i}))"
                                                               for i in range(1, 5))),
        (R, "Some robot must visit the navy ones.", " & ".join(f"any(F[0,inf] enter(o{i}))" for i in range(1, 5))),
        (W, "Some robot must reach the azure ones.", " & ".join(f"any(F[0,inf] enter(g{i}))" for i in range(1, 5))),
    ],
    "counted colour references": [
        (C, "Visit two doors of a reddish shade.", any_two(DOORS)),
        (C, "Visit two crimson doors.", any_two(DOORS)),
        (C, "Visit the two red doors.", "refuse:'the two red doors' means 2 regions but 5 match"),
        (H, "Visit two blue rooms.", "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"),
        (H, "Visit two rooms of a reddish shade.",
         "refuse:'two rooms of a reddish shade' means 2 regions but 1 match: restroom2"),
        (O, "Some robot must visit three cobalt ingredients.",
         "any(" + " | ".join(" & ".join(f"F[0,inf] enter(ingredients{i})" for i in trio)
                             for trio in combinations(range(1, 5), 3)) + ")"),
        (R, "Some robot must visit two cerulean observation spots.", f"any({any_two(SPOTS)})"),
        (W, "Some robot must reach two sky-blue goals.", f"any({any_two(GOALS)})"),
    ],
    "colours by size": [
        (H, "Go to the smaller blue room, then the larger blue room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Go to the smaller cobalt room first, then the larger navy room.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] enter(living_room))"),
        (H, "Visit the larger periwinkle room.", "F[0,inf] enter(living_room)"),
        (C, "Visit the larger azure goal, then the smaller one.",
         "F[0,inf] (enter(goal1) & F[0,inf] enter(goal2))"),
        (C, "Visit the smaller golden key.", "refuse:key1, key2, key3, key4, key5 are the same size"),
        (O, "Some robot must visit the smallest blue ingredient.", "refuse:are the same size"),
        (R, "Some robot must visit the larger green station.", "refuse:c1, c2 are the same size"),
        (W, "Some robot must reach the largest blue goal.", "refuse:g1, g2, g3, g4 are the same size"),
    ],
    "colours refused": [
        (H, "Go to the blue room.", "refuse:'the blue room' could mean living_room or exercise_room"),
        (H, "Go to the periwinkle room.", "refuse:'the periwinkle room' could mean living_room or exercise_room"),
        (H, "Go to the orange room.", "refuse:no region matches 'the orange room'; the regions are kitchen"),
        (H, "Go to the orange room.", "refuse:purple dining room.; none of their colours .cyan, red, green, pink, "
                                      "blue, yellow, purple. is orange or near it"),
        (H, "Avoid the sand, then go to the kitchen.", "refuse:'sand' names no place by itself"),
        (C, "Visit the purple key.", "refuse:none of their colours .blue, yellow, red. is purple or near it"),
        (O, "Some robot must visit the orange room.", "refuse:none of their colours .blue, red. is orange"),
        (R, "Some robot must visit the pink station.", "refuse:is pink or near it"),
        (W, "Some robot must reach the yellow goal.", "refuse:none of their colours .blue. is yellow"),
    ],
}


@parametrized(COLOURS)
def test_colour_reference(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)


def test_every_colour_construct_has_rows_on_every_scenario_family() -> None:
    family_of = {name: family for family, names in FAMILIES.items() for name in names}
    for construct, rows in COLOURS.items():
        assert {family_of[row[0]] for row in rows} == set(FAMILIES), construct


PERSON = {
    "master_bedroom": "jade emerald olive lime mint",
    "restroom": "saffron mustard gold lemon amber canary chartreuse",
    "restroom2": "vermilion crimson scarlet maroon coral",
    "kitchen": "teal turquoise aqua",
    "bedroom": "rose magenta mauve blush",
    "dining_room": "lavender violet lilac plum fuchsia",
}
"""Survey colour words and the houseworld room a person takes each for, as the translator does.
Not here: the blues (below), which mean both blue rooms, and four that resolve otherwise: salmon
(the red restroom2: the nearer of its pink and red), burgundy (purple: the nearer of its red and
purple), ochre (refused: its neighbours are browns) and peach (refused: it counts as orange)."""


@pytest.mark.parametrize(("word", "region"), [(w, r) for r, words in PERSON.items() for w in words.split()])
def test_survey_colour_words_name_the_room_a_person_would(word: str, region: str) -> None:
    assert translate(f"Go to the {word} room.", scenario("houseworld")).text == f"F[0,inf] enter({region})"


@pytest.mark.parametrize("word", ["navy", "azure", "cobalt", "cerulean", "periwinkle"])
def test_survey_blues_mean_both_blue_rooms(word: str) -> None:
    result = translate(f"Visit both {word} rooms.", scenario("houseworld"))
    assert result.text == "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room)"


@pytest.mark.parametrize("instruction", ["Visit every room that is neither blue nor green.",
                                         "Go to all the rooms that are not blue or green."])
def test_every_room_of_neither_colour_visits_the_others(instruction: str) -> None:
    """Once 'never enter any room' (planned trivially); then the second colour became a disjunct."""
    assert translate(instruction, scenario("houseworld")).text == (
        "F[0,inf] enter(kitchen) & F[0,inf] enter(restroom2) & F[0,inf] enter(bedroom) & F[0,inf] enter(restroom) & "
        "F[0,inf] enter(dining_room)")
