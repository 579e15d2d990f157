"""Restatements (:data:`autotamp.translate.offline.restated.RESTATEMENTS`): each rule alone, on the
tokens of instructions where it drops its words and where the sentence does not bear them out."""

from __future__ import annotations

import pytest
from construct_rows import H
from scenes import scenario

from autotamp.translate.offline.restated import RESTATEMENTS, Restatement
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import tokenise
from autotamp.translate.offline.tolerant import skim

RULE_ROWS: dict[str, tuple[str, str, str, str]] = {
    "count head before its list": (H, "visit three rooms: the gym, the kitchen and the bedroom", "three rooms",
                                   "visit three rooms: the gym and the kitchen"),
    "all of the places named": (H, "visit the gym, the kitchen and the bedroom, all three", "all three",
                                "visit the gym and the kitchen, all three"),
    "count aside after a kind": ("chip-env2", "each key before its door (3 of em)", "3 of",
                                 "each key before its door (4 of em)"),
    "'the following' before its list": (H, "visit each of the following rooms: the gym and the kitchen",
                                        "each of the following rooms", "visit each of the following rooms: the gym"),
    "a description, then its places": (H, "visit every room that is not a bedroom, namely the gym, the kitchen",
                                       "every room that is not a bedroom ,",
                                       "visit every room that is not a bedroom, namely the gym"),
    "a quantified kind, then its places": ("wall", "each of the blue goals, g1, g2, g3 and g4, is visited by some robot",
                                           ", g1 , g2 , g3 and g4",
                                           "each of the blue goals, g1 and g2, is visited by some robot"),
    "a general head, then its places": (H, "tour all the rooms downstairs: the gym, the kitchen and the den",
                                        "all the rooms :", "tour all the rooms: the gym"),
    "a pairing, then its pairs": ("chip-env1", "grab each key before its door, key 1 for door 1, key 2 for door 2.",
                                  ", key 1 for door 1 , key 2 for door 2",
                                  "grab each key before its door, key 1 for door 2."),
    "a pairing, then every place of its kind": ("chip-env2", "no door before its key, keys 1, 2 and 3.",
                                                ", keys 1 and 2 and 3", "no door before its key, keys 1 and 2."),
}
"""Rule name -> (scene, an instruction where it drops words, those words, one where it drops none)."""


def _spans(rule: Restatement, name: str, instruction: str) -> list[str]:
    """The words ``rule`` drops from the instruction's tokens."""
    scene = scene_of(scenario(name))
    tokens = list(skim(tokenise(instruction, scene.lexicon)).tokens)
    found = [span for i in range(len(tokens)) if (span := rule.find(tokens, i, scene)) is not None]
    return [" ".join(t.text for t in tokens[start:stop]) for start, stop in found]


def test_every_rule_has_a_row() -> None:
    assert {rule.name for rule in RESTATEMENTS} == set(RULE_ROWS)


@pytest.mark.parametrize("rule", RESTATEMENTS, ids=[rule.name for rule in RESTATEMENTS])
def test_rule_drops_what_its_sentence_bears_out(rule: Restatement) -> None:
    name, bears, words, does_not = RULE_ROWS[rule.name]
    assert _spans(rule, name, bears) == [words]
    assert _spans(rule, name, does_not) == []


def test_a_count_aside_needs_the_scene_to_have_that_many() -> None:
    assert [len(scene_of(scenario(name)).places_of("key")) for name in ("chip-env1", "chip-env2")] == [5, 3]
    assert _spans(RESTATEMENTS[1], "chip-env1", "each key before its door (3 of em)") == []


def test_a_quantified_kind_may_list_its_places_by_number() -> None:
    """'every goal (goal 1, goal 2, goal 3 and goal 4)': the list said by kind and number goes, and the comma
    that closes it stays (it had been read as one robot's list of visits)."""
    rule = next(r for r in RESTATEMENTS if r.name == "a quantified kind, then its places")
    assert _spans(rule, "wall", "the robots reach every goal (goal 1, goal 2, goal 3 and goal 4) in any order") == [
        ", goal 1 , goal 2 , goal 3 and goal 4"]
    assert _spans(rule, "wall", "the robots reach every goal (goal 1, goal 2 and goal 3) in any order") == []


def _rule(name: str) -> Restatement:
    return next(r for r in RESTATEMENTS if r.name == name)


def test_a_list_after_a_colon_may_part_its_items_by_semicolons() -> None:
    rule = _rule("count head before its list")
    assert _spans(rule, H, "three rooms must be visited: the gym; the kitchen; the bedroom") == ["three rooms"]
    assert _spans(rule, H, "three rooms must be visited: the gym; the kitchen") == []
    assert _spans(rule, H, "make two stops: the gym; then the kitchen") == ["two stops"]
    assert _spans(rule, H, "visit two rooms, the gym or the kitchen; thereafter, the bedroom is to be entered") == ["two rooms"]


def test_a_list_item_that_opens_a_clause_is_not_counted() -> None:
    """'..., the living room remains forbidden': the place after the last comma is the subject of a verb."""
    rule = _rule("count head before its list")
    assert _spans(rule, H, "make two visits, the kitchen then the bedroom, the living room stays forbidden") == ["two visits"]
    assert _spans(rule, H, "make three visits, the kitchen then the bedroom, the living room stays forbidden") == []


def test_the_following_count_must_match_its_list() -> None:
    rule = _rule("'the following' before its list")
    assert _spans(rule, H, "the following two rooms must be visited: the gym; the kitchen") == ["the following two rooms"]
    assert _spans(rule, H, "the following three rooms must be visited: the gym; the kitchen") == []


def test_all_of_them_may_take_fillers() -> None:
    rule = _rule("all of the places named")
    assert _spans(rule, H, "the gym, the kitchen, the bedroom. all 3 required") == ["all 3 required"]
    assert _spans(rule, H, "the gym, the kitchen. all 3 required") == []
