"""Enumerations: "door 1 before key 1, door 2 before key 2, and so on" said in full.

A list of items that differ only in their numbers, followed by "and so on" (or "and so forth",
"etc."), stands for the items after them with the numbers counted on.  :func:`expand` writes those
items out, on the tokens, before the clauses are cut:

- the **pattern** is the last item before "and so on"; its *indices* are the numbers of places and
  robots in it ("door 2", "robot 2", "g2", "a2"), not times;
- the **step** of each index is its difference from the item before (1 where there is none);
- the **end** is the largest number after "and so on" when one is given ("up to door 5 and key 5",
  "for 3 and 4"); else the items go on while every place and robot they name exists in the scene.

An "and so on" with no numbered item before it cannot be said in full and is refused with a
question, rather than dropped: dropping it would plan part of the task as if it were all of it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import NO_MATCH, Scene
from autotamp.translate.offline.text import Token

__all__ = ["EnumerationError", "expand"]

ETC = "etc"
"""The marker value of 'and so on', 'and so forth', 'etc.'."""

_LIMIT = 50
"""The most items an open 'and so on' adds (the scene's places run out long before)."""

_ITEM_ENDS = frozenset({Kind.SEP, Kind.AND})
_INDEXED = frozenset({Kind.NOUN, Kind.AGENT, Kind.GENERIC})
"""A number right after one of these is the index of a place or robot ('door 2', 'robot 2')."""
_TRAILING = re.compile(r"^(.*?)(\d+)$")


class EnumerationError(ValueError):
    """An 'and so on' that cannot be said in full; the message asks for the items."""


@dataclass(frozen=True)
class _Index:
    """Where an index sits in an item and its number."""

    position: int
    number: int


def _indices(item: Sequence[Token]) -> list[_Index]:
    found = []
    for i, token in enumerate(item):
        if token.kind is Kind.NUM and i > 0 and item[i - 1].kind in _INDEXED and float(token.value).is_integer():  # type: ignore[arg-type]
            found.append(_Index(i, int(float(token.value))))  # type: ignore[arg-type]
        elif token.kind in (Kind.NAME, Kind.AGENT_NAME) and (m := _TRAILING.match(str(token.value))):
            found.append(_Index(i, int(m.group(2))))
    return found


def _item_before(tokens: Sequence[Token], end: int) -> tuple[int, int]:
    """The ``(start, stop)`` of the item ending before index ``end``, passing over separators first."""
    stop = end
    while stop > 0 and tokens[stop - 1].kind in _ITEM_ENDS:
        stop -= 1
    start = stop
    while start > 0 and tokens[start - 1].kind not in _ITEM_ENDS:
        start -= 1
    return start, stop


def _renumbered(token: Token, number: int) -> Token:
    if token.kind is Kind.NUM:
        return Token(Kind.NUM, str(number), float(number))
    stem = _TRAILING.match(str(token.value)).group(1)  # type: ignore[union-attr]
    return Token(token.kind, f"{stem}{number}", f"{stem}{number}")


def _exists(item: Sequence[Token], index: _Index, number: int, scene: Scene) -> bool:
    token = item[index.position]
    if token.kind is Kind.AGENT_NAME:
        return scene.robot_named(_renumbered(token, number).text) is not None
    if token.kind is Kind.NAME:
        name = _renumbered(token, number).text
        return any(place.name == name for place in scene.places)
    head = item[index.position - 1]
    if head.kind is Kind.AGENT:
        return scene.robot(number) is not None
    if head.kind is Kind.GENERIC:
        return any(place.number == number for place in scene.places)
    return any(place.number == number and scene.match(place, str(head.value)) != NO_MATCH for place in scene.places)


def _tail(tokens: Sequence[Token], start: int) -> tuple[int | None, int]:
    """The largest number said after 'and so on' up to the next separator, and where that span stops."""
    stop = start
    while stop < len(tokens) and tokens[stop].kind is not Kind.SEP:
        stop += 1
    span = tokens[start:stop]
    numbers = [int(float(t.value)) for t in span if t.kind is Kind.NUM and float(t.value).is_integer()]  # type: ignore[arg-type]
    numbers += [i.number for i in _indices(span) if span[i.position].kind is not Kind.NUM]
    if not numbers or any(t.kind not in (Kind.NUM, Kind.PREP, Kind.AND, Kind.NOUN, Kind.AGENT, Kind.NAME,
                                         Kind.AGENT_NAME, Kind.GENERIC, Kind.MARK, Kind.FILLER, Kind.DET) for t in span):
        return None, start
    return max(numbers), stop


def _items(tokens: Sequence[Token], at: int, scene: Scene) -> tuple[list[list[Token]], int, int]:
    """The items an 'and so on' at ``at`` stands for, where the list before it stops, and where to go on."""
    start, stop = _item_before(tokens, at)
    pattern = list(tokens[start:stop])
    indices = _indices(pattern)
    if not indices:
        raise EnumerationError("could not tell what 'and so on' goes on with; list every item")
    before = _indices(tokens[slice(*_item_before(tokens, start))]) if start > 0 else []
    before = before[-len(indices):] if len(before) >= len(indices) else []
    steps = [b.number - a.number for a, b in zip(before, indices)] if before else [1] * len(indices)
    if any(step < 1 for step in steps):
        raise EnumerationError("could not tell how 'and so on' counts on; list every item")
    end, resume = _tail(tokens, at + 1)
    items: list[list[Token]] = []
    for n in range(1, _LIMIT + 1):
        numbers = [index.number + n * step for index, step in zip(indices, steps)]
        if end is not None and numbers[0] > end:
            break
        if end is None and not all(_exists(pattern, i, k, scene) for i, k in zip(indices, numbers)):
            break
        item = list(pattern)
        for index, number in zip(indices, numbers):
            item[index.position] = _renumbered(pattern[index.position], number)
        items.append(item)
    return items, stop, resume


def expand(tokens: Sequence[Token], scene: Scene) -> list[Token]:
    """``tokens`` with every 'and so on' replaced by the items it stands for (see the module doc)."""
    out = list(tokens)
    while (at := next((i for i, t in enumerate(out) if t.is_(Kind.MARK, ETC)), None)) is not None:
        items, stop, resume = _items(out, at, scene)
        comma = Token(Kind.SEP, ",", ",")
        written = [token for item in items for token in (comma, *item)]
        out = out[:stop] + written + out[max(resume, at + 1):]
    return out
