"""What the SDK-based back ends share: client set-up, error translation, structured-output fallback."""

from __future__ import annotations

import importlib
import json
import logging
import time
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import replace
from types import ModuleType
from typing import Any, ClassVar

from .chat import ChatRequest, ChatResponse, Constraint, Message, describe, schema_instruction, with_system_text
from .config import BASE_URL_ENVS, KEY_ENVS
from .errors import LLMError, Secret, TransientLLMError, one_line, redact
from .retry import retry_after_seconds

logger = logging.getLogger(__name__)

DEFAULT_TIMEOUT_S = 120.0
# Statuses with which servers refuse a response_format they do not support (vLLM and others use 422).
REJECTION_STATUSES = frozenset({400, 422})

TIMEOUT_HINT = "raise the time-out or check that the server is not overloaded"
CONNECTION_HINT = "check that the server is running and that the base URL is right"
RATE_LIMIT_HINT = "wait and retry later, or lower the request rate"
SERVER_HINT = "check the server or retry later"


class Malformed(Exception):
    """Raised by answer parsers: the answer lacks something a chat answer must have."""


def require(data: Any, key: str, kind: type) -> Any:
    """``data[key]`` if ``data`` is an object holding a ``kind`` there, else ``Malformed``."""
    if not isinstance(data, dict):
        raise Malformed(f"expected an object around {key!r}")
    if key not in data:
        raise Malformed(f"no {key!r}")
    if not isinstance(data[key], kind):
        raise Malformed(f"{key!r} is not a{'n' if kind.__name__[0] in 'aeiou' else ''} {kind.__name__}")
    return data[key]


def import_sdk(name: str, install: str) -> ModuleType:
    """The SDK module ``name``, or an ``LLMError`` saying how to install it."""
    try:
        return importlib.import_module(name)
    except ImportError:
        raise LLMError(f"the {name} back end needs the {name} package; install it with: {install}") from None


def server_param(body: object) -> str | None:
    """The request field an OpenAI-style error names: ``{"error": {"param": ...}}`` or the inner object."""
    error = body.get("error", body) if isinstance(body, dict) else None
    param = error.get("param") if isinstance(error, dict) else None
    return param if isinstance(param, str) else None


def server_message(body: object, text: str) -> str:
    """The human part of an error answer: OpenAI, Anthropic, FastAPI and bare-text shapes."""
    if isinstance(body, dict):
        error = body.get("error")
        if isinstance(error, dict) and error.get("message"):
            return str(error["message"])
        for key in ("message", "detail", "error"):
            if body.get(key):
                value = body[key]
                return value if isinstance(value, str) else json.dumps(value)
    return text


