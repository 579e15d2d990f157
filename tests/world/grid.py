"""A fine grid over a 2D scenario for checking that tasks are geometrically possible (test helper).

A cell is free for an agent when its centre is a place the agent may stand: its box inside the
workspace and, grown by the bloat, clear of every blocked region.  Paths move between 4-neighbour
cells, so a path's cell count times the step is its L1 length, the planner's default speed norm.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from autotamp.world.geometry import Polytope
from autotamp.world.model import Region, Scenario

UNREACHED = -1


@dataclass(frozen=True)
class Grid:
    scenario: Scenario
    agent: str
    step: float
    xs: NDArray[np.float64]
    ys: NDArray[np.float64]
    free: NDArray[np.bool_]  # indexed [iy, ix]

    @property
    def points(self) -> NDArray[np.float64]:
        gx, gy = np.meshgrid(self.xs, self.ys)
        return np.stack([gx, gy], axis=-1)

    def index(self, point: Iterable[float]) -> tuple[int, int]:
        x, y = point
        return int(np.argmin(np.abs(self.ys - y))), int(np.argmin(np.abs(self.xs - x)))

    def mask(self, shape: Polytope, closed: bool) -> NDArray[np.bool_]:
        """Cells whose centre lies in ``shape`` (boundary included when ``closed``)."""
        if not shape.is_box:
            depth = shape.depth(self.points)
            return np.asarray(depth >= 0 if closed else depth > 0)
        (x0, y0), (x1, y1) = shape.lower, shape.upper
        if closed:
            in_x, in_y = (x0 <= self.xs) & (self.xs <= x1), (y0 <= self.ys) & (self.ys <= y1)
        else:
            in_x, in_y = (x0 < self.xs) & (self.xs < x1), (y0 < self.ys) & (self.ys < y1)
        return np.outer(in_y, in_x) & (x0 <= x1) & (y0 <= y1)

    def inside(self, region: Region | str) -> NDArray[np.bool_]:
        """Cells where ``enter(region)`` holds for the agent (centre in the region shrunk by its extent)."""
        shape = self.scenario.region(region).shape if isinstance(region, str) else region.shape
        return self.mask(shape.shrunk(self.scenario.extent(self.agent)), closed=False)

    def distances(self, sources: NDArray[np.bool_], blocked: NDArray[np.bool_] | None = None) -> NDArray[np.int64]:
        """BFS steps from any free source cell to every cell (UNREACHED where none)."""
        free = self.free if blocked is None else self.free & ~blocked
        dist = np.full(free.shape, UNREACHED, dtype=np.int64)
        queue = deque(zip(*np.nonzero(sources & free)))
        for cell in queue:
            dist[cell] = 0
        ny, nx = free.shape
        while queue:
            iy, ix = queue.popleft()
            d = dist[iy, ix] + 1
            for jy, jx in ((iy + 1, ix), (iy - 1, ix), (iy, ix + 1), (iy, ix - 1)):
                if 0 <= jy < ny and 0 <= jx < nx and free[jy, jx] and dist[jy, jx] == UNREACHED:
                    dist[jy, jx] = d
                    queue.append((jy, jx))
        return dist

    def reachable(self, sources: NDArray[np.bool_], blocked: NDArray[np.bool_] | None = None) -> NDArray[np.bool_]:
        """Cells connected to a free source cell (flood fill by whole row and column runs at a time)."""
        free = self.free if blocked is None else self.free & ~blocked
        rows, columns = _runs(free), _runs(free.T).T
        reach = sources & free
        while True:
            grown = np.isin(rows, rows[reach]) & free
            grown = np.isin(columns, columns[grown]) & free
            if np.array_equal(grown, reach):
                return reach
            reach = grown

    def from_point(self, point: Iterable[float], blocked: NDArray[np.bool_] | None = None) -> NDArray[np.int64]:
        sources = np.zeros_like(self.free)
        sources[self.index(point)] = True
        return self.distances(sources, blocked)

    def inflated(self, region: Region | str) -> NDArray[np.bool_]:
        """Cells where the agent touches ``region`` (its box grown by the bloat meets it)."""
        return self.mask(self.scenario.inflated(region, self.agent), closed=True)


def _runs(free: NDArray[np.bool_]) -> NDArray[np.int64]:
    """A label per maximal run of free cells along each row (-1 where not free)."""
    starts = free & ~np.pad(free, ((0, 0), (1, 0)))[:, :-1]
    labels = np.cumsum(starts.ravel()).reshape(free.shape) - 1
    return np.where(free, labels, -1)


def grid(scenario: Scenario, agent: str | None = None, step: float = 0.02) -> Grid:
    """The free-space grid of ``agent`` (default: the first) with every obstacle blocked."""
    name = agent or scenario.agents[0].name
    lo, hi = scenario.workspace.lower, scenario.workspace.upper
    xs = np.arange(lo[0] + step / 2, hi[0], step)
    ys = np.arange(lo[1] + step / 2, hi[1], step)
    empty = Grid(scenario, name, step, xs, ys, np.ones((ys.size, xs.size), dtype=bool))
    free = empty.mask(scenario.workspace.shrunk(scenario.extent(name)), closed=False)
    for region in scenario.obstacles:
        free &= ~empty.inflated(region)
    return Grid(scenario, name, step, xs, ys, free)
