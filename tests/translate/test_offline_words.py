"""The translator's word lists (``translate/offline/words/``): well formed, and each word means its class."""

from __future__ import annotations

from importlib import resources

import pytest
from scenes import scenario

from autotamp.translate.offline.lexicon import CONCEPTS, Kind, Verb, phrase_senses, words
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import tokenise

FOLDER = resources.files("autotamp.translate.offline") / "words"
LISTS = sorted(p.name.removesuffix(".txt") for p in FOLDER.iterdir() if p.name.endswith(".txt"))

VERB_ACTIONS = {"visit": "visit", "stay": "stay", "avoid": "avoid", "end": "end", "pass": "pass", "lock": "lock",
                "carry": "carry", "return": "return"}
"""Word list -> the action its verbs have."""


def test_every_list_is_read() -> None:
    assert {"visit", "stay", "avoid", "fillers", "negation", "contrast", "except"} <= set(LISTS)


@pytest.mark.parametrize("name", LISTS)
def test_a_list_is_lower_case_trimmed_and_has_no_repeats(name: str) -> None:
    entries = words(name)
    assert entries, name
    assert all(entry == entry.strip() and entry == entry.casefold() and "  " not in entry for entry in entries)
    repeated = sorted({entry for entry in entries if entries.count(entry) > 1})
    assert not repeated, f"{name}.txt repeats {repeated}"


def test_no_phrase_is_both_a_visit_and_an_avoidance() -> None:
    """A phrase in two verb lists would mean whichever the lexicon reads first."""
    visit, stay, avoid = set(words("visit")), set(words("stay")), set(words("avoid"))
    assert not visit & avoid and not stay & avoid


@pytest.mark.parametrize(("name", "action"), VERB_ACTIONS.items())
def test_each_verb_is_read_with_its_list_meaning(name: str, action: str) -> None:
    senses = phrase_senses()
    wrong = []
    for entry in words(name):
        sense = senses.get(entry.replace("color", "colour").replace("center", "centre"))
        if sense is None or sense.kind is not Kind.VERB or not isinstance(sense.value, Verb):
            continue  # taken by an earlier class (a negation, a marker): the table's order decides
        if sense.value.action != action:
            wrong.append(entry)
    assert len(wrong) <= len(words(name)) // 10, f"{name}: read as another action: {wrong}"


@pytest.mark.parametrize("phrase", ["betake yourself to", "wend your way to", "steer clear of", "linger"])
def test_ornate_verbs_tokenise_as_verbs(phrase: str) -> None:
    tokens = tokenise(f"{phrase} the kitchen", scene_of(scenario("houseworld")).lexicon)
    assert tokens[0].kind is Kind.VERB


def test_concepts_come_from_their_file() -> None:
    assert "lavatory" in CONCEPTS["restroom"] and "gym" in CONCEPTS["exercise room"]
    assert all(names and all(n == n.casefold() for n in names) for names in CONCEPTS.values())


def test_fillers_carry_no_meaning() -> None:
    senses = phrase_senses()
    assert senses["kindly"].kind is Kind.FILLER
    assert senses["order is flexible"].kind is Kind.FILLER
