"""Passages: each rule of RULES alone on formulas, the notes, and what is left for the conflict check."""

from __future__ import annotations

import pytest
from construct_rows import C, Rows, check_row, parametrized
from scenes import scenario

from autotamp.stl.ast import conjunction
from autotamp.stl.parser import parse
from autotamp.stl.printer import to_text
from autotamp.translate.offline.passages import RULES, as_passages
from autotamp.translate.offline.scene import scene_of

# rule -> (a reading it rewrites, what it becomes)
RULE_ROWS = {
    "a visit of the passage after a place": ("F[0,inf] (enter(key2) & F[0,inf] enter(door2))",
                                             "not_enter(door2) U[0,inf] enter(key2)"),
    "the same inside its guard": ("not_enter(door2) U[0,inf] (enter(key2) & F[0,inf] enter(door2))",
                                  "not_enter(door2) U[0,inf] enter(key2)"),
    "a visit of the passage beside its guard": ("not_enter(door1) U[0,inf] enter(key1) & F[0,inf] G[0,inf] enter(door1)",
                                                "not_enter(door1) U[0,inf] enter(key1)"),
}


def _passed(reading: str) -> tuple[str, list[str]]:
    parts, notes = as_passages([parse(reading)], scene_of(scenario(C)))
    return to_text(conjunction(*parts)), notes


def test_every_rule_has_a_row() -> None:
    assert {rule.name for rule in RULES} == set(RULE_ROWS)


@pytest.mark.parametrize("name", RULE_ROWS)
def test_a_rule_reads_its_part_as_a_precedence(name: str) -> None:
    reading, expected = RULE_ROWS[name]
    text, notes = _passed(reading)
    assert text == to_text(parse(expected))
    assert len(notes) == 1 and "not visited" in notes[0]


@pytest.mark.parametrize("reading", [
    "F[0,inf] enter(door2)",  # no guard says when: the conflict check asks
    "F[0,inf] (enter(key2) & F[0,inf] enter(goal1))",  # a place the robot fits in
    "F[0,inf] (enter(goal1) & F[0,inf] enter(door2))",  # not the door's key: not about opening it
    "F[0,10] (enter(key2) & F[0,inf] enter(door2))",  # a deadline: said about the key, kept for the check
])
def test_other_parts_are_left_alone(reading: str) -> None:
    assert _passed(reading) == (to_text(parse(reading)), [])


CONSTRUCTS: Rows = {
    "a door said after its key is passed after it": [
        (C, "Stay in goal 2 for 3 s; key 2 first, and only after that door 2.",
         "F[0,inf] G[0,3] enter(goal2) & not_enter(door2) U[0,inf] enter(key2)"),
        (C, "Reach goal 1; door 3 only after key 3.", "F[0,inf] enter(goal1) & not_enter(door3) U[0,inf] enter(key3)"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
