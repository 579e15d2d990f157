"""What the planner returns, and its ``plan.json`` form.

``plan.json``::

    {"scenario": str, "spec": str (canonical), "status": str, "message": str,
     "agents": [{"name": str, "waypoints": [[t, x, y(, z)], ...]}],
     "robustness": float | null, "verified": bool,
     "solver": {"name": str, "time_s": float, "segments": int, "gap": float | null}}
"""

from __future__ import annotations

import difflib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autotamp.planner.status import STATUSES, PlanStatus
from autotamp.trajectory import Plan, Trajectory

__all__ = ["PlanStatus", "STATUSES", "Attempt", "SolverInfo", "Diagnosis", "PlanResult", "load_plan_json", "PlanFileError"]


class PlanFileError(ValueError):
    """A plan file that cannot be read; the message names the problem."""


@dataclass(frozen=True)
class Attempt:
    """One solver call of a search: the model it solved, its time limit and what came back."""

    encoding: str
    """Which model: ``all agents``, ``agent NAME`` (the others pinned to their paths), ``seed``
    (every agent pinned to a known plan), each with ``, guessed allocation`` when the team tasks'
    agents were fixed; ``polish`` is the LP that re-solves a solution with its integers fixed."""
    segments: int
    binaries: int
    time_limit: float
    """Seconds the solver was given."""
    status: PlanStatus
    objective: float | None
    gap: float | None
    seconds: float
    """Seconds the solver took."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", PlanStatus.of(self.status))


@dataclass(frozen=True)
class SolverInfo:
    """Which solver ran, for how long, on how many segments, and the gap it stopped at."""

    name: str
    time_s: float = 0.0
    segments: int = 0
    gap: float | None = None


@dataclass(frozen=True)
class Diagnosis:
    """Why a spec has no plan: a minimal set of its top-level conjuncts that cannot hold together.

    ``limits`` names the scenario limits (``time limit``, ``speed limit``) without which that
    set becomes feasible; ``more_segments`` says it might be feasible with more segments.
    """

    conflict: tuple[str, ...] = ()
    limits: tuple[str, ...] = ()
    more_segments: bool = False
    note: str = ""

    def __str__(self) -> str:
        if self.note and not self.conflict:
            return self.note
        parts = []
        if self.conflict:
            joined = "; ".join(self.conflict)
            parts.append(f"these parts cannot hold together: {joined}" if len(self.conflict) > 1 else f"this part cannot hold: {joined}")
        if self.limits:
            parts.append(f"it would hold without the {' and the '.join(self.limits)}")
        if self.more_segments:
            parts.append("it may need more segments")
        if self.note:
            parts.append(self.note)
        return "; ".join(parts)


@dataclass(frozen=True)
class PlanResult:
    """The planner's answer.  ``plan`` is set for ``optimal`` and ``feasible`` (and may be for ``error``)."""

    status: PlanStatus
    message: str
    scenario: str
    spec: str
    plan: Plan | None = None
    robustness: float | None = None
    verified: bool = False
    solver: SolverInfo = field(default_factory=lambda: SolverInfo("highs"))
    diagnosis: Diagnosis | None = None
    stats: dict[str, Any] = field(default_factory=dict, compare=False)
    """Model sizes and timings of the tries (for benchmarks and logs)."""
    attempts: tuple[Attempt, ...] = field(default=(), compare=False)
    """Every solver call of the search, in order (diagnosis excluded; not in ``plan.json``)."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", PlanStatus.of(self.status))

    @property
    def ok(self) -> bool:
        """A verified plan: status optimal or feasible."""
        return self.status.found and self.verified and self.plan is not None

    def to_json(self) -> dict[str, Any]:
        """The ``plan.json`` object."""
        agents = [] if self.plan is None else [{"name": tr.agent, "waypoints": tr.waypoints()} for tr in self.plan]
        return {
            "scenario": self.scenario,
            "spec": self.spec,
            "status": self.status.value,
            "message": self.message,
            "agents": agents,
            "robustness": _finite_or_none(self.robustness),
            "verified": bool(self.verified),
            "solver": {
                "name": self.solver.name,
                "time_s": float(self.solver.time_s),
                "segments": int(self.solver.segments),
                "gap": _finite_or_none(self.solver.gap),
            },
        }

    def dumps(self) -> str:
        return json.dumps(self.to_json(), indent=2)

    def save(self, path: str | Path) -> None:
        Path(path).write_text(self.dumps() + "\n", encoding="utf-8")


def _finite_or_none(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


MAGNITUDE = 1e12
"""No time or coordinate in a plan file lies beyond +-this (no plan is that large; checks stay free of overflow)."""

_FIELDS = ("scenario", "spec", "status", "message", "agents", "robustness", "verified", "solver")
_DESCRIBED = ("instruction", "understood_as", "skipped")
"""What ``autotamp plan`` adds to the planner's fields: the instruction and its reading (read past here)."""
_SOLVER_FIELDS = ("name", "time_s", "segments", "gap")
_FIX = "write it as 'autotamp solve --out' does"


