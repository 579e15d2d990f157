"""Run transcripts: everything a run of the loop did, enough to replay it exactly without the LLM.

A transcript holds the instruction, the scenario, the loop settings, every model exchange (prompts
and answers; never a key), every step with its STL and timing, the final plan, token counts and
cost, and the versions of the software that made it.
"""

from __future__ import annotations

import json
import platform
import sys
from collections.abc import Mapping
from dataclasses import asdict, fields
from datetime import datetime, timezone
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

from autotamp.llm import Exchange, LLMError, ReplayBackend, UsageLedger, exchanges_from_json, exchanges_to_json
from autotamp.llm.cache import write_atomically
from autotamp.llm.chat import MAX_TOP_LOGPROBS, ROLES
from autotamp.llm.errors import one_line
from autotamp.shape import ShapeError, entries, flag, known_keys, mapping, number, optional, required, shown, text, whole
from autotamp.translate.loop import LoopResult, LoopSettings

__all__ = ["TRANSCRIPT_FORMAT", "TranscriptError", "build_transcript", "plan_file", "save_transcript",
           "load_transcript", "replay_backend", "settings_of", "software_versions"]

TRANSCRIPT_FORMAT = "autotamp-transcript/1"
_PACKAGES = ("autotamp", "numpy", "highspy", "openai", "anthropic")


class TranscriptError(ValueError):
    """A transcript file that cannot be read or replayed; ``str()`` is one line: file, field, fix."""


def software_versions() -> dict[str, str]:
    """Python, the platform and the installed versions of the packages a run depends on."""
    found = {"python": sys.version.split()[0], "platform": platform.platform()}
    for package in _PACKAGES:
        try:
            found[package] = version(package)
        except PackageNotFoundError:
            continue
    return found


def build_transcript(
    *,
    instruction: str,
    scenario: str,
    model: str | None,
    translator: str,
    settings: LoopSettings,
    result: LoopResult,
    exchanges: tuple[Exchange, ...],
    ledger: UsageLedger | None = None,
    plan: Mapping[str, Any] | None = None,
    seed: int = 0,
) -> dict[str, Any]:
    """The transcript of one run as plain JSON data."""
    usage: dict[str, Any] = {}
    if ledger is not None:
        total = ledger.total_billed
        usage = {
            "prompt_tokens": total.prompt_tokens,
            "completion_tokens": total.completion_tokens,
            "cost_usd": ledger.total_cost_usd,
            "summary": ledger.summary(),
            "notes": list(ledger.notes),
        }
    return {
        "format": TRANSCRIPT_FORMAT,
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "instruction": instruction,
        "scenario": scenario,
        "model": model,
        "translator": translator,
        "settings": asdict(settings),
        "seed": seed,
        "outcome": result.outcome,
        "message": result.message,
        "stl": result.stl,
        "understood_as": result.understood_as,
        "skipped": list(result.skipped),
        "steps": [step.to_dict() for step in result.steps],
        "plan": dict(plan) if plan is not None else None,
        "usage": usage,
        "versions": software_versions(),
        "exchanges": exchanges_to_json(exchanges),
    }


def plan_file(instruction: str, result: LoopResult) -> dict[str, Any] | None:
    """The ``plan.json`` of a run: the planner's result with the instruction and its reading (None: no plan call)."""
    if result.plan_result is None:
        return None
    described = {"instruction": instruction, "understood_as": result.understood_as, "skipped": list(result.skipped)}
    return {**result.plan_result.to_json(), **described}


def save_transcript(transcript: Mapping[str, Any], path: str | Path) -> Path:
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomically(target, json.dumps(transcript, indent=2, sort_keys=False) + "\n")
    return target


