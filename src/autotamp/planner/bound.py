"""A lower bound on the time objective: no plan of the spec finishes sooner (one agent, the ``l1`` speed norm).

The discrete first plan's costs (:mod:`autotamp.planner.discrete`: cell centre to cell centre)
are estimates, not bounds, so the bound comes from a second search over the same product of
place and spec progress, with exact distances.  The places are the vertices of the grid that the
cells are cut from (:func:`~autotamp.planner.cells.free_grid`: the bounds of every grown
obstacle, of every region's ``enter`` and ``not_enter`` box and of the room), with the start's
and the goal's coordinates added; a move runs along a grid line between neighbouring vertices
where no grown obstacle, avoided region or still-shut door has it inside, and costs its length
over ``vmax``; a visit is made at a vertex of the region's ``enter`` box, and costs nothing (nor
does a stay).  Among axis-aligned boxes a shortest ``l1`` path through given kinds of points lies
on such a grid (Hanan's grid: shift every other line of a path to the nearest grid line in the
direction that does not lengthen it), so the cheapest path of the search is the shortest plan
of the spec with its windows and stays left out: a lower bound on every plan's finish time.

:func:`lower_bound` returns None where that argument does not hold: several agents, a speed
norm other than ``l1``, a spec outside the fragment (:mod:`autotamp.planner.fragment`) or with a
``G`` window shorter than a plan may last, shapes that are not boxes, a grid that is too large.
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.build import time_cap
from autotamp.planner.cells import free_grid
from autotamp.planner.fragment import Task, task_of
from autotamp.stl.ast import Always, Enter, Formula
from autotamp.world.model import Scenario

__all__ = ["lower_bound", "relative_gap", "BOUND_EXPANSIONS", "BOUND_SLACK", "MAX_VERTICES"]

BOUND_EXPANSIONS = 100_000
"""States expanded before the bound search gives up (no bound): about a second."""
MAX_VERTICES = 50_000
"""Most grid vertices the bound search uses (beyond it: no bound)."""
BOUND_SLACK = 1e-6
"""Seconds taken off the bound for round-off (grid coordinates closer than 1e-9 are merged)."""
_TOL = 1e-9

Box = tuple[NDArray[np.float64], NDArray[np.float64]]
"""Lower and upper corner."""
Progress = tuple[int, ...]
"""Per chain of the task: visits done."""


@dataclass(frozen=True)
class _Lattice:
    """The grid vertices a shortest path may use, and its moves along grid lines."""

    moves: tuple[tuple[tuple[int, float, int], ...], ...]
    """Per vertex: ``(neighbour, seconds, chains whose guard shuts the move as bits)``."""
    visits: dict[str, frozenset[int]]
    """Per visited region: the vertices where its ``enter`` holds."""
    start: int
    goal: int | None


def lower_bound(scenario: Scenario, formulas: Sequence[Formula], margin: float, limit: int = BOUND_EXPANSIONS) -> float | None:
    """Seconds every plan of the prepared ``formulas`` takes at least (the time objective, one agent); None where none is proven."""
    if len(scenario.agents) != 1 or scenario.settings.speed_norm != "l1" or not _windows_cover(formulas, time_cap(scenario)):
        return None
    agent = scenario.agents[0]
    task = task_of(formulas, agent.name)
    if task is None:
        return None
    lattice = _lattice(scenario, agent.name, margin, task)
    if lattice is None:
        return None
    cost = _cheapest(lattice, task, limit)
    return None if cost is None else max(0.0, cost - BOUND_SLACK)


def relative_gap(objective: float, bound: float) -> float:
    """How far above ``bound`` ``objective`` is, as a fraction of ``objective`` (as the solvers report a gap)."""
    return max(0.0, objective - bound) / objective if objective > 0 else 0.0


def _windows_cover(formulas: Sequence[Formula], cap: float) -> bool:
    """Whether every ``G`` but a stay's holds from 0 to at least ``cap`` (the fragment reads it as "never")."""
    return all(
        isinstance(node.child, Enter) or (node.interval.lo == 0 and node.interval.hi >= cap)
        for formula in formulas
        for node in formula.walk()
        if isinstance(node, Always)
    )