def load_plan_json(source: str | Path | dict[str, Any]) -> PlanResult:
    """A :class:`PlanResult` from a ``plan.json`` file, its text or its parsed object.

    The shape is checked before anything is built: a PlanFileError names the first problem
    (the field and the fix) in one line.
    """
    data = _read(source)
    try:
        return _parse(data)
    except PlanFileError as problem:
        if isinstance(source, dict) or _is_text(source):
            raise
        raise PlanFileError(f"{source}: {problem}") from None


def _is_text(source: str | Path) -> bool:
    """Whether ``source`` is the file's JSON text rather than its path."""
    return isinstance(source, str) and source.lstrip().startswith("{")


def _parse(data: dict[str, Any]) -> PlanResult:
    """The result a plan file's object describes, its shape checked field by field."""
    _known_keys(data, _FIELDS + _DESCRIBED, "")
    _described(data)
    try:
        status = PlanStatus.of(_text(data, "status"))
    except ValueError as problem:
        raise PlanFileError(str(problem)) from None
    agents = _entries(data.get("agents", _MISSING), "agents")
    if not agents and status.found:
        raise PlanFileError(f"agents: empty, but status {status} needs a plan; give every agent's waypoints")
    trajectories = tuple(_trajectory(entry, f"agents[{i}]") for i, entry in enumerate(agents))
    try:
        plan = Plan(trajectories) if trajectories else None
    except ValueError as problem:
        raise PlanFileError(f"agents: {problem}; give each agent once") from None
    return PlanResult(
        status=status,
        message=_text(data, "message", ""),
        scenario=_text(data, "scenario"),
        spec=_text(data, "spec"),
        plan=plan,
        robustness=_optional_number(data, "robustness"),
        verified=_flag(data, "verified"),
        solver=_solver(data.get("solver")),
    )


def _described(data: dict[str, Any]) -> None:
    """The fields ``autotamp plan`` adds are text (``understood_as`` may be null) and a list of words."""
    for key in ("instruction", "understood_as"):
        if key in data and not (isinstance(data[key], str) or (key == "understood_as" and data[key] is None)):
            raise PlanFileError(f"{key}: must be text; {_FIX}")
    skipped = data.get("skipped", [])
    if not isinstance(skipped, list) or not all(isinstance(word, str) for word in skipped):
        raise PlanFileError(f"skipped: must be a list of words; {_FIX}")


class _Missing:
    """Marks a field the file does not give."""


_MISSING = _Missing()


def _known_keys(data: dict[str, Any], known: tuple[str, ...], where: str) -> None:
    for key in data:
        if key not in known:
            close = difflib.get_close_matches(str(key), known, n=1)
            hint = f"did you mean {close[0]!r}?" if close else f"use only {', '.join(known)}"
            raise PlanFileError(f"{where}{key!r} is not a plan file field; {hint}")


def _required(data: dict[str, Any], key: str, where: str = "") -> Any:
    if key not in data:
        raise PlanFileError(f"plan file lacks the field {where}{key!r}; {_FIX}")
    return data[key]


def _text(data: dict[str, Any], key: str, default: str | None = None) -> str:
    value = data.get(key, default) if default is not None else _required(data, key)
    if not isinstance(value, str):
        raise PlanFileError(f"{key}: must be a string, got {_shown(value)}; {_FIX}")
    return value


def _flag(data: dict[str, Any], key: str) -> bool:
    value = data.get(key, False)
    if not isinstance(value, bool):
        raise PlanFileError(f"{key}: must be true or false, got {_shown(value)}; {_FIX}")
    return value


def _number(data: dict[str, Any], key: str, default: float, where: str = "") -> float:
    return _finite(data.get(key, default), f"{where}{key}")


