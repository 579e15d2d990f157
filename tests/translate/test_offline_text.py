"""The text layer: normalisation, lemmas, spelling correction, colours."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest
from scenes import scenario

from autotamp.translate.offline.colours import category, matching, nearest, shade
from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.phrases import GroundingError, Memory, NounPhrases, Target
from autotamp.translate.offline.scene import Scene, scene_of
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
    vocabulary = base_lexicon().by_initial_and_length
    assert correct("kitchn", vocabulary) == "kitchen"
    assert correct("bedrom", vocabulary) == "bedroom"
    assert correct("zzzzzz", vocabulary) is None
    assert correct("abc", vocabulary) is None  # too short to guess
    assert correct("transmiter", vocabulary) == "transmitter"  # 'transmited' is as close, but no slip
    assert correct("nice", vocabulary) != "nine"  # a number word only loses or swaps letters ('nice' may be a
    # known word itself: 'it would be nice if')
    assert correct("fiev", vocabulary) == "five"
    assert correct("nevr", vocabulary) == "never"  # not 'near': a left-out letter beats a changed one
    assert correct("litchen", vocabulary) != "kitchen"  # the first letter is kept (it is 'lichen', a survey
    # colour one letter away, since the colour names came from data)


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


# -- colours ---------------------------------------------------------------------------------------

# Cyan is not one of the eleven basic colour terms: teal counts as green first (and blue), aqua and
# cyan itself as blue (until the colours came from data, teal and aqua were 'cyan' here).
@pytest.mark.parametrize(("word", "basic"), [
    ("crimson", "red"), ("scarlet", "red"), ("emerald", "green"), ("mustard", "yellow"), ("rosy", "pink"),
    ("light pink", "pink"), ("azure", "blue"), ("true blue", "blue"), ("lavender", "purple"),
    ("violet", "purple"), ("teal", "green"), ("aqua", "blue"), ("Gray", "grey"), ("sky-blue", "blue"),
    ("jade-tinted", "green"), ("saffron-hued", "orange"), ("vermillion", "red"), ("reddish", "red"),
    ("red-ish", "red"), ("mint-coloured", "green"), ("sea-foam", "green"), ("periwinkle", "blue"),
    ("deep blue", "blue"), ("pale green", "green"), ("cyan", "blue"), ("#ff0000", "red"),
])
def test_colour_words_name_basic_colours(word: str, basic: str) -> None:
    assert category(word) == basic


@pytest.mark.parametrize(("word", "basics"), [
    ("saffron", ("orange", "yellow")), ("teal", ("green", "blue")), ("orange", ("orange",)),
    ("light saffron", ("yellow",)), ("sand", ("brown",)),
])
def test_the_basic_colours_a_colour_counts_as(word: str, basics: tuple[str, ...]) -> None:
    found = shade(word)
    assert found is not None and found.basics == basics


def test_words_that_are_not_colours() -> None:
    assert shade("glorp") is None
    assert shade("dark") is None  # a modifier alone (the survey has 'dark') says how light, not which colour
    assert shade("light glorp") is None


def test_nearest_colour_is_perceptual() -> None:
    scene = ["cyan", "green", "pink", "blue", "yellow", "purple"]
    assert nearest("red", scene) == "pink"  # purple is nearer in RGB, pink in CIELAB
    assert nearest("red", ["red", "blue"]) == "red"
    assert nearest("red", ["glorp"]) is None
    assert nearest("orange", ["blue", "red", "yellow"]) == "yellow"  # a superlative: the nearest, whatever it is


HOUSE = ("cyan", "red", "green", "pink", "blue", "yellow", "purple")


@pytest.mark.parametrize(("phrase", "meant"), [
    ("teal", ("cyan",)), ("turquoise", ("cyan",)), ("saffron", ("yellow",)), ("crimson", ("red",)),
    ("light pink", ("pink",)), ("navy", ("blue",)), ("lavender", ("purple",)), ("orange", ()), ("peach", ()),
    ("grey", ()), ("gray", ()),
])
def test_a_colour_means_the_nearest_scene_colour_sharing_a_basic_colour(phrase: str, meant: tuple[str, ...]) -> None:
    assert matching(phrase, HOUSE) == meant


def test_equal_colours_are_meant_together() -> None:
    assert matching("slate", ("grey", "gray", "blue")) == ("grey", "gray")
    assert matching("teal", ("teal", "cyan")) == ("teal",)


def _target(phrase: str, scene: Scene | None = None) -> Target:
    """The regions one noun phrase refers to (in houseworld unless ``scene`` is given)."""
    scene = scene or scene_of(scenario("houseworld"))
    tokens = tokenise(phrase, scene.lexicon)
    reader = NounPhrases(scene, Memory())
    description, end = reader.read(tokens, 0)
    assert end == len(tokens), [(t.kind, t.text) for t in tokens]
    return reader.ground(description)


@pytest.mark.parametrize(("phrase", "regions"), [
    ("the jade-tinted chamber", {"master_bedroom"}),
    ("the saffron-hued lavatory", {"restroom"}),
    ("a room washed in vermilion", {"restroom2"}),
    ("a shade near red", {"restroom2"}),
    ("the reddish room", {"restroom2"}),
    ("the red-ish washroom", {"restroom2"}),
    ("the room of a reddish shade", {"restroom2"}),
    ("the light pink room", {"bedroom"}),
    ("the deep blue rooms", {"living_room", "exercise_room"}),
    ("the smaller deep blue room", {"exercise_room"}),
    ("the true blue ones", {"living_room", "exercise_room"}),
    ("the teal room", {"kitchen"}),
    ("the sea green room", {"master_bedroom"}),
    ("the sea-foam room", {"master_bedroom"}),
    ("the larger periwinkle room", {"living_room"}),
    ("both periwinkle rooms", {"living_room", "exercise_room"}),
    ("the mint-coloured room", {"master_bedroom"}),
    ("the mint-colored room", {"master_bedroom"}),
    ("the pale green room", {"master_bedroom"}),
    ("the room in lavender", {"dining_room"}),
    ("the rosy bedroom", {"bedroom"}),
    ("the cyan", {"kitchen"}),
    ("the room whose colour is closest to crimson but not crimson", {"bedroom"}),
    ("every room that is not scarlet", {"kitchen", "master_bedroom", "bedroom", "living_room", "exercise_room",
                                        "restroom", "dining_room"}),
])
def test_colour_phrases_ground_in_houseworld(phrase: str, regions: set[str]) -> None:
    assert set(_target(phrase).regions) == regions


@pytest.mark.parametrize(("phrase", "message"), [
    ("the orange room", "none of their colours (cyan, red, green, pink, blue, yellow, purple) is orange or near it"),
    ("the grey room", "is grey or near it"),
    ("the blue room", "'the blue room' could mean living_room or exercise_room"),
    ("the navy room", "could mean living_room or exercise_room"),
    ("the sand", "'sand' names no place by itself"),  # a thing as much as a colour
    ("two rooms of a reddish shade", "means 2 regions but 1 match: restroom2"),
])
def test_colour_refusals_in_houseworld(phrase: str, message: str) -> None:
    with pytest.raises(GroundingError, match=re.escape(message)):
        _target(phrase)


def test_colour_names_with_words_of_other_senses_stay_out_of_the_lexicon() -> None:
    tokens = tokenise("key lime, off white, sky blue, forest green, sea-foam", base_lexicon())
    assert tokens[0].kind is Kind.NOUN  # 'key', then 'lime': 'key lime' would hide a key
    assert [t.text for t in tokens if t.kind is Kind.COLOUR] == ["lime", "white", "sky blue", "forest green",
                                                                  "sea foam"]


def test_scene_words_outrank_colour_names() -> None:
    house = scenario("houseworld")
    regions = tuple(replace(r, function="forest") if r.name == "kitchen" else r for r in house.regions)
    scene = Scene(replace(house, regions=regions))
    tokens = tokenise("the forest and the forest green room", scene.lexicon)
    assert [(t.kind, t.value) for t in tokens if t.kind in {Kind.NOUN, Kind.COLOUR}] == [
        (Kind.NOUN, "forest"), (Kind.COLOUR, "forest green")]


def test_a_region_colour_from_the_tables() -> None:
    house = scenario("houseworld")
    regions = tuple(replace(r, colour="teal") if r.name == "dining_room" else r for r in house.regions)
    scene = Scene(replace(house, regions=regions))
    assert _target("the teal room", scene).regions == ("dining_room",)  # teal itself, not the cyan kitchen
    assert _target("the cyan room", scene).regions == ("kitchen",)
