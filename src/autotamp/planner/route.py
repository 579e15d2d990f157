"""The discrete first plan end to end: cells, the product-graph search, and one LP for the waypoints.

:func:`discrete_plan` reads a one-agent spec into a :class:`~autotamp.planner.fragment.Task`,
cuts the free space into cells (:mod:`autotamp.planner.cells`), finds a cheapest
:class:`~autotamp.planner.discrete.Route`, and places the waypoints with one LP
(:func:`waypoint_lp`): every waypoint inside the cells of the segments it joins (a move into a
neighbour puts it on their shared facet), each visit's waypoint in its window, each stay a
segment inside its cell for at least its duration, the speed limit on every segment, the
earliest finish.  Every segment then lies in one convex cell of free space, clear of the
obstacles and of the shut doors by the margin.  The plan is still only a candidate: the caller
checks it with the monitor, and it seeds the MILP (:func:`padded` gives it any segment count).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.backends import Backend, SolverOptions
from autotamp.planner.build import SPEED_FACTOR, Waypoints, time_cap
from autotamp.planner.cells import CellMap, decompose
from autotamp.planner.discrete import Route, search
from autotamp.planner.fragment import Task, share_of, task_of
from autotamp.planner.model import ModelBuilder
from autotamp.planner.paths import PathVars, build_path, merged_trajectory, waypoint_values
from autotamp.planner.result import Attempt
from autotamp.planner.shortcut import Facets, shortcut
from autotamp.planner.status import PlanStatus
from autotamp.stl.ast import Formula
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, Region, Scenario

__all__ = ["Legs", "DiscretePlan", "discrete_plan", "legs_of", "waypoint_lp", "padded", "ENCODING"]

ENCODING = "cells"
"""The :attr:`Attempt.encoding` of the waypoint LP."""


@dataclass(frozen=True)
class Legs:
    """A route as the LP sees it: the cells each waypoint lies in, the visits' waypoints, the stays."""

    cells: tuple[tuple[int, ...], ...]
    """Per waypoint (0: the start), the cells it must lie in."""
    visits: tuple[tuple[int, int, int], ...]
    """``(waypoint, chain, visit)`` for every visit, in route order."""
    waits: tuple[tuple[int, float], ...]
    """``(segment, seconds)``: the segment lies in one cell for at least that long (a stay)."""

    @property
    def segments(self) -> int:
        return len(self.cells) - 1


@dataclass(frozen=True)
class DiscretePlan:
    """A plan from the cell graph (its waypoints shortcut where a straight move keeps clear), the route, the LP's attempt."""

    plan: Plan | None
    """None when the LP has no solution (a deadline the route cannot meet)."""
    route: Route
    attempt: Attempt
    cells: int
    """Cells of the decomposition."""

    @property
    def segments(self) -> int:
        """Segments of the LP's path (before the shortcut)."""
        return self.attempt.segments


def discrete_plan(
    scenario: Scenario, formulas: Sequence[Formula], margin: float, solver: Backend, options: SolverOptions
) -> DiscretePlan | None:
    """A candidate plan from the cell graph; None where there is none to try (outside the fragment,
    polygons, no route), a :class:`DiscretePlan` without a plan when the LP fails.

    One agent makes every visit: the first, in the scenario's order, whose share of the spec is
    in the fragment (:func:`~autotamp.planner.fragment.share_of`); any others stay at their
    starts, obstacles to it (their boxes grown by the bloat).
    """
    for doer in scenario.agents:
        task = _task_for(scenario, formulas, doer)
        if task is not None:
            return _plan_for(scenario, task, doer, margin, solver, options)
    return None


def _task_for(scenario: Scenario, formulas: Sequence[Formula], doer: Agent) -> Task | None:
    """``doer``'s task when it makes every visit and the others stay put; None outside the fragment or without a visit."""
    if any(a.goal is not None and a.goal != a.start for a in scenario.agents if a.name != doer.name):
        return None
    shares = [share_of(formula, doer.name) for formula in formulas]
    task = None if any(share is None for share in shares) else task_of(shares, doer.name)  # type: ignore[arg-type]
    return task if task is not None and task.chains else None  # no visit: the MILP alone is a small model


def _plan_for(scenario: Scenario, task: Task, doer: Agent, margin: float, solver: Backend, options: SolverOptions) -> DiscretePlan | None:
    """The discrete plan with ``doer`` making every visit, or None."""
    world = _parked(scenario, [a for a in scenario.agents if a.name != doer.name])
    cells = decompose(world, doer.name, margin, sorted(task.regions))
    if cells is None:
        return None
    route = search(cells, task, doer.start, doer.goal, doer.vmax, scenario.settings.speed_norm)
    if route is None:
        return None
    legs = legs_of(route, doer.goal is not None)
    started = time.perf_counter()
    builder = ModelBuilder()
    path = waypoint_lp(builder, world, cells, task, legs, margin)
    lp = builder.build()
    result = solver.solve(lp, options)
    attempt = Attempt(ENCODING, legs.segments, 0, options.time_limit, result.status, result.objective, result.gap, time.perf_counter() - started)
    if result.x is None or not result.status.found or lp.max_violation(result.x) > 1e-6:
        return DiscretePlan(None, route, attempt, len(cells.cells))
    times, points = waypoint_values(path, result.x)
    kept = shortcut(points, _pinned(legs), *_keep_out(world, task, legs, margin))
    moved = merged_trajectory(doer.name, times[kept], points[kept])
    plan = Plan(tuple(moved if a.name == doer.name else Trajectory(a.name, (0.0,), (a.start,)) for a in scenario.agents))
    return DiscretePlan(plan, route, attempt, len(cells.cells))


