"""The shape of recorded exchanges (a ``Recorder`` file, or the ``exchanges`` of a run transcript).

Checked before :meth:`Exchange.from_dict` walks them, so a damaged recording is a
:class:`~autotamp.shape.ShapeError` naming the field, never an ``AttributeError``.  Both readers
of recordings use it: ``--model replay:FILE`` (:func:`autotamp.llm.record.exchanges_from_json`)
and ``plan --replay`` (:func:`autotamp.translate.transcript.load_transcript`).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from autotamp.shape import (
    ShapeError, entries, flag, known_keys, mapping, number, optional, required, shown, text, whole,
)

from .chat import CONSTRAINT_MODES, MAX_TOP_LOGPROBS, ROLES

__all__ = ["check_recording", "recorded_list"]

_EXCHANGE_KEYS = ("kind", "base_url", "request", "response", "error")


def recorded_list(data: object, where: str = "") -> tuple[list[Any], str]:
    """The list of exchanges in ``data`` and where it sits: ``data`` itself, or under ``exchanges``
    of an object (a recording), at any depth (a transcript embeds a whole recording)."""
    items, at = data, where
    while isinstance(items, Mapping):
        items = required(mapping(items, at), "exchanges", at)
        at = f"{at}.exchanges" if at else "exchanges"
    if not isinstance(items, list):
        raise ShapeError(at, f"must be a list of exchanges, got {shown(items)}")
    return items, at


def check_recording(data: object, where: str = "") -> list[Mapping[str, Any]]:
    """Every exchange of the recording in ``data``, each of its shape checked (see :func:`recorded_list`)."""
    items, at = recorded_list(data, where)
    return entries(items, at, check_exchange)


def check_exchange(value: object, where: str) -> Mapping[str, Any]:
    """One exchange: kind, base_url, a request and exactly one of response or error."""
    entry = mapping(value, where, "an object (kind, base_url, request, response, error)")
    known_keys(entry, _EXCHANGE_KEYS, where)
    text(required(entry, "kind", where), f"{where}.kind")
    optional(text)(entry.get("base_url"), f"{where}.base_url")
    _request(required(entry, "request", where), f"{where}.request")
    response, error = entry.get("response"), entry.get("error")
    if (response is None) == (error is None):
        raise ShapeError(where, "holds both a response and an error, or neither; it needs exactly one")
    optional(text)(error, f"{where}.error")
    if response is not None:
        _response(response, f"{where}.response")
    return entry


def _request(value: object, where: str) -> None:
    request = mapping(value, where)
    text(required(request, "model", where), f"{where}.model", empty=False)
    messages = entries(required(request, "messages", where), f"{where}.messages", _message)
    if not messages:
        raise ShapeError(f"{where}.messages", "is empty; a request has at least one message")
    number(request.get("temperature", 0.0), f"{where}.temperature", low=0.0, high=100.0)
    optional(whole)(request.get("seed"), f"{where}.seed", low=-(2**63), high=2**63)
    optional(whole)(request.get("max_tokens"), f"{where}.max_tokens", low=1)
    logprobs = flag(request.get("logprobs", False), f"{where}.logprobs")
    top = optional(whole)(request.get("top_logprobs"), f"{where}.top_logprobs", high=MAX_TOP_LOGPROBS)
    if top is not None and not logprobs:
        raise ShapeError(f"{where}.top_logprobs", "is given but logprobs is false")
    form, constraint = request.get("response_format"), request.get("constraint")
    if form is not None and constraint is not None:
        raise ShapeError(where, "has both a response_format and a constraint; a request takes one of them")
    if form is not None:
        _response_format(form, f"{where}.response_format")
    if constraint is not None:
        _constraint(constraint, f"{where}.constraint")


def _response_format(value: object, where: str) -> None:
    form = mapping(value, where)
    text(required(form, "name", where), f"{where}.name")
    mapping(required(form, "schema", where), f"{where}.schema")
    flag(form.get("strict", True), f"{where}.strict")


def _constraint(value: object, where: str) -> None:
    constraint = mapping(value, where, "an object {mode, text}")
    known_keys(constraint, ("mode", "text", "max_tokens"), where)
    if required(constraint, "mode", where) not in CONSTRAINT_MODES:
        raise ShapeError(f"{where}.mode", f"is {shown(constraint['mode'])}; use one of {', '.join(CONSTRAINT_MODES)}")
    text(required(constraint, "text", where), f"{where}.text")
    optional(whole)(constraint.get("max_tokens"), f"{where}.max_tokens", low=1)


def _message(value: object, where: str) -> None:
    message = mapping(value, where, "an object {role, content}")
    if required(message, "role", where) not in ROLES:
        raise ShapeError(f"{where}.role", f"is {shown(message['role'])}; use one of {', '.join(ROLES)}")
    text(required(message, "content", where), f"{where}.content")


def _response(value: object, where: str) -> None:
    response = mapping(value, where)
    text(required(response, "text", where), f"{where}.text")
    usage = mapping(response.get("usage") or {}, f"{where}.usage")
    for key in ("prompt_tokens", "completion_tokens"):
        whole(usage.get(key, 0), f"{where}.usage.{key}")
    optional(text)(response.get("model"), f"{where}.model")
    optional(text)(response.get("finish_reason"), f"{where}.finish_reason")
    flag(response.get("cached", False), f"{where}.cached")
    number(response.get("latency_s", 0.0), f"{where}.latency_s", low=0.0)
    optional(entries)(response.get("logprobs"), f"{where}.logprobs", _logprob)


def _logprob(value: object, where: str, depth: int = 0) -> None:
    entry = mapping(value, where, "an object {token, logprob, top}")
    text(required(entry, "token", where), f"{where}.token")
    number(required(entry, "logprob", where), f"{where}.logprob", high=0.0)
    top = entries(entry.get("top", []), f"{where}.top")
    if top and depth >= 1:
        raise ShapeError(f"{where}.top", "alternatives of an alternative; only one level is recorded")
    for index, item in enumerate(top):
        _logprob(item, f"{where}.top[{index}]", depth + 1)
