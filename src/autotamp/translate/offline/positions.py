"""Positions: words that place a region on the map ('the goal on the right', 'the upper-left goal').

The words and their directions are data (``words/positions.toml``, read by :mod:`~.lexicon`).  Two
steps use them:

- :func:`mark_positions` finds them where they describe a place and makes each run of them one
  comparative token whose value is a :class:`~.lexicon.Position`: before a place noun ('the upper
  left goal', 'the top wall') or after one, behind a preposition ('the goal on the right-hand
  side', 'the gym on the left side of the house', 'every goal along the top wall', 'the master
  bedroom in the upper right'); two positions share a head ('the upper-left and lower-right spots' are
  the upper-left spot and the lower-right spot); in an aside right after its place ('goal 1 (top left)',
  'o3, bottom right,').  Anywhere else ('you have left it', '10 s tops') a position word
  keeps its other sense, or is an unknown word;
- :func:`placed` grounds them on the scene's geometry: one place is the one farthest that way
  (it must lie in that half of the workspace, and clearly ahead of the next), several places are
  those in that half ('centre': the middle third).  The map is seen from above: x to the right,
  y up.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from autotamp.translate.offline.lexicon import (
    POSITION_BORDERS, POSITION_PARTS, POSITION_PHRASES, POSITION_PREPOSITIONS, Kind, Position,
)
from autotamp.translate.offline.scene import Place
from autotamp.translate.offline.text import Token
from autotamp.world.geometry import Polytope

__all__ = ["PositionError", "mark_positions", "placed"]

_HEADS = frozenset({Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.NUM})
"""What a position after a preposition follows: 'the goal on the right', 'goal 2 on the right'."""
_BEFORE_HEAD = frozenset({Kind.NOUN, Kind.GENERIC, Kind.COLOUR, Kind.NAME})
"""What a position before its place may stand before: 'the upper left goal', 'the left blue room'."""
_TRAILING = frozenset(POSITION_PARTS) | frozenset(POSITION_BORDERS)
_CLEAR_LEAD = 0.1
"""How far (as a share of the half-width) the farthest place must lead the next to be 'the one'."""


class PositionError(ValueError):
    """A position names no place, or cannot tell one place from another."""


def _position_run(tokens: Sequence[Token], i: int, trailing: frozenset[str] = frozenset()) -> tuple[frozenset[str], int]:
    """The directions of the position words from ``i`` and the index after them and after any
    ``trailing`` nouns ('right | side', 'top | wall')."""
    directions: set[str] = set()
    j = i
    while j < len(tokens) and isinstance(value := POSITION_PHRASES.get(tokens[j].text), Position):
        directions |= value.directions
        j += 1
    while directions and j < len(tokens) and tokens[j].text in trailing:
        j += 1
    return frozenset(directions), j


def _token(tokens: Sequence[Token], start: int, stop: int, directions: frozenset[str]) -> Token:
    return Token(Kind.COMPARE, " ".join(t.text for t in tokens[start:stop]), Position(directions))


def mark_positions(tokens: Sequence[Token]) -> list[Token]:
    """``tokens`` with each run of position words that describes a place as one comparative token
    (see the module docstring), and every other position word of no other sense an unknown word."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        token = tokens[i]
        if out and out[-1].kind in _HEADS and token.text in POSITION_PREPOSITIONS:
            start = i + 1 + (i + 1 < len(tokens) and tokens[i + 1].kind is Kind.DET)
            directions, stop = _position_run(tokens, start, _TRAILING)
            if directions:
                out.append(_token(tokens, i, stop, directions))  # 'on the right side': after its place
                i = stop
                continue
        if len(out) > 1 and out[-1].is_(Kind.SEP, ",") and out[-2].kind in _HEADS:
            start = i + (token.text in POSITION_PREPOSITIONS)
            start += start < len(tokens) and tokens[start].kind is Kind.DET
            directions, stop = _position_run(tokens, start, _TRAILING)
            if directions and (stop == len(tokens) or tokens[stop].kind is Kind.SEP):
                out[-1] = _token(tokens, i, stop, directions)  # 'goal 1 (top left)', 'o3 (bottom right)': an aside
                i = stop
                continue
        directions, stop = _position_run(tokens, i)
        if directions and stop + 1 < len(tokens) and tokens[stop].kind is Kind.AND:
            second_at = stop + 1 + (tokens[stop + 1].kind is Kind.DET)  # 'the upper left and (the) lower right spots'
            second, end = _position_run(tokens, second_at)
            head = _head(tokens, end) if second else None
            if head is not None:  # 'the upper left and lower right spots': each position with the head
                single = [replace(t, plural=False) for t in tokens[end:head]]
                out += [_token(tokens, i, stop, directions), *single, tokens[stop], Token(Kind.DET, "the"),
                        _token(tokens, second_at, end, second), *single]
                i = head
                continue
        if directions and stop < len(tokens) and tokens[stop].kind in _BEFORE_HEAD:
            out.append(_token(tokens, i, stop, directions))  # 'the upper left goal', 'the top wall'
            i = stop
            continue
        if token.kind is Kind.COMPARE and isinstance(token.value, Position):
            out.append(Token(Kind.UNKNOWN, token.text))  # 'you have left it'
        else:
            out.append(token)
        i += 1
    return out


