"""Planning each distinct problem of a run once: plan results kept on disk, shared by workers.

The wordings of a task share its start/goal draws, so the oracle plans the same gold spec in the
same world for every wording, and a translation that comes out equal to the gold (or to another
wording's translation) asks for a plan already made.  :class:`CachedPlanner` keys a result by
the complete world (:func:`~autotamp.world.files.dump_scenario`), the canonical text of the
spec and the planner's options, so only an identical problem is ever answered from the cache.
Entries are written atomically (a crash leaves none half-written) and read back as the same
:class:`~autotamp.planner.PlanResult` (plan, status, message, diagnosis text, solver figures).
A cached answer is the answer the planner gave the first time it met the problem, time-outs
included, so every case with that problem is judged on the same plan.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from autotamp.planner import Diagnosis, PlanFileError, PlanResult, SolveOptions, load_plan_json, plan
from autotamp.stl.ast import Formula
from autotamp.stl.parser import parse
from autotamp.stl.printer import to_text
from autotamp.world.files import dump_scenario
from autotamp.world.model import Scenario

__all__ = ["CachedPlanner", "CACHE_VERSION", "read_entry", "write_entry"]

CACHE_VERSION = 1
"""Bumped when the planner's answer to the same problem may change meaning."""


@dataclass(frozen=True)
class CachedPlanner:
    """``plan(world, spec, options)``, answered from ``directory`` when the problem was planned before."""

    directory: Path
    options: SolveOptions

    def __call__(self, world: Scenario, spec: Formula | str) -> PlanResult:
        canonical = _canonical(spec)
        if canonical is None:  # not STL: the planner says why, at once
            return plan(world, spec, self.options)
        path = self._path(world, canonical)
        cached = read_entry(path)
        if cached is not None:
            return cached
        result = plan(world, canonical, self.options)
        write_entry(path, result)
        return result

    def _path(self, world: Scenario, spec: str) -> Path:
        options = {k: v for k, v in asdict(self.options).items() if k != "verbose"}
        problem = {"v": CACHE_VERSION, "world": dump_scenario(world), "spec": spec, "options": options}
        key = hashlib.sha256(json.dumps(problem, sort_keys=True, default=str).encode()).hexdigest()
        return self.directory / key[:2] / f"{key}.json"


def _canonical(spec: Formula | str) -> str | None:
    if isinstance(spec, Formula):
        return to_text(spec)
    try:
        return to_text(parse(spec))
    except ValueError:  # STLSyntaxError is one
        return None


def read_entry(path: Path) -> PlanResult | None:
    """The cached result at ``path``; None when there is none or it cannot be read (it is planned again)."""
    try:
        entry = json.loads(path.read_text(encoding="utf-8"))
        result = load_plan_json(entry["result"])
    except (OSError, ValueError, KeyError, TypeError, RecursionError, PlanFileError):
        return None
    diagnosis = entry.get("diagnosis")
    return replace(result, diagnosis=None if diagnosis is None else Diagnosis(note=str(diagnosis)))


def write_entry(path: Path, result: PlanResult) -> None:
    """Write ``result`` at ``path`` atomically: a unique temporary file in the same folder, flushed to
    disk, then renamed over ``path``.  Writers racing on one problem each leave a whole entry (the
    last rename wins; they hold the same answer); a crash leaves the old entry or none, never half a one."""
    entry: dict[str, Any] = {
        "result": result.to_json(),
        "diagnosis": None if result.diagnosis is None else str(result.diagnosis),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{path.stem[:12]}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(json.dumps(entry) + "\n")
            out.flush()
            os.fsync(out.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
