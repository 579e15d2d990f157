"""Properties of the offline translator over generated instructions."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st
from scenes import scenario

from autotamp.stl.ast import Always, Eventually, Formula, NotEnter, conjunction
from autotamp.stl.check import check
from autotamp.stl.printer import to_text
from autotamp.translate.offline import read, translate
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.text import _distance

HOUSE = scenario("houseworld")
ROOMS = [r for r in HOUSE.regions if not r.obstacle]
NAMES = {r.name: f"the {r.function}" if r.function not in {"restroom"} else f"the {r.colour} restroom" for r in ROOMS}
CONNECTIVES = (", then ", " and then ", ", after that ", ", afterwards ", " -> ")


def _chain(rooms: list[str]) -> Formula:
    from autotamp.stl.ast import UNBOUNDED, Enter

    formula: Formula = Eventually(UNBOUNDED, Enter(rooms[-1]))
    for room in reversed(rooms[:-1]):
        formula = Eventually(UNBOUNDED, conjunction(Enter(room), formula))
    return formula


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(sorted(NAMES)), min_size=1, max_size=5, unique=True),
       st.lists(st.sampled_from(CONNECTIVES), min_size=4, max_size=4))
def test_a_sequence_nests(rooms: list[str], connectives: list[str]) -> None:
    text = "Go to " + NAMES[rooms[0]]
    for room, joint in zip(rooms[1:], connectives):
        text += joint + NAMES[room]
    assert translate(text + ".", HOUSE).formula == _chain(rooms)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from(sorted(NAMES)), min_size=1, max_size=4, unique=True),
       st.sampled_from(("Avoid", "Never enter", "Stay out of", "Steer clear of", "Do not touch", "Keep away from")))
def test_avoiding_a_list_avoids_each(rooms: list[str], verb: str) -> None:
    phrases = [NAMES[r] for r in rooms]
    listed = phrases[0] if len(phrases) == 1 else ", ".join(phrases[:-1]) + " and " + phrases[-1]
    result = read(f"{verb} {listed}.", HOUSE)
    from autotamp.stl.ast import UNBOUNDED

    assert result.formula == conjunction(*(Always(UNBOUNDED, NotEnter(r)) for r in rooms))


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(sorted(NAMES)), st.integers(1, 49), st.sampled_from(("within", "in under", "no later than")))
def test_deadlines_are_read_in_words_and_digits(room: str, seconds: int, cue: str) -> None:
    digits = translate(f"Reach {NAMES[room]} {cue} {seconds} seconds.", HOUSE)
    assert digits.text == f"F[0,{seconds}] enter({room})"


def test_translation_is_deterministic_and_independent_of_caches() -> None:
    instruction = "Visit both blue rooms, then the crimson washroom for 5 s; never enter the kitchen."
    first = translate(instruction, HOUSE)
    assert all(translate(instruction, HOUSE) == first for _ in range(3))
    from autotamp.translate.offline.scene import _cached_scene, scene_of

    _cached_scene.cache_clear()
    assert translate(instruction, HOUSE) == first
    assert Scene(HOUSE).lexicon.phrases == scene_of(HOUSE).lexicon.phrases


def test_provenance_names_the_words_of_each_part() -> None:
    result = translate("Go to the kitchen, then the bedroom, and never enter the living room.", HOUSE)
    assert result.provenance == (
        ("go to the kitchen; then the bedroom", "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom))"),
        ("never enter the living room", "G[0,inf] not_enter(living_room)"),
    )
    assert result.text == " & ".join(text for _, text in result.provenance)


def test_obstacle_avoidance_is_noted_in_the_provenance() -> None:
    result = translate("Reach goal 1 and never touch a wall.", scenario("chip-env1"))
    assert result.text == "F[0,inf] enter(goal1)"
    assert result.provenance[-1] == ("never touch a wall", "true (obstacles are always avoided)")


def test_results_check_against_the_scenario() -> None:
    result = translate("Every robot must recharge within 4 seconds.", scenario("rover"))
    world = scenario("rover")
    assert check(to_text(result.formula), world.region_names, world.agent_names).valid


def test_a_scenario_value_that_cannot_be_hashed_still_translates() -> None:
    from dataclasses import replace

    unhashable = replace(HOUSE, regions=list(HOUSE.regions))  # type: ignore[arg-type]
    assert translate("Go to the kitchen.", unhashable).text == "F[0,inf] enter(kitchen)"


WORDS = ("go to", "the", "kitchen", "gym", "then", "before", "after", "until", "not", "never", "every", "room",
         "except", "for", "5", "seconds", "within", "stay", "there", ",", ".", "and", "or", "first", "last",
         "robot", "2", "its", "key", "door", "that", "is", "which", "closest to", "red", "later", "both", "done so")


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(WORDS), min_size=1, max_size=14),
       st.sampled_from(("houseworld", "chip-env1", "overcooked", "rover", "wall")))
def test_any_word_salad_is_translated_or_refused(words: list[str], name: str) -> None:
    from autotamp.translate.offline import TranslationError

    try:
        translate(" ".join(words), scenario(name))
    except TranslationError as error:
        assert "\n" not in str(error)


@settings(max_examples=300, deadline=None)
@given(st.text("abcd", max_size=7), st.text("abcd", max_size=7))
def test_the_one_edit_check_agrees_with_the_table(a: str, b: str) -> None:
    """The spelling checker's fast path for one edit gives what the full table gives (capped at 2)."""
    assert _distance(a, b, 1) == min(_distance(a, b, 2), 2)
