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
from dataclasses import asdict
from datetime import datetime, timezone
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any

from autotamp.llm import Exchange, ReplayBackend, UsageLedger, exchanges_from_json, exchanges_to_json
from autotamp.llm.cache import write_atomically
from autotamp.translate.loop import LoopResult, LoopSettings

__all__ = ["TRANSCRIPT_FORMAT", "TranscriptError", "build_transcript", "save_transcript", "load_transcript",
           "replay_backend", "settings_of", "software_versions"]

TRANSCRIPT_FORMAT = "autotamp-transcript/1"
_PACKAGES = ("autotamp", "numpy", "highspy", "openai", "anthropic")


class TranscriptError(ValueError):
    """A transcript file that cannot be read or replayed."""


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


def save_transcript(transcript: Mapping[str, Any], path: str | Path) -> Path:
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    write_atomically(target, json.dumps(transcript, indent=2, sort_keys=False) + "\n")
    return target


def load_transcript(path: str | Path) -> dict[str, Any]:
    """A transcript read back and checked for the fields a replay needs."""
    source = Path(path)
    try:
        data = json.loads(source.read_text(encoding="utf-8"))
    except OSError as error:
        raise TranscriptError(f"{source}: cannot read the transcript ({error.strerror}); check the path") from None
    except ValueError as error:
        raise TranscriptError(f"{source}: not valid JSON ({error}); pass a transcript.json written by autotamp plan") from None
    if not isinstance(data, dict) or data.get("format") != TRANSCRIPT_FORMAT:
        raise TranscriptError(f"{source}: not an autotamp transcript (format {TRANSCRIPT_FORMAT!r} expected)")
    for key in ("instruction", "scenario", "translator", "settings", "exchanges"):
        if key not in data:
            raise TranscriptError(f"{source}: the transcript has no {key!r}; it cannot be replayed")
    return data


def settings_of(transcript: Mapping[str, Any]) -> LoopSettings:
    try:
        return LoopSettings(**transcript["settings"])
    except TypeError as error:
        raise TranscriptError(f"the transcript's settings are not loop settings: {error}") from None


def replay_backend(transcript: Mapping[str, Any]) -> ReplayBackend:
    """A back end that answers exactly the recorded requests with the recorded answers."""
    return ReplayBackend(exchanges_from_json(transcript["exchanges"], "transcript"), name="transcript")
