"""The interface every method of the evaluation speaks: ``method.run(case, world, tools) -> Attempt``."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Protocol

from autotamp.llm import ChatBackend
from autotamp.methods.case import Case
from autotamp.methods.failures import FailureClass
from autotamp.planner import PlanResult
from autotamp.stl.ast import Formula
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = ["Attempt", "Method", "PlannerFn", "Tools"]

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
