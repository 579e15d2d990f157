"""A first plan one agent at a time, where the spec lets the agents be planned apart.

Once every team task has a guessed agent (:mod:`autotamp.planner.allocate`), a spec whose every
top-level part concerns one agent splits into one single-agent problem per agent.  Those small
models find plans far faster than the joint one, whose solver must satisfy every agent's part
at once (Rover-v2: 0.2 to 2.3 s per agent, against no joint plan in 6 s).  Clearance then comes
by priority, earliest finisher first: an agent whose own plan keeps clear of the agents before
it keeps that plan; otherwise it is planned again with their paths pinned and clearance rows
against them added lazily (:func:`~autotamp.planner.rounds.plan_agent`).

What comes out is a plan of the whole spec, checked by the monitor like any other, but nothing
follows about its optimality; when a stage fails, the caller falls back to the joint model.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.allocate import TeamTask, greedy_choice
from autotamp.planner.backends import Backend, SolverOptions
from autotamp.planner.budget import Budget
from autotamp.planner.build import EncodingSettings, PlanModel, Waypoints
from autotamp.planner.prepare import agents_of, conjuncts, is_team_task
from autotamp.planner.result import Attempt
from autotamp.planner.rounds import Outcome, plan_agent, solve_model
from autotamp.stl.ast import Formula
from autotamp.world.model import Scenario

__all__ = ["Apart", "shares", "plan_apart"]

log = logging.getLogger(__name__)


@dataclass
class Apart:
    """A plan found one agent at a time."""

    model: PlanModel
    """A model of the whole scenario (no formulas): read the plan with ``model.plan(x)``."""
    x: NDArray[np.float64]
    """Every agent's waypoints in ``model``'s columns (only the waypoint columns mean anything)."""
    build_s: float = 0.0
    rounds: int = 0
    binaries: int = 0
    """The most binaries of any one agent's model."""
    attempts: list[Attempt] = field(default_factory=list)
    """Every solver call, in order."""

    @property
    def solve_s(self) -> float:
        """Seconds spent in the solver."""
        return sum(attempt.seconds for attempt in self.attempts)


def shares(scenario: Scenario, formulas: Sequence[Formula]) -> dict[str, tuple[Formula, ...]] | None:
    """Each agent's part of the (prepared) spec, every team task given to its guessed agent.

    ``None`` when some top-level part concerns several agents at once: then they cannot be
    planned apart.  A part that names no agent (a constant) goes to the first agent.
    """
    parts = [part for formula in formulas for part in conjuncts(formula)]
    tasks = {k: TeamTask.of(part) for k, part in enumerate(parts) if is_team_task(part)}
    branch = dict(zip(tasks, greedy_choice(scenario, list(tasks.values()))))
    out: dict[str, list[Formula]] = {agent.name: [] for agent in scenario.agents}
    for k, part in enumerate(parts):
        if k in tasks:
            out[tasks[k].agents[branch[k]]].append(tasks[k].operands[branch[k]])
            continue
        agents = agents_of(part) or (scenario.agents[0].name,)
        if len(agents) > 1:
            return None
        out[agents[0]].append(part)
    return {name: tuple(parts) for name, parts in out.items()}


def plan_apart(
    scenario: Scenario,
    formulas: Sequence[Formula],
    settings: EncodingSettings,
    solver: Backend,
    options: SolverOptions,
    budget: Budget,
) -> Apart | None:
    """A plan of every agent without collisions, found one agent at a time within the ``budget``.

    ``None`` when the spec ties agents together, or an agent finds no plan alone, or no order
    of priority tried in the time makes them all clear of each other.
    """
    split = shares(scenario, formulas) if len(scenario.agents) > 1 else None
    if split is None:
        return None
    return _Planner(scenario, split, settings, solver, options, budget).run()


@dataclass
class _Planner:
    scenario: Scenario
    split: dict[str, tuple[Formula, ...]]
    settings: EncodingSettings
    solver: Backend
    options: SolverOptions
    budget: Budget

    def __post_init__(self) -> None:
        self.apart = Apart(PlanModel(self.scenario, (), self.settings, movers=()), np.zeros(0))
        self.names = [agent.name for agent in self.scenario.agents]

    def run(self) -> Apart | None:
        alone: dict[str, Waypoints] = {}
        for index, name in enumerate(self.names):
            # An even share of the time for each agent alone, and one share kept for the clearance.
            found = self.alone(name, self.budget.part(1 / (len(self.names) - index + 1)))
            if found is None:
                log.debug("apart: %s finds no plan alone", name)
                return None
            alone[name] = found
        # Latest finisher first: the longest plan keeps it and the quicker agents give way.
        # An agent that cannot give way goes first in the next try.
        order = sorted(self.names, key=lambda name: -alone[name][0][-1])
        tried: set[tuple[str, ...]] = set()
        while tuple(order) not in tried and self.budget.remaining() > 0:
            tried.add(tuple(order))
            clear, stuck = self.by_priority(order, alone)
            if clear is not None:
                self.apart.x = self.apart.model.with_waypoints(clear)
                return self.apart
            order = [stuck, *(name for name in order if name != stuck)]
        return None

    def alone(self, name: str, budget: Budget) -> Waypoints | None:
        """The agent's plan of its share as if it were the only agent."""
        model = self.built(replace(self.scenario, agents=(self.scenario.agent(name),)), name, movers=None)
        return self.found(model, name, solve_model(model, self.solver, self.options, budget, improve=False))

    def by_priority(self, order: Sequence[str], alone: dict[str, Waypoints]) -> tuple[dict[str, Waypoints] | None, str]:
        """Every agent's waypoints clear of the agents before it in ``order``, or None and the agent that cannot."""
        waypoints = dict(alone)
        layout = self.apart.model
        for index, name in enumerate(order):
            planned = order[:index]
            if not layout.clearance_conflicts(layout.with_waypoints(waypoints), layout.pairs_with(name, planned)):
                continue
            model = self.built(self.scenario, name, movers=(name,))
            budget = self.budget.part(1 / (len(order) - index))
            outcome = plan_agent(model, self.solver, self.options, name, planned, model.with_waypoints(waypoints), budget)
            found = self.found(model, name, outcome)
            if found is None:
                log.debug("apart: %s finds no plan clear of %s (%s)", name, planned, outcome.status)
                return None, name
            waypoints[name] = found
        return waypoints, ""

    def built(self, scenario: Scenario, name: str, movers: tuple[str, ...] | None) -> PlanModel:
        """The model of ``name``'s share in ``scenario`` (its build time and size recorded)."""
        started = time.perf_counter()
        model = PlanModel(scenario, self.split[name], self.settings, movers)
        self.apart.build_s += time.perf_counter() - started
        self.apart.binaries = max(self.apart.binaries, model.size["binaries"])
        return model

    def found(self, model: PlanModel, name: str, outcome: Outcome) -> Waypoints | None:
        """``name``'s waypoints in the outcome's plan (None without one); the solve's costs recorded."""
        self.apart.attempts.extend(outcome.attempts)
        self.apart.rounds += outcome.rounds
        return None if outcome.x is None else model.waypoints(outcome.x)[name]