def _optional_number(data: dict[str, Any], key: str, where: str = "") -> float | None:
    value = data.get(key)
    return None if value is None else _finite(value, f"{where}{key}")


def _finite(value: Any, where: str) -> float:
    """``value`` as a float, when it is a finite number within +-MAGNITUDE."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise PlanFileError(f"{where}: must be a number, got {_shown(value)}; {_FIX}")
    if not math.isfinite(value) or abs(value) > MAGNITUDE:
        raise PlanFileError(f"{where}: {_shown(value)} is not a finite number within +-{MAGNITUDE:g}; {_FIX}")
    return float(value)


def _entries(value: Any, where: str) -> list[Any]:
    if value is _MISSING:
        raise PlanFileError(f"plan file lacks the field {where!r}; {_FIX}")
    if not isinstance(value, list):
        raise PlanFileError(f"{where}: must be a list, got {_shown(value)}; {_FIX}")
    return value


def _trajectory(entry: Any, where: str) -> Trajectory:
    """One ``{"name": ..., "waypoints": [[t, x, y(, z)], ...]}`` entry."""
    if not isinstance(entry, dict):
        raise PlanFileError(f"{where}: must be an object with name and waypoints, got {_shown(entry)}; {_FIX}")
    _known_keys(entry, ("name", "waypoints"), f"{where}: ")
    name = _required(entry, "name", f"{where}.")
    if not isinstance(name, str) or not name:
        raise PlanFileError(f"{where}.name: must be an agent's name, got {_shown(name)}; {_FIX}")
    rows = _entries(entry.get("waypoints", _MISSING), f"{where}.waypoints")
    for k, row in enumerate(rows):
        if not isinstance(row, list) or len(row) not in (3, 4):
            raise PlanFileError(f"{where}.waypoints[{k}]: must be [t, x, y] or [t, x, y, z], got {_shown(row)}; {_FIX}")
    points = [[_finite(v, f"{where}.waypoints[{k}][{j}]") for j, v in enumerate(row)] for k, row in enumerate(rows)]
    try:
        return Trajectory.from_waypoints(name, points)
    except ValueError as problem:
        raise PlanFileError(f"{where}.waypoints: {problem}; {_FIX}") from None


def _solver(value: Any) -> SolverInfo:
    if value is None:
        return SolverInfo("")
    if not isinstance(value, dict):
        raise PlanFileError(f"solver: must be an object (name, time_s, segments, gap), got {_shown(value)}; {_FIX}")
    _known_keys(value, _SOLVER_FIELDS, "solver: ")
    name = value.get("name", "")
    if not isinstance(name, str):
        raise PlanFileError(f"solver.name: must be a string, got {_shown(name)}; {_FIX}")
    segments = value.get("segments", 0)
    if isinstance(segments, bool) or not isinstance(segments, int) or not 0 <= segments <= MAGNITUDE:
        raise PlanFileError(f"solver.segments: must be a whole number >= 0, got {_shown(segments)}; {_FIX}")
    return SolverInfo(
        name=name,
        time_s=_number(value, "time_s", 0.0, "solver."),
        segments=segments,
        gap=_optional_number(value, "gap", "solver."),
    )


def _shown(value: Any) -> str:
    """A value for a one-line message: short, and lists and objects by their kind."""
    if isinstance(value, dict):
        return "an object"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _read(source: str | Path | dict[str, Any]) -> dict[str, Any]:
    """The file's top-level object."""
    if isinstance(source, dict):
        return source
    where = "plan file" if _is_text(source) else str(source)
    try:
        data = json.loads(_raw(source))
    except json.JSONDecodeError as problem:
        raise PlanFileError(f"{where} is not valid JSON ({problem.msg} at line {problem.lineno}); {_FIX}") from None
    except RecursionError:
        raise PlanFileError(f"{where} is not valid JSON (nested too deep); {_FIX}") from None
    if not isinstance(data, dict):
        raise PlanFileError(f"{where} must hold a JSON object; {_FIX}")
    return data


def _raw(source: str | Path) -> str:
    """The file's text: ``source`` itself when it is JSON text, else the file at that path."""
    if _is_text(source):
        return str(source)
    path = Path(source)
    if not path.is_file():
        raise PlanFileError(f"no plan file at {path}; give the path of a plan.json written by 'autotamp solve --out'")
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as problem:
        raise PlanFileError(f"{path}: cannot be read ({type(problem).__name__}); check the file") from None
