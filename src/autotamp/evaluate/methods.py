"""Every method of the evaluation behind one interface (:mod:`autotamp.evaluate.interface`).

AutoTAMP and its ablations, the offline translator and the oracle (gold STL + planner) run the
AutoTAMP loop or the planner; the LLM baselines and the NL2TL plug-in live in
:mod:`autotamp.baselines`.  :func:`method_named` finds one by name; the group name ``autotamp``
stands for the four ablations, ``baselines`` for the LLM baselines.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import cache

from autotamp.evaluate.checkers import FailureClass
from autotamp.evaluate.dataset import Case
from autotamp.evaluate.interface import Attempt, Method, Tools, failure_of_plan_result
from autotamp.translate.loop import LoopResult, LoopSettings, run_loop
from autotamp.world.model import Scenario

__all__ = ["GROUPS", "all_methods", "expand_methods", "loop_attempt", "method_named"]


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


# -- the methods ------------------------------------------------------------------------------------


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


def _offline_translator() -> Callable[[str, Scenario], str] | None:
    """The offline translator as the loop wants it, or None where it is not installed."""
    try:
        from autotamp.translate.offline import translate
    except ImportError:
        return None
    return lambda instruction, scenario: translate(instruction, scenario).text


@dataclass(frozen=True)
class Offline:
    """The offline (rule-based) translator and the planner: no language model at all."""

    name: str = "offline"
    title: str = "Offline translator + planner"
    needs_llm: bool = False
    single_agent_only: bool = False

    def unavailable(self, tools: Tools) -> str | None:
        return (
            None
            if _offline_translator() is not None
            else "the offline translator (autotamp.translate.offline) is missing"
        )

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        translator = _offline_translator()
        assert translator is not None
        result = run_loop(
            case.instruction,
            world,
            tools.planner,
            offline=translator,
            settings=LoopSettings.ablation("none"),
        )
        return loop_attempt(result)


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


@cache
def all_methods() -> Mapping[str, Method]:
    """Every method by name, in the order of the report's rows."""
    from autotamp.baselines import (
        BASELINES,  # the baselines build on this package: import them late
    )

    methods: list[Method] = [
        AutoTAMP("none", "autotamp-none", "AutoTAMP (no corrections)"),
        AutoTAMP("syntax", "autotamp-syntax", "AutoTAMP (+syntax)"),
        AutoTAMP(
            "syntax+semantics", "autotamp-semantics", "AutoTAMP (+syntax +semantics)"
        ),
        AutoTAMP(
            "full", "autotamp-full", "AutoTAMP (+syntax +semantics +infeasibility)"
        ),
        Offline(),
        Oracle(),
        *BASELINES,
    ]
    return {m.name: m for m in methods}


GROUPS: Mapping[str, tuple[str, ...]] = {
    "autotamp": (
        "autotamp-none",
        "autotamp-syntax",
        "autotamp-semantics",
        "autotamp-full",
    ),
    "baselines": ("e2e-motion", "task-naive", "saycan", "task-feedback"),
}
"""Names that stand for several methods on the command line."""


def method_named(name: str) -> Method:
    """The method called ``name``; ValueError naming the known ones otherwise."""
    try:
        return all_methods()[name.casefold()]
    except KeyError:
        raise ValueError(
            f"unknown method {name!r}; choose from {', '.join([*all_methods(), *GROUPS])}"
        ) from None


def expand_methods(names: list[str]) -> list[Method]:
    """Methods for names and group names (``autotamp``, ``baselines``), each once, in the given order."""
    chosen: list[Method] = []
    for name in names:
        for member in GROUPS.get(name.casefold(), (name,)):
            method = method_named(member)
            if method not in chosen:
                chosen.append(method)
    return chosen
