"""The AutoTAMP loop: translate, check syntax, plan, check semantics, and correct (paper, III-C).

One instruction runs as one conversation with the language model:

1. translate the instruction into STL (the LLM, or the offline translator);
2. syntax check: the checker's errors go back to the LLM, which corrects; at most ``syntax_rounds``;
   a correction that repeats an answer of this check (the same text, or the same formula once
   parsed) ends the run as ``syntax_error`` with "the model repeats the same answer": a model that
   answers the same thing at temperature 0 would only repeat it for the remaining rounds;
3. beyond the paper: triviality check (:mod:`autotamp.translate.trivial`): an STL that asks for no
   visit or already holds where the robots start goes back to the LLM with a question, spending one
   of the ``semantic_rounds``; without a model or rounds left, or when the LLM repeats it, the run
   ends as ``translation_error``;
4. plan with the STL planner (every plan is verified by the exact monitor before it counts);
5. semantic check: the instruction, the STL and the plan's exact state sequence go to the LLM, which
   says whether the plan does what was asked and otherwise returns a corrected STL; it goes through
   steps 2-5 again; the loop stops when the LLM accepts the plan or repeats the STL; at most
   ``semantic_rounds``;
6. beyond the paper: when the planner proves the STL infeasible, its diagnosis goes back to the LLM
   (at most ``infeasible_rounds``).

Each stage can be switched off to reproduce the paper's ablations (:meth:`LoopSettings.ablation`).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal, Protocol

from autotamp.llm import ChatBackend, ChatRequest, JsonSchema, LLMError, Message
from autotamp.planner.result import PlanResult
from autotamp.stl.ast import Formula
from autotamp.stl.check import CheckResult, check
from autotamp.stl.errors import STLSyntaxError
from autotamp.stl.explain import explain
from autotamp.stl.grammar import GrammarScope
from autotamp.stl.parser import parse
from autotamp.stl.states import format_state_sequence, state_sequence
from autotamp.translate import prompts
from autotamp.translate.extract import extract_stl, parse_semantic_verdict
from autotamp.translate.offline.result import Translation
from autotamp.translate.trivial import trivial_reason
from autotamp.world.describe import describe_scene
from autotamp.world.model import Scenario

__all__ = [
    "ABLATIONS",
    "LoopSettings",
    "Step",
    "LoopResult",
    "InitialTranslator",
    "StepObserver",
    "run_loop",
    "REPEATED",
]

REPEATED = "the model repeats the same answer"
"""The message (and step detail) of a syntax check that ended on a repeated answer."""

Stage = Literal["translate", "syntax", "trivial", "plan", "semantic", "infeasible"]
Outcome = Literal["success", "syntax_error", "translation_error", "infeasible", "planner_failure", "llm_error"]


@dataclass(frozen=True)
class LoopSettings:
    """How many correction rounds of each kind the loop may spend (0 switches a stage off).

    ``semantic_rounds`` also pays for sending a trivial STL back (loop step 3).
    """

    syntax_rounds: int = 5
    semantic_rounds: int = 3
    infeasible_rounds: int = 2

    @classmethod
    def ablation(cls, name: str) -> LoopSettings:
        """The paper's ablations by name: ``none``, ``syntax``, ``syntax+semantics``; ours: ``full``."""
        try:
            return ABLATIONS[name]
        except KeyError:
            raise ValueError(f"unknown ablation {name!r}; choose one of {', '.join(ABLATIONS)}") from None


ABLATIONS: dict[str, LoopSettings] = {
    "none": LoopSettings(0, 0, 0),
    "syntax": LoopSettings(5, 0, 0),
    "syntax+semantics": LoopSettings(5, 3, 0),
    "full": LoopSettings(5, 3, 2),
}


@dataclass(frozen=True)
class Step:
    """One stage of the loop as it happened."""

    stage: Stage
    stl: str
    ok: bool
    detail: str
    seconds: float
    understood_as: str | None = None
    """What a formula that passed the syntax check says, in plain English (:func:`autotamp.stl.explain`)."""

    def to_dict(self) -> dict[str, Any]:
        return {"stage": self.stage, "stl": self.stl, "ok": self.ok, "detail": self.detail, "seconds": self.seconds,
                "understood_as": self.understood_as}


