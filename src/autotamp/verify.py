"""Independent verification of a plan: what guarantees that a failing plan is never a success.

:func:`verify_plan` re-checks a plan on the continuous path, exactly, against everything a plan
must satisfy: the STL spec (robustness > 0), the speed limit, obstacles, mutual clearance, the
workspace, start and goal positions and the time limit.  Each problem is one :class:`Violation`
whose message names the agent, the region and the times, so a person (or an LLM) can act on it.

Geometric contact is allowed within :data:`CONTACT_TOL` (a plan from a solver sits exactly on
the boundaries it was asked to respect); the spec has no tolerance: robustness 0 fails.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass
from itertools import combinations
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from autotamp.shape import MAGNITUDE
from autotamp.stl.ast import And, Formula
from autotamp.stl.monitor import depth_signal, path_grid, robustness_signal
from autotamp.stl.printer import to_text
from autotamp.stl.signal import Signal, upper_envelope
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.model import Agent, Scenario

__all__ = [
    "ViolationKind",
    "Violation",
    "Verification",
    "verify_plan",
    "CONTACT_TOL",
    "MAGNITUDE",
    "MAX_AGENTS",
    "MAX_WAYPOINTS",
    "SPEED_RTOL",
    "POSITION_TOL",
    "TIME_TOL",
]

ViolationKind = Literal["plan", "spec", "speed", "obstacle", "collision", "workspace", "start", "goal", "time_limit"]

CONTACT_TOL = 1e-7
"""How far a box may reach into an obstacle, another robot's clearance or past the workspace."""
SPEED_RTOL = 1e-6
"""Relative tolerance on the speed limit."""
POSITION_TOL = 1e-6
"""How far the first (last) waypoint may lie from the agent's start (goal)."""
TIME_TOL = 1e-9
"""Tolerance on the start time 0 and on the time limit."""

MAX_AGENTS = 1_000
"""Most trajectories a plan may hold (the plan-file loader refuses more too)."""
MAX_WAYPOINTS = 10_000
"""Most waypoints one trajectory may hold; times and coordinates lie within +-:data:`MAGNITUDE`."""

_NORMS = {"l1": 1, "l2": 2, "linf": np.inf}


@dataclass(frozen=True)
class Violation:
    """One thing wrong with a plan; ``time`` is when it starts, where that is meaningful."""

    kind: ViolationKind
    message: str
    agent: str | None = None
    time: float | None = None


@dataclass(frozen=True)
class Verification:
    """The verdict: ``ok`` exactly when there is no violation."""

    robustness: float | None
    """Robustness of the spec at t=0 (None without a spec or when the plan lacks an agent)."""
    violations: tuple[Violation, ...] = ()

    @property
    def ok(self) -> bool:
        return not self.violations

    def of_kind(self, kind: ViolationKind) -> tuple[Violation, ...]:
        return tuple(v for v in self.violations if v.kind == kind)

    def summary(self) -> str:
        """One line per violation, or ``ok``."""
        return "\n".join(v.message for v in self.violations) if self.violations else "ok"


def verify_plan(plan: Plan, scenario: Scenario, spec: Formula | None = None) -> Verification:
    """Check ``plan`` in ``scenario`` (and against ``spec`` when given) on the continuous path.

    Raises ValueError only when ``spec`` names a region or agent the scenario lacks (a bad
    spec, not a bad plan); everything wrong with the plan is reported as a violation.  A plan
    beyond the bounds (:data:`MAX_AGENTS`, :data:`MAX_WAYPOINTS`, :data:`MAGNITUDE`) is one
    ``plan`` violation, found before anything else is checked.
    """
    oversized = _bounds(plan)
    if oversized is not None:
        return Verification(None, (oversized,))
    structural = list(_structure(plan, scenario))
    trajectories = _matched(plan, scenario)
    violations = list(structural)
    for agent, trajectory in trajectories:
        violations += _start_and_goal(agent, trajectory)
        violations += _speed(agent, trajectory, scenario)
        violations += _time_limit(agent, trajectory, scenario)
        violations += _workspace(agent, trajectory, scenario)
        violations += _obstacles(agent, trajectory, scenario)
    violations += _collisions(trajectories, scenario)
    rho = None
    if spec is not None and not structural:
        rho, spec_violations = _spec(spec, plan, scenario)
        violations += spec_violations
    return Verification(rho, tuple(violations))


# -- structure ------------------------------------------------------------------------------------


