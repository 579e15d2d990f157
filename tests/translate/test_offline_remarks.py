"""Remarks: each rule of REMARKS alone (what it removes or replaces, and where it must not apply), then end to end."""

from __future__ import annotations

import pytest
from construct_rows import H, O, Rows, check_row, each, parametrized
from scenes import scenario

from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.remarks import REMARKS, drop_remarks
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import tokenise

# rule -> (text, the words it removes (or the marker it writes), text it must leave alone)
RULE_ROWS = {
    "a waived constraint": ("visit it, with no particular deadline, then go", "with no particular deadline",
                            "never pause in the kitchen"),
    "a word for the time itself": ("stay there for a continuous period of 5 seconds", "continuous period of",
                                   "visit the window for 5 seconds"),
    "a strict order": ("visit them in precisely the same sequence", "in precisely the same sequence", "visit them in that order"),
    "a free choice": ("visit them, in whichever order suits you", "in whichever order suits you",
                      "whichever robot gets there first must then stay in the kitchen"),
    "a heading": ("two conditions apply: visit the gym", "two conditions apply :", "the rooms: the gym"),
}


def _tokens(text: str) -> list:
    return tokenise(text, scene_of(scenario(H)).lexicon)


def test_every_rule_has_a_row() -> None:
    assert {remark.name for remark in REMARKS} == set(RULE_ROWS)


@pytest.mark.parametrize("name", RULE_ROWS)
def test_a_rule_finds_its_phrase_and_only_it(name: str) -> None:
    text, found, untouched = RULE_ROWS[name]
    rule = next(r for r in REMARKS if r.name == name)
    tokens = _tokens(text)
    spans = [s for i in range(len(tokens)) if (s := rule.find(tokens, i)) is not None]
    assert [" ".join(t.text for t in tokens[s.start:s.stop]) for s in spans[:1]] == [found]
    other = _tokens(untouched)
    assert all(rule.find(other, i) is None for i in range(len(other)))


@pytest.mark.parametrize(("text", "removed"), [
    ("without interruption for five seconds", ["without interruption"]),
    ("no ordering among them is imposed.", ["no ordering among them is imposed"]),
    ("with no constraint imposed on the order of the visits.", ["with no constraint imposed on the order of the visits"]),
    ("the gym, with no particular deadline, then the kitchen", ["with no particular deadline"]),
    ("within a time window of 10 seconds", ["time window of"]),
    ("five seconds long", ["long"]),
    ("within a 2 second window", ["window"]),
    ("the gym, though you are free to arrange them however you wish.", ["though you are free to arrange them however you wish"]),
    ("the gym; the sequence is left to your discretion", ["the sequence is left to your discretion"]),
    ("the gym, order notwithstanding: the kitchen", ["order notwithstanding"]),
    ("both blue rooms, unordered.", ["unordered"]),
    ("the gym and the kitchen, which one first is no matter", ["which one first is no matter"]),
    ("every goal by some robot, do not care which", ["do not care which"]),
    ("every goal by some robot. which robot: does not matter.", ["which robot : does not matter"]),
    ("the gym, in the order you like", ["in the order you like"]),
])
def test_what_is_removed(text: str, removed: list[str]) -> None:
    assert drop_remarks(_tokens(text))[1] == removed


@pytest.mark.parametrize("text", [
    "no deadline for the kitchen",  # about a place: the guard asks
    "never enter the kitchen",
    "not the gym, no",
    "in the order listed you see",  # neither strict nor free: the guard of the tolerant reading asks
    "the gym, whichever robot collects it",  # a task verb: not a remark
    "the gym, in any order within 10 seconds",  # a time
])
def test_what_is_left_alone(text: str) -> None:
    tokens = _tokens(text)
    assert drop_remarks(tokens) == (tokens, [])


def test_a_strict_order_becomes_the_in_order_marker() -> None:
    tokens, removed = drop_remarks(_tokens("in a fixed order"))
    assert removed == [] and [(t.kind, t.value) for t in tokens] == [(Kind.MARK, "in_order")]


CONSTRUCTS: Rows = {
    "a waived constraint adds nothing": [
        (H, "Reach the kitchen within 10 s, then the dining room, with no particular deadline.",
         "F[0,10] (enter(kitchen) & F[0,inf] enter(dining_room))"),
        (H, "Visit the gym and the kitchen; no restriction whatsoever on the ordering.",
         "F[0,inf] enter(exercise_room) & F[0,inf] enter(kitchen)"),
        (H, "Stay in the kitchen without a break for 4 seconds.", "F[0,inf] G[0,4] enter(kitchen)"),
    ],
    "a word for the time itself": [
        (H, "Remain in the bedroom for an unbroken stretch of 3 seconds.", "F[0,inf] G[0,3] enter(bedroom)"),
        (O, "Within a 5-second timeframe, some robot visits ingredient 1.", "any(F[0,5] enter(ingredients1))"),
        (H, "Wait in the kitchen 6 seconds long.", "F[0,inf] G[0,6] enter(kitchen)"),
    ],
    "a strict order": [
        (H, "The gym, the kitchen and the bedroom, in exactly that order.",
         "F[0,inf] (enter(exercise_room) & F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)))"),
        (H, "Visit, in a fixed sequence, the kitchen and the bedroom.",
         "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    ],
}


@parametrized(CONSTRUCTS)
def test_construct(construct: str, name: str, instruction: str, expected: str) -> None:
    check_row(name, instruction, expected)
