"""The chat interface every back end speaks: immutable requests and responses, and the protocol."""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, Protocol, runtime_checkable

if TYPE_CHECKING:  # the STL layer is imported where a constraint is built, not by every chat
    from autotamp.stl.grammar import GrammarScope

Role = Literal["system", "user", "assistant"]
ConstraintMode = Literal["grammar", "schema"]
CONSTRAINT_MODES: tuple[ConstraintMode, ...] = ("grammar", "schema")
ROLES: tuple[Role, ...] = ("system", "user", "assistant")
MAX_TOP_LOGPROBS = 20


@dataclass(frozen=True)
class Message:
    """One chat message."""

    role: Role
    content: str

    def __post_init__(self) -> None:
        if self.role not in ROLES:
            raise ValueError(f"message role {self.role!r} is not one of {', '.join(ROLES)}")
        if not isinstance(self.content, str):
            raise TypeError(f"message content must be a string, not {type(self.content).__name__}")


@dataclass(frozen=True)
class JsonSchema:
    """A JSON schema the answer must follow (OpenAI ``response_format`` of type ``json_schema``)."""

    name: str
    schema: Mapping[str, Any] = field(hash=False)
    strict: bool = True

    def __post_init__(self) -> None:
        try:
            detached = json.loads(json.dumps(self.schema, sort_keys=True, allow_nan=False))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"JSON schema {self.name!r} is not plain JSON: {exc}") from None
        if not isinstance(detached, dict):
            raise ValueError(f"JSON schema {self.name!r} must be a JSON object")
        object.__setattr__(self, "schema", detached)


@dataclass(frozen=True)
class Constraint:
    """What the decoder may produce: a GBNF ``grammar``, or a JSON ``schema`` (as canonical JSON text).

    A back end sends it in its server's own request field (see ``docs/llm.md``); it is part of
    the request, so it keys the cache.
    """

    mode: ConstraintMode
    text: str
    max_tokens: int | None = None
    """The most tokens an answer under it takes (its longest string's characters); None: no bound.
    A back end whose decoder stops at a default limit raises that limit to this one."""

    def __post_init__(self) -> None:
        if self.mode not in CONSTRAINT_MODES:
            raise ValueError(f"constraint mode {self.mode!r} is not one of {', '.join(CONSTRAINT_MODES)}")
        if self.max_tokens is not None and (not isinstance(self.max_tokens, int) or self.max_tokens < 1):
            raise ValueError(f"a constraint's max_tokens must be a whole number >= 1, not {self.max_tokens!r}")
        if self.mode == "schema":
            try:
                schema = json.loads(self.text)
            except ValueError as exc:
                raise ValueError(f"a schema constraint must be JSON text: {exc}") from None
            if not isinstance(schema, dict):
                raise ValueError("a schema constraint must be a JSON object")

    @property
    def schema(self) -> dict[str, Any]:
        """The JSON schema of a ``schema`` constraint."""
        if self.mode != "schema":
            raise ValueError("only a schema constraint has a JSON schema")
        return dict(json.loads(self.text))


