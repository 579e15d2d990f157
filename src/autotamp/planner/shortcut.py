"""Fewer waypoints for a path: drop the waypoints a straight move can skip, as the MILP would accept it.

A path through cells has a waypoint at every facet it crosses; most of them are not needed.
:func:`shortcut` walks the path and replaces a run of waypoints by one straight move while both
ends of the move lie beyond one common facet of every shape it must keep out of (the obstacles,
grown by the robot's box and the bloat, and the regions the spec keeps shut at that point of the
path), by the margin: the MILP's own rule for a segment clear of a convex shape.  Waypoints in
``keep`` (visits, the ends of stays) stay; times are kept, so every move takes as long as the
moves it replaces and is no faster (triangle inequality in the speed norm).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence

import numpy as np
from numpy.typing import NDArray

from autotamp.world.geometry import Polytope
from autotamp.world.model import TOUCH_TOL

__all__ = ["Facets", "shortcut"]

_TOL = 1e-7
"""How far inside the margin a waypoint may be and still count as beyond a facet (the LP's precision)."""


class Facets:
    """Every facet of a list of convex shapes, stacked, to test moves against all of them at once."""

    def __init__(self, shapes: Sequence[Polytope], margin: float) -> None:
        self.count = len(shapes)
        self.normals = np.vstack([s.A for s in shapes]) if shapes else np.zeros((0, 0))
        self.offsets = np.concatenate([s.b for s in shapes]) if shapes else np.zeros(0)
        self.owner = np.concatenate([np.full(len(s.b), k) for k, s in enumerate(shapes)]) if shapes else np.zeros(0, dtype=int)
        self.margin = margin

    def clear(self, start: NDArray[np.float64], end: NDArray[np.float64], given_start: bool) -> NDArray[np.bool_]:
        """Per shape: whether both ends lie beyond one of its facets (a given start only on or beyond it)."""
        if not self.count:
            return np.zeros(0, dtype=bool)
        past_start = self.normals @ start - self.offsets >= (-TOUCH_TOL if given_start else self.margin - _TOL)
        past_end = self.normals @ end - self.offsets >= self.margin - _TOL
        both = past_start & past_end
        out = np.zeros(self.count, dtype=bool)
        np.logical_or.at(out, self.owner, both)
        return out


def shortcut(
    points: NDArray[np.float64],
    keep: Collection[int],
    facets: Facets,
    required: Callable[[int, int], NDArray[np.bool_]],
) -> list[int]:
    """Indices of the waypoints to keep (the first and last always): each move between two kept
    waypoints is clear of every shape ``required(i, j)`` marks for the move from waypoint ``i`` to ``j``."""
    last = len(points) - 1
    kept = [0]
    while kept[-1] < last:
        i = kept[-1]
        j = i + 1
        while j < last and j not in keep:
            need = required(i, j + 1)
            if not np.all(facets.clear(points[i], points[j + 1], i == 0)[need]):
                break
            j += 1
        kept.append(j)
    return kept
