"""The splitter's rules (:data:`autotamp.translate.offline.splitting.SPLIT_RULES`), one row each.

Each row is an instruction in which its rule reads a token (a hook on the table records which rules
read one), and the pieces :func:`split` cuts it into, as their shown words.
"""

from __future__ import annotations

from dataclasses import replace

import pytest
from construct_rows import C, H, O, R, W
from scenes import scenario

from autotamp.translate.offline.clauses import split as split_from_clauses
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.splitting import SPLIT_RULES, Piece, SplitRule, SplitState, split
from autotamp.translate.offline.text import Token, tokenise
from autotamp.translate.offline.tolerant import skim

RULE_ROWS: dict[str, tuple[str, str, tuple[str, ...]]] = {
    "consumed": (H, "Visit the gym, then the living room (not before!)",
                 ("visit the gym", "then the living room not before")),
    "not before, closing": (H, "Visit the gym, then the living room (not before!)",
                            ("visit the gym", "then the living room not before")),
    "comma before an exclusion": (H, "Visit the room closest to red, other than red.",
                                  ("visit the room closest to red other than red",)),
    "comma after a leading negation": (H, "Never, at any point, enter the living room.",
                                       ("never at any point enter the living room",)),
    "comma after a leading deadline": (R, "Every spot must be observed by someone, and after observing, within 2 s, "
                                            "that rover must reach a transmitter.",
                                       ("every spot must be observed by some robot", "after observing",
                                        "within 2 s that rover must reach a transmitter")),
    "comma after a leading 'at the end'": (H, "When everything is done, be in the kitchen.",
                                           ("when everything is done be in the kitchen",)),
    "closing step": (H, "First the kitchen, then the gym, and finish up in the bedroom.",
                     ("first the kitchen", "then the gym", "finish up in the bedroom")),
    "'at the end' after a stop": (H, "First the gym, after that the kitchen, and the bedroom at the end.",
                                  ("first the gym", "after that the kitchen", "the bedroom at the end")),
    "having": (R, "Having observed o1, rover 1 must reach a transmitter within 2 s.",
               ("having observed o1", "rover 1 must reach a transmitter within 2 s")),
    "aside in a list": (H, "Go to the kitchen or, if you prefer, the dining room.",
                        ("go to the kitchen or the dining room",)),
    "comma in a list of names": (R, "o1, o2, o3 and o4 must each be observed.",
                                 ("o1 o2 o3 and o4 must each be observed",)),
    "apposition after a name": (C, "Collect key 2, the yellow square in the middle, then goal 1.",
                                ("collect key 2 the yellow square in the middle", "then goal 1")),
    "colon after a heading verb": (R, "Charging: every rover at least every 4 s.",
                                   ("charging every rover at least every 4 s",)),
    "separator": (H, "Go to the kitchen. Avoid the gym.", ("go to the kitchen", "avoid the gym")),
    "until then": (H, "Visit the gym and stay out of the kitchen until then.",
                   ("visit the gym", "stay out of the kitchen until then")),
    "leading ordinal": (H, "First the kitchen, second the bedroom.", ("first the kitchen", "second the bedroom")),
    "trailing ordinal": (H, "The exercise room first, the living room second.",
                         ("the exercise room first", "the living room second")),
    "negation after a verbless clause": (H, "go kitchen then bedroom dont go living room",
                                         ("go kitchen", "then bedroom", "do not go living room")),
    "requires": (C, "Each door requires its key first.", ("each door", "requires its key first")),
    "not before, opening": (H, "Go to the living room, but not before you have visited the exercise room.",
                            ("go to the living room", "you have visited the exercise room")),
    "robot arrow": (O, "r1 -> ingredient 1", ("robot 1 ingredient 1",)),
    "they then": (O, "Robot 1 fetches ingredient 1 and robot 2 fetches ingredient 4. They then return to the kitchen.",
                  ("robot 1 fetches ingredient 1", "robot 2 fetches ingredient 4", "they then return to the kitchen")),
    "after as afterwards": (H, "Go to the kitchen, after go to the bedroom.",
                            ("go to the kitchen", "after go to the bedroom")),
    "without an exclusion": (H, "Visit the room closest to red without being red.",
                             ("visit the room closest to red without being red",)),
    "first after its verb": (H, "Go first to the kitchen, then to the bedroom.",
                             ("go first to the kitchen", "then to the bedroom")),
    "first between cuts, before then": (H, "kitchen or gym, first, then the bedroom.",
                                        ("kitchen or gym first", "then the bedroom")),
    "until then, leading": (H, "Go to the gym; until then the living room is off limits.",
                            ("go to the gym", "until then the living room is off limits")),
    "permanence between cuts": (W, "every goal occupied, any robot, permanently.",
                                ("every goal occupied permanently", "any robot")),
    "link after its subject": (H, "Never enter the gym; it should first visit the kitchen.",
                               ("never enter the gym", "it should first visit the kitchen")),
    "link after a passive subject": (H, "Visit the gym; the kitchen should then be entered.",
                                     ("visit the gym", "the kitchen should then be entered")),
    "trailing link": (H, "Visit the kitchen, and the bedroom after.", ("visit the kitchen", "the bedroom after")),
    "link inside a link clause": (H, "Go to the kitchen, but only after you have first visited the gym.",
                                  ("go to the kitchen", "only after you have first visited the gym")),
    "link after its words": (H, "Go to the kitchen, but only after the gym.",
                             ("go to the kitchen", "only after the gym")),
    "link": (H, "Go to the kitchen, then the bedroom.", ("go to the kitchen", "then the bedroom")),
    "conjunction": (H, "Go to the kitchen and avoid the bedroom.", ("go to the kitchen", "avoid the bedroom")),
    "relative after a robot": (R, "o1 must be observed by a robot that reaches a transmitter within 2 s.",
                               ("o1 must be observed by a robot", "that reaches a transmitter within 2 s")),
    "relative opening a piece": (H, "Go to the kitchen, which you must reach within 10 s, then the gym.",
                                 ("go to the kitchen", "which you must reach within 10 s", "then the gym")),
    "relative inside a piece": (H, "Go to every room which is not a bedroom.",
                                ("go to every room which is not a bedroom",)),
    "second verb": (H, "Before going to the bedroom you must visit the kitchen.",
                    ("before going to the bedroom", "you must visit the kitchen")),
}
"""Rule name -> (scenario, an instruction in which the rule reads a token, the pieces' shown words)."""


