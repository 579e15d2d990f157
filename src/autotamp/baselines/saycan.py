"""Baseline: SayCan (Ahn et al., 2022) with the project's planner as the affordance (paper, IV-A).

The plan is built one navigation step at a time.  At each step the model scores the skills
(``go to R`` for every region that is not an obstacle, and ``done``) and the top
:data:`TOP_K` candidates are tried in order of likelihood x feasibility, where feasibility is 1
when the planner finds a plan for the step from the robot's current position and 0 otherwise;
feasibility is 0 or 1, so the first feasible candidate in likelihood order wins.

Likelihood, two ways (see docs/dataset.md):

* **log-probabilities** where the back end returns them: the multiple-choice prompt is asked
  once with ``logprobs``; the probability of each option is that of its letter as the first
  answer token, and the K most likely letters are the candidates;
* **multiple-choice fallback** otherwise: the model names its best option; when that is not
  feasible it is struck from the list and the model is asked again, up to K times, which ranks
  the candidates by elimination.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

from autotamp.baselines.common import Chat, LLMMethod, Step, join, plan_leg, step_stl
from autotamp.baselines.prompts import (
    choice_messages,
    choice_options,
    listed_options,
    option_label,
)
from autotamp.llm import ChatResponse, LLMError
from autotamp.methods import Attempt, Case, PlannerFn, Tools, failure_of_plan_result
from autotamp.planner import PlanResult
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.model import Scenario

__all__ = ["MAX_STEPS", "TOP_K", "SayCan", "letter_probabilities"]

TOP_K = 5
MAX_STEPS = 10
"""Steps after which SayCan stops (a task of the dataset needs at most seven)."""
DONE = "done"


def letter_probabilities(
    response: ChatResponse, options: tuple[str, ...]
) -> dict[str, float] | None:
    """Option -> probability from the first answer token's top log-probabilities (None without them)."""
    if not response.logprobs:
        return None
    first = response.logprobs[0]
    letters = {option_label(i): option for i, option in enumerate(options)}
    scores: dict[str, float] = {}
    for candidate in (first, *first.top):
        option = letters.get(candidate.token.strip().rstrip(").").upper())
        if option is not None and option not in scores:
            scores[option] = math.exp(candidate.logprob)
    return scores


def _chosen(text: str, options: tuple[str, ...]) -> str | None:
    """The option whose letter opens the answer (None when there is none)."""
    letter = text.strip().lstrip("(").upper()[:1]
    for i, option in enumerate(options):
        if option_label(i) == letter:
            return option
    return None


@dataclass
class _Position:
    """Where the robot is after the steps chosen so far."""

    world: Scenario
    pieces: list[Trajectory]

    @property
    def point(self) -> tuple[float, ...]:
        return self.pieces[-1].points[-1] if self.pieces else self.world.agents[0].start

    def attempt(self, option: str, planner: PlannerFn) -> PlanResult:
        spec = "true" if option == DONE else step_stl(Step(option))
        return plan_leg(self.world, self.point, spec, planner, goal=option == DONE)


@dataclass(frozen=True)
class SayCan(LLMMethod):
    """SayCan: next step = argmax over the top-5 skills of LM likelihood x planner feasibility."""

    name: str = "saycan"
    title: str = "SayCan (LLM likelihood x feasibility)"
    single_agent_only: bool = True

    def run(self, case: Case, world: Scenario, tools: Tools) -> Attempt:
        assert tools.backend is not None
        position = _Position(world, [])
        done: list[str] = []
        rounds = {"steps": 0, "rejected": 0}
        try:
            for _ in range(MAX_STEPS + 1):
                result, option = self._next(case, position, tuple(done), tools, rounds)
                if result is None or result.plan is None:
                    failure = (
                        failure_of_plan_result(result)
                        if result is not None
                        else "infeasible"
                    )
                    return Attempt(
                        None,
                        None,
                        failure,
                        f"no feasible next step after {', '.join(done) or 'the start'}",
                        rounds,
                    )
                position.pieces.append(result.plan[world.agents[0].name])
                if option == DONE:
                    trajectory = join(world.agents[0].name, position.pieces)
                    return Attempt(
                        Plan((trajectory,)),
                        None,
                        None,
                        "; ".join(f"go to {d}" for d in done) or "no steps",
                        rounds,
                    )
                done.append(option)
                rounds["steps"] += 1
        except LLMError as error:
            return Attempt(None, None, "llm_error", str(error), rounds)
        return Attempt(
            None, None, "semantic", f"no 'done' within {MAX_STEPS} steps", rounds
        )

    def _next(
        self,
        case: Case,
        position: _Position,
        done: tuple[str, ...],
        tools: Tools,
        rounds: dict[str, int],
    ) -> tuple[PlanResult | None, str]:
        """The first feasible of the top-K candidates and its planner result (None, '' when none is)."""
        last: PlanResult | None = None
        for option in self._candidates(case, position.world, done, tools):
            result = position.attempt(option, tools.planner)
            if result.ok:
                return result, option
            rounds["rejected"] += 1
            last = result
        return last, ""

    def _candidates(
        self, case: Case, world: Scenario, done: tuple[str, ...], tools: Tools
    ) -> Iterator[str]:
        assert tools.backend is not None
        options = choice_options(world)
        chat, question = Chat.opening(
            tools.backend, choice_messages(world, case.instruction, done)
        )
        response = chat.ask(question, logprobs=True)
        probabilities = letter_probabilities(response, options)
        if probabilities is not None:
            yield from sorted(probabilities, key=lambda o: -probabilities[o])[:TOP_K]
            return
        remaining = list(options)
        for _ in range(TOP_K):
            choice = _chosen(response.text, tuple(remaining))
            if choice is None:
                return
            yield choice
            remaining.remove(choice)
            if not remaining:
                return
            response = chat.ask(
                f"That option cannot be carried out now. Choose again among:\n{listed_options(remaining)}\nNext step:"
            )
