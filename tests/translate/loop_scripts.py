"""What the loop tests share: the README task, a planner with test time limits, and a spying back end."""

from __future__ import annotations

from autotamp.llm import ChatRequest, ChatResponse, ScriptedBackend
from autotamp.planner import SolveOptions, plan

GOOD = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
INSTRUCTION = "Go to the kitchen, then to the bedroom, and never enter the living room."


def planner(scenario, formula):
    return plan(scenario, formula, SolveOptions(time_limit=20, diagnosis_time_limit=10))


class Spy:
    """Keeps every request the loop sends, answering from a script."""

    def __init__(self, answers):
        self.inner = ScriptedBackend(answers)
        self.requests: list[ChatRequest] = []
        self.kind, self.base_url, self.model = "scripted", None, "scripted"

    @property
    def asked(self) -> list[str]:
        """The last user message of every request."""
        return [request.last_user_message for request in self.requests]

    def complete(self, request: ChatRequest) -> ChatResponse:
        self.requests.append(request)
        return self.inner.complete(request)