def _tokens(name: str, instruction: str) -> list[Token]:
    return list(skim(tokenise(instruction, scene_of(scenario(name)).lexicon)).tokens)


def _traced(rules: tuple[SplitRule, ...], fired: list[str]) -> tuple[SplitRule, ...]:
    """``rules``, each writing its name into ``fired`` when it reads a token."""

    def traced(rule: SplitRule) -> SplitRule:
        def apply(state: SplitState, tokens: list[Token], i: int) -> None:
            fired.append(rule.name)
            rule.apply(state, tokens, i)

        return replace(rule, apply=apply)

    return tuple(traced(rule) for rule in rules)


def _words(pieces: list[Piece]) -> tuple[str, ...]:
    return tuple(" ".join(piece.shown) for piece in pieces)


def test_every_rule_has_a_row() -> None:
    assert [rule.name for rule in SPLIT_RULES] == list(dict.fromkeys(rule.name for rule in SPLIT_RULES))
    assert set(RULE_ROWS) == {rule.name for rule in SPLIT_RULES}


@pytest.mark.parametrize("rule", SPLIT_RULES, ids=[rule.name for rule in SPLIT_RULES])
def test_rule_has_a_one_line_docstring_with_its_example(rule: SplitRule) -> None:
    assert "\n" not in rule.doc and rule.doc.startswith(("'", '"')), rule.doc


@pytest.mark.parametrize(("rule", "row"), RULE_ROWS.items(), ids=list(RULE_ROWS))
def test_rule_reads_its_example(rule: str, row: tuple[str, str, tuple[str, ...]]) -> None:
    name, instruction, pieces = row
    fired: list[str] = []
    assert _words(split(_tokens(name, instruction), _traced(SPLIT_RULES, fired))) == pieces
    assert rule in fired


def test_the_first_rule_that_holds_reads_the_token() -> None:
    """Order is behaviour: with ``separator`` first, the commas of a list of names cut it."""
    tokens = _tokens(R, "o1, then o2, o3 and o4 observed.")
    separator = next(rule for rule in SPLIT_RULES if rule.name == "separator")
    reordered = (separator, *(rule for rule in SPLIT_RULES if rule is not separator))
    assert _words(split(tokens)) == ("o1", "then o2 o3 and o4 observed")
    assert _words(split(tokens, reordered)) == ("o1", "then o2", "o3 and o4 observed")


def test_a_token_no_rule_reads_joins_the_piece() -> None:
    assert _words(split(_tokens(W, "Reach g1"), ())) == ("reach g1",)


def test_clauses_split_is_the_splitter() -> None:
    assert split_from_clauses is split
