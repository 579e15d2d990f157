"""One try of the search: one segment count's model built and solved (:func:`solve_once`).

Below :mod:`autotamp.planner.solve` (the search over segment counts) and
:mod:`autotamp.planner.diagnose` (which re-solves parts of an infeasible spec), so the two
import it and never each other.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.backends import Backend, SolverOptions
from autotamp.planner.budget import Budget
from autotamp.planner.build import EncodingSettings, PlanModel, Waypoints
from autotamp.planner.options import SolveOptions
from autotamp.planner.result import Attempt
from autotamp.planner.rounds import solve_model
from autotamp.planner.status import PlanStatus
from autotamp.stl.ast import Formula
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = ["Try", "solve_once", "encoding_settings", "solver_options"]


@dataclass(frozen=True)
class Try:
    """One segment count (or one shortcut of the search): the model, the answer, what it cost."""

    segments: int
    status: PlanStatus
    message: str = ""
    model: PlanModel | None = None
    x: NDArray[np.float64] | None = None
    """The polished solution, when there is a plan."""
    gap: float | None = None
    build_s: float = 0.0
    rounds: int = 0
    """Rounds of lazy clearance rows."""
    sizes: Mapping[str, int] = field(default_factory=dict)
    """The model's size (``variables``, ``binaries``, ``rows``); for a whole search, the binaries
    of each segment count tried."""
    attempts: tuple[Attempt, ...] = ()
    """Every solver call, in order."""
    found: Plan | None = None
    """A plan found without a model of this count (the discrete first plan); else the plan is ``model.plan(x)``."""

    @property
    def planned(self) -> Plan | None:
        """The try's plan, if it has one."""
        if self.found is not None:
            return self.found
        return None if self.model is None or self.x is None else self.model.plan(self.x)

    @property
    def solve_s(self) -> float:
        """Seconds spent in the solver."""
        return sum(attempt.seconds for attempt in self.attempts)


def solve_once(
    scenario: Scenario,
    formulas: Sequence[Formula],
    segments: int,
    options: SolveOptions,
    solver: Backend,
    budget: Budget,
    allocated: bool = False,
    seed: Mapping[str, Waypoints] | None = None,
) -> Try:
    """One segment count: build the model, find a plan by the budget's first deadline, improve it until its deadline.

    ``seed``: every agent's waypoints of a plan without collisions, kept unless a better one is found.
    """
    started = time.perf_counter()
    model = PlanModel(scenario, formulas, encoding_settings(options, segments))
    build_s = time.perf_counter() - started
    outcome = solve_model(
        model, solver, solver_options(options, budget.total), budget,
        improve=not options.first_plan, allocated=allocated, seed=None if seed is None else model.with_waypoints(seed),
    )
    return Try(
        segments, outcome.status, outcome.message, model, outcome.x, outcome.gap, build_s, outcome.rounds,
        dict(model.size), outcome.attempts,
    )


def encoding_settings(options: SolveOptions, segments: int) -> EncodingSettings:
    """How the search's options build a model of ``segments`` segments per agent."""
    return EncodingSettings(
        segments=segments,
        margin=options.margin,
        objective=options.objective,
        order_cuts=options.order_cuts,
        lazy=options.lazy_collisions,
        cells=options.cell_encoding,
    )


def solver_options(options: SolveOptions, time_limit: float) -> SolverOptions:
    """The back end's options for the search's options (each solve sets its own time limit)."""
    return SolverOptions(
        time_limit=time_limit,
        mip_gap=options.mip_gap,
        threads=options.threads,
        seed=options.seed,
        verbose=options.verbose,
    )
