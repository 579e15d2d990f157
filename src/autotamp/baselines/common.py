"""What the LLM baselines share: reading JSON answers, the chat, and planning a sequence of steps.

A task-planning baseline turns an instruction into navigation steps (``go to R``, optionally
avoiding regions or staying a while); each step becomes a small STL formula that the project's
planner solves from where the previous step ended, and the pieces are joined into one plan.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from autotamp.llm import ChatBackend, ChatRequest, ChatResponse, Message
from autotamp.methods import PlannerFn, Tools
from autotamp.planner import PlanResult
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.model import Scenario

__all__ = [
    "AnswerError",
    "Chat",
    "SequenceOutcome",
    "Step",
    "join",
    "json_answer",
    "plan_leg",
    "plan_sequence",
    "plan_team_sequences",
    "solo",
    "step_stl",
    "steps_from_json",
]


@dataclass(frozen=True)
class LLMMethod:
    """What every method that talks to a model shares: it needs one, and with one it can always run."""

    name: str = ""
    title: str = ""
    needs_llm: bool = True
    single_agent_only: bool = False

    def unavailable(self, tools: Tools) -> str | None:
        return None


class AnswerError(ValueError):
    """A model's answer that does not have the shape the prompt asked for."""


def json_answer(text: str) -> dict[str, Any]:
    """The first JSON object in a model's answer (prose and code fences around it are ignored)."""
    decoder = json.JSONDecoder()
    for start in (i for i, char in enumerate(text) if char == "{"):
        try:
            value, _ = decoder.raw_decode(text, start)
        except ValueError:
            continue
        if isinstance(value, dict):
            return value
    raise AnswerError("the answer holds no JSON object")


@dataclass
class Chat:
    """A running conversation with the model."""

    backend: ChatBackend
    messages: list[Message] = field(default_factory=list)

    @classmethod
    def opening(
        cls, backend: ChatBackend, prompt: Sequence[Message]
    ) -> tuple[Chat, str]:
        """A chat holding ``prompt`` but its last (user) message, and that message's text to ask."""
        return cls(backend, list(prompt[:-1])), prompt[-1].content

    def ask(self, content: str, *, logprobs: bool = False) -> ChatResponse:
        self.messages.append(Message("user", content))
        request = ChatRequest(
            self.backend.model,
            tuple(self.messages),
            logprobs=logprobs,
            top_logprobs=20 if logprobs else None,
        )
        response = self.backend.complete(request)
        self.messages.append(Message("assistant", response.text))
        return response


# -- navigation steps ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Step:
    """One navigation sub-task: go to ``region`` (and stay ``stay`` seconds), never touching ``avoid``."""

    region: str
    avoid: tuple[str, ...] = ()
    stay: float = 0.0
    agent: str | None = None

    def describe(self) -> str:
        text = f"go to {self.region}"
        if self.stay > 0:
            text += f" and stay {self.stay:g} s"
        if self.avoid:
            text += f" avoiding {', '.join(self.avoid)}"
        return text if self.agent is None else f"{self.agent}: {text}"


def steps_from_json(answer: Mapping[str, Any], world: Scenario) -> list[Step]:
    """Steps from ``{"steps": [{"go_to": R, "avoid": [...], "stay": s, "agent": a}, ...]}``.

    Region and agent names are checked against the scenario (AnswerError names the bad one).
    """
    raw = answer.get("steps")
    if not isinstance(raw, list) or not raw:
        raise AnswerError('the answer has no non-empty "steps" list')
    steps = []
    for number, entry in enumerate(raw, 1):
        if not isinstance(entry, Mapping) or not isinstance(entry.get("go_to"), str):
            raise AnswerError(f'step {number} has no "go_to" region')
        try:
            region = world.region(entry["go_to"]).name
            avoid = tuple(world.region(str(r)).name for r in entry.get("avoid") or ())
            agent = (
                world.agent(str(entry["agent"])).name
                if entry.get("agent") is not None
                else None
            )
            stay = float(entry.get("stay") or 0.0)
        except (KeyError, TypeError, ValueError) as problem:
            raise AnswerError(
                f"step {number}: {str(problem).strip(chr(34) + chr(39))}"
            ) from None
        steps.append(Step(region, avoid, max(stay, 0.0), agent))
    return steps