def _bounds(plan: Plan) -> Violation | None:
    """A violation when the plan is too large to check: too many agents or waypoints, or too far out."""
    if len(plan) > MAX_AGENTS:
        return Violation("plan", f"the plan has {len(plan)} trajectories, more than {MAX_AGENTS}; "
                         "give one trajectory per agent of the scenario")
    for trajectory in plan:
        if len(trajectory.times) > MAX_WAYPOINTS:
            return Violation("plan", f"agent {trajectory.agent}'s trajectory has {len(trajectory.times)} waypoints, "
                             f"more than {MAX_WAYPOINTS}; thin it out", trajectory.agent)
        if not (np.all(np.abs(trajectory.t) <= MAGNITUDE) and np.all(np.abs(trajectory.p) <= MAGNITUDE)):
            return Violation("plan", f"agent {trajectory.agent}'s trajectory has a time or coordinate beyond "
                             f"+-{MAGNITUDE:g}; give waypoints inside the scenario", trajectory.agent)
    return None


def _matched(plan: Plan, scenario: Scenario) -> list[tuple[Agent, Trajectory]]:
    """The scenario's agents that have a trajectory of the right dimension, with it."""
    by_key = {tr.agent.casefold(): tr for tr in plan}
    pairs = [(agent, by_key.get(agent.name.casefold())) for agent in scenario.agents]
    return [(agent, tr) for agent, tr in pairs if tr is not None and tr.dim == scenario.dim]


def _structure(plan: Plan, scenario: Scenario) -> Iterator[Violation]:
    known = {a.name.casefold() for a in scenario.agents}
    present = {tr.agent.casefold() for tr in plan}
    for agent in scenario.agents:
        if agent.name.casefold() not in present:
            yield Violation(
                "plan",
                f"the plan has no trajectory for agent {agent.name}; it has: {', '.join(plan.agents)}",
                agent.name,
            )
    for trajectory in plan:
        if trajectory.agent.casefold() not in known:
            yield Violation(
                "plan",
                f"the plan has a trajectory for {trajectory.agent}, which is not an agent of {scenario.name} "
                f"({', '.join(scenario.agent_names)})",
                trajectory.agent,
            )
        elif trajectory.dim != scenario.dim:
            yield Violation(
                "plan",
                f"agent {trajectory.agent}'s waypoints are {trajectory.dim}D but {scenario.name} is {scenario.dim}D",
                trajectory.agent,
            )


# -- per agent ------------------------------------------------------------------------------------


def _start_and_goal(agent: Agent, trajectory: Trajectory) -> Iterator[Violation]:
    if abs(trajectory.start_time) > TIME_TOL:
        yield Violation(
            "start",
            f"agent {agent.name}'s first waypoint is at t={trajectory.start_time:.6g}, not at t=0",
            agent.name,
            trajectory.start_time,
        )
    if _far(trajectory.points[0], agent.start):
        yield Violation(
            "start",
            f"agent {agent.name} starts at {_point(trajectory.points[0])}, not at its start {_point(agent.start)}",
            agent.name,
            trajectory.start_time,
        )
    if agent.goal is not None and _far(trajectory.points[-1], agent.goal):
        yield Violation(
            "goal",
            f"agent {agent.name} ends at {_point(trajectory.points[-1])}, not at its goal {_point(agent.goal)}",
            agent.name,
            trajectory.end_time,
        )


def _speed(agent: Agent, trajectory: Trajectory, scenario: Scenario) -> Iterator[Violation]:
    norm_name = scenario.settings.speed_norm
    if norm_name not in _NORMS:
        raise ValueError(f"unknown speed norm {norm_name!r} in {scenario.name}; use one of {', '.join(_NORMS)}")
    limit = agent.vmax * (1 + SPEED_RTOL)
    for (t0, t1, _, _), speed in zip(trajectory.segments(), trajectory.speeds(_NORMS[norm_name])):
        if speed > limit:
            yield Violation(
                "speed",
                f"agent {agent.name} moves at {speed:.6g} ({norm_name}) between t={t0:.6g} and t={t1:.6g}, "
                f"above its vmax {agent.vmax:g}",
                agent.name,
                t0,
            )


def _time_limit(agent: Agent, trajectory: Trajectory, scenario: Scenario) -> Iterator[Violation]:
    if scenario.time_limit is None:
        return
    finish = finish_time(trajectory)
    if finish > scenario.time_limit + TIME_TOL:
        yield Violation(
            "time_limit",
            f"agent {agent.name} finishes at t={finish:.6g}, after the time limit {scenario.time_limit:g}",
            agent.name,
            finish,
        )