def _parked(scenario: Scenario, agents: Sequence[Agent]) -> Scenario:
    """``scenario`` with each of ``agents`` an obstacle where it starts: its box grown by the bloat,
    which the mover keeps its own box and bloat clear of (the inter-agent separation)."""
    if not agents:
        return scenario
    parked = tuple(
        Region(f"{a.name} (parked)", Polytope.box(np.subtract(a.start, a.extent) - scenario.bloat, np.add(a.start, a.extent) + scenario.bloat), kind="agent", obstacle=True)
        for a in agents
    )
    return replace(scenario, regions=(*scenario.regions, *parked))


def _pinned(legs: Legs) -> set[int]:
    """Waypoints a shortcut keeps: the visits' and both ends of every stay."""
    return {k for k, _, _ in legs.visits} | {k for segment, _ in legs.waits for k in (segment, segment + 1)}


def _keep_out(scenario: Scenario, task: Task, legs: Legs, margin: float) -> tuple[Facets, Callable[[int, int], NDArray[np.bool_]]]:
    """The shapes a move must keep out of, and which of them a move from waypoint ``i`` to ``j`` must:
    the obstacles and avoided regions always, a chain's guard until its first visit."""
    agent = task.agent
    guarded = sorted({name for chain in task.chains for name in chain.guard} - task.avoid)
    names = [*sorted(task.avoid), *guarded]
    shapes = [scenario.inflated(r, agent) for r in scenario.obstacles] + [scenario.inflated(name, agent) for name in names]
    always = np.zeros(len(shapes), dtype=bool)
    always[: len(scenario.obstacles) + len(task.avoid)] = True
    first = {chain: k for k, chain, visit in reversed(legs.visits) if visit == 0}
    shut = []
    for index, chain in enumerate(task.chains):
        mask = np.zeros(len(shapes), dtype=bool)
        for name in chain.guard - task.avoid:
            mask[len(scenario.obstacles) + len(task.avoid) + guarded.index(name)] = True
        shut.append((first.get(index, legs.segments + 1), mask))

    def required(i: int, j: int) -> NDArray[np.bool_]:
        mask = always.copy()
        for until, guard in shut:
            if j <= until:
                mask |= guard
        return mask

    return Facets(shapes, margin), required


def legs_of(route: Route, goal: bool) -> Legs:
    """The waypoints of a route: one per move (on the shared facet), one after each stay, one at a hard goal."""
    current = route.steps[0].cell
    cells: list[tuple[int, ...]] = [(current,)]
    visits: list[tuple[int, int, int]] = []
    waits: list[tuple[int, float]] = []
    done = [0] * len(route.task.chains)
    for step in route.steps[1:]:
        if step.visit is None:
            cells.append((current, step.cell))
            current = step.cell
            continue
        visits.append((len(cells) - 1, step.visit, done[step.visit]))
        stay = route.task.chains[step.visit].visits[done[step.visit]].stay
        done[step.visit] += 1
        if stay > 0:
            waits.append((len(cells) - 1, stay))
            cells.append((current,))
    if goal or len(cells) == 1:
        cells.append((current,))
    return Legs(tuple(cells), tuple(visits), tuple(waits))


def waypoint_lp(builder: ModelBuilder, scenario: Scenario, cells: CellMap, task: Task, legs: Legs, margin: float) -> PathVars:
    """The LP of ``legs`` in ``builder`` (the earliest finish), and the agent's waypoint variables."""
    agent = scenario.agent(task.agent)
    path = build_path(builder, scenario, agent, legs.segments, time_cap(scenario), SPEED_FACTOR, margin)
    for k, inside in enumerate(legs.cells):
        for index in inside:
            cell = cells.cells[index]
            for axis, (lo, hi) in enumerate(zip(cell.lower, cell.upper)):
                builder.add_row(path.p[k][axis], lo, hi, why=f"waypoint {k} in its cell")
    last: dict[int, int] = {}
    for k, chain, visit in legs.visits:
        window = task.chains[chain].visits[visit]
        since = path.t[last[chain]] if chain in last else 0.0
        builder.add_row(path.t[k] - since, window.lo, window.hi, why="visit window")
        last[chain] = k
    for segment, seconds in legs.waits:
        builder.at_least(path.t[segment + 1] - path.t[segment], seconds, why="stay")
    builder.minimise(path.finish)
    return path


def padded(waypoints: Waypoints, segments: int) -> Waypoints:
    """The same path with ``segments`` segments: the last waypoint repeated (moves of no duration)."""
    times, points = waypoints
    extra = segments + 1 - len(times)
    if extra < 0:
        raise ValueError(f"a path of {len(times) - 1} segments does not fit in {segments}")
    return np.concatenate([times, np.repeat(times[-1:], extra)]), np.concatenate([points, np.repeat(points[-1:], extra, axis=0)])
