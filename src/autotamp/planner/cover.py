"""Free space as overlapping maximal boxes: the convex sets of the MILP's cell encoding.

The cells of :func:`~autotamp.planner.cells.decompose` are cut by every label's bounds, so a
path crosses many of them; the MILP gives each segment one convex set, and the fewer sets a path
needs, the fewer segments.  :func:`cover` grows each cell (of the free space cut only by the
``not_enter`` sets of the ``regions``) into a largest box of free grid boxes, one side at a time,
never into a region the cell itself is clear of: a cell clear of every door grows into a box
clear of every door, a cell in a doorway into a box through it.  The boxes overlap; each is free
(so a segment inside one is clear of every obstacle by the margin), and meets a region's
``not_enter`` set or is clear of it, as the cells are.  Two boxes are neighbours when they
overlap or share a piece of facet.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.cells import CellMap, FreeGrid, Ranges, adjacency, free_grid
from autotamp.world.model import Scenario

__all__ = ["cover"]


def cover(scenario: Scenario, agent: str, margin: float, regions: Iterable[str] = ()) -> CellMap | None:
    """Maximal free boxes of ``agent``, labelled by the ``not_enter`` sets of ``regions``; None where not exact."""
    grid = free_grid(scenario, agent, margin, regions)
    if grid is None:
        return None
    touching = grid.signature & grid.touching
    seeds = _seeds(grid.free, touching)
    grown: dict[Ranges, int] = {}
    for ranges, sig in seeds:
        box = _grow(ranges, grid.free & ((touching & ~sig) == 0))
        grown.setdefault(box, int(np.bitwise_or.reduce(touching[_slices(box)], axis=None)))
    boxes = [box for box in grown if not any(other != box and _within(box, other) for other in grown)]
    cells = tuple(grid.cell(box, grown[box]) for box in boxes)
    return CellMap(scenario.agent(agent).name, cells, adjacency(boxes))


def _seeds(free: NDArray[np.bool_], touching: NDArray[np.int64]) -> list[tuple[Ranges, int]]:
    """Runs of free grid boxes of one label set along the first axis: where the boxes grow from."""
    seeds = []
    shape = free.shape
    for rest in np.ndindex(*shape[1:]):
        column = free[(slice(None), *rest)]
        sigs = touching[(slice(None), *rest)]
        start = None
        for i in range(shape[0] + 1):
            same = start is not None and i < shape[0] and column[i] and sigs[i] == sigs[start]
            if start is not None and not same:
                seeds.append((((start, i), *((r, r + 1) for r in rest)), int(sigs[start])))
                start = None
            if start is None and i < shape[0] and column[i]:
                start = i
    return seeds


def _grow(ranges: Ranges, allowed: NDArray[np.bool_]) -> Ranges:
    """``ranges`` grown one grid step at a time on every side while the new slab is all ``allowed``."""
    box = [list(r) for r in ranges]
    grew = True
    while grew:
        grew = False
        for axis in range(len(box)):
            for side, step in ((0, -1), (1, 1)):
                edge = box[axis][0] - 1 if side == 0 else box[axis][1]
                if not 0 <= edge < allowed.shape[axis]:
                    continue
                slab = [slice(a, b) for a, b in box]
                slab[axis] = slice(edge, edge + 1)
                if allowed[tuple(slab)].all():
                    box[axis][side] += step
                    grew = True
    return tuple((a, b) for a, b in box)


def _slices(box: Ranges) -> tuple[slice, ...]:
    return tuple(slice(a, b) for a, b in box)


def _within(box: Ranges, other: Ranges) -> bool:
    return all(o[0] <= b[0] and b[1] <= o[1] for b, o in zip(box, other))