def load_transcript(path: str | Path) -> dict[str, Any]:
    """A transcript read back, its shape checked before anything walks it (see :func:`check_transcript`)."""
    source = Path(path)
    try:
        data = json.loads(source.read_text(encoding="utf-8"))
    except OSError as error:
        raise TranscriptError(f"{source}: cannot read the transcript ({error.strerror}); check the path") from None
    except UnicodeDecodeError:
        raise TranscriptError(f"{source}: not UTF-8 text; {_FIX}") from None
    except RecursionError:
        raise TranscriptError(f"{source}: not valid JSON (nested too deeply); {_FIX}") from None
    except ValueError as error:
        raise TranscriptError(f"{source}: not valid JSON ({one_line(str(error), 80)}); {_FIX}") from None
    try:
        check_transcript(data)
    except ShapeError as problem:
        raise TranscriptError(f"{source}: {problem}; {_FIX}") from None
    return data


_FIX = "pass a transcript.json written by 'autotamp plan'"
_REQUIRED = ("instruction", "scenario", "translator", "settings", "exchanges")
MAX_INSTRUCTION = 100_000
"""Longest instruction a transcript may hold (characters)."""


def check_transcript(data: object) -> None:
    """ShapeError naming the first field of ``data`` that a replay could not use."""
    top = mapping(data, "", "a JSON object (an autotamp transcript)")
    if top.get("format") != TRANSCRIPT_FORMAT:
        raise ShapeError("format", f"is {shown(top.get('format'))}, not {TRANSCRIPT_FORMAT!r}: not an autotamp transcript")
    for key in _REQUIRED:
        required(top, key)
    text(top["instruction"], "instruction", empty=False, limit=MAX_INSTRUCTION)
    text(top["scenario"], "scenario", empty=False, limit=1000)
    if top["translator"] not in ("llm", "offline"):
        raise ShapeError("translator", f"is {shown(top['translator'])}; it must be llm or offline")
    optional(text)(top.get("model"), "model")
    for key in ("outcome", "stl", "message"):
        optional(text)(top.get(key), key)
    settings = mapping(top["settings"], "settings")
    names = [f.name for f in fields(LoopSettings)]
    known_keys(settings, names, "settings")
    for name in names:
        if name in settings:
            whole(settings[name], f"settings.{name}", high=100)
    recording = top["exchanges"]
    where = "exchanges"
    if isinstance(recording, Mapping):  # {"format": ..., "version": ..., "exchanges": [...]}
        where = "exchanges.exchanges"
        recording = required(mapping(recording, "exchanges"), "exchanges", "exchanges")
    entries(recording, where, _exchange)


def _exchange(value: object, where: str) -> None:
    entry = mapping(value, where, "an object (kind, base_url, request, response, error)")
    known_keys(entry, ("kind", "base_url", "request", "response", "error"), where)
    text(required(entry, "kind", where), f"{where}.kind")
    optional(text)(entry.get("base_url"), f"{where}.base_url")
    _request(required(entry, "request", where), f"{where}.request")
    response, error = entry.get("response"), entry.get("error")
    if (response is None) == (error is None):
        raise ShapeError(where, "holds both a response and an error, or neither; it needs exactly one")
    optional(text)(error, f"{where}.error")
    if response is not None:
        _response(response, f"{where}.response")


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
    form = request.get("response_format")
    if form is not None:
        form = mapping(form, f"{where}.response_format")
        text(required(form, "name", f"{where}.response_format"), f"{where}.response_format.name")
        mapping(required(form, "schema", f"{where}.response_format"), f"{where}.response_format.schema")
        flag(form.get("strict", True), f"{where}.response_format.strict")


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


def settings_of(transcript: Mapping[str, Any]) -> LoopSettings:
    """The loop settings a (checked) transcript was run with."""
    try:
        return LoopSettings(**transcript["settings"])
    except TypeError as error:
        raise TranscriptError(f"the transcript's settings are not loop settings: {error}") from None


def replay_backend(transcript: Mapping[str, Any]) -> ReplayBackend:
    """A back end that answers exactly the recorded requests with the recorded answers."""
    try:
        exchanges = exchanges_from_json(transcript["exchanges"], "transcript")
    except LLMError as error:
        raise TranscriptError(str(error)) from None
    return ReplayBackend(exchanges, name="transcript")
