"""The oracle: the gold STL and the planner, the upper bound of every STL-based method."""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.methods.case import Case
from autotamp.methods.failures import failure_of_plan_result
from autotamp.methods.interface import Attempt, Tools
from autotamp.world.model import Scenario

__all__ = ["Oracle"]


@dataclass(frozen=True)
class Oracle:
    """The gold STL and the planner: the upper bound of every STL-based method."""

    name: str = "oracle"
    title: str = "Oracle (gold STL + planner)"
    needs_llm: bool = False
    single_agent_only: bool = False

    def unavailable(self, tools: Tools) -> str | None:
        return None

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        result = tools.planner(world, case.gold)
        if result.ok and result.plan is not None:
            return Attempt(result.plan, case.gold, None, result.status)
        return Attempt(None, case.gold, failure_of_plan_result(result), result.message)
