"""The ``openai`` back end: any server speaking OpenAI chat completions (OpenAI, vLLM, Ollama, ...).

The ``llamacpp``, ``vllm`` and ``ollama`` kinds are the same protocol with each server's own field
for a decoding constraint (sent through the SDK's ``extra_body``):

| kind | grammar | schema |
| --- | --- | --- |
| ``llamacpp`` | ``grammar`` (GBNF) | ``json_schema`` |
| ``vllm`` | ``structured_outputs.grammar`` and, for vLLM before 0.12, ``guided_grammar`` | ``structured_outputs.json`` and ``guided_json`` |
| ``ollama`` | (none) | ``response_format`` (Ollama's ``/v1`` turns it into its ``format``) |
| ``openai`` | (none) | ``response_format`` |
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, ClassVar

from .chat import ChatRequest, ChatResponse, Constraint, Message, TokenLogprob, Usage
from .errors import LLMError
from .sdk import Malformed, SdkBackend, require


STL_SCHEMA_NAME = "stl_formula"
"""The name a schema constraint goes by in ``response_format``."""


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

    def constraint_fields(self, constraint: Constraint) -> dict[str, Any]:
        if constraint.mode != "schema":
            return {}
        return {"response_format": _json_schema_format(STL_SCHEMA_NAME, constraint.schema, strict=True)}

    def _send(self, request: ChatRequest, messages: tuple[Message, ...], structured: bool, extra: dict[str, Any]) -> str:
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
            params["response_format"] = _json_schema_format(fmt.name, dict(fmt.schema), fmt.strict)
        if request.logprobs:
            params["logprobs"] = True
            if request.top_logprobs is not None:
                params["top_logprobs"] = request.top_logprobs
        if extra:
            params["extra_body"] = extra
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
            logprobs=openai_logprobs(choice.get("logprobs")),
        )


class LlamaCppBackend(OpenAIBackend):
    """llama.cpp's server (``llama-server``, or ``python -m llama_cpp.server``): GBNF in ``grammar``."""

    kind = "llamacpp"

    def constraint_fields(self, constraint: Constraint) -> dict[str, Any]:
        if constraint.mode == "grammar":
            return {"grammar": constraint.text}
        return {"json_schema": constraint.schema}


class VllmBackend(OpenAIBackend):
    """vLLM's OpenAI-compatible server: ``structured_outputs`` (0.12 on), and the ``guided_*`` field
    that earlier versions read (each version ignores the field it does not know)."""

    kind = "vllm"

    def constraint_fields(self, constraint: Constraint) -> dict[str, Any]:
        if constraint.mode == "grammar":
            return {"structured_outputs": {"grammar": constraint.text}, "guided_grammar": constraint.text}
        return {"structured_outputs": {"json": constraint.schema}, "guided_json": constraint.schema}


class OllamaBackend(OpenAIBackend):
    """Ollama's OpenAI-compatible API (``/v1``): a JSON schema only, in ``response_format``."""

    kind = "ollama"


def _json_schema_format(name: str, schema: dict[str, Any], strict: bool) -> dict[str, Any]:
    return {"type": "json_schema", "json_schema": {"name": name, "schema": schema, "strict": strict}}


def _content_text(content: object) -> str | None:
    """Message content as text: a string, or the text parts of a list of content parts."""
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return "".join(p.get("text", "") for p in content if isinstance(p, dict) and p.get("type") == "text")
    if content is None:
        return None
    raise Malformed("'content' is neither text nor a list of parts")


def openai_logprobs(data: object) -> tuple[TokenLogprob, ...] | None:
    """Token log-probabilities in OpenAI's shape (``{"content": [{token, logprob, top_logprobs}]}``)."""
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