def step_stl(step: Step) -> str:
    """The STL of one step, in the project's syntax.

    A step that stays ends inside its region (``F G enter``); :func:`plan_sequence` then waits there
    ``stay`` seconds, since a plan that ends early is only *held* at its end, which the next step
    would cut short.
    """
    reach = (
        f"F[0,inf] G[0,inf] enter({step.region})"
        if step.stay > 0
        else f"F[0,inf] enter({step.region})"
    )
    return " & ".join([reach, *(f"G[0,inf] not_enter({r})" for r in step.avoid)])


def solo(world: Scenario, agent: str) -> Scenario:
    """``world`` with only ``agent`` in it (others are planned separately)."""
    return replace(world, agents=(world.agent(agent),))


@dataclass(frozen=True)
class SequenceOutcome:
    """A planned sequence: the joined plan, or the first step that failed and the planner's answer."""

    plan: Plan | None
    failed_step: int | None = None
    result: PlanResult | None = None
    pieces: tuple[Trajectory, ...] = ()


def plan_leg(
    world: Scenario,
    position: Sequence[float],
    spec: str,
    planner: PlannerFn,
    goal: bool,
) -> PlanResult:
    """Plan ``spec`` for the world's single agent from ``position`` (keeping its hard goal when ``goal``).

    The time limit applies to the joined plan (the checker judges it), not to each leg.
    """
    (agent,) = world.agents
    here = replace(agent, start=tuple(position), goal=agent.goal if goal else None)
    return planner(replace(world, agents=(here,)).with_time_limit(None), spec)


def plan_sequence(
    world: Scenario, steps: Sequence[Step], planner: PlannerFn
) -> SequenceOutcome:
    """Plan ``steps`` of the world's single agent in turn, each from where the previous one ended.

    Only the last step keeps the agent's hard goal.
    """
    (agent,) = world.agents
    position: Sequence[float] = agent.start
    pieces: list[Trajectory] = []
    for index, step in enumerate(steps):
        result = plan_leg(
            world, position, step_stl(step), planner, goal=index == len(steps) - 1
        )
        if not result.ok or result.plan is None:
            return SequenceOutcome(None, index, result, tuple(pieces))
        pieces.append(_wait(result.plan[agent.name], step.stay))
        position = pieces[-1].points[-1]
    return SequenceOutcome(Plan((join(agent.name, pieces),)), None, None, tuple(pieces))


def plan_team_sequences(
    world: Scenario, steps: Sequence[Step], planner: PlannerFn
) -> SequenceOutcome:
    """Plan each agent's steps (``Step.agent``; None: the first agent) on its own, then run them together.

    An agent without steps stays at its start (or goes straight to its goal).  Clearance between
    agents is not planned: the checker finds the collisions, as the naive baseline deserves.
    """
    by_agent: dict[str, list[Step]] = {a.name: [] for a in world.agents}
    for step in steps:
        by_agent[step.agent or world.agents[0].name].append(step)
    trajectories = []
    for agent in world.agents:
        mine = by_agent[agent.name]
        if not mine:
            trajectories.append(Trajectory(agent.name, (0.0,), (agent.start,)))
            continue
        outcome = plan_sequence(solo(world, agent.name), mine, planner)
        if outcome.plan is None:
            failed = steps.index(mine[outcome.failed_step or 0])
            return SequenceOutcome(None, failed, outcome.result)
        trajectories.append(outcome.plan[agent.name])
    return SequenceOutcome(Plan(tuple(trajectories)))


def _wait(piece: Trajectory, seconds: float) -> Trajectory:
    """``piece`` followed by ``seconds`` of standing still at its end."""
    if seconds <= 0:
        return piece
    return Trajectory(
        piece.agent,
        (*piece.times, piece.end_time + seconds),
        (*piece.points, piece.points[-1]),
    )


def join(agent: str, pieces: Iterable[Trajectory]) -> Trajectory:
    """One trajectory from pieces planned one after another, each starting at time 0 where the last ended."""
    times: list[float] = []
    points: list[tuple[float, ...]] = []
    offset = 0.0
    for piece in pieces:
        for t, p in zip(piece.times, piece.points):
            when = offset + t
            if times and when <= times[-1]:
                continue  # the piece's first waypoint is where and when the previous piece ended
            times.append(when)
            points.append(p)
        offset = times[-1]
    return Trajectory(agent, tuple(times), tuple(points))
