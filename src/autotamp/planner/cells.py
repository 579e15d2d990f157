"""Free space as convex cells: the workspace minus the bloated obstacles, cut into boxes with their adjacency.

Exact for axis-aligned boxes (every wall, door, key and goal of the built-in mazes and of
:mod:`autotamp.world.maze`): the bounds of the room the robot's centre may use (the workspace
shrunk by its box and the margin), of every obstacle grown by the box, the bloat and the margin,
and of every labelled region (a region the spec names, shrunk for ``enter`` and grown for
``not_enter``) cut the space into a grid; grid boxes outside every obstacle are the free space,
and neighbouring ones with the same labels are merged into larger boxes, one axis at a time.

So every point of a cell keeps the margin from every obstacle and from the workspace border,
and a cell is either inside a label's set or clear of it, never partly: a region is a union of
cells.  Two cells are adjacent when they share a piece of facet (of positive area), which is
where a path may pass from one to the other.  :func:`decompose` returns ``None`` where the
decomposition is not exact (a polygon among the shapes it needs) or would be too large.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from autotamp.world.model import Scenario

__all__ = ["Cell", "CellMap", "FreeGrid", "Ranges", "adjacency", "decompose", "free_grid", "MAX_GRID"]

Box = tuple[NDArray[np.float64], NDArray[np.float64]]
"""Lower and upper corner."""
_Label = tuple[str, bool, Box | None]
"""A region, whether the set is its ``enter`` set (else its ``not_enter`` one), and that set's box in the room."""

Ranges = tuple[tuple[int, int], ...]
"""A box of grid cells: ``[start, stop)`` of grid indices along each axis."""

MAX_GRID = 200_000
"""Most grid boxes a decomposition may start from (beyond it :func:`decompose` gives up)."""
MAX_TESTS = 20_000_000
"""Most (grid box, shape) pairs a decomposition may test (10,000 obstacles on a large grid: gives up)."""
MAX_CELLS = 5_000
"""Most cells a decomposition may have (their adjacency takes time quadratic in them)."""
_TOL = 1e-9


@dataclass(frozen=True)
class Cell:
    """A closed box of free space, and the labelled regions it lies in (``inside``) or meets (``touches``)."""

    lower: tuple[float, ...]
    upper: tuple[float, ...]
    inside: frozenset[str]
    """Regions whose robot-shrunk set (less the margin) contains the cell: ``enter`` holds there."""
    touches: frozenset[str]
    """Regions whose bloated set (plus the margin) meets the cell's interior: ``not_enter`` may fail there."""

    @property
    def centre(self) -> NDArray[np.float64]:
        return (np.asarray(self.lower) + np.asarray(self.upper)) / 2

    def contains(self, point: Sequence[float], tol: float = _TOL) -> bool:
        p = np.asarray(point, dtype=float)
        return bool(np.all(p >= np.asarray(self.lower) - tol) and np.all(p <= np.asarray(self.upper) + tol))


