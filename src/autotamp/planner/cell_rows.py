"""Obstacles as cells in the MILP: each segment in one free cell, consecutive ones in the same or adjacent cells.

The optional encoding of :attr:`~autotamp.planner.build.EncodingSettings.cells`: instead of one
choice of facet per obstacle and segment, one choice of cell (:mod:`autotamp.planner.cells`) per
segment, both its ends inside that closed box (so the whole segment is: cells are convex), which
keeps it clear of every obstacle by the margin.  Segment ``k`` may only use cells within ``k``
moves of the start's (and, with a hard goal, within ``N - 1 - k`` of the goal's).  The rows
"segment ``k + 1``'s cell is segment ``k``'s or a neighbour of it" are implied by the shared
waypoint and only tighten the relaxation.  ``not_enter(R)`` for a labelled region on a covered
segment becomes "its cell does not meet ``R``" (:func:`keep_out`), which replaces the facet choice
of ``_outside``: ``not_enter(door) U enter(key)`` is then no segment in a door cell before the
key visit.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from autotamp.planner.cells import CellMap
from autotamp.planner.model import Expr, ModelBuilder, total
from autotamp.planner.paths import PathVars

__all__ = ["CellPicks", "pick_cells", "keep_out"]


@dataclass(frozen=True)
class CellPicks:
    """One agent's cells and, per segment, the 0/1 selection of each cell it may use."""

    cells: CellMap
    labelled: frozenset[str]
    """Regions every cell is labelled for (inside or clear of)."""
    picks: tuple[dict[int, Expr], ...]

    def meeting(self, segment: int, region: str) -> Expr:
        """1 when ``segment`` (``N``: the tail, which rests where the last segment ends) lies in a cell that meets ``region``."""
        chosen = self.picks[min(segment, len(self.picks) - 1)]
        return total(z for index, z in chosen.items() if region in self.cells.cells[index].touches)


def pick_cells(builder: ModelBuilder, path: PathVars, cells: CellMap, labelled: frozenset[str]) -> CellPicks | None:
    """The cell rows of ``path``; None when its start lies in no cell (it touches an obstacle's margin)."""
    start = path.given(0)
    first = cells.containing(start) if start is not None else []
    if not first:
        return None
    n = path.segments
    from_start = _hops(cells, first)
    goal = path.given(n)
    to_goal = _hops(cells, cells.containing(goal)) if goal is not None else None
    picks: list[dict[int, Expr]] = []
    for k in range(n):
        allowed = [c for c in range(len(cells.cells)) if from_start[c] <= k and (to_goal is None or to_goal[c] <= n - 1 - k)]
        chosen = dict(zip(allowed, builder.choice(Expr(const=1.0), len(allowed), why=f"cell of segment {k}")))
        for index, z in chosen.items():
            cell = cells.cells[index]
            for end in path.segment_ends(k):
                for axis, (lo, hi) in enumerate(zip(cell.lower, cell.upper)):
                    builder.implies(z, path.p[end][axis], hi, why="segment in its cell")
                    builder.implies(z, -path.p[end][axis], -lo, why="segment in its cell")
        if picks:
            before = picks[-1]
            for index, z in chosen.items():
                near = total(before[c] for c in (index, *cells.neighbours[index]) if c in before)
                builder.at_most(z - near, 0.0, why="cells in a row")
        picks.append(chosen)
    return CellPicks(cells, labelled, tuple(picks))


def keep_out(builder: ModelBuilder, picks: CellPicks, covered: Sequence[Expr], region: str) -> None:
    """No covered segment (``covered[j]``: 1 when segment ``j`` is) lies in a cell that meets ``region``."""
    for segment, active in enumerate(covered):
        if builder.bounds(active)[1] <= 0.5:
            continue
        bad = picks.meeting(segment, region)
        if bad.terms:
            builder.at_most(active + bad, 1.0, why=f"not in a cell of {region}")


def _hops(cells: CellMap, sources: Sequence[int]) -> list[float]:
    """Moves from the nearest of ``sources`` to every cell (inf where unreachable)."""
    dist = [float("inf")] * len(cells.cells)
    frontier = list(sources)
    for s in sources:
        dist[s] = 0
    while frontier:
        nxt = []
        for a in frontier:
            for b in cells.neighbours[a]:
                if dist[b] == float("inf"):
                    dist[b] = dist[a] + 1
                    nxt.append(b)
        frontier = nxt
    return dist
