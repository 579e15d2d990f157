"""Piecewise-linear timed waypoints as decision variables: one :class:`PathVars` per agent.

Waypoint ``k`` of ``N`` is ``(t_k, p_k)``; ``t_0 = 0`` and ``p_0`` is the start (constants), a
hard goal fixes ``p_N``.  Segment ``k < N`` is the straight move from ``p_k`` to ``p_{k+1}``
during ``[t_k, t_{k+1}]``; segment ``N``, the *tail*, is the rest at ``p_N`` from ``t_N`` on (the
monitor holds a finished robot at its last position).  Times only need to be non-decreasing: a
segment of zero duration is a waypoint the plan does not use, and is dropped from the result.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.model import Expr, ModelBuilder
from autotamp.trajectory import Trajectory
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, Scenario

__all__ = ["PathVars", "speed_directions", "build_path", "dot", "waypoint_values", "set_waypoints", "extract_trajectory", "merged_trajectory"]

_MERGE_S = 1e-7
"""Waypoints closer in time than this are one waypoint in the returned trajectory."""


@dataclass(frozen=True)
class PathVars:
    """The waypoint variables of one agent (expressions: constants where the value is fixed)."""

    agent: Agent
    t: tuple[Expr, ...]
    p: tuple[tuple[Expr, ...], ...]
    horizon: float
    """Upper bound on every waypoint time (the agent's finish-time limit)."""

    @property
    def segments(self) -> int:
        """``N``: the number of straight segments (the tail not counted)."""
        return len(self.t) - 1

    @property
    def name(self) -> str:
        return self.agent.name

    @property
    def finish(self) -> Expr:
        return self.t[-1]

    @property
    def columns(self) -> NDArray[np.int64]:
        """Model columns of the waypoint variables (times and free coordinates)."""
        exprs = [*self.t, *(c for p in self.p for c in p)]
        return np.array(sorted({i for e in exprs for i in e.terms}), dtype=np.int64)

    def given(self, k: int) -> NDArray[np.float64] | None:
        """Waypoint ``k``'s position where it is given (the start, a hard goal); None where planned."""
        point = self.p[k]
        return np.array([c.const for c in point]) if all(c.is_constant for c in point) else None

    def segment_ends(self, k: int) -> tuple[int, ...]:
        """Waypoints of segment ``k`` (one for the tail)."""
        return (k,) if k == self.segments else (k, k + 1)


@lru_cache(maxsize=None)
def speed_directions(norm: str, dim: int) -> tuple[NDArray[np.float64], float]:
    """Rows ``D`` and a factor ``c`` with ``{d : D d <= c}`` inside the unit ball of ``norm``.

    ``l1`` and ``linf`` are exact; ``l2`` is a polytope inscribed in the ball (16 directions in
    2D, 26 in 3D), so the planned speed never exceeds vmax in any norm the monitor may use.
    """
    if norm == "l1":
        return np.array(list(itertools.product((1.0, -1.0), repeat=dim))), 1.0
    if norm == "linf":
        return np.vstack([np.eye(dim), -np.eye(dim)]), 1.0
    if norm != "l2":
        raise ValueError(f"unknown speed norm {norm!r}; use l1, l2 or linf")
    if dim == 2:
        k = 16
        angles = 2 * math.pi * np.arange(k) / k
        return np.column_stack([np.cos(angles), np.sin(angles)]), math.cos(math.pi / k)
    directions = np.array([d for d in itertools.product((-1.0, 0.0, 1.0), repeat=dim) if any(d)])
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    return directions, 1.0 / _max_vertex_norm(directions)


def _max_vertex_norm(normals: NDArray[np.float64]) -> float:
    """Largest norm of a vertex of ``{d : normals d <= 1}`` (a bounded polytope)."""
    dim = normals.shape[1]
    worst = 0.0
    for rows in itertools.combinations(range(len(normals)), dim):
        a = normals[list(rows)]
        if abs(np.linalg.det(a)) < 1e-9:
            continue
        vertex = np.linalg.solve(a, np.ones(dim))
        if np.all(normals @ vertex <= 1 + 1e-9):
            worst = max(worst, float(np.linalg.norm(vertex)))
    return worst


def build_path(
    builder: ModelBuilder,
    scenario: Scenario,
    agent: Agent,
    segments: int,
    horizon: float,
    speed_factor: float,
    margin: float,
) -> PathVars:
    """Waypoint variables for ``agent`` with the workspace, speed-limit and goal rows.

    The robot's box keeps ``margin`` from the workspace border at planned waypoints (given ones,
    the start and a hard goal, may touch it: :meth:`Scenario.fits`); times stay within ``horizon``.
    """
    room = scenario.workspace.shrunk(np.asarray(agent.extent, dtype=float), margin)
    if room.is_empty:
        raise ValueError(f"agent {agent.name!r} is larger than the workspace; reduce its extent")
    lower, upper = room.lower, room.upper
    times: list[Expr] = [Expr(const=0.0)]
    points: list[tuple[Expr, ...]] = [tuple(Expr(const=float(x)) for x in agent.start)]
    for k in range(1, segments + 1):
        times.append(builder.continuous(0.0, horizon))
        if k == segments and agent.goal is not None:
            points.append(tuple(Expr(const=float(x)) for x in agent.goal))
        else:
            points.append(tuple(builder.continuous(lo, hi) for lo, hi in zip(lower, upper)))
    path = PathVars(agent, tuple(times), tuple(points), horizon)
    if not room.is_box:
        for k in range(1, segments + 1):
            if path.given(k) is None:
                _inside(builder, room, points[k], f"workspace of {agent.name}")
    _speed_rows(builder, path, scenario.settings.speed_norm, agent.vmax * speed_factor)
    return path


def _inside(builder: ModelBuilder, shape: Polytope, point: tuple[Expr, ...], why: str) -> None:
    for normal, offset in zip(shape.A, shape.b):
        builder.at_most(dot(normal, point), float(offset), why=why)


def dot(normal: NDArray[np.float64], point: tuple[Expr, ...]) -> Expr:
    """``normal . point`` for a point of expressions."""
    out = Expr()
    for coef, coord in zip(normal, point):
        if coef != 0.0:
            out = out + coord * float(coef)
    return out


def _speed_rows(builder: ModelBuilder, path: PathVars, norm: str, vmax: float) -> None:
    directions, factor = speed_directions(norm, path.agent.dim)
    for k in range(path.segments):
        step = tuple(b - a for a, b in zip(path.p[k], path.p[k + 1]))
        duration = path.t[k + 1] - path.t[k]
        builder.at_least(duration, 0.0, why=f"time order of {path.name}")
        for d in directions:
            builder.at_most(dot(d, step) - duration * (vmax * factor), 0.0, why=f"speed limit of {path.name}")


def waypoint_values(path: PathVars, x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Times ``(N+1,)`` and points ``(N+1, dim)`` of ``path`` in the solution ``x``."""
    times = np.array([e.value(x) for e in path.t])
    points = np.array([[e.value(x) for e in p] for p in path.p])
    return times, points


def set_waypoints(path: PathVars, times: NDArray[np.float64], points: NDArray[np.float64], x: NDArray[np.float64]) -> None:
    """Write waypoints into the solution vector ``x`` (the inverse of :func:`waypoint_values`).

    Waypoints that are constants of the model (the start, a hard goal) are left as they are.
    """
    values = [*times, *np.asarray(points, dtype=float).ravel()]
    exprs = [*path.t, *(c for p in path.p for c in p)]
    for expr, value in zip(exprs, values, strict=True):
        if expr.terms:
            ((column, coef),) = expr.terms.items()
            x[column] = (value - expr.const) / coef


def extract_trajectory(path: PathVars, x: NDArray[np.float64]) -> Trajectory:
    """The agent's trajectory in solution ``x``, waypoints of (near) zero duration merged away.

    A run of waypoints at one time keeps its first waypoint, except the run that ends the plan,
    which keeps its last (the hard goal).  Either way the straight moves that remain respect the
    speed limit (triangle inequality over the merged moves) and the start and goal stay exact.
    """
    times, points = waypoint_values(path, x)
    return merged_trajectory(path.name, times, points)


def merged_trajectory(agent: str, times: NDArray[np.float64], points: NDArray[np.float64]) -> Trajectory:
    """The trajectory of timed waypoints, those of (near) zero duration merged away as in :func:`extract_trajectory`."""
    times = np.maximum.accumulate(np.maximum(times, 0.0))
    kept = [0]
    for k in range(1, len(times)):
        if times[k] - times[kept[-1]] > _MERGE_S:
            kept.append(k)
        elif k == len(times) - 1 and kept[-1] != 0:
            kept[-1] = k
    return Trajectory(agent, tuple(float(times[k]) for k in kept), tuple(tuple(map(float, points[k])) for k in kept))
