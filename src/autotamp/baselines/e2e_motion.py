"""Baseline: the language model plans motion end to end, writing timed waypoints itself (paper, IV-A).

The exact verifier checks the waypoints against everything a plan must respect (speed, obstacles,
other robots, the workspace, start, goal, time limit; not the task, which the model alone
interprets) and its violations go back to the model, at most :data:`MAX_FEEDBACK` times.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from autotamp.baselines.common import AnswerError, Chat, LLMMethod, json_answer
from autotamp.baselines.prompts import waypoint_feedback, waypoint_messages
from autotamp.llm import LLMError
from autotamp.methods import Attempt, Case, Tools
from autotamp.trajectory import Plan, Trajectory
from autotamp.verify import verify_plan
from autotamp.world.model import Scenario

__all__ = ["MAX_FEEDBACK", "E2EMotion", "plan_from_answer"]

MAX_FEEDBACK = 5
"""Re-prompts with the verifier's violations (paper: at most 5)."""


def plan_from_answer(answer: Mapping[str, Any], world: Scenario) -> Plan:
    """The plan in ``{"agents": [{"name", "waypoints": [[t, x, y], ...]}]}``; AnswerError when malformed."""
    entries = answer.get("agents")
    if not isinstance(entries, list) or not entries:
        raise AnswerError('the answer has no non-empty "agents" list')
    trajectories = []
    for entry in entries:
        try:
            name = world.agent(str(entry["name"])).name
            trajectories.append(Trajectory.from_waypoints(name, entry["waypoints"]))
        except (KeyError, TypeError, ValueError, IndexError) as problem:
            raise AnswerError(
                f"bad waypoints: {str(problem).strip(chr(34) + chr(39))}"
            ) from None
    try:
        return Plan(tuple(trajectories))
    except ValueError as problem:
        raise AnswerError(str(problem)) from None


@dataclass(frozen=True)
class E2EMotion(LLMMethod):
    """The LLM writes the waypoints; the verifier's violations are fed back."""

    name: str = "e2e-motion"
    title: str = "LLM end-to-end motion planning"

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        assert tools.backend is not None
        chat, question = Chat.opening(
            tools.backend, waypoint_messages(world, case.instruction)
        )
        plan: Plan | None = None
        problem = ""
        try:
            for round_ in range(MAX_FEEDBACK + 1):
                try:
                    plan = plan_from_answer(json_answer(chat.ask(question).text), world)
                except AnswerError as error:
                    plan, problem = None, str(error)
                    question = waypoint_feedback(
                        [f"the answer could not be read: {error}"]
                    )
                    continue
                verdict = verify_plan(plan, world)
                if verdict.ok:
                    return Attempt(
                        plan,
                        None,
                        None,
                        "waypoints pass the verifier",
                        {"feedback": round_},
                    )
                question = waypoint_feedback([v.message for v in verdict.violations])
        except LLMError as error:
            return Attempt(None, None, "llm_error", str(error))
        if plan is None:
            return Attempt(
                None,
                None,
                "syntax",
                f"no readable waypoints: {problem}",
                {"feedback": MAX_FEEDBACK},
            )
        return Attempt(
            plan,
            None,
            None,
            "still violates after the last feedback",
            {"feedback": MAX_FEEDBACK},
        )
