"""Why a case failed: the failure classes a method's attempt or the evaluation's checker names."""

from __future__ import annotations

from typing import Literal, get_args

from autotamp.planner import PlanResult

__all__ = ["FAILURE_CLASSES", "FailureClass", "failure_of_plan_result"]

FailureClass = Literal[
    "syntax",
    "semantic",
    "infeasible",
    "time_limit",
    "collision",
    "speed",
    "planner_timeout",
    "planner_error",
    "llm_error",
]
FAILURE_CLASSES: tuple[FailureClass, ...] = get_args(FailureClass)
"""``syntax``: no valid STL came out; ``semantic``: a plan exists but does the wrong task (fails the gold
spec, or starts/ends in the wrong place); ``infeasible``: the planner proved the method's task impossible;
``time_limit``: right task, too late; ``collision``: touches an obstacle, another robot or leaves the
workspace; ``speed``: exceeds vmax; ``planner_timeout``: no plan within the planner's time;
``planner_error``: the planner rejected the spec; ``llm_error``: the language model failed to answer."""


def failure_of_plan_result(result: PlanResult) -> FailureClass:
    """The failure class of a planner answer without a verified plan."""
    if result.status == "infeasible":
        return "infeasible"
    if result.status == "timeout":
        return "planner_timeout"
    return "planner_error"
