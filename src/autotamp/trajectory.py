"""Piecewise-linear timed-waypoint trajectories: what the planner returns and the monitor reads.

A robot moves in a straight line at constant speed between consecutive waypoints ``(t_k, p_k)``.
Before its first waypoint and after its last one it stays where it is: a robot that has finished
waits at its final position, so formulas may look past the end of a plan.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["Trajectory", "Plan"]


@dataclass(frozen=True)
class Trajectory:
    """Timed waypoints of one agent: strictly increasing times, one point (2D or 3D) each."""

    agent: str
    times: tuple[float, ...]
    points: tuple[tuple[float, ...], ...]

    def __post_init__(self) -> None:
        times = tuple(float(t) for t in self.times)
        points = tuple(tuple(float(x) for x in p) for p in self.points)
        if not times:
            raise ValueError(f"trajectory of {self.agent!r} has no waypoints")
        if len(times) != len(points):
            raise ValueError(f"trajectory of {self.agent!r}: {len(times)} times but {len(points)} points")
        if len({len(p) for p in points}) != 1 or len(points[0]) not in (2, 3):
            raise ValueError(f"trajectory of {self.agent!r}: every point needs the same dimension, 2 or 3")
        if not np.all(np.isfinite(times)) or not np.all(np.isfinite(points)):
            raise ValueError(f"trajectory of {self.agent!r} has a non-finite time or coordinate")
        if any(b <= a for a, b in zip(times, times[1:])):
            raise ValueError(f"trajectory of {self.agent!r}: waypoint times must strictly increase")
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "points", points)

    @classmethod
    def from_waypoints(cls, agent: str, waypoints: Iterable[Sequence[float]]) -> Trajectory:
        """From rows ``[t, x, y(, z)]`` as in plan files."""
        rows = [tuple(row) for row in waypoints]
        return cls(agent, tuple(r[0] for r in rows), tuple(tuple(r[1:]) for r in rows))

    def waypoints(self) -> list[list[float]]:
        """Rows ``[t, x, y(, z)]``."""
        return [[t, *p] for t, p in zip(self.times, self.points)]

    @cached_property
    def t(self) -> NDArray[np.float64]:
        return np.array(self.times)

    @cached_property
    def p(self) -> NDArray[np.float64]:
        return np.array(self.points)

    @property
    def dim(self) -> int:
        return len(self.points[0])

    @property
    def start_time(self) -> float:
        return self.times[0]

    @property
    def end_time(self) -> float:
        return self.times[-1]

    def position(self, time: ArrayLike) -> NDArray[np.float64]:
        """Position at each time, held constant outside the waypoints' span."""
        tq = np.asarray(time, dtype=float)
        return np.stack([np.interp(tq, self.t, self.p[:, j]) for j in range(self.dim)], axis=-1)

    def segments(self) -> Iterator[tuple[float, float, NDArray[np.float64], NDArray[np.float64]]]:
        """``(t0, t1, p0, p1)`` for each straight piece."""
        for k in range(len(self.times) - 1):
            yield self.times[k], self.times[k + 1], self.p[k], self.p[k + 1]

    def speeds(self, norm: float = 2) -> NDArray[np.float64]:
        """Speed on each segment in the given vector norm (2, 1 or ``np.inf``)."""
        if len(self.times) < 2:
            return np.zeros(0)
        return np.linalg.norm(np.diff(self.p, axis=0), ord=norm, axis=1) / np.diff(self.t)


@dataclass(frozen=True)
class Plan:
    """One trajectory per agent, in the scenario's agent order."""

    trajectories: tuple[Trajectory, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "trajectories", tuple(self.trajectories))
        names = [tr.agent for tr in self.trajectories]
        if not names:
            raise ValueError("a plan needs at least one trajectory")
        if len(set(names)) != len(names):
            raise ValueError(f"a plan has two trajectories for one agent: {names}")

    @classmethod
    def single(cls, trajectory: Trajectory) -> Plan:
        return cls((trajectory,))

    @property
    def agents(self) -> tuple[str, ...]:
        return tuple(tr.agent for tr in self.trajectories)

    @cached_property
    def by_agent(self) -> Mapping[str, Trajectory]:
        return {tr.agent: tr for tr in self.trajectories}

    def __getitem__(self, agent: str) -> Trajectory:
        return self.by_agent[agent]

    def __iter__(self) -> Iterator[Trajectory]:
        return iter(self.trajectories)

    def __len__(self) -> int:
        return len(self.trajectories)

    @property
    def end_time(self) -> float:
        return max(tr.end_time for tr in self.trajectories)