def _lattice(scenario: Scenario, agent: str, margin: float, task: Task) -> _Lattice | None:
    """The grid of the cells with the start's and goal's coordinates, and the bounds of the boxes the search tests, added;
    None where there is none, or it is too large."""
    grid = free_grid(scenario, agent, margin, sorted(task.regions))
    robot = scenario.agent(agent)
    if grid is None:
        return None
    ends = [np.asarray(p, dtype=float) for p in (robot.start, robot.goal) if p is not None]
    shut = {name: _grown(scenario, agent, margin, name) for name in task.avoid.union(*(c.guard for c in task.chains))}
    entered = {name: _entered(scenario, agent, margin, name) for name in _visited(task)}
    corners = [*ends, *(c for box in [*shut.values(), *entered.values()] for c in box)]
    axes = [_merged(axis, [p[a] for p in corners]) for a, axis in enumerate(grid.axes)]
    shape = tuple(len(axis) for axis in axes)
    if int(np.prod(shape)) > MAX_VERTICES or any(p[a] < axes[a][0] - _TOL or p[a] > axes[a][-1] + _TOL for p in ends for a in range(len(axes))):
        return None
    points = np.stack([m.ravel() for m in np.meshgrid(*axes, indexing="ij")], axis=1)
    grow = scenario.extent(agent) + scenario.bloat + margin
    walls = [(o.shape.lower - grow, o.shape.upper + grow) for o in scenario.obstacles]
    bits = {name: sum(1 << i for i, chain in enumerate(task.chains) if name in chain.guard) for name in shut}
    moves: list[list[tuple[int, float, int]]] = [[] for _ in range(len(points))]
    for axis in range(len(axes)):
        _add_moves(moves, points, shape, axis, walls, [shut[n] for n in task.avoid], [(shut[n], bits[n]) for n in shut if n not in task.avoid], float(robot.vmax))
    visits = {name: frozenset(np.flatnonzero(_inside(points, box)).tolist()) for name, box in entered.items()}
    start = _vertex(points, ends[0])
    goal = None if robot.goal is None else _vertex(points, ends[1])
    return _Lattice(tuple(tuple(m) for m in moves), visits, start, goal)


def _add_moves(
    moves: list[list[tuple[int, float, int]]],
    points: NDArray[np.float64],
    shape: tuple[int, ...],
    axis: int,
    walls: list[Box],
    avoided: list[Box],
    guarded: list[tuple[Box, int]],
    vmax: float,
) -> None:
    """Add the moves along ``axis`` between neighbouring vertices: none through a wall or an avoided region, each
    with the chains whose guard it crosses."""
    index = np.arange(len(points)).reshape(shape)
    first = np.take(index, range(shape[axis] - 1), axis=axis).ravel()
    second = np.take(index, range(1, shape[axis]), axis=axis).ravel()
    middle = (points[first] + points[second]) / 2
    free = np.ones(len(first), dtype=bool)
    for box in [*walls, *avoided]:
        free &= ~_strictly(middle, box)
    crossed = np.zeros(len(first), dtype=np.int64)
    for box, bit in guarded:
        crossed |= np.where(_strictly(middle, box), bit, 0)
    seconds = (points[second, axis] - points[first, axis]) / vmax
    for a, b, s, c in zip(first[free].tolist(), second[free].tolist(), seconds[free].tolist(), crossed[free].tolist()):
        moves[a].append((b, s, c))
        moves[b].append((a, s, c))


def _merged(axis: NDArray[np.float64], extra: list[float]) -> NDArray[np.float64]:
    """The sorted coordinates of ``axis`` and those of ``extra`` within its range, those closer than the tolerance once
    (every box the search tests has its bounds on the grid, even one too thin for a cell)."""
    out: list[float] = []
    inner = [v for v in extra if axis[0] - _TOL <= v <= axis[-1] + _TOL]
    for v in sorted([*axis.tolist(), *inner]):
        if not out or v - out[-1] > _TOL:
            out.append(v)
    return np.array(out)


def _vertex(points: NDArray[np.float64], p: NDArray[np.float64]) -> int:
    return int(np.argmin(np.abs(points - p).sum(axis=1)))


def _strictly(points: NDArray[np.float64], box: Box) -> NDArray[np.bool_]:
    lo, hi = box
    return np.all((points > lo + _TOL) & (points < hi - _TOL), axis=1)


def _inside(points: NDArray[np.float64], box: Box) -> NDArray[np.bool_]:
    lo, hi = box
    return np.all((points >= lo - _TOL) & (points <= hi + _TOL), axis=1)


def _grown(scenario: Scenario, agent: str, margin: float, name: str) -> Box:
    """Where ``not_enter(name)`` fails (the open box): the region grown by the robot, the bloat and the margin."""
    shape, grow = scenario.region(name).shape, scenario.extent(agent) + scenario.bloat + margin
    return shape.lower - grow, shape.upper + grow