def _head(tokens: Sequence[Token], start: int) -> int | None:
    """The index after the head noun of the phrase from ``start`` ('blue | goal'), if a head comes
    before anything else."""
    j = start
    while j < len(tokens) and tokens[j].kind is Kind.COLOUR:
        j += 1
    return j + 1 if j < len(tokens) and tokens[j].kind in {Kind.NOUN, Kind.GENERIC} else None


def _offsets(place: Place, workspace: Polytope) -> tuple[float, float]:
    """The place's centre relative to the workspace's, in half-widths (-1 .. 1), as (x, y)."""
    lower, upper = workspace.lower[:2], workspace.upper[:2]
    middle, half = (lower + upper) / 2, np.maximum((upper - lower) / 2, 1e-9)
    x, y = (place.region.shape.center[:2] - middle) / half
    return float(x), float(y)


def _score(directions: frozenset[str], x: float, y: float) -> float:
    """How far that way a place lies: the sum over the directions."""
    ways = {"left": -x, "right": x, "top": y, "bottom": -y, "centre": -(abs(x) + abs(y))}
    return sum(ways[d] for d in directions)


def _in_half(directions: frozenset[str], x: float, y: float) -> bool:
    """Whether a place lies in the half of the map each direction names (the middle third for 'centre')."""
    ways = {"left": -x > 0, "right": x > 0, "top": y > 0, "bottom": -y > 0,
            "centre": abs(x) < 1 / 3 and abs(y) < 1 / 3}
    return all(ways[d] for d in directions)


def placed(places: Sequence[Place], position: Position, many: bool, workspace: Polytope,
           said: str) -> list[Place]:
    """The places that ``position`` picks: all those in its half (``many``), else the one farthest
    that way; :class:`PositionError` where none lies there or two are about as far."""
    directions = position.directions
    offsets = {p.name: _offsets(p, workspace) for p in places}
    inside = [p for p in places if _in_half(directions, *offsets[p.name])]
    if not inside:
        raise PositionError(f"'{said}': none of {', '.join(p.name for p in places)} lies there; "
                            "say which by name, colour or size")
    if many or len(inside) == 1:
        return inside
    ranked = sorted(inside, key=lambda p: -_score(directions, *offsets[p.name]))
    if _score(directions, *offsets[ranked[0].name]) - _score(directions, *offsets[ranked[1].name]) < _CLEAR_LEAD:
        raise PositionError(f"'{said}': {ranked[0].name} and {ranked[1].name} are about as far that way; say which")
    return ranked[:1]
