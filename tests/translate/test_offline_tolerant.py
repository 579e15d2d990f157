"""Tolerant reading: unknown words are skipped and reported, except where the meaning depends on them.

Each guard of :data:`autotamp.translate.offline.tolerant.GUARDS` is tested alone on the tokens of
one instruction (it fires there, and no other guard does), then end to end through ``translate``.
"""

from __future__ import annotations

import pytest
from construct_rows import H, O
from scenes import scenario

from autotamp.translate.offline import TranslationError, translate
from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import tokenise
from autotamp.translate.offline.tolerant import GUARDS, Phrase, Refusal, may_be_verb, skim

GUARD_ROWS = {
    "left unread by normalisation": "Robot 1 fetches ingredient 1; robot 2 does the same.",
    "holding a number": "Visit the kitchen at 3pm.",
    "after a negation": "Go to the bedroom, not the grandiose one.",
    "inside a duration": "Stay in the kitchen for 5 long seconds.",
    "after a number": "Visit the two kitchens in the four quadrants.",
    "after 'by' and a number": "The kitchen is reached by one member.",
    "next to a time": "With a deadline of 5 seconds for each ingredient, some robot must fetch every ingredient.",
    "a contrast": "Spend more than 5 seconds in the kitchen versus the gym.",
    "a pronoun of places": "Visit everything.",
    "a verb of order": "Visit the kitchen, the gym succeeding it.",
    "a negative word": "Visit the kitchen; the lounge stays unvisitable.",
    "about the order": "Visit the kitchen, the gym and the bedroom; order is negotiable.",
    "as the verb of a clause": "Eschew the kitchen and go to the bedroom.",
    "where the place should be": "Go to the kitchen then fly to the moon.",
    "a noun where the place should be": "Go to the kitchen and then to the bdx.",
    "restricting a quantified kind": "Visit all of the upstairs rooms.",
    "naming a place": "Visit the living room and the zorblax room.",
}
"""Guard name -> an instruction in which that guard, and no guard before it, refuses a phrase."""

SCENE_OF_ROW = {"left unread by normalisation": O, "next to a time": O}


def _first_guard(instruction: str, name: str) -> str | None:
    """The name of the first guard that fires on any unknown phrase of ``instruction``."""
    tokens = tokenise(instruction, scene_of(scenario(name)).lexicon)
    starts = [i for i, t in enumerate(tokens) if t.kind is Kind.UNKNOWN and (i == 0 or tokens[i - 1].kind is not Kind.UNKNOWN)]
    for start in starts:
        stop = start
        while stop < len(tokens) and tokens[stop].kind is Kind.UNKNOWN:
            stop += 1
        for guard in GUARDS:
            if guard.applies(tokens, Phrase(start, stop)):
                return guard.name
    return None


def test_every_guard_has_a_row() -> None:
    assert {guard.name for guard in GUARDS} == set(GUARD_ROWS)


@pytest.mark.parametrize(("guard", "instruction"), GUARD_ROWS.items(), ids=list(GUARD_ROWS))
def test_guard_fires_alone(guard: str, instruction: str) -> None:
    assert _first_guard(instruction, SCENE_OF_ROW.get(guard, H)) == guard


@pytest.mark.parametrize(("guard", "instruction"), GUARD_ROWS.items(), ids=list(GUARD_ROWS))
def test_guarded_phrase_is_refused_with_its_question(guard: str, instruction: str) -> None:
    (question,) = [g.question for g in GUARDS if g.name == guard]
    with pytest.raises(TranslationError) as caught:
        translate(instruction, scenario(SCENE_OF_ROW.get(guard, H)))
    fixed = question.split("'{phrase}'")[-1].split("{before}")[-1][:20]
    assert fixed in str(caught.value)


SKIPPED = [
    (H, "Kindly go to the kitchen, as usual, and then the bedroom.",
     "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))", ("as usual",)),
    (H, "Go to the kitchen for old times' sake, then the bedroom.",
     "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))", ("old", "sake")),
    (H, "Go sightsee the exercise room.", "F[0,inf] enter(exercise_room)", ("sightsee",)),
    (H, "Go to the gym; then, without further ado, avoid the living room.",
     "F[0,inf] enter(exercise_room) & G[0,inf] not_enter(living_room)", ("ado",)),
    (H, "Go to the kitchen pronto, posthaste.", "F[0,inf] enter(kitchen)", ("pronto", "posthaste")),
]


