"""Why a spec has no plan: a minimal conflicting set of its top-level conjuncts, and the limits.

A deletion filter over the conjuncts the planner plans (those another one implies left out:
:func:`autotamp.planner.prepare.prepare_parts`): drop one; if the rest is still infeasible, it
was not needed for the conflict.  What survives cannot hold together, and dropping any one of them makes
the rest feasible (within the time budget; a check that runs out of time keeps the conjunct).
Then the scenario's limits are relaxed one at a time on that set (speed limit, time limit or
horizon, the margin asked for), so the message can say "it would hold without the speed limit".
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from autotamp.planner.backends import Backend
from autotamp.planner.budget import Budget
from autotamp.planner.options import SolveOptions
from autotamp.planner.prepare import prepare, prepare_parts
from autotamp.planner.result import Diagnosis
from autotamp.planner.status import PlanStatus
from autotamp.planner.tries import solve_once
from autotamp.stl.ast import Formula
from autotamp.stl.printer import to_text
from autotamp.world.model import Scenario

__all__ = ["diagnose"]

_FAST = 1000.0
"""Speed-limit relaxation: every vmax times this."""

Feasible = Callable[..., bool | None]
"""``feasible(indices, world=..., n=..., margin=...)``: True (plan), False (proved infeasible), None (out of time)."""


def diagnose(
    scenario: Scenario, formula: Formula, segments: int, options: SolveOptions, solver: Backend, budget: Budget
) -> Diagnosis:
    """A :class:`Diagnosis` of an infeasible ``formula`` planned with ``segments`` segments, within ``budget``."""
    quick = replace(options, mip_gap=1.0, diagnose=False)
    parts = tuple(part for part, _ in prepare_parts(formula, scenario))

    def feasible(
        indices: list[int], world: Scenario = scenario, n: int = segments, margin: float = options.margin
    ) -> bool | None:
        """True (plan), False (proved infeasible) or None (out of time)."""
        if budget.remaining() <= 0:
            return None
        formulas = [prepare(parts[i], world) for i in indices]
        tried = solve_once(world, formulas, n, replace(quick, margin=margin), solver, budget)
        if tried.x is not None:
            return True
        return False if tried.status is PlanStatus.INFEASIBLE else None

    if feasible([]) is False:
        limits = _limits(scenario, [], feasible, options)
        return Diagnosis((), limits, note="the scenario itself has no plan (start, goal, obstacles or limits), whatever the spec")
    core = list(range(len(parts)))
    if len(core) > 1:
        for index in list(core):
            trial = [i for i in core if i != index]
            if feasible(trial) is False:
                core = trial
    limits = _limits(scenario, core, feasible, options)
    more = False
    if not limits and feasible(core, n=2 * segments) is True:
        more = True
    note = "diagnosis ran out of time; the set may not be minimal" if budget.remaining() <= 0 else ""
    return Diagnosis(tuple(to_text(parts[i]) for i in core), limits, more, note)


def _limits(scenario: Scenario, core: list[int], feasible: Feasible, options: SolveOptions) -> tuple[str, ...]:
    """The limits that make ``core`` infeasible: each one relaxed alone makes it feasible."""
    found = []
    faster = replace(scenario, agents=tuple(replace(a, vmax=a.vmax * _FAST) for a in scenario.agents))
    if feasible(core, faster) is True:
        found.append("speed limit")
    if scenario.time_limit is not None:
        if feasible(core, replace(scenario, time_limit=None)) is True:
            found.append("time limit")
    elif feasible(core, replace(scenario, horizon=scenario.horizon * 10)) is True:
        found.append("horizon")
    least = SolveOptions.margin
    if options.margin > least and feasible(core, margin=least) is True:
        found.append(f"margin {options.margin:g}")
    return tuple(found)
