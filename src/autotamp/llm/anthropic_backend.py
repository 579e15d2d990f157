"""The ``anthropic`` back end: Claude through the anthropic SDK (optional extra ``autotamp[anthropic]``)."""

from __future__ import annotations

from typing import Any

from .chat import ChatRequest, ChatResponse, Message, Usage
from .errors import LLMError
from .sdk import Malformed, SdkBackend, require

DEFAULT_MAX_TOKENS = 4096
_FINISH_REASONS = {"end_turn": "stop", "stop_sequence": "stop", "max_tokens": "length"}


class AnthropicBackend(SdkBackend):
    """Claude's Messages API. System messages become the system prompt.

    The Messages API of the anthropic SDK (2.x) takes no temperature or seed; those fields of the
    request still key the cache, and caching is what makes re-runs reproducible here.
    """

    kind = "anthropic"
    sdk_name = "anthropic"
    sdk_install = "pip install 'autotamp[anthropic]'"
    client_class = "Anthropic"
    answer_name = "Messages API answer"
    base_url_hint = "check that the base URL points to the Anthropic API (without /v1)"

    def _send(self, request: ChatRequest, messages: tuple[Message, ...], structured: bool, extra: dict[str, Any]) -> str:
        # ``extra`` is always empty: Claude takes no decoding constraint (constraint_fields is {}).
        if request.logprobs:
            raise LLMError(
                f"{self._label(request)}: Claude does not expose log-probabilities; "
                "use an OpenAI-compatible server (e.g. vLLM) for likelihood scoring"
            )
        params: dict[str, Any] = {
            "model": request.model,
            "max_tokens": request.max_tokens or DEFAULT_MAX_TOKENS,
            "messages": [{"role": m.role, "content": m.content} for m in messages if m.role != "system"],
        }
        system = "\n\n".join(m.content for m in messages if m.role == "system")
        if system:
            params["system"] = system
        if structured and request.response_format is not None:
            params["output_config"] = {
                "format": {"type": "json_schema", "schema": dict(request.response_format.schema)}
            }
        return self._client.messages.with_raw_response.create(**params).http_response.text

    def _parse(self, data: dict[str, Any], request: ChatRequest) -> ChatResponse:
        blocks = require(data, "content", list)
        if not all(isinstance(b, dict) for b in blocks):
            raise Malformed("'content' holds something other than blocks")
        text = "".join(b.get("text", "") for b in blocks if b.get("type") == "text")
        usage = data.get("usage") or {}
        stop_reason = data.get("stop_reason")
        return ChatResponse(
            text=text,
            usage=Usage(int(usage.get("input_tokens") or 0), int(usage.get("output_tokens") or 0)),
            model=str(data.get("model") or request.model),
            finish_reason=_FINISH_REASONS.get(stop_reason, stop_reason),
        )
