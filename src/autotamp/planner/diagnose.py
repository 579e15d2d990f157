"""Why a spec has no plan: a minimal conflicting set of its top-level conjuncts, and the limits.

A deletion filter over the conjuncts the planner plans (those another one implies left out:
:func:`autotamp.planner.prepare.prepare_parts`): drop one; if the rest is still infeasible, it
was not needed for the conflict.  What survives cannot hold together, and dropping any one of them makes
the rest feasible (within the time budget; a check that runs out of time keeps the conjunct).
Then the scenario's limits are relaxed one at a time on that set (speed limit, time limit or
horizon, segment count), so the message can say "it would hold without the speed limit".
"""

from __future__ import annotations

import time
from dataclasses import replace

from autotamp.planner.backends import Backend
from autotamp.planner.prepare import prepare, prepare_parts
from autotamp.planner.result import Diagnosis
from autotamp.stl.ast import Formula
from autotamp.stl.printer import to_text
from autotamp.world.model import Scenario

__all__ = ["diagnose"]

_FAST = 1000.0
"""Speed-limit relaxation: every vmax times this."""


def diagnose(scenario: Scenario, formula: Formula, segments: int, options, solver: Backend) -> Diagnosis:
    """A :class:`Diagnosis` of an infeasible ``formula`` planned with ``segments`` segments."""
    from autotamp.planner.solve import solve_once

    deadline = time.perf_counter() + options.diagnosis_time_limit
    quick = replace(options, mip_gap=1.0, diagnose=False)
    parts = tuple(part for part, _ in prepare_parts(formula, scenario))

    def feasible(indices: list[int], world: Scenario = scenario, n: int = segments) -> bool | None:
        """True (plan), False (proved infeasible) or None (out of time)."""
        remaining = deadline - time.perf_counter()
        if remaining <= 0:
            return None
        formulas = [prepare(parts[i], world) for i in indices]
        attempt = solve_once(world, formulas, n, quick, solver, remaining)
        if attempt.x is not None:
            return True
        return False if attempt.status == "infeasible" else None

    if feasible([]) is False:
        limits = _limits(scenario, [], feasible)
        return Diagnosis((), limits, note="the scenario itself has no plan (start, goal, obstacles or limits), whatever the spec")
    core = list(range(len(parts)))
    if len(core) > 1:
        for index in list(core):
            trial = [i for i in core if i != index]
            if feasible(trial) is False:
                core = trial
    limits = _limits(scenario, core, feasible)
    more = False
    if not limits and feasible(core, n=2 * segments) is True:
        more = True
    timed_out = time.perf_counter() > deadline
    note = "diagnosis ran out of time; the set may not be minimal" if timed_out else ""
    return Diagnosis(tuple(to_text(parts[i]) for i in core), limits, more, note)


def _limits(scenario: Scenario, core: list[int], feasible) -> tuple[str, ...]:
    """The scenario limits that make ``core`` infeasible: each one relaxed alone makes it feasible."""
    found = []
    faster = replace(scenario, agents=tuple(replace(a, vmax=a.vmax * _FAST) for a in scenario.agents))
    if feasible(core, faster) is True:
        found.append("speed limit")
    if scenario.time_limit is not None:
        if feasible(core, replace(scenario, time_limit=None)) is True:
            found.append("time limit")
    elif feasible(core, replace(scenario, horizon=scenario.horizon * 10)) is True:
        found.append("horizon")
    return tuple(found)
