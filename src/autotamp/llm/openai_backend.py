"""The ``openai`` back end: any server speaking OpenAI chat completions (OpenAI, vLLM, Ollama, ...)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

from .chat import ChatRequest, ChatResponse, Message, TokenLogprob, Usage
from .errors import LLMError
from .sdk import Malformed, SdkBackend, require


class OpenAIBackend(SdkBackend):
    """Chat completions through the openai SDK; ``base_url`` picks the server."""

    kind = "openai"
    sdk_name = "openai"
    sdk_install = "pip install openai"
    client_class = "OpenAI"
    answer_name = "chat completion"
    base_url_hint = "check that the base URL points to the API itself (OpenAI-compatible servers end in /v1)"
    # What OpenAI's reasoning models (o-series, gpt-5) refuse, and how we ask instead.
    droppable_options: ClassVar[Mapping[str, str]] = {
        "temperature": "sending no temperature, so the model samples at its default (cache answers to repeat them)",
        "seed": "sending no seed",
        "max_tokens": "sending the limit as max_completion_tokens",
    }

    def _send(self, request: ChatRequest, messages: tuple[Message, ...], structured: bool) -> str:
        refused = self.refused_options
        params: dict[str, Any] = {
            "model": request.model,
            "messages": [{"role": m.role, "content": m.content} for m in messages],
        }
        if "temperature" not in refused:
            params["temperature"] = request.temperature
        if request.seed is not None and "seed" not in refused:
            params["seed"] = request.seed
        if request.max_tokens is not None:
            params["max_completion_tokens" if "max_tokens" in refused else "max_tokens"] = request.max_tokens
        if structured and request.response_format is not None:
            fmt = request.response_format
            params["response_format"] = {
                "type": "json_schema",
                "json_schema": {"name": fmt.name, "schema": dict(fmt.schema), "strict": fmt.strict},
            }
        if request.logprobs:
            params["logprobs"] = True
            if request.top_logprobs is not None:
                params["top_logprobs"] = request.top_logprobs
        return self._client.chat.completions.with_raw_response.create(**params).http_response.text

    def _parse(self, data: dict[str, Any], request: ChatRequest) -> ChatResponse:
        choices = require(data, "choices", list)
        if not choices:
            raise Malformed("'choices' is empty")
        choice = choices[0]
        message = require(choice, "message", dict)
        text = _content_text(message.get("content"))
        finish_reason = choice.get("finish_reason")
        if text is None:
            refusal = message.get("refusal")
            why = f"it refused: {self._clean(str(refusal))}" if refusal else f"finish reason {finish_reason!r}"
            raise LLMError(
                f"{self._label(request)}: the model answered with no text ({why}); rephrase or try another model"
            )
        usage = data.get("usage") or {}
        return ChatResponse(
            text=text,
            usage=Usage(int(usage.get("prompt_tokens") or 0), int(usage.get("completion_tokens") or 0)),
            model=str(data.get("model") or request.model),
            finish_reason=finish_reason,
            logprobs=_logprobs(choice.get("logprobs")),
        )


def _content_text(content: object) -> str | None:
    """Message content as text: a string, or the text parts of a list of content parts."""
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return "".join(p.get("text", "") for p in content if isinstance(p, dict) and p.get("type") == "text")
    if content is None:
        return None
    raise Malformed("'content' is neither text nor a list of parts")


def _logprobs(data: object) -> tuple[TokenLogprob, ...] | None:
    if not isinstance(data, dict) or data.get("content") is None:
        return None
    return tuple(
        TokenLogprob(
            item["token"],
            float(item["logprob"]),
            tuple(TokenLogprob(t["token"], float(t["logprob"])) for t in item.get("top_logprobs") or ()),
        )
        for item in require(data, "content", list)
    )