@pytest.mark.parametrize(("name", "instruction", "stl", "skipped"), SKIPPED, ids=[r[1][:40] for r in SKIPPED])
def test_words_that_carry_nothing_are_skipped_and_listed(name: str, instruction: str, stl: str,
                                                         skipped: tuple[str, ...]) -> None:
    result = translate(instruction, scenario(name))
    assert result.text == stl
    assert result.skipped == skipped


def test_known_words_skip_nothing() -> None:
    result = translate("Visit the kitchen, then the bedroom, and never enter the living room.", scenario(H))
    assert result.skipped == ()


def test_a_refusal_after_grounding_names_the_skipped_words() -> None:
    with pytest.raises(TranslationError, match="could mean .*could not understand 'nice'"):
        translate("Go to the nice room.", scenario(H))


def test_skim_keeps_order_and_drops_only_unknown_tokens() -> None:
    tokens = tokenise("Wholeheartedly go to the kitchen pronto", scene_of(scenario(H)).lexicon)
    reading = skim(tokens)
    assert [t.text for t in reading.tokens] == [t.text for t in tokens if t.kind is not Kind.UNKNOWN]
    assert reading.skipped == ("wholeheartedly", "pronto")


@pytest.mark.parametrize(("word", "verb"), [("juggle", True), ("eschew", True), ("sing", True), ("mosey", True),
                                            ("usual", False), ("ado", False), ("pronto", False), ("alcove", False)])
def test_may_be_verb(word: str, verb: bool) -> None:
    assert may_be_verb(word) is verb


def test_refusal_is_a_value_error() -> None:
    assert issubclass(Refusal, ValueError)


NUMBERED = [
    (H, "1) kitchen 2) bedroom", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
    (H, "1) living room 2) exercise room 3) yellow restroom (order is flexible)",
     "F[0,inf] enter(living_room) & F[0,inf] enter(exercise_room) & F[0,inf] enter(restroom)"),
    (H, "1) kitchen 2) dining room, any sequence works", "F[0,inf] enter(kitchen) & F[0,inf] enter(dining_room)"),
    ("wall", "1) some robot reaches goal 1 2) some robot reaches goal 2",
     "any(F[0,inf] enter(g1)) & any(F[0,inf] enter(g2))"),
    ("rover", "Requirements: 1) some rover observes spot 2 2) every rover reaches a charger at least every 4 seconds",
     "any(F[0,inf] enter(o2)) & all(G[0,inf] F[0,4] (enter(c1) | enter(c2)))"),
    (H, "Rules: 1) visit the kitchen 2) never enter the bedroom", "F[0,inf] enter(kitchen) & G[0,inf] not_enter(bedroom)"),
]


@pytest.mark.parametrize(("name", "instruction", "stl"), NUMBERED, ids=[r[1][:40] for r in NUMBERED])
def test_numbered_items_are_steps_unless_listed_as_rules_or_free_in_order(name: str, instruction: str, stl: str) -> None:
    assert translate(instruction, scenario(name)).text == stl


@pytest.mark.parametrize(("instruction", "stl", "read"), [
    ("Traipse through the kitchen.", "F[0,inf] enter(kitchen)", ("traipse",)),
    ("Gallivant to the pink bedroom and then scurry into the kitchen.",
     "F[0,inf] (enter(bedroom) & F[0,inf] enter(kitchen))", ("gallivant", "scurry")),
    ("Never gallivant into the kitchen; visit the gym.", "G[0,inf] not_enter(kitchen) & F[0,inf] enter(exercise_room)",
     ("gallivant",)),
])
def test_an_unknown_verb_of_motion_into_a_place_is_a_visit_and_reported(instruction: str, stl: str,
                                                                          read: tuple[str, ...]) -> None:
    translation = translate(instruction, scenario(H))
    assert translation.text == stl
    assert translation.skipped == tuple(f"{verb} (read as go to)" for verb in read)


def test_an_unknown_verb_without_a_place_of_motion_is_still_refused() -> None:
    with pytest.raises(TranslationError, match="could not understand 'juggle'"):
        translate("Juggle with the plates in the kitchen.", scenario(H))
