"""The text layer: normalisation, lemmas, spelling correction, colours."""

from __future__ import annotations

import pytest
from scenes import scenario

from autotamp.translate.offline.colours import category, nearest
from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import (
    base_lexicon,
    correct,
    lemma,
    normalise,
    tokenise,
)


@pytest.mark.parametrize(("raw", "normal"), [
    ("Don't enter the KITCHEN!", "do not enter the kitchen ."),
    ("kitchen -> bedroom", "kitchen then bedroom"),
    ("stay 5s, then go", "stay 5 s , then go"),
    ("by t=20", "by time 20"),
    ("the light-pink room (10 seconds max)", "the light pink room , 10 seconds max ,"),
    ("Visit the 2.5 m square", "visit the 2.5 m square"),
    ("go thru door 1 b4 u leave", "go through door 1 before you leave"),
    ("you gotta go w/o stopping", "you have to go without stopping"),
    ("a door's key, any order's fine", "a door possessiveof key , any order is fine"),
    ("kitchen (<= 10 s) - then", "kitchen , at most 10 s , , then"),
])
def test_normalise(raw: str, normal: str) -> None:
    assert normalise(raw) == normal


@pytest.mark.parametrize(("word", "singular"), [
    ("rooms", "room"), ("supplies", "supply"), ("bathrooms", "bathroom"), ("is", "is"), ("glass", "glass"),
])
def test_lemma(word: str, singular: str) -> None:
    assert lemma(word) == singular


def test_spelling_is_corrected_only_when_one_word_is_close() -> None:
    vocabulary = base_lexicon().by_length
    assert correct("kitchn", vocabulary) == "kitchen"
    assert correct("bedrom", vocabulary) == "bedroom"
    assert correct("zzzzzz", vocabulary) is None
    assert correct("abc", vocabulary) is None  # too short to guess
    assert correct("transmiter", vocabulary) == "transmitter"  # 'transmited' is as close, but no slip
    assert correct("nice", vocabulary) is None  # not 'nine': a number word only loses or swaps letters
    assert correct("fiev", vocabulary) == "five"
    assert correct("nevr", vocabulary) == "never"  # not 'near': a left-out letter beats a changed one
    assert correct("litchen", vocabulary) is None  # not "kitchen": the first letter is kept


def test_phrases_are_one_token_each() -> None:
    tokens = tokenise("Steer clear of the living room and recharge at a charging station", base_lexicon())
    assert [(t.kind, t.text) for t in tokens] == [
        (Kind.VERB, "steer clear of"), (Kind.DET, "the"), (Kind.NOUN, "living room"), (Kind.AND, "and"),
        (Kind.VERB, "recharge"), (Kind.PREP, "at"), (Kind.DET, "a"), (Kind.NOUN, "charging station"),
    ]


def test_plural_of_a_noun_is_marked_but_a_plural_entry_is_not() -> None:
    tokens = tokenise("the bedrooms and the sleeping quarters", base_lexicon())
    assert [t.plural for t in tokens if t.kind is Kind.NOUN] == [True, False]


def test_scene_words_join_the_lexicon() -> None:
    lexicon = scene_of(scenario("houseworld")).lexicon
    tokens = tokenise("restroom2 and master_bedroom", lexicon)
    assert [(t.kind, t.value) for t in tokens if t.kind is Kind.NAME] == [(Kind.NAME, "restroom2"),
                                                                          (Kind.NAME, "master_bedroom")]


@pytest.mark.parametrize(("word", "basic"), [
    ("crimson", "red"), ("scarlet", "red"), ("emerald", "green"), ("mustard", "yellow"), ("rosy", "pink"),
    ("light pink", "pink"), ("azure", "blue"), ("true blue", "blue"), ("lavender", "purple"),
    ("violet", "purple"), ("teal", "cyan"), ("aqua", "cyan"), ("Gray", "grey"), ("sky-blue", "blue"),
])
def test_colour_words_name_basic_colours(word: str, basic: str) -> None:
    assert category(word) == basic


def test_nearest_colour_is_perceptual() -> None:
    scene = ["cyan", "green", "pink", "blue", "yellow", "purple"]
    assert nearest("red", scene) == "pink"  # purple is nearer in RGB, pink in CIELAB
    assert nearest("red", ["red", "blue"]) == "red"
    assert nearest("red", ["chartreuse-ish"]) is None