class SdkBackend(ABC):
    """A back end that talks to a hosted or local server through a vendor SDK.

    The SDK's own retries are switched off (``RetryingBackend`` does ours). A JSON schema is sent as
    structured output until the server rejects it once; from then on this back end asks for the
    schema in words instead. Likewise a request option in ``droppable_options`` that the server
    refuses by name is adjusted from then on (``refused_options``), with a warning.  A decoding
    ``constraint`` goes in the fields :meth:`constraint_fields` names; when the server refuses them
    (HTTP 400/422 naming one of them, or naming none) and the plain request goes through, this back
    end warns once and sends plain requests from then on (``constraint_refused``).
    """

    kind: ClassVar[str]
    sdk_name: ClassVar[str]
    sdk_install: ClassVar[str]
    client_class: ClassVar[str]
    answer_name: ClassVar[str]
    base_url_hint: ClassVar[str]
    droppable_options: ClassVar[Mapping[str, str]] = {}  # option -> what is sent instead, in words

    def __init__(self, model: str, *, base_url: str, api_key: Secret, timeout_s: float = DEFAULT_TIMEOUT_S) -> None:
        sdk = import_sdk(self.sdk_name, self.sdk_install)
        self._model = model
        self._base_url = base_url
        self._key = api_key
        self.timeout_s = timeout_s
        self._status_error = sdk.APIStatusError
        self._timeout_error = sdk.APITimeoutError
        self._connection_error = sdk.APIConnectionError
        self._client = getattr(sdk, self.client_class)(
            api_key=api_key.reveal(), base_url=base_url, timeout=timeout_s, max_retries=0
        )
        self.structured_output: bool | None = None  # unknown until the server accepts or rejects it
        self.refused_options: frozenset[str] = frozenset()
        self.constraint_refused = False

    @property
    def base_url(self) -> str:
        return self._base_url

    @property
    def model(self) -> str:
        return self._model

    def complete(self, request: ChatRequest) -> ChatResponse:
        while True:
            try:
                return self._complete_with_constraint(request)
            except LLMError as error:
                if not self._learn_refused_option(error, request):
                    raise

    def constraint_fields(self, constraint: Constraint) -> dict[str, Any]:
        """The request fields that carry ``constraint`` to this server (none: it cannot take one)."""
        return {}

    def _complete_with_constraint(self, request: ChatRequest) -> ChatResponse:
        constraint = request.constraint
        fields = {} if constraint is None or self.constraint_refused else self.constraint_fields(constraint)
        if not fields:
            return self._complete_with_format(request, {})
        try:
            return self._complete_with_format(request, fields)
        except LLMError as error:
            if error.status not in REJECTION_STATUSES or error.param not in (None, *fields):
                raise
            refusal = error
        response = self._complete_with_format(request, {})
        self.constraint_refused = True
        label = self._label(request)
        logger.warning(
            "%s refuses the %s constraint (sent in %s: %s); sending plain requests from now on",
            label, constraint.mode if constraint else "", ", ".join(fields), str(refusal).removeprefix(f"{label}: "),
        )
        return response

    def _complete_with_format(self, request: ChatRequest, extra: dict[str, Any]) -> ChatResponse:
        if request.response_format is None or self.structured_output is False:
            return self._complete_once(request, structured=False, extra=extra)
        try:
            response = self._complete_once(request, structured=True, extra=extra)
        except LLMError as error:
            if error.status not in REJECTION_STATUSES or error.param not in (None, "response_format"):
                raise
            label = self._label(request)
            logger.info("%s: structured output refused (%s); asking for the JSON schema in words", label, error)
            response = self._complete_once(request, structured=False, extra=extra)
            self.structured_output = False
            return response
        self.structured_output = True
        return response

    def _learn_refused_option(self, error: LLMError, request: ChatRequest) -> bool:
        """Whether ``error`` refuses an option this back end can do without (now remembered)."""
        option = error.param
        if error.status not in REJECTION_STATUSES or option not in self.droppable_options:
            return False
        if option in self.refused_options:
            return False
        self.refused_options |= {option}
        logger.warning("%s refuses %r; %s from now on", self._label(request), option, self.droppable_options[option])
        return True

    @abstractmethod
    def _send(self, request: ChatRequest, messages: tuple[Message, ...], structured: bool, extra: dict[str, Any]) -> str:
        """Send the request through the SDK, with the ``extra`` body fields; return the raw body of the answer."""

    @abstractmethod
    def _parse(self, data: dict[str, Any], request: ChatRequest) -> ChatResponse:
        """Read a decoded answer; raise ``Malformed`` when it is not one."""

    def _label(self, request: ChatRequest) -> str:
        return describe(self.kind, request.model, self._base_url)

    def _clean(self, text: str, limit: int = 200) -> str:
        return redact(one_line(text, limit), [self._key])

    def _complete_once(self, request: ChatRequest, *, structured: bool, extra: dict[str, Any]) -> ChatResponse:
        fmt = request.response_format
        messages = request.messages
        if fmt is not None and not structured:
            messages = with_system_text(messages, schema_instruction(fmt))
        started = time.perf_counter()
        try:
            body = self._send(request, messages, structured, extra)
        except (self._status_error, self._connection_error) as exc:
            raise self._translate(exc, request) from None
        latency_s = time.perf_counter() - started
        label = self._label(request)
        try:
            data = json.loads(body)
        except ValueError:
            raise LLMError(
                f"{label}: the answer is not JSON ({self._clean(body, 60)!r}); {self.base_url_hint}"
            ) from None
        try:
            response = self._parse(data, request)
        except Malformed as exc:
            raise LLMError(f"{label}: the answer is not a {self.answer_name} ({exc}); {self.base_url_hint}") from None
        return replace(response, latency_s=latency_s)

    def _translate(self, exc: Exception, request: ChatRequest) -> LLMError:
        label = self._label(request)
        if isinstance(exc, self._timeout_error):
            return TransientLLMError(label, f"timed out ({self.timeout_s:g} s)", TIMEOUT_HINT)
        if not isinstance(exc, self._status_error):
            return TransientLLMError(label, "connection failed", CONNECTION_HINT)
        status, response = exc.status_code, exc.response
        if status == 429:
            wait = retry_after_seconds(response.headers)
            return TransientLLMError(label, "HTTP 429 (rate limited)", RATE_LIMIT_HINT, status=status, retry_after=wait)
        if status >= 500:
            return TransientLLMError(label, f"HTTP {status}", SERVER_HINT, status=status)
        detail = self._clean(server_message(exc.body, response.text))
        said = f": {detail}" if detail else ""
        hint = self._status_hint(status)
        return LLMError(f"{label}: HTTP {status}{said}; {hint}", status=status, param=server_param(exc.body))

    def _status_hint(self, status: int) -> str:
        if status in (401, 403):
            return (
                f"check the API key ({KEY_ENVS[self.kind]} or api_key under [{self.kind}] in the config file); "
                f"a key goes only to its own base URL ({BASE_URL_ENVS[self.kind]} or base_url beside it)"
            )
        if status == 404:
            return "check the model name and the base URL"
        if status in REJECTION_STATUSES:
            return "the server rejected the request; check the model and its options"
        return "see the server's message"
