"""The methods that run the AutoTAMP loop: its four ablations and the offline (rule-based) translator."""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.methods.case import Case
from autotamp.methods.failures import FailureClass, failure_of_plan_result
from autotamp.methods.interface import Attempt, Tools
from autotamp.translate.loop import LoopResult, LoopSettings, run_loop
from autotamp.translate.offline import translate
from autotamp.world.model import Scenario

__all__ = ["AutoTAMP", "Offline", "loop_attempt"]

_LOOP_FAILURES: dict[str, FailureClass] = {
    "syntax_error": "syntax",
    "translation_error": "syntax",
    "infeasible": "infeasible",
    "llm_error": "llm_error",
}


def loop_attempt(result: LoopResult) -> Attempt:
    """An :class:`Attempt` from the AutoTAMP loop's result."""
    rounds = {
        stage: result.rounds(stage) for stage in ("syntax", "semantic", "infeasible")
    }
    if (
        result.succeeded
        and result.plan_result is not None
        and result.plan_result.plan is not None
    ):
        return Attempt(
            result.plan_result.plan, result.stl, None, result.message, rounds
        )
    if result.outcome == "planner_failure" and result.plan_result is not None:
        failure = failure_of_plan_result(result.plan_result)
    else:
        failure = _LOOP_FAILURES.get(result.outcome, "planner_error")
    return Attempt(None, result.stl, failure, result.message, rounds)


@dataclass(frozen=True)
class AutoTAMP:
    """The AutoTAMP loop with one of its ablations (``none``, ``syntax``, ``syntax+semantics``, ``full``)."""

    ablation: str
    name: str
    title: str
    needs_llm: bool = True
    single_agent_only: bool = False

    def unavailable(self, tools: Tools) -> str | None:
        return None

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        result = run_loop(
            case.instruction,
            world,
            tools.planner,
            backend=tools.backend,
            settings=LoopSettings.ablation(self.ablation),
        )
        return loop_attempt(result)


@dataclass(frozen=True)
class Offline:
    """The offline (rule-based) translator and the planner: no language model at all."""

    name: str = "offline"
    title: str = "Offline translator + planner"
    needs_llm: bool = False
    single_agent_only: bool = False

    def unavailable(self, tools: Tools) -> str | None:
        return None

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        result = run_loop(
            case.instruction,
            world,
            tools.planner,
            offline=translate,
            settings=LoopSettings.ablation("none"),
        )
        return loop_attempt(result)
