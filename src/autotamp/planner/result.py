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
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from autotamp.trajectory import Plan, Trajectory

__all__ = ["PlanStatus", "SolverInfo", "Diagnosis", "PlanResult", "load_plan_json", "PlanFileError"]

PlanStatus = Literal["optimal", "feasible", "infeasible", "timeout", "error"]
STATUSES: tuple[str, ...] = ("optimal", "feasible", "infeasible", "timeout", "error")


class PlanFileError(ValueError):
    """A plan file that cannot be read; the message names the problem."""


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

    @property
    def ok(self) -> bool:
        """A verified plan: status optimal or feasible."""
        return self.status in ("optimal", "feasible") and self.verified and self.plan is not None

    def to_json(self) -> dict[str, Any]:
        """The ``plan.json`` object."""
        agents = [] if self.plan is None else [{"name": tr.agent, "waypoints": tr.waypoints()} for tr in self.plan]
        return {
            "scenario": self.scenario,
            "spec": self.spec,
            "status": self.status,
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


def load_plan_json(source: str | Path | dict[str, Any]) -> PlanResult:
    """A :class:`PlanResult` from a ``plan.json`` file, its text or its parsed object.

    Raises PlanFileError naming the first problem found.
    """
    data = _read(source)
    try:
        status = data["status"]
        if status not in STATUSES:
            raise PlanFileError(f"status {status!r} is not one of {', '.join(STATUSES)}")
        trajectories = tuple(Trajectory.from_waypoints(a["name"], a["waypoints"]) for a in data["agents"])
        solver = data.get("solver") or {}
        return PlanResult(
            status=status,
            message=str(data.get("message", "")),
            scenario=str(data["scenario"]),
            spec=str(data["spec"]),
            plan=Plan(trajectories) if trajectories else None,
            robustness=None if data.get("robustness") is None else float(data["robustness"]),
            verified=bool(data.get("verified", False)),
            solver=SolverInfo(
                name=str(solver.get("name", "")),
                time_s=float(solver.get("time_s", 0.0)),
                segments=int(solver.get("segments", 0)),
                gap=None if solver.get("gap") is None else float(solver["gap"]),
            ),
        )
    except PlanFileError:
        raise
    except KeyError as missing:
        raise PlanFileError(f"plan file lacks the field {missing}; write it as the planner does") from None
    except (TypeError, ValueError, IndexError) as problem:
        raise PlanFileError(f"plan file is malformed: {problem}") from None


def _read(source: str | Path | dict[str, Any]) -> dict[str, Any]:
    if isinstance(source, dict):
        return source
    text = str(source)
    if isinstance(source, str) and text.lstrip().startswith("{"):
        raw = text
    else:
        path = Path(source)
        if not path.is_file():
            raise PlanFileError(f"no plan file at {path}; give the path of a plan.json written by 'autotamp solve --out'")
        raw = path.read_text(encoding="utf-8")
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as problem:
        raise PlanFileError(f"plan file is not valid JSON ({problem.msg} at line {problem.lineno})") from None
    if not isinstance(data, dict):
        raise PlanFileError("plan file must hold a JSON object")
    return data
