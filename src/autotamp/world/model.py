"""The world model: a scenario is a workspace, named regions, agents, a horizon and planner settings.

These are plain immutable values.  Scenario files (YAML/JSON) are read and validated into them by
:mod:`autotamp.world.files`; the STL monitor and the planner read them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from autotamp.world.geometry import Polytope

__all__ = ["Region", "Agent", "PlannerSettings", "Scenario"]


@dataclass(frozen=True)
class Region:
    """A named convex region.  ``obstacle`` regions are avoided at all times, whatever the spec says."""

    name: str
    shape: Polytope
    colour: str = "grey"
    kind: str = "room"
    obstacle: bool = False
    function: str = ""
    """What an instruction may call it ("master bedroom", "restroom"); defaults to ``kind``."""

    @property
    def label(self) -> str:
        """``colour name``, as in the state sequences the LLM reads (``cyan kitchen``)."""
        return f"{self.colour} {self.name}"


@dataclass(frozen=True)
class Agent:
    """A robot: a point with an axis-aligned box of half-sizes ``extent`` around it."""

    name: str
    start: tuple[float, ...]
    extent: tuple[float, ...]
    vmax: float
    goal: tuple[float, ...] | None = None
    """Hard end point: when set, the last waypoint equals it."""

    @property
    def dim(self) -> int:
        return len(self.start)


@dataclass(frozen=True)
class PlannerSettings:
    """How the planner discretises and pads the problem."""

    segments: int = 20
    bloat: float = 0.05
    """Clearance kept from obstacles and ``not_enter`` regions, and between agents, beyond extents."""
    speed_norm: str = "l1"
    """Norm of the speed limit: ``l1`` (as the reference), ``l2`` or ``linf``."""


@dataclass(frozen=True)
class Scenario:
    """Everything the planner and the monitor need to know about one world."""

    name: str
    workspace: Polytope
    regions: tuple[Region, ...]
    agents: tuple[Agent, ...]
    horizon: float
    settings: PlannerSettings = field(default_factory=PlannerSettings)
    time_limit: float | None = None
    """Hard limit on every agent's finish time, where the scenario has one."""
    description: str = ""

    @property
    def dim(self) -> int:
        return self.workspace.dim

    @property
    def bloat(self) -> float:
        return self.settings.bloat

    @property
    def is_multi_agent(self) -> bool:
        return len(self.agents) > 1

    @property
    def region_names(self) -> tuple[str, ...]:
        return tuple(r.name for r in self.regions)

    @property
    def agent_names(self) -> tuple[str, ...]:
        return tuple(a.name for a in self.agents)

    @cached_property
    def _regions_by_key(self) -> Mapping[str, Region]:
        return {r.name.casefold(): r for r in self.regions}

    @cached_property
    def _agents_by_key(self) -> Mapping[str, Agent]:
        return {a.name.casefold(): a for a in self.agents}

    def region(self, name: str) -> Region:
        """The region called ``name`` (case-insensitive); KeyError naming the known ones otherwise."""
        try:
            return self._regions_by_key[name.casefold()]
        except KeyError:
            raise KeyError(f"unknown region {name!r}; known: {', '.join(self.region_names)}") from None

    def agent(self, name: str) -> Agent:
        """The agent called ``name`` (case-insensitive)."""
        try:
            return self._agents_by_key[name.casefold()]
        except KeyError:
            raise KeyError(f"unknown agent {name!r}; known: {', '.join(self.agent_names)}") from None

    @property
    def obstacles(self) -> tuple[Region, ...]:
        return tuple(r for r in self.regions if r.obstacle)

    def extent(self, agent: str) -> NDArray[np.float64]:
        return np.asarray(self.agent(agent).extent, dtype=float)
