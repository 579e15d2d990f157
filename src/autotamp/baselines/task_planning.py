"""Baselines: the language model writes the whole sequence of navigation steps (paper, IV-A).

``task-naive`` plans the sequence as written (each step an STL formula for the planner, in turn);
``task-feedback`` checks every step's feasibility and re-prompts with the first infeasible one,
at most :data:`MAX_FEEDBACK` times (single-agent, as in the paper).
"""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.baselines.common import (
    AnswerError,
    Chat,
    LLMMethod,
    SequenceOutcome,
    Step,
    json_answer,
    plan_sequence,
    plan_team_sequences,
    steps_from_json,
)
from autotamp.baselines.prompts import sequence_feedback, sequence_messages
from autotamp.llm import LLMError
from autotamp.methods import Attempt, Case, PlannerFn, Tools, failure_of_plan_result
from autotamp.world.model import Scenario

__all__ = ["MAX_FEEDBACK", "TaskFeedback", "TaskNaive"]

MAX_FEEDBACK = 5
"""Re-prompts with an infeasible step."""


def _plan_steps(
    world: Scenario, steps: list[Step], planner: PlannerFn
) -> SequenceOutcome:
    if world.is_multi_agent:
        return plan_team_sequences(world, steps, planner)
    return plan_sequence(
        world, [Step(s.region, s.avoid, s.stay) for s in steps], planner
    )


def _outline(steps: list[Step]) -> str:
    return "; ".join(step.describe() for step in steps)


def _why(outcome: SequenceOutcome) -> str:
    if outcome.result is None:
        return "no plan"
    return (
        str(outcome.result.diagnosis)
        if outcome.result.diagnosis is not None
        else outcome.result.message or outcome.result.status
    )


def _failed(
    outcome: SequenceOutcome, steps: list[Step], rounds: dict[str, int]
) -> Attempt:
    assert outcome.failed_step is not None and outcome.result is not None
    step = steps[outcome.failed_step]
    detail = f"step {outcome.failed_step + 1} ({step.describe()}): {_why(outcome)}"
    return Attempt(None, None, failure_of_plan_result(outcome.result), detail, rounds)


@dataclass(frozen=True)
class TaskNaive(LLMMethod):
    """The LLM writes the whole sub-task sequence once; each step is planned in turn."""

    name: str = "task-naive"
    title: str = "LLM task planning (naive)"

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        assert tools.backend is not None
        chat, question = Chat.opening(
            tools.backend, sequence_messages(world, case.instruction)
        )
        try:
            steps = steps_from_json(json_answer(chat.ask(question).text), world)
        except AnswerError as error:
            return Attempt(None, None, "syntax", f"unreadable step sequence: {error}")
        except LLMError as error:
            return Attempt(None, None, "llm_error", str(error))
        outcome = _plan_steps(world, steps, tools.planner)
        if outcome.plan is None:
            return _failed(outcome, steps, {})
        return Attempt(outcome.plan, None, None, _outline(steps))


@dataclass(frozen=True)
class TaskFeedback(LLMMethod):
    """The LLM writes the whole sequence; the first infeasible step is fed back, at most 5 times."""

    name: str = "task-feedback"
    title: str = "LLM task planning + feedback"
    single_agent_only: bool = True

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        assert tools.backend is not None
        chat, question = Chat.opening(
            tools.backend, sequence_messages(world, case.instruction)
        )
        attempt = Attempt(None, None, "syntax", "no step sequence")
        try:
            for round_ in range(MAX_FEEDBACK + 1):
                rounds = {"feedback": round_}
                try:
                    steps = steps_from_json(json_answer(chat.ask(question).text), world)
                except AnswerError as error:
                    attempt = Attempt(
                        None,
                        None,
                        "syntax",
                        f"unreadable step sequence: {error}",
                        rounds,
                    )
                    question = f'The answer could not be read: {error}. Reply with the JSON form {{"steps": [...]}}.'
                    continue
                outcome = _plan_steps(world, steps, tools.planner)
                if outcome.plan is not None:
                    return Attempt(outcome.plan, None, None, _outline(steps), rounds)
                attempt = _failed(outcome, steps, rounds)
                assert outcome.failed_step is not None
                question = sequence_feedback(
                    outcome.failed_step + 1,
                    steps[outcome.failed_step].describe(),
                    _why(outcome),
                )
        except LLMError as error:
            return Attempt(None, None, "llm_error", str(error))
        return attempt
