"""The interface every method of the evaluation speaks: ``method.run(case, world, tools) -> Attempt``."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Protocol

from autotamp.evaluate.checkers import FailureClass
from autotamp.evaluate.dataset import Case
from autotamp.evaluate.plan_cache import CachedPlanner
from autotamp.llm import ChatBackend
from autotamp.planner import PlanResult, SolveOptions, plan
from autotamp.stl.ast import Formula
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = [
    "Attempt",
    "Method",
    "PlannerFn",
    "Tools",
    "failure_of_plan_result",
    "planner_with",
]

PlannerFn = Callable[[Scenario, Formula | str], PlanResult]


@dataclass(frozen=True)
class Attempt:
    """What a method produced for a case: a plan (judged against the gold STL), or why there is none."""

    plan: Plan | None
    stl: str | None = None
    failure: FailureClass | None = None
    """Only without a plan: the class of the failure that stopped the method."""
    detail: str = ""
    rounds: Mapping[str, int] = field(default_factory=dict)
    """Correction rounds by kind (``syntax``, ``semantic``, ``feedback``, ...)."""


@dataclass(frozen=True)
class Tools:
    """What a method may use on a case: the planner, the language model (None: none configured), extras."""

    planner: PlannerFn
    backend: ChatBackend | None = None
    nl2tl_model: str | None = None


class Method(Protocol):
    """A method of the evaluation."""

    name: str
    title: str
    needs_llm: bool
    single_agent_only: bool

    def unavailable(self, tools: Tools) -> str | None:
        """Why the method cannot run with these tools (None: it can)."""
        ...

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt: ...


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


def failure_of_plan_result(result: PlanResult) -> FailureClass:
    """The failure class of a planner answer without a verified plan."""
    if result.status == "infeasible":
        return "infeasible"
    if result.status == "timeout":
        return "planner_timeout"
    return "planner_error"
