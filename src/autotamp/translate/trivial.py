"""The triviality check: refuse an STL that gives the planner nothing to do, with a question.

A translation can lose the task and still be valid STL: "visit every room that is neither red nor
blue" once came out as "never enter any room".  Planned as written, such a formula is met by
standing still and would be reported as a verified success.  :func:`trivial_reason` catches it,
for offline translations and LLM answers alike, and says what to ask instead.

Two tests, in this order:

(a) no visit: once constants are folded, no ``enter`` atom occurs with positive polarity
    (``not_enter(r)`` is a negative occurrence of ``r``; ``!`` and the left side of ``->`` flip
    polarity; the sides of ``<->`` count both ways).  ``true`` asks for no visit either;
(b) already true wherever the robots start: the plan in which every robot stands still satisfies
    the formula, by the exact monitor, both at the robots' starts and at a point clear of every
    region (the first such point of a grid over the workspace).  The second start keeps a real
    task that the scenario's starts happen to meet ("visit a charger" where the rovers start on
    chargers) from being refused.

A formula that asks for no visit but is not met at rest ("leave the kitchen" from inside it, or
``false``) needs motion or is impossible, so it is left to the planner.  Where some agent has no
start, (b) cannot be checked and (a) decides alone.

The scenario's goal positions (agents that must end at a point) are part of the planner's task,
not of the formula: a trivial formula is still trivial when a robot must drive to its goal.
"""

from __future__ import annotations

import itertools
from functools import lru_cache

import numpy as np

from autotamp.stl.ast import All, Always, And, Enter, Eventually, Formula, Iff, Implies, Not, NotEnter, Or, Until
from autotamp.stl.ast import Any as AnyOf
from autotamp.stl.monitor import satisfies
from autotamp.stl.transform import resolve_horizon, simplify
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.model import Agent, Scenario

__all__ = ["trivial_reason"]


def trivial_reason(formula: Formula, scenario: Scenario) -> str | None:
    """Why ``formula`` is no real task in ``scenario``, in one line ending in a question; None for a real task.

    ``formula`` must pass the syntax check for ``scenario`` (known regions and agents).
    """
    still = _standing_still(scenario)
    resolved = resolve_horizon(formula, scenario.horizon)
    at_rest = still is not None and not _surely_false_at_start(resolved, scenario) and all(
        satisfies(resolved, plan, scenario) for plan in (still, *_elsewhere(scenario)))
    core = simplify(formula)
    if not _asks_for_a_visit(core) and (still is None or at_rest):
        return _no_visit_message(core, scenario)
    if at_rest:
        return _at_rest_message(scenario)
    return None


def _surely_false_at_start(formula: Formula, scenario: Scenario) -> bool:
    """A shortcut before the exact monitor, sound by construction: some conjunct is built only from
    ``enter`` atoms with and/or/F/G/U/any/all (monotone), and no agent starts inside (or on the edge
    of) any of its regions, so it is false for robots standing still at their starts, and so is the
    formula.  False when unsure; the monitor then decides."""
    parts = formula.args if isinstance(formula, And) else (formula,)
    return any(_monotone_false_at_start(part, scenario) for part in parts)


def _monotone_false_at_start(node: Formula, scenario: Scenario) -> bool:
    match node:
        case Enter(region=region, agent=agent):
            agents = [a for a in scenario.agents if agent is None or a.name == agent]
            return all(_start_depth(scenario, region, a) < 0 for a in agents)
        case And() | Or() | Eventually() | Always() | Until() | AnyOf() | All():
            return all(_monotone_false_at_start(child, scenario) for child in node.children)
    return False


def _asks_for_a_visit(node: Formula, positive: bool = True) -> bool:
    """Whether an ``enter`` atom occurs in ``node`` with positive polarity (``positive``: that of ``node``)."""
    match node:
        case Enter():
            return positive
        case NotEnter():
            return not positive
        case Not(child=child):
            return _asks_for_a_visit(child, not positive)
        case Implies(left=left, right=right):
            return _asks_for_a_visit(left, not positive) or _asks_for_a_visit(right, positive)
        case Iff(left=left, right=right):
            return any(_asks_for_a_visit(side, sign) for side in (left, right) for sign in (True, False))
    return any(_asks_for_a_visit(child, positive) for child in node.children)


def _standing_still(scenario: Scenario) -> Plan | None:
    """Every agent at its start from time 0 on; None when some agent has no start.

    A trajectory holds its last waypoint for ever, so one waypoint covers the whole horizon.
    """
    if not scenario.agents or any(not agent.start for agent in scenario.agents):
        return None
    return Plan(tuple(Trajectory(agent.name, (0.0,), (agent.start,)) for agent in scenario.agents))


_GRID = 24
"""Points per axis of the grid searched for a start clear of every region."""


def _elsewhere(scenario: Scenario) -> tuple[Plan, ...]:
    """Every agent standing still at the first grid point where it touches no region; () if none.

    Computed once per (hashable) scenario value."""
    try:
        return _cached_elsewhere(scenario)
    except TypeError:  # a scenario value holding something unhashable: search afresh
        return _search_elsewhere(scenario)


def _search_elsewhere(scenario: Scenario) -> tuple[Plan, ...]:
    """The grid search of :func:`_elsewhere`, vectorised over the grid points."""
    axes = [np.linspace(lo, hi, _GRID) for lo, hi in zip(scenario.workspace.lower, scenario.workspace.upper)]
    grid = np.array(list(itertools.product(*axes)))
    clear: list[tuple[float, ...]] = []
    for agent in scenario.agents:
        free = np.asarray(scenario.workspace.shrunk(scenario.extent(agent.name)).contains(grid), dtype=bool)
        for region in scenario.regions:
            free &= np.asarray(scenario.inflated(region, agent.name).depth(grid)) < 0
        if not free.any():
            return ()
        clear.append(tuple(float(v) for v in grid[np.argmax(free)]))
    return (Plan(tuple(Trajectory(agent.name, (0.0,), (at,)) for agent, at in zip(scenario.agents, clear))),)


_cached_elsewhere = lru_cache(maxsize=64)(_search_elsewhere)


def _no_visit_message(formula: Formula, scenario: Scenario) -> str:
    what = "it only avoids places" if next(formula.atoms(), None) is not None else "it names no place"
    return f"the STL asks for no visit at all ({what}): which place should the {_robots(scenario)} go to?"


def _at_rest_message(scenario: Scenario) -> str:
    places = ", ".join(_start_places(scenario))
    where = f" ({places})" if places else ""
    who = "robots start" if scenario.is_multi_agent else "robot starts"
    they = "they" if scenario.is_multi_agent else "it"
    return (f"the STL is already true where the {who}{where} and anywhere else, so {they} need not move: "
            "did you mean to visit a place?")


def _robots(scenario: Scenario) -> str:
    return "robots" if scenario.is_multi_agent else "robot"


def _start_places(scenario: Scenario) -> list[str]:
    """``agent in region`` for every region an agent starts inside (as ``enter`` means it)."""
    return [
        f"{agent.name} in {region.name}"
        for agent in scenario.agents
        for region in scenario.regions
        if _start_depth(scenario, region.name, agent) > 0
    ]


def _start_depth(scenario: Scenario, region: str, agent: Agent) -> float:
    """How deep ``agent``'s start is inside ``region`` as ``enter`` means it (the whole robot inside; < 0: outside)."""
    return float(scenario.inside(region, agent.name).depth(agent.start))