def _entered(scenario: Scenario, agent: str, margin: float, name: str) -> Box:
    """Where ``enter(name)`` holds (closed): the region shrunk by the robot and the margin."""
    shape, shrink = scenario.region(name).shape, scenario.extent(agent) + margin
    return shape.lower + shrink, shape.upper - shrink


def _visited(task: Task) -> set[str]:
    return {v.region for chain in task.chains for v in chain.visits}


def _distances(lattice: _Lattice, sources: Iterable[int]) -> list[float]:
    """Seconds from every vertex to the nearest of ``sources`` with every guard open (inf where unreachable)."""
    dist = [np.inf] * len(lattice.moves)
    heap = [(0.0, s) for s in sources]
    for _, s in heap:
        dist[s] = 0.0
    heapq.heapify(heap)
    while heap:
        d, a = heapq.heappop(heap)
        if d > dist[a]:
            continue
        for b, seconds, _ in lattice.moves[a]:
            if d + seconds < dist[b]:
                dist[b] = d + seconds
                heapq.heappush(heap, (d + seconds, b))
    return dist


def _cheapest(lattice: _Lattice, task: Task, limit: int) -> float | None:
    """The least cost of doing ``task`` on the lattice; None when there is none within ``limit``.

    A*, its heuristic the farthest remaining visit or pair of visits (in the better order) with
    every door open: each term changes along a move by at most the move's cost, so it is consistent.

    Every visit a vertex allows is made on arrival: a state further on (fewer visits to make,
    doors no more shut) can do whatever one behind it can, so nothing cheaper is lost."""
    names = sorted(_visited(task))
    field = np.array([_distances(lattice, lattice.visits[name]) for name in names]).reshape(len(names), len(lattice.moves))
    apart = np.array([[min((field[b][u] for u in lattice.visits[a]), default=np.inf) for b in range(len(names))] for a in names]).reshape(len(names), len(names))
    """Seconds at least between a visit of one region and one of another."""
    to_goal = [0.0] * len(lattice.moves) if lattice.goal is None else _distances(lattice, [lattice.goal])
    needed = tuple(chain.needed for chain in task.chains)
    here = [[(i, k) for i, chain in enumerate(task.chains) for k, v in enumerate(chain.visits) if vertex in lattice.visits[v.region]] for vertex in range(len(lattice.moves))]
    left: dict[Progress, tuple[NDArray[np.int64], NDArray[np.float64]]] = {}
    """Per progress: the regions still to visit, and the seconds between them."""

    def advance(vertex: int, progress: Progress) -> Progress:
        """``progress`` after every visit ``vertex`` allows, in turn."""
        done = list(progress)
        for i, k in here[vertex]:  # in chain order, so an order's visits at one vertex all count
            if done[i] == k:
                done[i] = k + 1
        return tuple(done)

    def estimate(vertex: int, progress: Progress) -> float:
        """The larger of the goal and the farthest remaining pair of visits in the better order (or single visit)."""
        if progress not in left:
            rows = np.array(sorted({names.index(v.region) for i, k in enumerate(progress) for v in task.chains[i].visits[k : needed[i]]}), dtype=np.int64)
            left[progress] = rows, apart[np.ix_(rows, rows)]
        rows, between = left[progress]
        if not rows.size:
            return to_goal[vertex]
        pairs = field[rows, vertex][:, None] + between
        return max(to_goal[vertex], float(np.minimum(pairs, pairs.T).max()))

    counter = itertools.count()
    best: dict[tuple[int, Progress], float] = {}
    heap: list[tuple[float, int, float, int, Progress]] = []

    def push(vertex: int, progress: Progress, cost: float) -> None:
        progress = advance(vertex, progress)
        if cost < best.get((vertex, progress), np.inf) - 1e-12:
            guess = estimate(vertex, progress)
            if guess < np.inf:
                best[(vertex, progress)] = cost
                heapq.heappush(heap, (cost + guess, next(counter), cost, vertex, progress))

    push(lattice.start, tuple(0 for _ in task.chains), 0.0)
    expanded = 0
    while heap and expanded < limit:
        _, _, cost, vertex, progress = heapq.heappop(heap)
        if cost > best[(vertex, progress)] + 1e-12:
            continue
        expanded += 1
        if all(k >= n for k, n in zip(progress, needed)) and (lattice.goal is None or vertex == lattice.goal):
            return cost
        closed = sum(1 << i for i, k in enumerate(progress) if k == 0)
        for other, seconds, crossed in lattice.moves[vertex]:
            if not crossed & closed:
                push(other, progress, cost + seconds)
    return None