def finish_time(trajectory: Trajectory) -> float:
    """When the robot stops for good: the end of its last segment that moves (by over POSITION_TOL)."""
    moves = np.nonzero(np.max(np.abs(np.diff(trajectory.p, axis=0)), axis=1, initial=0.0) > POSITION_TOL)[0]
    return float(trajectory.t[moves[-1] + 1]) if moves.size else trajectory.start_time


def _workspace(agent: Agent, trajectory: Trajectory, scenario: Scenario) -> Iterator[Violation]:
    depth = depth_signal(trajectory, scenario.workspace.shrunk(agent.extent))
    for (a, b), worst in _excursions(-depth, CONTACT_TOL):
        yield Violation(
            "workspace",
            f"agent {agent.name}'s box leaves the workspace {_span(a, b)} (by up to {worst:.3g})",
            agent.name,
            a,
        )


def _obstacles(agent: Agent, trajectory: Trajectory, scenario: Scenario) -> Iterator[Violation]:
    for obstacle in scenario.obstacles:
        depth = depth_signal(trajectory, obstacle.shape.grown(agent.extent, scenario.bloat))
        for (a, b), worst in _excursions(depth, CONTACT_TOL):
            yield Violation(
                "obstacle",
                f"agent {agent.name} hits obstacle {obstacle.label} {_span(a, b)} "
                f"(its box, grown by bloat {scenario.bloat:g}, reaches {worst:.3g} into it)",
                agent.name,
                a,
            )


# -- between agents -------------------------------------------------------------------------------


def _collisions(trajectories: list[tuple[Agent, Trajectory]], scenario: Scenario) -> Iterator[Violation]:
    for (first, path1), (second, path2) in combinations(trajectories, 2):
        needed = scenario.separation(first.name, second.name)
        for (a, b), worst in _excursions(-_separation(path1, path2, needed), CONTACT_TOL):
            yield Violation(
                "collision",
                f"agents {first.name} and {second.name} come too close {_span(a, b)} "
                f"(their boxes, each grown by bloat {scenario.bloat:g}, overlap by up to {worst:.3g})",
                first.name,
                a,
            )


def _separation(path1: Trajectory, path2: Trajectory, needed: NDArray[np.float64]) -> Signal:
    """``max_j (|c1_j - c2_j| - needed_j)``: negative exactly when the two agents are too close.

    ``needed`` is :meth:`Scenario.separation`: both extents plus the bloat around each box.

    On the merged time grid the difference of centres is linear between grid points, so this
    is an upper envelope of ``2 x dim`` lines.
    """
    times = np.union1d(path_grid(path1)[0], path_grid(path2)[0])
    gap = path1.position(times) - path2.position(times)  # times x dim
    lines = np.concatenate([gap - needed, -gap - needed], axis=1).T
    return upper_envelope(times, lines)


# -- the spec -------------------------------------------------------------------------------------


def _spec(spec: Formula, plan: Plan, scenario: Scenario) -> tuple[float, list[Violation]]:
    rho = float(robustness_signal(spec, plan, scenario).at(0.0))
    if rho > 0:
        return rho, []
    parts = spec.args if isinstance(spec, And) else (spec,)
    violations = []
    for part in parts:
        part_rho = rho if len(parts) == 1 else float(robustness_signal(part, plan, scenario).at(0.0))
        if part_rho <= 0:
            what = "the spec" if len(parts) == 1 else "spec conjunct"
            violations.append(
                Violation("spec", f"{what} {to_text(part)} is not satisfied: robustness {part_rho:.6g} <= 0")
            )
    return rho, violations


# -- helpers --------------------------------------------------------------------------------------


def _excursions(signal: Signal, tolerance: float) -> Iterator[tuple[tuple[float, float], float]]:
    """Each maximal interval where ``signal`` exceeds ``tolerance``, with the signal's peak there."""
    for a, b in signal.intervals_above(tolerance):
        yield (a, b), signal.sup_on(a, b if math.isfinite(b) else signal.end + 1.0)


def _far(point: tuple[float, ...], target: tuple[float, ...]) -> bool:
    return len(point) != len(target) or float(np.max(np.abs(np.subtract(point, target)))) > POSITION_TOL


def _point(p: tuple[float, ...]) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in p) + ")"


def _span(a: float, b: float) -> str:
    return f"from t={a:.4g} on" if math.isinf(b) else f"from t={a:.4g} to t={b:.4g}"
