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
from autotamp.llm.exchange_shape import check_recording
from autotamp.shape import ShapeError, known_keys, mapping, optional, read_json, required, shown, text, whole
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
        data = read_json(source)
    except OSError as error:
        raise TranscriptError(f"{source}: cannot read the transcript ({error.strerror}); check the path") from None
    except ShapeError as problem:
        raise TranscriptError(f"{source}: {problem}; {_FIX}") from None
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
    check_recording(top["exchanges"], "exchanges")  # a list, or a recording {"format": ..., "exchanges": [...]}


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
