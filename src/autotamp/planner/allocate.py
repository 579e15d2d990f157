"""A first guess at who does which team task, to find a first plan fast.

A team task (``any(...)`` at the top of the spec) becomes a disjunction over the agents, and the
solver must choose the agent as well as the motion: with a few agents and tasks that choice is
most of the search for a first plan.  Fixing it with a cheap guess leaves a much smaller
problem, and its plan is a plan of the full model (only its optimality is not).

The guess is greedy insertion by estimated finish time: a task's visits are reduced to the
centres of the regions it must enter, in order; travel is the speed-norm distance over ``vmax``,
and a task that ends holding a region (``F G p``) keeps the agent there for the hold; the (task,
agent) pair that would finish earliest is assigned first, and that agent moves on from the
task's last region.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.model import Expr
from autotamp.planner.prepare import agents_of
from autotamp.stl.ast import Always, And, Enter, Eventually, Formula, Or, Until
from autotamp.world.model import Scenario

__all__ = ["TeamTask", "Allocation", "greedy_choice", "pins"]

_NORM_ORDER = {"l1": 1, "l2": 2, "linf": np.inf}


@dataclass(frozen=True)
class TeamTask:
    """A top-level disjunction whose operands each belong to one agent: the branch is the agent."""

    operands: tuple[Formula, ...]
    agents: tuple[str, ...]

    @classmethod
    def of(cls, node: Or) -> TeamTask:
        """The task of a prepared team disjunction (:func:`~autotamp.planner.prepare.is_team_task`)."""
        return cls(node.args, tuple(agents_of(arg)[0] for arg in node.args))


@dataclass(frozen=True)
class Allocation(TeamTask):
    """A team task as encoded in a model."""

    branches: tuple[Expr, ...] = ()
    """The model's activation of each operand (exactly one is 1)."""


def greedy_choice(scenario: Scenario, allocations: Sequence[TeamTask]) -> list[int]:
    """The branch to take in each allocation: greedy insertion by estimated finish time."""
    position = {a.name: np.asarray(a.start, dtype=float) for a in scenario.agents}
    clock = {a.name: 0.0 for a in scenario.agents}
    chains = [[_chain(scenario, op, agent) for op, agent in zip(x.operands, x.agents)] for x in allocations]
    holds = [[_hold(op) for op in x.operands] for x in allocations]
    choice = [0] * len(allocations)
    waiting = list(range(len(allocations)))
    while waiting:
        finish, task, branch = min(
            (clock[agent] + _travel(scenario, agent, position[agent], chains[task][branch]) + holds[task][branch], task, branch)
            for task in waiting
            for branch, agent in enumerate(allocations[task].agents)
        )
        agent = allocations[task].agents[branch]
        choice[task], clock[agent] = branch, finish
        if chains[task][branch]:
            position[agent] = chains[task][branch][-1]
        waiting.remove(task)
    return choice


def pins(allocations: Sequence[Allocation], choice: Sequence[int]) -> dict[int, float]:
    """Column values that make each allocation take its chosen branch.

    Branches are the disjunction's binaries and one minus their sum
    (:meth:`~autotamp.planner.model.ModelBuilder.choice`): setting the binaries sets them all.
    """
    out: dict[int, float] = {}
    for allocation, chosen in zip(allocations, choice):
        for k, branch in enumerate(allocation.branches):
            if len(branch.terms) == 1 and branch.const == 0.0:
                ((column, coef),) = branch.terms.items()
                out[column] = 1.0 / coef if k == chosen else 0.0
    return out


def _travel(scenario: Scenario, agent: str, origin: NDArray[np.float64], chain: Sequence[NDArray[np.float64]]) -> float:
    """Time to visit the points of ``chain`` in order from ``origin`` at the agent's top speed."""
    order = _NORM_ORDER[scenario.settings.speed_norm]
    points = [origin, *chain]
    distance = sum(float(np.linalg.norm(b - a, ord=order)) for a, b in zip(points, points[1:]))
    return distance / scenario.agent(agent).vmax


def _chain(scenario: Scenario, node: Formula, agent: str) -> list[NDArray[np.float64]]:
    """Centres of the regions ``node`` sends ``agent`` to, in the order it must reach them."""
    match node:
        case Enter(region=region, agent=who) if who == agent:
            return [scenario.region(region).shape.center]
        case Eventually(child=child) | Always(child=child) | Until(right=child):
            return _chain(scenario, child, agent)
        case And(args=args):
            # Where the agent is when the conjunction starts, then the visits nested below it.
            now = [p for arg in args if not _is_temporal(arg) for p in _chain(scenario, arg, agent)]
            later = [p for arg in args if _is_temporal(arg) for p in _chain(scenario, arg, agent)]
            return now + later
    return []


def _hold(node: Formula) -> float:
    """How long ``node`` keeps its agent in the last region it sends it to (the ``G`` it ends with)."""
    match node:
        case Always(interval=interval):
            return float(interval.hi)
        case Eventually(child=child) | Until(right=child):
            return _hold(child)
        case And(args=args):
            return max((_hold(arg) for arg in args if _is_temporal(arg)), default=0.0)
    return 0.0


def _is_temporal(node: Formula) -> bool:
    return isinstance(node, (Eventually, Always, Until))
