"""Normalisation's rewrites (:data:`autotamp.translate.offline.rewrites.REWRITES`), one test each.

Each rewrite carries its example phrase and what it makes of it, so a new rewrite is tested by being
added to the table; the rows below show where the table's order is behaviour.
"""

from __future__ import annotations

import re

import pytest

from autotamp.translate.offline.rewrites import (
    CONTRACTIONS,
    NOTATION,
    PHRASINGS,
    PUNCTUATION,
    REMARKS,
    REWRITES,
    SHAPES,
    SPELLINGS,
    SYMBOLS,
    TEMPORAL_OPERATORS,
    Rewrite,
    apply_rewrites,
    required_literals,
)
from autotamp.translate.offline.text import normalise

NAMED = {rewrite.name: rewrite for rewrite in REWRITES}

ORDER_ROWS: dict[str, tuple[str, str, str, str, str]] = {
    "'w/o' before 'w/'": ("w/o", "w/", "go w/o stopping", "go without stopping", "go with o stopping"),
    "spellings before slashes": ("w/o", "slash between words", "go w/o stopping",
                                 "go without stopping", "go w or o stopping"),
    "spellings before phrasings": ("don t", "not yet, first", "don t enter the gym yet, visit the kitchen first",
                                   "do not enter the gym until you visit the kitchen",
                                   "do not enter the gym yet, visit the kitchen first"),
    "phrasings before brackets": ("(and so on)", "brackets", "each door needs its key (door 3 needs key 3 and so on)",
                                  "each door needs its key ",
                                  "each door needs its key  , door 3 needs key 3 and so on , "),
    "'won't' before 'n't'": ("won't", "n't", "it won't enter", "it will not enter", "it wo not enter"),
    "'let's' before a possessive": ("let's", "possessive 's", "let's go", "let us go", "let possessiveof go"),
    "'it's' before a possessive": ("it's", "possessive 's", "it's fine", "it is fine", "it possessiveof fine"),
    "a possessive before any other 's": ("possessive 's", "other 's", "a door's key",
                                         "a door possessiveof key", "a door key"),
}
"""Why two rewrites come in the order they do -> (the earlier, the later, a phrase, what the two make
of it in the table's order, what they would make of it the other way round)."""


def test_names_are_unique() -> None:
    assert len(NAMED) == len(REWRITES)


def test_the_table_is_its_groups_in_order() -> None:
    assert REWRITES == (*SHAPES, *TEMPORAL_OPERATORS, *SYMBOLS, *SPELLINGS, *PHRASINGS, *CONTRACTIONS, *REMARKS, *NOTATION, *PUNCTUATION)


@pytest.mark.parametrize("rewrite", REWRITES, ids=[rewrite.name for rewrite in REWRITES])
def test_rewrite_makes_its_example_the_expected_text(rewrite: Rewrite) -> None:
    assert rewrite.apply(rewrite.example) == rewrite.expected


@pytest.mark.parametrize("rewrite", REWRITES, ids=[rewrite.name for rewrite in REWRITES])
def test_rewrite_changes_its_example(rewrite: Rewrite) -> None:
    assert rewrite.expected != rewrite.example


@pytest.mark.parametrize(("earlier", "later", "phrase", "in_order", "swapped"), ORDER_ROWS.values(),
                         ids=list(ORDER_ROWS))
def test_order_is_behaviour(earlier: str, later: str, phrase: str, in_order: str, swapped: str) -> None:
    first, second = NAMED[earlier], NAMED[later]
    assert REWRITES.index(first) < REWRITES.index(second)
    assert apply_rewrites(phrase, (first, second)) == in_order
    assert apply_rewrites(phrase, (second, first)) == swapped


def test_the_rewrites_follow_the_sentence_shape_passes() -> None:
    """'goals 1-4' is a range (a pass) before its hyphen is a space (a rewrite)."""
    assert normalise("Visit goals 1-4.") == "visit goals 1 and 2 and 3 and 4 ."
    assert " ".join(apply_rewrites("visit goals 1-4.").split()) == "visit goals 1 4 ."


@pytest.mark.parametrize(("raw", "normal"), [
    ("Don\u2019t enter the gym \u2014 then the kitchen!", "do not enter the gym , then the kitchen ."),
    ("  go   thru\tdoor 1 ", "go through door 1"),
    ("Only after the gym may you enter the kitchen.", "you may enter the kitchen only after the gym ."),
    ("Someone must visit o1 (no deadline)", "some robot must visit o1"),
    ("It won't enter the gym b4 t=20", "it will not enter the gym before time 20"),
    ("go w/o stopping, kitchen&gym", "go without stopping , kitchen and gym"),
])
def test_normalise_applies_every_group(raw: str, normal: str) -> None:
    assert normalise(raw) == normal


@pytest.mark.parametrize(("pattern", "literals"), [
    (r"\bwithout (?:ever )?(?=\w+ing\b)", ("without ",)),
    (r"\b(visit|go) to (?:the )?kitchen\b", ("kitchen",)),
    (r"(?:abc|xyz)e", ("abc", "xyz")),         # one string from each branch of a choice
    (r"(?:abc|x)yz", ("yz",)),                 # the most selective: the longest shortest string
    (r"(?:abc|)e", ("e",)),                    # a branch that may match nothing guarantees nothing
    (r"x(?:yz)?w", ("x",)),                    # nor does an optional group
    (r"(?:hello)+ there", (" there",)),        # through a repeat of at least one: the longer kept
    ("(?:" + "|".join(f"{c}q" for c in "abcdefghijklm") + ")", ()),  # past 12 strings, none
    (r"[ab]c", ("c",)),
    (r"\s*[\u2713\u2714]", ("\u2713", "\u2714")),  # a class of plain characters: one of them
    (r"[^ab]", ()),                            # not a negated class
    (r"[a-z]", ()),                            # nor a range
    (r"\d+", ()),
])
def test_required_literals(pattern: str, literals: tuple[str, ...]) -> None:
    assert required_literals(re.compile(pattern)) == literals


def test_the_literal_pre_filter_changes_nothing() -> None:
    """Each rewrite's literal is in every text it changes: over every example of the table, a rewrite
    with its pre-filter gives what the bare pattern gives."""
    texts = [r.example for r in REWRITES] + [r.expected for r in REWRITES]
    for rewrite in REWRITES:
        for text in texts:
            assert rewrite.apply(text) == rewrite.pattern.sub(rewrite.replacement, text), (rewrite.name, text)

