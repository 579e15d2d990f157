"""What the planner returns, and its ``plan.json`` form.

``plan.json``::

    {"scenario": str, "spec": str (canonical), "status": str, "message": str,
     "agents": [{"name": str, "waypoints": [[t, x, y(, z)], ...]}],
     "robustness": float | null, "verified": bool,
     "solver": {"name": str, "time_s": float, "segments": int, "gap": float | null}}
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from autotamp import shape
from autotamp.planner.status import STATUSES, PlanStatus
from autotamp.trajectory import Plan, Trajectory
from autotamp.verify import MAGNITUDE, MAX_AGENTS, MAX_WAYPOINTS

__all__ = ["PlanStatus", "STATUSES", "Attempt", "SolverInfo", "Diagnosis", "PlanResult", "load_plan_json", "PlanFileError"]


class PlanFileError(ValueError):
    """A plan file that cannot be read; the message names the problem."""


@dataclass(frozen=True)
class Attempt:
    """One solver call of a search: the model it solved, its time limit and what came back."""

    encoding: str
    """Which model: ``all agents``, ``agent NAME`` (the others pinned to their paths), ``seed``
    (every agent pinned to a known plan), each with ``, guessed allocation`` when the team tasks'
    agents were fixed; ``polish`` is the LP that re-solves a solution with its integers fixed;
    ``cells`` is the waypoint LP of the discrete first plan (:mod:`autotamp.planner.route`)."""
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
    """The plan's relative gap: the MILP's, or the one to :attr:`PlanResult.lower_bound` where that is smaller."""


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
    lower_bound: float | None = field(default=None, compare=False)
    """Seconds every plan of the spec takes at least (:mod:`autotamp.planner.bound`; None where none
    is proven); the gap to it is the solver's gap where it is the smaller (not in ``plan.json``)."""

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


_FIELDS = ("scenario", "spec", "status", "message", "agents", "robustness", "verified", "solver")
_DESCRIBED = ("instruction", "understood_as", "skipped")
"""What ``autotamp plan`` adds to the planner's fields: the instruction and its reading (read past here)."""
_SOLVER_FIELDS = ("name", "time_s", "segments", "gap")
_FIX = "write it as 'autotamp solve --out' does"


def load_plan_json(source: str | Path | dict[str, Any]) -> PlanResult:
    """A :class:`PlanResult` from a ``plan.json`` file, its text or its parsed object.

    The shape is checked before anything is built (with :mod:`autotamp.shape`, and the bounds of
    :func:`autotamp.verify.verify_plan`): a PlanFileError names the first problem (the field and
    the fix) in one line.
    """
    where = "plan file" if isinstance(source, dict) or _is_text(source) else str(source)
    try:
        return _parse(shape.mapping(_read(source), "", "a JSON object (a plan file)"))
    except shape.MissingField as problem:
        raise PlanFileError(f"{where}: lacks the field {problem.where!r}; {_FIX}") from None
    except shape.ShapeError as problem:
        raise PlanFileError(f"{where}: {problem}; {_FIX}") from None
    except PlanFileError as problem:
        raise PlanFileError(f"{where}: {problem}") from None


def _is_text(source: str | Path) -> bool:
    """Whether ``source`` is the file's JSON text rather than its path."""
    return isinstance(source, str) and source.lstrip().startswith("{")


def _parse(data: Mapping[str, Any]) -> PlanResult:
    """The result a plan file's object describes, its shape checked field by field."""
    shape.known_keys(data, _FIELDS + _DESCRIBED)
    _described(data)
    status_text = shape.text(shape.required(data, "status"), "status")
    try:
        status = PlanStatus.of(status_text)
    except ValueError as problem:
        raise PlanFileError(str(problem)) from None
    agents = shape.entries(shape.required(data, "agents"), "agents", _trajectory, limit=MAX_AGENTS)
    if not agents and status.found:
        raise PlanFileError(f"agents: empty, but status {status} needs a plan; give every agent's waypoints")
    try:
        plan = Plan(tuple(agents)) if agents else None
    except ValueError as problem:
        raise PlanFileError(f"agents: {problem}; give each agent once") from None
    return PlanResult(
        status=status,
        message=shape.text(data.get("message", ""), "message"),
        scenario=shape.text(shape.required(data, "scenario"), "scenario"),
        spec=shape.text(shape.required(data, "spec"), "spec"),
        plan=plan,
        robustness=shape.optional(shape.number)(data.get("robustness"), "robustness"),
        verified=shape.flag(data.get("verified", False), "verified"),
        solver=_solver(data.get("solver")),
    )


def _described(data: Mapping[str, Any]) -> None:
    """The fields ``autotamp plan`` adds are text (``understood_as`` may be null) and a list of words."""
    shape.text(data.get("instruction", ""), "instruction")
    shape.optional(shape.text)(data.get("understood_as"), "understood_as")
    try:
        shape.entries(data.get("skipped", []), "skipped", shape.text)
    except shape.ShapeError:
        raise PlanFileError(f"skipped: must be a list of words; {_FIX}") from None


def _trajectory(value: object, where: str) -> Trajectory:
    """One ``{"name": ..., "waypoints": [[t, x, y(, z)], ...]}`` entry."""
    entry = shape.mapping(value, where, "an object with name and waypoints")
    shape.known_keys(entry, ("name", "waypoints"), where)
    name = shape.text(shape.required(entry, "name", where), f"{where}.name", empty=False)
    points = shape.entries(shape.required(entry, "waypoints", where), f"{where}.waypoints", _waypoint,
                           limit=MAX_WAYPOINTS)
    try:
        return Trajectory.from_waypoints(name, points)
    except ValueError as problem:
        raise PlanFileError(f"{where}.waypoints: {problem}; {_FIX}") from None


def _waypoint(value: object, where: str) -> list[float]:
    """``[t, x, y]`` or ``[t, x, y, z]``, each a finite number within +-MAGNITUDE."""
    row = shape.entries(value, where)
    if len(row) not in (3, 4):
        raise shape.ShapeError(where, f"must be [t, x, y] or [t, x, y, z], got {shape.shown(row)}")
    return [shape.number(v, f"{where}[{j}]", low=-MAGNITUDE, high=MAGNITUDE) for j, v in enumerate(row)]


def _solver(value: object) -> SolverInfo:
    """The ``solver`` object: name, time, segments and gap, each optional (none at all: an unnamed solver)."""
    if value is None:
        return SolverInfo("")
    solver = shape.mapping(value, "solver", "an object (name, time_s, segments, gap)")
    shape.known_keys(solver, _SOLVER_FIELDS, "solver")
    return SolverInfo(
        name=shape.text(solver.get("name", ""), "solver.name"),
        time_s=shape.number(solver.get("time_s", 0.0), "solver.time_s"),
        segments=shape.whole(solver.get("segments", 0), "solver.segments"),
        gap=shape.optional(shape.number)(solver.get("gap"), "solver.gap"),
    )


def _read(source: str | Path | dict[str, Any]) -> object:
    """The file's JSON value: ``source`` itself when it is an object, parsed when it is JSON text, else read."""
    if isinstance(source, dict):
        return source
    if _is_text(source):
        return shape.parsed_json(str(source))
    path = Path(source)
    if not path.is_file():
        raise PlanFileError("no such file; give the path of a plan.json written by 'autotamp solve --out'")
    try:
        return shape.read_json(path)
    except OSError as problem:
        raise PlanFileError(f"cannot be read ({problem.strerror}); check the file") from None