@dataclass(frozen=True)
class CellMap:
    """The cells of one agent's free space and which of them are adjacent (symmetric, no self-loops)."""

    agent: str
    cells: tuple[Cell, ...]
    neighbours: tuple[tuple[int, ...], ...]

    def containing(self, point: Sequence[float]) -> list[int]:
        """The cells that contain ``point`` (several on shared facets; none in an obstacle's margin)."""
        return [index for index, cell in enumerate(self.cells) if cell.contains(point)]

    def portal(self, first: int, second: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Lower and upper corner of the facet piece two adjacent cells share."""
        a, b = self.cells[first], self.cells[second]
        return np.maximum(a.lower, b.lower), np.minimum(a.upper, b.upper)


@dataclass(frozen=True)
class FreeGrid:
    """The grid the cells are made of: cut coordinates per axis, which grid boxes are free, and
    each grid box's labels as bits (bit ``i``: it lies in ``labels[i]``'s set)."""

    axes: tuple[NDArray[np.float64], ...]
    free: NDArray[np.bool_]
    signature: NDArray[np.int64]
    labels: tuple[_Label, ...]

    @property
    def touching(self) -> int:
        """The bits of the ``not_enter`` (grown) sets."""
        return sum(1 << bit for bit, (_, inside, _) in enumerate(self.labels) if not inside)

    def cell(self, ranges: Ranges, sig: int) -> Cell:
        """The cell of a box of grid boxes with the given label bits."""
        lower = tuple(float(self.axes[a][start]) for a, (start, _) in enumerate(ranges))
        upper = tuple(float(self.axes[a][stop]) for a, (_, stop) in enumerate(ranges))
        inside = frozenset(name for bit, (name, is_inside, _) in enumerate(self.labels) if is_inside and sig >> bit & 1)
        touches = frozenset(name for bit, (name, is_inside, _) in enumerate(self.labels) if not is_inside and sig >> bit & 1)
        return Cell(lower, upper, inside, touches)


def decompose(scenario: Scenario, agent: str, margin: float, regions: Iterable[str] = ()) -> CellMap | None:
    """The free space of ``agent`` as cells, labelled by the named ``regions``; None where not exact or too large."""
    grid = free_grid(scenario, agent, margin, regions)
    if grid is None:
        return None
    merged = _merge(grid.free.shape, grid.free, grid.signature)
    if len(merged) > MAX_CELLS:
        return None
    cells = tuple(grid.cell(ranges, sig) for ranges, sig in merged)
    return CellMap(scenario.agent(agent).name, cells, adjacency([ranges for ranges, _ in merged]))


def free_grid(scenario: Scenario, agent: str, margin: float, regions: Iterable[str] = ()) -> FreeGrid | None:
    """The grid of :func:`decompose`; None where not exact (a polygon) or too large (:data:`MAX_GRID`)."""
    h = scenario.extent(agent)
    room = scenario.workspace
    shapes = [room, *(r.shape for r in scenario.obstacles), *(scenario.region(name).shape for name in regions)]
    if not all(shape.is_box for shape in shapes):
        return None
    low, high = room.lower + h + margin, room.upper - h - margin
    if np.any(high - low <= _TOL):
        return None
    blocked = [_clip(r.shape.lower - h - scenario.bloat - margin, r.shape.upper + h + scenario.bloat + margin, low, high) for r in scenario.obstacles]
    labels: list[_Label] = []
    for name in dict.fromkeys(scenario.region(n).name for n in regions):
        shape = scenario.region(name).shape
        labels.append((name, True, _clip(shape.lower + h + margin, shape.upper - h - margin, low, high)))
        labels.append((name, False, _clip(shape.lower - h - scenario.bloat - margin, shape.upper + h + scenario.bloat + margin, low, high)))
    boxes = [box for box in blocked if box is not None] + [box for _, _, box in labels if box is not None]
    axes = [_breakpoints(low[a], high[a], [v for lo, hi in boxes for v in (lo[a], hi[a])]) for a in range(low.size)]
    grid_boxes = int(np.prod([len(c) - 1 for c in axes]))
    if grid_boxes > MAX_GRID or grid_boxes * len(boxes) > MAX_TESTS:
        return None
    mids = np.meshgrid(*[(c[1:] + c[:-1]) / 2 for c in axes], indexing="ij")
    points = np.stack([m.ravel() for m in mids], axis=1)
    free = np.ones(len(points), dtype=bool)
    for box in blocked:
        if box is not None:
            free &= ~_strictly_in(points, box)
    signature = np.zeros(len(points), dtype=np.int64)
    for bit, (_, _, box) in enumerate(labels):
        if box is not None:
            signature |= _strictly_in(points, box).astype(np.int64) << bit
    shape = tuple(len(c) - 1 for c in axes)
    return FreeGrid(tuple(axes), free.reshape(shape), signature.reshape(shape), tuple(labels))


def _clip(lo: NDArray[np.float64], hi: NDArray[np.float64], low: NDArray[np.float64], high: NDArray[np.float64]) -> Box | None:
    """The box ``[lo, hi]`` within ``[low, high]``; None when it has no interior there."""
    lo, hi = np.maximum(lo, low), np.minimum(hi, high)
    return None if np.any(hi - lo <= _TOL) else (lo, hi)


def _breakpoints(low: float, high: float, values: Iterable[float]) -> NDArray[np.float64]:
    """Sorted cut coordinates along one axis, within ``[low, high]``, near-equal ones once."""
    cuts = sorted(v for v in values if low + _TOL < v < high - _TOL)
    out = [low]
    for v in [*cuts, high]:
        if v - out[-1] > _TOL:
            out.append(v)
        elif v == high:
            out[-1] = high
    return np.array(out)


def _strictly_in(points: NDArray[np.float64], box: Box) -> NDArray[np.bool_]:
    lo, hi = box
    return np.all((points > lo + _TOL) & (points < hi - _TOL), axis=1)


def _merge(shape: tuple[int, ...], free: NDArray[np.bool_], signature: NDArray[np.int64]) -> list[tuple[Ranges, int]]:
    """Free grid cells merged into boxes of equal signature: runs along each axis in turn."""
    boxes: list[tuple[Ranges, int]] = [
        (tuple((i, i + 1) for i in index), int(signature[index]))
        for index in itertools.product(*(range(n) for n in shape))
        if free[index]
    ]
    for axis in range(len(shape)):
        groups: dict[tuple, list[Ranges]] = {}
        for ranges, sig in boxes:
            key = (sig, ranges[:axis], ranges[axis + 1 :])
            groups.setdefault(key, []).append(ranges)
        boxes = []
        for (sig, _, _), members in groups.items():
            members.sort(key=lambda r: r[axis][0])
            current = members[0]
            for ranges in members[1:]:
                if ranges[axis][0] == current[axis][1]:
                    current = (*current[:axis], (current[axis][0], ranges[axis][1]), *current[axis + 1 :])
                else:
                    boxes.append((current, sig))
                    current = ranges
            boxes.append((current, sig))
    return boxes


def adjacency(boxes: Sequence[Ranges]) -> tuple[tuple[int, ...], ...]:
    """Pairs of boxes that share a piece of facet of positive area, or overlap: along every axis
    but at most one their ranges overlap, along that one they at least touch (a box is not its own neighbour)."""
    if not boxes:
        return ()
    ranges = np.array(boxes)  # (cells, axes, 2)
    lo, hi = ranges[:, :, 0], ranges[:, :, 1]
    out = []
    for a in range(len(boxes)):  # one row at a time: memory linear in the cells
        overlap = np.minimum(hi[a], hi) - np.maximum(lo[a], lo)
        adjacent = ((overlap == 0).sum(axis=1) <= 1) & (overlap >= 0).all(axis=1)
        adjacent[a] = False
        out.append(tuple(int(j) for j in np.flatnonzero(adjacent)))
    return tuple(out)