@dataclass(frozen=True)
class LoopResult:
    """What the loop ended with: the outcome, the last STL, the planner's result and every step."""

    outcome: Outcome
    message: str
    stl: str | None
    formula: Formula | None
    plan_result: PlanResult | None
    steps: tuple[Step, ...]
    understood_as: str | None = None
    """The last formula in plain English (:func:`autotamp.stl.explain`), for the user to check."""
    skipped: tuple[str, ...] = ()
    """Words the offline translator read past as carrying no part of the task."""

    @property
    def succeeded(self) -> bool:
        return self.outcome == "success"

    def rounds(self, stage: Stage) -> int:
        return sum(1 for step in self.steps if step.stage == stage)


class InitialTranslator(Protocol):
    """Something that writes the first STL for an instruction without a model.

    The offline translator returns its :class:`Translation`, whose formula the loop takes as it is
    (with the words it skipped); a translator that writes text (a seq2seq model) returns the text,
    which is checked as a model's answer is.  A ``ValueError`` is a refusal.
    """

    def __call__(self, instruction: str, scenario: Scenario) -> Translation | str: ...


PlannerFn = Callable[[Scenario, Formula], PlanResult]
"""``(scenario, formula) -> PlanResult``, e.g. :func:`autotamp.planner.plan` with fixed options."""

StepObserver = Callable[[Step], None]
"""Called with each step as soon as it is done (progress output, a live page)."""


def _why_infeasible(plan_result: PlanResult) -> str:
    return str(plan_result.diagnosis) if plan_result.diagnosis is not None else plan_result.message


@dataclass
class _Conversation:
    """The running chat with the model; None as backend means "no model": no corrections possible."""

    backend: ChatBackend | None
    messages: list[Message] = field(default_factory=list)
    scope: GrammarScope | None = None
    """What an STL answer may name: sent with every request that asks for STL (one without a
    response format), for back ends that constrain decoding to the STL grammar."""

    @property
    def available(self) -> bool:
        return self.backend is not None

    def ask(self, message: Message | None = None, response_format: JsonSchema | None = None) -> str:
        assert self.backend is not None
        if message is not None:
            self.messages.append(message)
        request = ChatRequest(self.backend.model, tuple(self.messages), response_format=response_format,
                              stl_scope=None if response_format is not None else self.scope)
        answer = self.backend.complete(request).text
        self.messages.append(Message("assistant", answer))
        return answer


