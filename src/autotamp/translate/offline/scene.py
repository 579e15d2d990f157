"""What the translator knows about a scene: its regions and robots as words an instruction may use.

Everything comes from the :class:`~autotamp.world.model.Scenario`: region names (``restroom2``
is "restroom" number 2), functions and kinds (matched against the lexicon's concepts and their
synonyms), colours (as the scenario writes them, for :mod:`~.colours` to read) and sizes (for "the
smaller blue room"); robots by name and by number ("robot 2", "the second robot").  A scene's own
words outrank colour names: a region whose function is 'forest' is not the colour forest.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache, cached_property, lru_cache

import numpy as np

from autotamp.translate.offline.lexicon import CONCEPTS, Kind, Sense
from autotamp.translate.offline.text import Lexicon, base_lexicon, lemma
from autotamp.world.model import Region, Scenario

__all__ = ["BY_HEAD", "EXACT", "NO_MATCH", "Place", "Robot", "Scene", "concept_words", "scene_of"]

NO_MATCH, BY_HEAD, EXACT = 0, 1, 2
"""How well a region matches a concept: not, by the head word of its function, or exactly."""

_TRAILING_NUMBER = re.compile(r"^(.*?)[\s_]*(\d+)$")


def _phrase(text: str) -> str:
    """Lemmatised words of a name or function: ``master_bedroom`` -> ``master bedroom``."""
    return " ".join(lemma(w) for w in text.casefold().replace("_", " ").replace("-", " ").split())


def _size(region: Region) -> float:
    shape = region.shape
    if shape.is_box or shape.dim == 3:
        return float(np.prod(shape.upper - shape.lower))
    x, y = shape.vertices[:, 0], shape.vertices[:, 1]
    return float(abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))) / 2)


@dataclass(frozen=True)
class Place:
    """A region with the words that name it."""

    region: Region
    order: int
    number: int | None
    phrases: frozenset[str]
    colour: str
    size: float

    @property
    def name(self) -> str:
        return self.region.name

    @cached_property
    def heads(self) -> frozenset[str]:
        return frozenset(p.split()[-1] for p in self.phrases)


@dataclass(frozen=True)
class Robot:
    name: str
    number: int


def _place(region: Region, order: int) -> Place:
    match = _TRAILING_NUMBER.match(region.name)
    stem, number = (match.group(1), int(match.group(2))) if match else (region.name, None)
    phrases = {_phrase(region.function or region.kind), _phrase(region.kind), *map(_phrase, region.synonyms)}
    if len(stem) > 1:
        phrases.add(_phrase(stem))
    return Place(region, order, number, frozenset(p for p in phrases if p), region.colour, _size(region))


@cache
def concept_words(concept: str) -> frozenset[str]:
    """The (lemmatised) phrases that name ``concept``: its synonyms, or itself for a scene word."""
    return frozenset(_phrase(w) for w in CONCEPTS.get(concept, (concept,)))


def _robot(name: str, position: int) -> Robot:
    match = _TRAILING_NUMBER.match(name)
    return Robot(name, int(match.group(2)) if match else position)


class Scene:
    """The regions and robots of one scenario, indexed for grounding words."""

    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        self.places = tuple(_place(r, i) for i, r in enumerate(scenario.regions))
        robots = [_robot(a.name, i) for i, a in enumerate(scenario.agents, 1)]
        numbers = [r.number for r in robots]
        if len(set(numbers)) != len(numbers):  # names do not number them: use their order
            robots = [Robot(r.name, i) for i, r in enumerate(robots, 1)]
        self.robots = tuple(robots)

    @property
    def multi_agent(self) -> bool:
        return len(self.robots) > 1

    @cached_property
    def lexicon(self) -> Lexicon:
        """The general lexicon plus this scene's region names, functions, kinds and agent names, and
        the modifiers that name a region alone (:meth:`elided_heads`)."""
        base = _without_colours(base_lexicon(), self._words())
        extra: dict[str, Sense] = {}
        for modifier, phrase in self.elided_heads(base).items():
            extra[modifier] = Sense(Kind.NOUN, phrase)
        for initials, phrase in self.initialisms(base).items():
            extra[initials] = Sense(Kind.NOUN, phrase)
        for place in self.places:
            written = place.name.casefold()
            for phrase in place.phrases:
                if tuple(phrase.split()) not in base.phrases:
                    extra.setdefault(phrase, Sense(Kind.NOUN, phrase))
            if tuple(_phrase(written).split()) not in base.phrases or "_" in written or written[-1:].isdigit():
                extra[written] = Sense(Kind.NAME, place.name)
        for robot in self.robots:
            if (robot.name.casefold(),) not in base.phrases:
                extra[robot.name.casefold()] = Sense(Kind.AGENT_NAME, robot.name)
        return base.overlaid(extra, frozenset(w for place in self.places for phrase in place.phrases for w in phrase.split()))

    def initialisms(self, base: Lexicon) -> dict[str, str]:
        """'lr' for 'living room', 'cr' for 'cooking room': the initials of a region's phrase of two or
        more words, where no other phrase of the scene has them and they are no word of ``base``."""
        found: dict[str, set[str]] = {}
        for place in self.places:
            for phrase in place.phrases:
                words = phrase.split()
                if len(words) >= 2:
                    found.setdefault("".join(w[0] for w in words), set()).add(phrase)
        return {initials: next(iter(phrases)) for initials, phrases in found.items()
                if len(phrases) == 1 and initials not in base.words and (initials,) not in base.phrases}

    def elided_heads(self, base: Lexicon) -> dict[str, str]:
        """'living' for 'living room', 'cooking' for 'cooking room': the modifier of a two-word function
        whose head is a generic place noun, where the word means nothing else (not in ``base``) and
        no other region's function has that modifier ('exercise -> living -> master bedroom')."""
        found: dict[str, set[str]] = {}
        for place in self.places:
            for phrase in place.phrases:
                words = phrase.split()
                head = base.phrases.get((words[-1],))
                if len(words) == 2 and head is not None and head.kind is Kind.GENERIC \
                        and (words[0],) not in base.phrases:
                    found.setdefault(words[0], set()).add(phrase)
        return {modifier: next(iter(phrases)) for modifier, phrases in found.items() if len(phrases) == 1}

    def _words(self) -> frozenset[str]:
        """The phrases that name this scene's regions and robots."""
        return frozenset({phrase for place in self.places for phrase in place.phrases}
                         | {_phrase(place.name) for place in self.places} | {_phrase(r.name) for r in self.robots})

    def places_named(self, names: Iterable[str]) -> list[Place]:
        """The places whose region names are among ``names``, in scene order."""
        wanted = set(names)
        return [p for p in self.places if p.name in wanted]

    def all_of(self, names: Iterable[str], concepts: Iterable[str]) -> bool:
        """Whether every region in ``names`` is a place one of ``concepts`` names ('door': a passage)."""
        wanted = tuple(concepts)
        places = {p.name: p for p in self.places}
        return all(any(self.match(places[name], c) != NO_MATCH for c in wanted) for name in names)

    def places_of(self, concept: str) -> list[Place]:
        """The places ``concept`` names (by a phrase or a phrase's head), in scene order."""
        return [p for p in self.places if self.match(p, concept) != NO_MATCH]

    def match(self, place: Place, concept: str) -> int:
        """:data:`EXACT`, :data:`BY_HEAD` or :data:`NO_MATCH`."""
        words = concept_words(concept)
        if place.phrases & words:
            return EXACT
        return BY_HEAD if place.heads & words else NO_MATCH

    def robot(self, number: int) -> Robot | None:
        return next((r for r in self.robots if r.number == number), None)

    def robot_named(self, name: str) -> Robot | None:
        return next((r for r in self.robots if r.name.casefold() == name.casefold()), None)

    def region_list(self) -> str:
        """The regions an error message offers: ``kitchen (cyan kitchen), ...``."""
        return ", ".join(f"{p.name} ({p.region.colour} {p.region.function or p.region.kind})"
                         for p in self.places if not p.region.obstacle)


def _without_colours(base: Lexicon, phrases: frozenset[str]) -> Lexicon:
    """``base`` without the colour senses of the scene's own words: a region whose function is
    'forest' or that is named 'olive' is that region, not a colour."""
    keys = {key for phrase in phrases if (sense := base.phrases.get(key := tuple(phrase.split()))) is not None
            and sense.kind is Kind.COLOUR}
    if not keys:
        return base
    return Lexicon({k: s for k, s in base.phrases.items() if k not in keys}, base.words, base.written)


@lru_cache(maxsize=32)
def _cached_scene(scenario: Scenario) -> Scene:
    return Scene(scenario)


def scene_of(scenario: Scenario) -> Scene:
    """The scene index of ``scenario``, built once per (hashable) scenario value."""
    try:
        return _cached_scene(scenario)
    except TypeError:  # a scenario value holding something unhashable: index it afresh
        return Scene(scenario)
