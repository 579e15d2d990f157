"""A discrete first plan: shortest path over the product of the cell graph and the spec's progress.

A state is a cell (:mod:`autotamp.planner.cells`) and how far each chain of the
:class:`~autotamp.planner.fragment.Task` has got (visits done, which is also keys held: a chain's
guard shuts its regions until its first visit).  Moves go to adjacent cells the state allows
(none touching an avoided region, nor a guarded one before its key); a visit advances a chain in
a cell inside its region, at the cost of its stay.  Costs are travel times between cell centres
through the shared facet, in the scenario's speed norm; A* with the farthest remaining visit as
heuristic (admissible for these costs) finds a cheapest :class:`Route`, which
:mod:`autotamp.planner.route` turns into waypoints with one LP.

The search ignores deadlines and the exact positions inside cells: the LP and, after it, the
monitor decide whether the route is a plan; when it is not, the caller plans with the MILP alone.
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass

import numpy as np

from autotamp.planner.cells import CellMap
from autotamp.planner.fragment import Task

__all__ = ["Step", "Route", "search", "MAX_EXPANSIONS"]

MAX_EXPANSIONS = 400_000
"""States expanded before the search gives up."""

_NORMS = {"l1": 1, "l2": 2, "linf": np.inf}

Progress = tuple[int, ...]
"""Per chain of the task: visits done."""


@dataclass(frozen=True)
class Step:
    """One step of a route: a move into ``cell``, or (``visit`` set) the next visit of chain ``visit``."""

    cell: int
    visit: int | None = None


@dataclass(frozen=True)
class Route:
    """Where the agent goes, cell by cell, and where each visit happens: the first step is the start cell."""

    task: Task
    steps: tuple[Step, ...]
    cost: float
    """Estimated seconds (travel between cell centres and stays)."""


def search(cells: CellMap, task: Task, start: tuple[float, ...], goal: tuple[float, ...] | None, vmax: float, norm: str, limit: int = MAX_EXPANSIONS) -> Route | None:
    """A cheapest route for ``task`` from ``start`` (to ``goal``, if the agent has one); None if there is none within ``limit``."""
    travel = _travel(cells, vmax, _norm(norm))
    shut = [sum(1 << i for i, chain in enumerate(task.chains) if c.touches & chain.guard) for c in cells.cells]
    """Per cell: the chains whose guard it meets (shut until their first visit)."""
    open_ = [not c.touches & task.avoid for c in cells.cells]
    visits = [[(i, k) for i, chain in enumerate(task.chains) for k, v in enumerate(chain.visits) if v.region in c.inside] for c in cells.cells]
    remaining = _remaining(cells, task, travel)
    finish = None if goal is None else set(cells.containing(goal))
    to_goal = [0.0] * len(cells.cells) if finish is None else _distances(cells, travel, sorted(finish))
    needed = tuple(chain.needed for chain in task.chains)

    def estimate(cell: int, progress: Progress) -> float:
        return max(to_goal[cell], *(remaining[i][k][cell] for i, k in enumerate(progress)))

    def waiting(progress: Progress) -> int:
        return sum(1 << i for i, k in enumerate(progress) if k == 0)

    counter = itertools.count()
    best: dict[tuple[int, Progress], float] = {}
    came: dict[tuple[int, Progress], tuple[tuple[int, Progress], Step] | None] = {}
    heap: list[tuple[float, int, float, int, Progress]] = []
    begin = tuple(0 for _ in task.chains)
    for cell in cells.containing(start):
        if open_[cell] and not shut[cell] & waiting(begin):
            best[(cell, begin)] = 0.0
            came[(cell, begin)] = None
            heapq.heappush(heap, (estimate(cell, begin), next(counter), 0.0, cell, begin))
    expanded = 0
    while heap and expanded < limit:
        _, _, cost, cell, progress = heapq.heappop(heap)
        state = (cell, progress)
        if cost > best[state] + 1e-12:
            continue
        expanded += 1
        if all(k >= n for k, n in zip(progress, needed)) and (finish is None or cell in finish):
            return Route(task, _steps(came, state), cost)
        moves: list[tuple[tuple[int, Progress], Step, float]] = []
        for index, k in visits[cell]:
            if progress[index] == k:
                after = (*progress[:index], k + 1, *progress[index + 1 :])
                moves.append(((cell, after), Step(cell, index), task.chains[index].visits[k].stay))
        closed = waiting(progress)
        for other in cells.neighbours[cell]:
            if open_[other] and not shut[other] & closed:
                moves.append(((other, progress), Step(other), travel[(cell, other)]))
        for nxt, step, price in moves:
            total = cost + price
            if total < best.get(nxt, np.inf) - 1e-12:
                guess = estimate(*nxt)
                if guess < np.inf:
                    best[nxt] = total
                    came[nxt] = (state, step)
                    heapq.heappush(heap, (total + guess, next(counter), total, *nxt))
    return None


def _remaining(cells: CellMap, task: Task, travel: dict[tuple[int, int], float]) -> list[list[list[float]]]:
    """Per chain and visits done, per cell: seconds to the farthest of the chain's visits still to come
    (0 when none, or when the chain is optional)."""
    to = {name: _distances(cells, travel, [i for i, c in enumerate(cells.cells) if name in c.inside]) for name in _visited(task)}
    out = []
    for chain in task.chains:
        rows = []
        for k in range(len(chain.visits) + 1):
            later = () if chain.optional else chain.visits[k:]
            rows.append([max([0.0, *(to[v.region][cell] for v in later)]) for cell in range(len(cells.cells))])
        out.append(rows)
    return out


def _norm(norm: str) -> float:
    try:
        return _NORMS[norm]
    except KeyError:
        raise ValueError(f"unknown speed norm {norm!r}; use l1, l2 or linf") from None


def _visited(task: Task) -> set[str]:
    return {v.region for chain in task.chains for v in chain.visits}


def _travel(cells: CellMap, vmax: float, order: float) -> dict[tuple[int, int], float]:
    """Seconds from each cell's centre to each neighbour's, through the middle of the facet they share."""
    out = {}
    for a, near in enumerate(cells.neighbours):
        for b in near:
            lo, hi = cells.portal(a, b)
            middle = (lo + hi) / 2
            length = np.linalg.norm(middle - cells.cells[a].centre, order) + np.linalg.norm(cells.cells[b].centre - middle, order)
            out[(a, b)] = float(length) / vmax
    return out


def _distances(cells: CellMap, travel: dict[tuple[int, int], float], sources: list[int]) -> list[float]:
    """Seconds from every cell to the nearest of ``sources`` along the cell graph (inf where none is reachable)."""
    dist = [np.inf] * len(cells.cells)
    heap = [(0.0, s) for s in sources]
    for s in sources:
        dist[s] = 0.0
    while heap:
        d, a = heapq.heappop(heap)
        if d > dist[a]:
            continue
        for b in cells.neighbours[a]:
            nd = d + travel[(b, a)]
            if nd < dist[b]:
                dist[b] = nd
                heapq.heappush(heap, (nd, b))
    return dist


def _steps(came: dict, state: tuple[int, Progress]) -> tuple[Step, ...]:
    """The steps that lead to ``state``, the start cell first."""
    steps: list[Step] = []
    while (back := came[state]) is not None:
        state, step = back
        steps.append(step)
    steps.append(Step(state[0]))
    return tuple(reversed(steps))