class _Run:
    """The mutable state of one loop run; :func:`run_loop` is its only user."""

    def __init__(self, instruction: str, scenario: Scenario, settings: LoopSettings, planner: PlannerFn,
                 conversation: _Conversation, on_step: StepObserver | None = None) -> None:
        self.instruction = instruction
        self.scenario = scenario
        self.settings = settings
        self.planner = planner
        self.chat = conversation
        self.steps: list[Step] = []
        self.skipped: tuple[str, ...] = ()
        self.on_step = on_step
        self.repeated = False
        """Whether the last syntax check ended because the model repeated an answer."""
        self._explained: dict[Formula, str] = {}

    def understood(self, formula: Formula) -> str:
        """``formula`` in plain English, written once per formula of the run."""
        if formula not in self._explained:
            self._explained[formula] = explain(formula, self.scenario)
        return self._explained[formula]

    def record(self, stage: Stage, stl: str, ok: bool, detail: str, started: float,
               formula: Formula | None = None) -> None:
        """Keep a step (with the plain-English reading of ``formula`` when given) and show it to the observer."""
        understood = None if formula is None else self.understood(formula)
        step = Step(stage, stl, ok, detail, round(time.perf_counter() - started, 6), understood)
        self.steps.append(step)
        if self.on_step is not None:
            self.on_step(step)

    def checked(self, text: str) -> CheckResult:
        """The syntax loop: check ``text``, feeding errors back until clean, out of rounds, or repeated."""
        seen: set[str | Formula] = set()
        self.repeated = False
        for attempt in range(self.settings.syntax_rounds + 1):
            started = time.perf_counter()
            result = check(text, self.scenario.region_names, self.scenario.agent_names)
            keys = _answer_keys(text)
            self.repeated = not result.valid and bool(keys & seen)
            seen |= keys
            detail = "ok" if result.valid else "; ".join(e.message for e in result.errors)
            if self.repeated:
                detail = f"{REPEATED}: {detail}"
            self.record("syntax", text, result.valid, detail, started, result.formula if result.valid else None)
            if result.valid or self.repeated or attempt == self.settings.syntax_rounds or not self.chat.available:
                return result
            text = extract_stl(self.chat.ask(prompts.syntax_feedback(result.errors)))
        return result  # pragma: no cover - the loop always returns

    def trivial(self, result: CheckResult) -> str | None:
        """Why ``result``'s formula is no real task (recorded as a failed step), or None."""
        started = time.perf_counter()
        assert result.formula is not None
        reason = trivial_reason(result.formula, self.scenario)
        if reason is not None:
            self.record("trivial", result.text, False, reason, started)
        return reason

    def trivial_correction(self, result: CheckResult, reason: str) -> str:
        return extract_stl(self.chat.ask(prompts.trivial_feedback(result.text, reason)))

    def plan(self, result: CheckResult) -> PlanResult:
        started = time.perf_counter()
        assert result.formula is not None
        plan_result = self.planner(self.scenario, result.formula)
        detail = f"{plan_result.status}: {plan_result.message}" if plan_result.message else plan_result.status
        self.record("plan", result.text, plan_result.ok, detail, started)
        return plan_result

    def semantic_verdict(self, result: CheckResult, plan_result: PlanResult) -> tuple[bool, str]:
        started = time.perf_counter()
        states = format_state_sequence(state_sequence(plan_result.plan, self.scenario), self.scenario)
        assert result.formula is not None
        message = prompts.semantic_check_message(self.instruction, result.text, self.understood(result.formula), states)
        verdict = parse_semantic_verdict(self.chat.ask(message, prompts.SEMANTIC_VERDICT_SCHEMA), result.text)
        self.record("semantic", verdict.stl, verdict.matches, verdict.reason, started)
        return verdict.matches, verdict.stl

    def infeasible_correction(self, result: CheckResult, plan_result: PlanResult) -> str:
        started = time.perf_counter()
        diagnosis = _why_infeasible(plan_result)
        text = extract_stl(self.chat.ask(prompts.infeasible_feedback(result.text, diagnosis)))
        self.record("infeasible", text, False, diagnosis, started)
        return text

    def finish(self, outcome: Outcome, message: str, result: CheckResult | None,
               plan_result: PlanResult | None = None) -> LoopResult:
        formula = result.formula if result is not None and result.valid else None
        stl = result.text if formula is not None else None
        understood = None if formula is None else self.understood(formula)
        return LoopResult(outcome, message, stl, formula, plan_result, tuple(self.steps), understood, self.skipped)


def _same(a: CheckResult, b: CheckResult) -> bool:
    return a.valid and b.valid and a.formula == b.formula


def _answer_keys(text: str) -> set[str | Formula]:
    """What makes two answers the same: their text (spaces aside), and their formula when the
    text parses with its names as written (an unknown region still parses)."""
    keys: set[str | Formula] = {" ".join(text.split())}
    try:
        keys.add(parse(text))
    except (STLSyntaxError, ValueError):
        pass
    return keys


