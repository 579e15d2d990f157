"""Exact continuous-time check of clearance between two agents' piecewise-linear paths.

Between consecutive times of either path both agents move in straight lines, so their relative
position does too; the agents are too close when it enters the open box of half-sizes ``gap``
(per axis).  :func:`conflicts` reports the pairs of segments during which that happens, which is
what the lazy clearance rows of the planner need.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from autotamp.world.model import Agent

__all__ = ["conflicts", "separation"]

Array = NDArray[np.float64]


def separation(first: Agent, second: Agent, bloat: float) -> Array:
    """Per-axis centre distance below which two agents' boxes, each grown by the bloat, overlap.

    The stricter reading of "boxes grown by bloat" (the bloat once per box), so a plan is clear
    under either reading.
    """
    return np.asarray(first.extent, dtype=float) + np.asarray(second.extent, dtype=float) + 2 * bloat


def conflicts(first: tuple[Array, Array], second: tuple[Array, Array], gap: Array) -> list[tuple[int, int]]:
    """Segment pairs ``(i, j)`` (``N`` = the tail) during which the two agents come within ``gap``.

    ``first`` and ``second`` are ``(times, points)`` with non-decreasing times; a path rests at
    its last point after its last time.
    """
    (ta, pa), (tb, pb) = first, second
    cuts = np.union1d(ta, tb)
    found: list[tuple[int, int]] = []
    for k, lo in enumerate(cuts):
        hi = cuts[k + 1] if k + 1 < len(cuts) else None
        if hi is not None and hi - lo <= 0:
            continue
        i, j = _segment_at(ta, lo), _segment_at(tb, lo)
        r0 = _position(ta, pa, lo) - _position(tb, pb, lo)
        r1 = r0 if hi is None else _position(ta, pa, hi) - _position(tb, pb, hi)
        if _enters_box(r0, r1, gap):
            found.append((i, j))
    return list(dict.fromkeys(found))


def _segment_at(times: Array, time: float) -> int:
    """The segment of positive duration that starts at or before ``time`` (the tail after the end)."""
    return int(min(np.searchsorted(times, time, side="right") - 1, len(times) - 1))


def _position(times: Array, points: Array, time: float) -> Array:
    return np.array([np.interp(time, times, points[:, d]) for d in range(points.shape[1])])


def _enters_box(r0: Array, r1: Array, gap: Array) -> bool:
    """Whether the straight move ``r0 -> r1`` meets the open box ``|r_d| < gap_d`` for every d."""
    s0, s1 = 0.0, 1.0
    d = r1 - r0
    for axis in range(r0.size):
        if abs(d[axis]) < 1e-15:
            if abs(r0[axis]) >= gap[axis]:
                return False
            continue
        a = (-gap[axis] - r0[axis]) / d[axis]
        b = (gap[axis] - r0[axis]) / d[axis]
        s0, s1 = max(s0, min(a, b)), min(s1, max(a, b))
        if s0 >= s1:
            return False
    return s0 < s1 or (s0 == s1 and bool(np.all(np.abs(r0 + s0 * d) < gap)))
