"""Passages: a region too small to hold the robot (a door in Chip's Challenge) is passed, not visited.

``enter(door1)`` asks for the whole robot inside the door, which no plan can do; when a reading
writes it, the words were about the order of passing ('door 2 only after key 2', 'door 1 waits for
key 1', 'key 2 first, only after that door 2').  :func:`as_passages` reads those parts as the
precedence they say, each rule one case of its table :data:`RULES`, tested on its own:

- a visit of the passage after the place of its number (its key), ``F (enter(K) & F enter(D))``:
  not ``D`` until ``K`` (the paper's reading of a key and its door);
- the same inside a guard that already keeps out of it, ``not_enter(D) U (enter(K) & F enter(D))``:
  ``not_enter(D) U enter(K)``;
- a visit of the passage by itself (``F enter(D)``, ``F G enter(D)``) beside a guard that keeps
  out of it until something: the guard says it all, the visit goes.

Each change is listed with the skipped words, as ``door1 (read as passed after key1, not
visited)``.  Any other ``enter`` of such a region is left for the conflict check to ask about.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from autotamp.stl.ast import UNBOUNDED, Always, And, Enter, Eventually, Formula, NotEnter, Until
from autotamp.translate.conflicts import too_small
from autotamp.translate.offline.scene import Scene

__all__ = ["RULES", "PassageRule", "as_passages"]


@dataclass(frozen=True)
class PassageRule:
    """One case: ``read`` returns the part rewritten and the note, or None where it does not apply."""

    name: str
    read: Callable[[Formula, Scene, frozenset[str]], tuple[Formula | None, str] | None]


def _passage(scene: Scene, node: Formula) -> str | None:
    """The region of ``enter(D)`` when no robot fits inside ``D``."""
    if isinstance(node, Enter) and too_small(scene.scenario, node.region, node.agent):
        return node.region
    return None


def _then_passage(node: Formula, scene: Scene) -> tuple[Enter, str] | None:
    """``enter(K) & F enter(D)`` with ``D`` a passage and ``K`` a place of the same number (its key):
    (the visit of K, D).  'Goal 1, then go through door 2' is not about opening door 2: left alone."""
    match node:
        case And(args=(Enter() as first, Eventually(interval=interval, child=later))) \
                if interval == UNBOUNDED and _passage(scene, first) is None:
            door = _passage(scene, later)
            if door is not None:
                numbers = {place.name: place.number for place in scene.places}
                if numbers[door] is not None and numbers[door] == numbers[first.region]:
                    return first, door
    return None


def _visit_then_passage(part: Formula, scene: Scene, guarded: frozenset[str]) -> tuple[Formula | None, str] | None:
    if isinstance(part, Eventually) and part.interval == UNBOUNDED and (found := _then_passage(part.child, scene)):
        first, door = found
        return Until(NotEnter(door, first.agent), UNBOUNDED, first), f"{door} (read as passed after {first.region}, not visited)"
    return None


def _guard_then_passage(part: Formula, scene: Scene, guarded: frozenset[str]) -> tuple[Formula | None, str] | None:
    match part:
        case Until(left=NotEnter(region=blocked) as left, interval=interval, right=right):
            found = _then_passage(right, scene)
            if found is not None and found[1] == blocked:
                return Until(left, interval, found[0]), f"{blocked} (read as passed after {found[0].region}, not visited)"
    return None


def _passage_beside_its_guard(part: Formula, scene: Scene, guarded: frozenset[str]) -> tuple[Formula | None, str] | None:
    match part:
        case Eventually(interval=interval, child=Enter() as inside) | \
                Eventually(interval=interval, child=Always(child=Enter() as inside)) if interval == UNBOUNDED:
            door = _passage(scene, inside)
            if door is not None and door in guarded:
                return None, f"{door} (read as passed, not visited)"
    return None


RULES: tuple[PassageRule, ...] = (
    PassageRule("a visit of the passage after a place", _visit_then_passage),
    PassageRule("the same inside its guard", _guard_then_passage),
    PassageRule("a visit of the passage beside its guard", _passage_beside_its_guard),
)
"""The parts :func:`as_passages` rewrites, tried in this order on each part (the last one in a second pass)."""


def _guarded(parts: Sequence[Formula]) -> frozenset[str]:
    """The regions some part keeps out of until something: ``not_enter(D) U ...``."""
    return frozenset(part.left.region for part in parts if isinstance(part, Until) and isinstance(part.left, NotEnter))


def _apply(rules: Sequence[PassageRule], parts: Sequence[Formula], scene: Scene, notes: list[str]) -> list[Formula]:
    guarded = _guarded(parts)
    out: list[Formula] = []
    for part in parts:
        found = next((r for rule in rules if (r := rule.read(part, scene, guarded)) is not None), None)
        if found is None:
            out.append(part)
            continue
        rewritten, note = found
        notes.append(note)
        if rewritten is not None:
            out.append(rewritten)
    return out


def as_passages(parts: Sequence[Formula], scene: Scene) -> tuple[list[Formula], list[str]]:
    """The conjuncts with each visit of a passage read as the precedence it says, and the notes; the
    last rule runs after the others, so it sees the guards they wrote."""
    notes: list[str] = []
    flat = [arg for part in parts for arg in (part.args if isinstance(part, And) else (part,))]
    ordered = _apply(RULES[:-1], flat, scene, notes)
    return _apply(RULES[-1:], ordered, scene, notes), notes