def run_loop(
    instruction: str,
    scenario: Scenario,
    planner: PlannerFn,
    *,
    backend: ChatBackend | None = None,
    offline: InitialTranslator | None = None,
    settings: LoopSettings = LoopSettings(),
    on_step: StepObserver | None = None,
) -> LoopResult:
    """Run AutoTAMP on one instruction.

    ``backend`` is the language model (translation, corrections and checks); ``offline``, when
    given, writes the first translation instead, and the model (if any) still does the checks.
    Without a model no correction is possible and only the first translation is planned.
    ``on_step`` sees each step as it is done.
    """
    if backend is None and offline is None:
        raise ValueError("run_loop needs a language model (backend) or an offline translator")
    chat = _Conversation(backend, list(prompts.translation_messages(instruction, describe_scene(scenario))),
                         _answer_scope(scenario))
    run = _Run(instruction, scenario, settings, planner, chat, on_step)
    try:
        return _drive(run, offline)
    except LLMError as error:
        return run.finish("llm_error", str(error), None)


def _answer_scope(scenario: Scenario) -> GrammarScope | None:
    """The names and horizon an STL answer may use; None when a name is no single word (no
    grammar could write it, so nothing is constrained)."""
    try:
        return GrammarScope(scenario.region_names, scenario.agent_names, scenario.horizon)
    except ValueError:
        return None


def _first(run: _Run, offline: InitialTranslator | None) -> CheckResult | LoopResult:
    """The first translation, checked; or the finished run when the offline translator refused."""
    started = time.perf_counter()
    if offline is None:
        text = extract_stl(run.chat.ask())
        run.record("translate", text, True, "llm", started)
        return run.checked(text)
    try:
        first = offline(run.instruction, run.scenario)
    except ValueError as error:
        run.record("translate", "", False, str(error), started)
        return run.finish("translation_error", str(error), None)
    if isinstance(first, str):
        run.chat.messages.append(Message("assistant", first))
        run.record("translate", first, True, "offline", started)
        return run.checked(first)
    run.skipped = first.skipped
    run.chat.messages.append(Message("assistant", first.text))
    skipped = "; skipped: " + ", ".join(f"'{words}'" for words in first.skipped) if first.skipped else ""
    run.record("translate", first.text, True, f"offline{skipped}", started)
    run.record("syntax", first.text, True, "ok (the offline translator's formula)", time.perf_counter(), first.formula)
    return CheckResult(first.formula)


def _drive(run: _Run, offline: InitialTranslator | None) -> LoopResult:
    first = _first(run, offline)
    if isinstance(first, LoopResult):
        return first
    result = first
    semantic_left, infeasible_left = run.settings.semantic_rounds, run.settings.infeasible_rounds
    while True:
        if not result.valid:
            errors = "; ".join(e.message for e in result.errors)
            why = f"{REPEATED}; " if run.repeated else ""
            return run.finish("syntax_error", f"{why}the STL still has syntax errors: {errors}", result)
        reason = run.trivial(result)
        if reason is not None:
            if semantic_left == 0 or not run.chat.available:
                return run.finish("translation_error", reason, result)
            semantic_left -= 1
            corrected = run.checked(run.trivial_correction(result, reason))
            if _same(corrected, result):
                return run.finish("translation_error", reason, result)
            result = corrected
            continue
        plan_result = run.plan(result)
        if plan_result.ok:
            if semantic_left == 0 or not run.chat.available:
                return run.finish("success", "plan verified", result, plan_result)
            semantic_left -= 1
            matches, new_text = run.semantic_verdict(result, plan_result)
            if matches:
                return run.finish("success", "plan verified and accepted by the semantic check", result, plan_result)
        elif plan_result.status == "infeasible" and infeasible_left > 0 and run.chat.available:
            infeasible_left -= 1
            new_text = run.infeasible_correction(result, plan_result)
        else:
            outcome: Outcome = "infeasible" if plan_result.status == "infeasible" else "planner_failure"
            return run.finish(outcome, _why_infeasible(plan_result), result, plan_result)
        corrected = run.checked(new_text)
        if _same(corrected, result):
            if plan_result.ok:
                return run.finish("success", "plan verified; the semantic check repeated the STL", result, plan_result)
            return run.finish("infeasible", _why_infeasible(plan_result), result, plan_result)
        result = corrected
