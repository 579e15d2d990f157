"""The planner a run hands its methods, and the method interface (:mod:`autotamp.methods`) re-exported.

The interface lives in :mod:`autotamp.methods` so that :mod:`autotamp.baselines` can build on it
without importing this package.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path

from autotamp.evaluate.plan_cache import CachedPlanner
from autotamp.methods.failures import failure_of_plan_result
from autotamp.methods.interface import Attempt, Method, PlannerFn, Tools
from autotamp.planner import SolveOptions, plan

__all__ = [
    "Attempt",
    "Method",
    "PlannerFn",
    "Tools",
    "failure_of_plan_result",
    "planner_with",
]


def planner_with(time_limit: float, cache: str | None = None) -> PlannerFn:
    """The STL planner with a per-call time limit (and a shorter one for explaining infeasible specs).

    It stops at the first plan that verifies: a case succeeds on any plan that satisfies the
    gold spec within the limits, so proving the earliest finish would only cost time.  With
    ``cache`` (a directory), each distinct problem is planned once (:mod:`.plan_cache`).
    """
    options = SolveOptions(time_limit=time_limit, diagnosis_time_limit=min(10.0, time_limit), first_plan=True)
    if cache is not None:
        return CachedPlanner(Path(cache), options)
    return partial(plan, options=options)
