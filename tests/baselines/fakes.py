"""Test doubles for the baselines: a model answering from a function, a planner that refuses some specs."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from autotamp.llm import ChatRequest, ChatResponse, TokenLogprob, Usage
from autotamp.planner import PlanResult


@dataclass
class FunctionBackend:
    """Answers each request with ``answer(request)``; keeps every request it saw."""

    answer: Callable[[ChatRequest], ChatResponse]
    seen: list[ChatRequest] = field(default_factory=list)
    kind: str = "scripted"
    base_url: str | None = None
    model: str = "fake"

    def complete(self, request: ChatRequest) -> ChatResponse:
        self.seen.append(request)
        return self.answer(request)


def letters(*ranked: tuple[str, float]) -> ChatResponse:
    """An answer whose first token is the first letter, with the others as top alternatives."""
    top = tuple(TokenLogprob(letter, logprob) for letter, logprob in ranked)
    return ChatResponse(
        ranked[0][0],
        Usage(10, 1),
        "fake",
        logprobs=(TokenLogprob(ranked[0][0], ranked[0][1], top),),
    )


def refusing(planner, word: str):
    """``planner``, except that specs mentioning ``word`` are declared infeasible."""

    def plan(scenario, spec):
        if word in str(spec):
            return PlanResult(
                "infeasible", f"{word} is out of reach", scenario.name, str(spec)
            )
        return planner(scenario, spec)

    return plan
