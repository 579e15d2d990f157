"""Plain-JSON forms of requests and responses (for caches and transcripts) and request fingerprints."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from typing import Any

from .chat import ChatRequest, ChatResponse, Constraint, JsonSchema, Message, TokenLogprob, Usage

FINGERPRINT_VERSION = 1


def request_to_dict(request: ChatRequest) -> dict[str, Any]:
    """The request as plain JSON; a ``constraint`` appears only when there is one, so requests
    without one keep the fingerprints (cache keys, recordings) they always had."""
    fmt = request.response_format
    data: dict[str, Any] = {
        "model": request.model,
        "messages": [{"role": m.role, "content": m.content} for m in request.messages],
        "temperature": request.temperature,
        "seed": request.seed,
        "max_tokens": request.max_tokens,
        "response_format": None
        if fmt is None
        else {"name": fmt.name, "schema": dict(fmt.schema), "strict": fmt.strict},
        "logprobs": request.logprobs,
        "top_logprobs": request.top_logprobs,
    }
    if request.constraint is not None:
        data["constraint"] = {"mode": request.constraint.mode, "text": request.constraint.text}
        if request.constraint.max_tokens is not None:
            data["constraint"]["max_tokens"] = request.constraint.max_tokens
    return data


def request_from_dict(data: Mapping[str, Any]) -> ChatRequest:
    fmt = data.get("response_format")
    constraint = data.get("constraint")
    return ChatRequest(
        model=data["model"],
        messages=tuple(Message(m["role"], m["content"]) for m in data["messages"]),
        temperature=float(data.get("temperature", 0.0)),
        seed=data.get("seed"),
        max_tokens=data.get("max_tokens"),
        response_format=None if fmt is None else JsonSchema(fmt["name"], fmt["schema"], fmt.get("strict", True)),
        logprobs=bool(data.get("logprobs", False)),
        top_logprobs=data.get("top_logprobs"),
        constraint=None if constraint is None else Constraint(constraint["mode"], constraint["text"],
                                                              constraint.get("max_tokens")),
    )


def _logprob_to_dict(lp: TokenLogprob) -> dict[str, Any]:
    return {"token": lp.token, "logprob": lp.logprob, "top": [_logprob_to_dict(t) for t in lp.top]}


def _logprob_from_dict(data: Mapping[str, Any]) -> TokenLogprob:
    return TokenLogprob(
        data["token"], float(data["logprob"]), tuple(_logprob_from_dict(t) for t in data.get("top", ()))
    )


def response_to_dict(response: ChatResponse) -> dict[str, Any]:
    return {
        "text": response.text,
        "usage": {"prompt_tokens": response.usage.prompt_tokens, "completion_tokens": response.usage.completion_tokens},
        "model": response.model,
        "finish_reason": response.finish_reason,
        "logprobs": None if response.logprobs is None else [_logprob_to_dict(t) for t in response.logprobs],
        "cached": response.cached,
        "latency_s": response.latency_s,
    }


def response_from_dict(data: Mapping[str, Any]) -> ChatResponse:
    usage = data.get("usage") or {}
    logprobs = data.get("logprobs")
    return ChatResponse(
        text=data["text"],
        usage=Usage(int(usage.get("prompt_tokens", 0)), int(usage.get("completion_tokens", 0))),
        model=data.get("model", ""),
        finish_reason=data.get("finish_reason", "stop"),
        logprobs=None if logprobs is None else tuple(_logprob_from_dict(t) for t in logprobs),
        cached=bool(data.get("cached", False)),
        latency_s=float(data.get("latency_s", 0.0)),
    )


def canonical_json(value: Any) -> str:
    """Deterministic JSON: sorted keys, no whitespace, no NaN."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False)


def fingerprint(request: ChatRequest, **context: str | None) -> str:
    """SHA-256 of the full request plus ``context`` (e.g. back end kind and base URL); never a key."""
    payload = {"v": FINGERPRINT_VERSION, "context": context, "request": request_to_dict(request)}
    return hashlib.sha256(canonical_json(payload).encode("utf-8")).hexdigest()
