"""The ``scripted`` back end: answers from a list or a file, for tests, demos and hand-written runs."""

from __future__ import annotations

import json
import reprlib
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from autotamp import shape

from .chat import ChatRequest, ChatResponse, Usage
from .errors import LLMError, one_line

ANY_REQUEST = "*"
ScriptReply = str | Mapping[str, Any]
Script = Sequence[ScriptReply] | Mapping[str, ScriptReply | Sequence[ScriptReply]]

SCRIPT_SHAPE = (
    "a script is a list of answers, or a mapping from a text to find in the last user message "
    f"('{ANY_REQUEST}' matches any) to a list of answers; an answer is a string or "
    "{text, finish_reason, usage: {prompt_tokens, completion_tokens}} or {error: MESSAGE}"
)


@dataclass(frozen=True)
class ScriptedAnswer:
    """One scripted answer: a text to return, or an error message to raise as ``LLMError``."""

    text: str | None = None
    error: str | None = None
    finish_reason: str = "stop"
    usage: Usage = Usage()

    @classmethod
    def parse(cls, value: object, where: str) -> ScriptedAnswer:
        """One answer of a script: a string, or a mapping with ``text`` or ``error`` (shape checked)."""
        if isinstance(value, str):
            return cls(text=value)
        if isinstance(value, Mapping) and any(isinstance(value.get(key), str) for key in ("text", "error")):
            try:
                return cls._from_mapping(value, where)
            except shape.ShapeError as problem:
                raise LLMError(f"{problem}; {SCRIPT_SHAPE}") from None
        raise LLMError(f"{where}: {one_line(reprlib.repr(value), 60)} is not an answer; {SCRIPT_SHAPE}")

    @classmethod
    def _from_mapping(cls, value: Mapping[str, Any], where: str) -> ScriptedAnswer:
        shape.known_keys(shape.mapping(value, where), _ANSWER_KEYS, where)
        if "error" in value:
            if "text" in value:
                raise shape.ShapeError(where, "has both text and error; give one of them")
            return cls(error=shape.text(value["error"], f"{where}.error", empty=False))
        finish = shape.text(value.get("finish_reason", "stop"), f"{where}.finish_reason", empty=False)
        usage = value.get("usage") or {}
        try:
            tokens = shape.mapping(usage, f"{where}.usage")
            shape.known_keys(tokens, _USAGE_KEYS, f"{where}.usage")
            counts = [shape.whole(tokens.get(key, 0), f"{where}.usage.{key}") for key in _USAGE_KEYS]
        except shape.ShapeError as problem:
            raise LLMError(f"{problem}; 'usage' needs whole-number prompt_tokens and completion_tokens") from None
        return cls(text=value["text"], finish_reason=finish, usage=Usage(*counts))


_ANSWER_KEYS = ("text", "error", "finish_reason", "usage")
_USAGE_KEYS = ("prompt_tokens", "completion_tokens")


def _answers(value: object, where: str) -> deque[ScriptedAnswer]:
    items = value if isinstance(value, list | tuple) else [value]
    return deque(ScriptedAnswer.parse(item, f"{where}[{i}]") for i, item in enumerate(items))


class ScriptedBackend:
    """Answers requests from a script, in order; each answer is used once.

    With a list, the answers come in turn whatever is asked. With a mapping, each request takes the
    next answer of the first pattern that occurs in its last user message and still has answers.
    Running out, or a request no pattern matches, is an ``LLMError`` naming the script.
    """

    kind = "scripted"
    base_url = None

    def __init__(self, script: Script, *, name: str = "script", model: str = "scripted") -> None:
        self.name = name
        self._model = model
        if isinstance(script, Mapping):
            self._queues = {str(k): _answers(v, f"{name}[{k!r}]") for k, v in script.items()}
        elif isinstance(script, Sequence) and not isinstance(script, str):
            self._queues = {ANY_REQUEST: _answers(list(script), name)}
        else:
            raise LLMError(f"{name}: {SCRIPT_SHAPE}")
        self._used = 0

    @classmethod
    def from_file(cls, path: str | Path) -> ScriptedBackend:
        """A scripted back end from a JSON or YAML file (see ``SCRIPT_SHAPE``)."""
        path = Path(path).expanduser()
        try:
            content = path.read_text(encoding="utf-8")
        except OSError as exc:
            raise LLMError(f"cannot read the script {path}: {exc.strerror}; check the path after 'scripted:'") from None
        except UnicodeDecodeError:
            raise LLMError(f"{path}: not UTF-8 text; {SCRIPT_SHAPE}") from None
        try:
            script = json.loads(content) if path.suffix.lower() == ".json" else yaml.safe_load(content)
        except RecursionError:
            raise LLMError(f"{path}: nested too deeply to be a script; {SCRIPT_SHAPE}") from None
        except (ValueError, yaml.YAMLError) as exc:
            raise LLMError(
                f"{path}: not valid {path.suffix.lstrip('.').upper() or 'YAML'} ({one_line(str(exc), 120)})"
            ) from None
        return cls(script, name=str(path), model=path.stem)

    @property
    def model(self) -> str:
        return self._model

    @property
    def remaining(self) -> int:
        """How many answers are left."""
        return sum(len(q) for q in self._queues.values())

    def complete(self, request: ChatRequest) -> ChatResponse:
        answer = self._next_answer(request)
        self._used += 1
        if answer.error is not None:
            raise LLMError(answer.error)
        assert answer.text is not None
        return ChatResponse(answer.text, answer.usage, request.model, answer.finish_reason)

    def _next_answer(self, request: ChatRequest) -> ScriptedAnswer:
        asked = request.last_user_message
        matching = [p for p in self._queues if p == ANY_REQUEST or p in asked]
        for pattern in matching:
            if self._queues[pattern]:
                return self._queues[pattern].popleft()
        if matching:
            raise LLMError(
                f"scripted:{self.name}: the script ran out after {self._used} answers; "
                "add answers for this request to the script"
            )
        raise LLMError(
            f"scripted:{self.name}: no pattern matches the request (last user message "
            f"{one_line(asked, 80)!r}); add a pattern or '{ANY_REQUEST}' to the script"
        )
