"""Recording every exchange with a model (for transcripts) and replaying a recording with no model."""

from __future__ import annotations

import json
from collections import defaultdict, deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Protocol

from autotamp.shape import ShapeError, entries, read_json

from .cache import write_atomically
from .chat import BackendWrapper, ChatBackend, ChatRequest, ChatResponse
from .codec import fingerprint, request_from_dict, request_to_dict, response_from_dict, response_to_dict
from .errors import LLMError, one_line
from .exchange_shape import check_exchange, recorded_list

EXCHANGES_FORMAT = "autotamp.llm.exchanges"
EXCHANGES_VERSION = 1
RECORDING_FIX = "pass a file written by Recorder.save or a run transcript"
"""The fix for a recording that cannot be replayed."""


@dataclass(frozen=True)
class Exchange:
    """One request and what came back: a response, or the one-line error it failed with."""

    kind: str
    base_url: str | None
    request: ChatRequest
    response: ChatResponse | None
    error: str | None = None

    def __post_init__(self) -> None:
        if (self.response is None) == (self.error is None):
            raise ValueError("an exchange holds either a response or an error")

    def to_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "base_url": self.base_url,
            "request": request_to_dict(self.request),
            "response": None if self.response is None else response_to_dict(self.response),
            "error": self.error,
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Exchange:
        response = data.get("response")
        return cls(
            kind=data["kind"],
            base_url=data.get("base_url"),
            request=request_from_dict(data["request"]),
            response=None if response is None else response_from_dict(response),
            error=data.get("error"),
        )


class ExchangeObserver(Protocol):
    """Told about every exchange, answered or failed (``Recorder``, ``UsageLedger``)."""

    def observe(self, exchange: Exchange) -> None: ...


class ObservedBackend(BackendWrapper):
    """Reports every exchange of the inner back end to the observers, cache hits included."""

    def __init__(self, inner: ChatBackend, observers: Sequence[ExchangeObserver]) -> None:
        super().__init__(inner)
        self.observers = tuple(observers)

    def complete(self, request: ChatRequest) -> ChatResponse:
        try:
            response = self.inner.complete(request)
        except LLMError as error:
            self._tell(Exchange(self.kind, self.base_url, request, None, str(error)))
            raise
        self._tell(Exchange(self.kind, self.base_url, request, response))
        return response

    def _tell(self, exchange: Exchange) -> None:
        for observer in self.observers:
            observer.observe(exchange)


def exchanges_to_json(exchanges: Iterable[Exchange]) -> dict[str, Any]:
    return {
        "format": EXCHANGES_FORMAT,
        "version": EXCHANGES_VERSION,
        "exchanges": [e.to_dict() for e in exchanges],
    }


def exchanges_from_json(data: object, where: str = "recording") -> tuple[Exchange, ...]:
    """Exchanges from a bare list, or from an object holding them under ``exchanges``, at any depth,
    their shape checked first (:mod:`autotamp.llm.exchange_shape`).

    A run transcript may embed a whole recording: ``{"exchanges": {"format": ..., "exchanges": [...]}}``.
    """
    try:
        items, at = recorded_list(data)
    except ShapeError as problem:
        raise LLMError(f"{where}: no list of exchanges found ({problem}); {RECORDING_FIX}") from None
    try:
        entries(items, at, check_exchange)
        return tuple(Exchange.from_dict(item) for item in items)
    except (ShapeError, KeyError, TypeError, ValueError) as exc:
        raise LLMError(f"{where}: an exchange is damaged ({one_line(str(exc), 160)}); record the run again") from None


class Recorder:
    """Keeps every exchange in order, for the run transcript and for exact replay."""

    def __init__(self) -> None:
        self._exchanges: list[Exchange] = []

    def observe(self, exchange: Exchange) -> None:
        self._exchanges.append(exchange)

    @property
    def exchanges(self) -> tuple[Exchange, ...]:
        return tuple(self._exchanges)

    def to_json(self) -> dict[str, Any]:
        return exchanges_to_json(self._exchanges)

    def save(self, path: str | Path) -> None:
        write_atomically(Path(path), json.dumps(self.to_json(), indent=2, ensure_ascii=False) + "\n")


def _replay_key(request: ChatRequest) -> str:
    """What a replay matches on: the whole request but its decoding constraint, which only steered
    the model that answered (the scenario and the --constrain choice determine it)."""
    return fingerprint(replace(request, constraint=None))


class ReplayBackend:
    """Answers exactly the recorded requests with the recorded answers (or errors), with no model.

    Identical requests (decoding constraints aside) get their recorded answers in the order they
    were recorded; any other request is an ``LLMError``. Replayed answers come back with
    ``cached=True``: they cost nothing.
    """

    kind = "replay"
    base_url = None

    def __init__(self, exchanges: Iterable[Exchange], *, name: str = "recording") -> None:
        self.name = name
        self._queues: dict[str, deque[Exchange]] = defaultdict(deque)
        self._served: dict[str, int] = defaultdict(int)
        models = []
        for exchange in exchanges:
            self._queues[_replay_key(exchange.request)].append(exchange)
            models.append(exchange.request.model)
        self._model = models[0] if models else "replay"

    @classmethod
    def from_file(cls, path: str | Path) -> ReplayBackend:
        """The back end of ``--model replay:FILE``: the recording (or run transcript) at ``path``."""
        path = Path(path).expanduser()
        try:
            data = read_json(path)
        except OSError as exc:
            raise LLMError(
                f"cannot read the recording {path}: {exc.strerror}; check the path after 'replay:'"
            ) from None
        except ShapeError as problem:
            raise LLMError(f"{path}: {problem}; {RECORDING_FIX}") from None
        return cls(exchanges_from_json(data, str(path)), name=str(path))

    @property
    def model(self) -> str:
        return self._model

    @property
    def remaining(self) -> int:
        return sum(len(q) for q in self._queues.values())

    def complete(self, request: ChatRequest) -> ChatResponse:
        key = _replay_key(request)
        queue = self._queues.get(key)
        if not queue:
            served = self._served[key]
            why = (
                f"it was recorded {served} time{'s' if served != 1 else ''} and is asked again"
                if served
                else f"it was not recorded (model {request.model!r}, last user message "
                f"{one_line(request.last_user_message, 60)!r})"
            )
            raise LLMError(
                f"replay of {self.name}: {why}; the prompt, instruction, scenario or settings differ from the "
                "recorded run"
            )
        exchange = queue.popleft()
        self._served[key] += 1
        if exchange.error is not None:
            raise LLMError(exchange.error)
        assert exchange.response is not None
        return replace(exchange.response, cached=True)