@dataclass(frozen=True)
class ChatRequest:
    """Everything that determines an answer; two equal requests are the same question."""

    model: str
    messages: tuple[Message, ...]
    temperature: float = 0.0
    seed: int | None = 0
    max_tokens: int | None = None
    response_format: JsonSchema | None = None
    logprobs: bool = False
    top_logprobs: int | None = None
    constraint: Constraint | None = None
    """How the answer's decoding is constrained (None: free text)."""
    stl_scope: GrammarScope | None = field(default=None, compare=False)
    """The answer is an STL formula over this scope: a hint, not part of the question (it is never
    stored or sent); a constraining back end turns it into a :attr:`constraint`."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "messages", tuple(self.messages))
        if self.constraint is not None and self.response_format is not None:
            raise ValueError("a chat request takes a response_format or a constraint, not both")
        if not self.model:
            raise ValueError("a chat request needs a model name")
        if not self.messages:
            raise ValueError("a chat request needs at least one message")
        if not all(isinstance(m, Message) for m in self.messages):
            raise TypeError("chat request messages must be Message values")
        if not (math.isfinite(self.temperature) and self.temperature >= 0):
            raise ValueError(f"temperature must be a finite number >= 0, not {self.temperature}")
        if self.max_tokens is not None and self.max_tokens < 1:
            raise ValueError(f"max_tokens must be at least 1, not {self.max_tokens}")
        if self.top_logprobs is not None:
            if not self.logprobs:
                raise ValueError("top_logprobs needs logprobs=True")
            if not 0 <= self.top_logprobs <= MAX_TOP_LOGPROBS:
                raise ValueError(f"top_logprobs must be in 0..{MAX_TOP_LOGPROBS}, not {self.top_logprobs}")

    @property
    def last_user_message(self) -> str:
        """The content of the last user message ('' when there is none)."""
        return next((m.content for m in reversed(self.messages) if m.role == "user"), "")


@dataclass(frozen=True)
class Usage:
    """Token counts of one answer (or a sum of answers)."""

    prompt_tokens: int = 0
    completion_tokens: int = 0

    @property
    def total_tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def __add__(self, other: Usage) -> Usage:
        return Usage(self.prompt_tokens + other.prompt_tokens, self.completion_tokens + other.completion_tokens)


@dataclass(frozen=True)
class TokenLogprob:
    """A generated token, its log-probability and (when asked) the most likely alternatives."""

    token: str
    logprob: float
    top: tuple[TokenLogprob, ...] = ()


@dataclass(frozen=True)
class ChatResponse:
    """One answer. ``cached`` marks answers served without asking a model (cache or replay)."""

    text: str
    usage: Usage = Usage()
    model: str = ""
    finish_reason: str | None = "stop"
    logprobs: tuple[TokenLogprob, ...] | None = None
    cached: bool = False
    latency_s: float = 0.0


@runtime_checkable
class ChatBackend(Protocol):
    """Anything that answers chat requests.

    ``kind`` names the back end ("openai", "anthropic", "scripted", "replay"), ``base_url`` the server
    (None when there is none) and ``model`` the model to put in requests made for it.
    """

    @property
    def kind(self) -> str: ...

    @property
    def base_url(self) -> str | None: ...

    @property
    def model(self) -> str: ...

    def complete(self, request: ChatRequest) -> ChatResponse: ...


def describe(kind: str, model: str, base_url: str | None) -> str:
    """How errors and summaries name a model: ``openai:gpt-4o at https://api.openai.com/v1``."""
    return f"{kind}:{model}" + (f" at {base_url}" if base_url else "")


def conversation(*turns: tuple[Role, str] | Message) -> tuple[Message, ...]:
    """Messages from ``(role, content)`` pairs: ``conversation(("system", s), ("user", u))``."""
    return tuple(t if isinstance(t, Message) else Message(*t) for t in turns)


class BackendWrapper:
    """Base of back ends that add behaviour around another one; names pass through unchanged."""

    def __init__(self, inner: ChatBackend) -> None:
        self.inner = inner

    @property
    def kind(self) -> str:
        return self.inner.kind

    @property
    def base_url(self) -> str | None:
        return self.inner.base_url

    @property
    def model(self) -> str:
        return self.inner.model

    def complete(self, request: ChatRequest) -> ChatResponse:  # pragma: no cover - overridden
        return self.inner.complete(request)


def schema_instruction(schema: JsonSchema) -> str:
    """The text that asks for ``schema`` in words, for servers that cannot enforce it."""
    return "Reply with a single JSON object and nothing else. It must conform to this JSON schema:\n" + json.dumps(
        schema.schema, sort_keys=True
    )


def with_system_text(messages: Sequence[Message], text: str) -> tuple[Message, ...]:
    """``messages`` with ``text`` appended to the first system message (or a new one put first)."""
    for i, message in enumerate(messages):
        if message.role == "system":
            merged = Message("system", f"{message.content}\n\n{text}")
            return (*messages[:i], merged, *messages[i + 1 :])
    return (Message("system", text), *messages)
