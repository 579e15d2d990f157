"""The world model: a scenario is a workspace, named regions, agents, a horizon and planner settings.

These are plain immutable values.  Scenario files (YAML/JSON) are read and validated into them by
:mod:`autotamp.world.files`; the STL monitor and the planner read them.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from autotamp.world.geometry import Polytope

__all__ = [
    "Region",
    "Agent",
    "PlannerSettings",
    "DesignChoice",
    "DrawRule",
    "TimeLimitRule",
    "Scenario",
    "Points",
    "TOUCH_TOL",
]

TOUCH_TOL = 1e-9
"""How far a box at a given point may reach past a boundary and still only touch it (rounding).

The one boundary rule for given points (starts, goals): a box may touch the workspace border
and the regions it avoids, never reach into them.  :meth:`Scenario.fits`,
:meth:`Scenario.touched` and the planner's rows for given waypoints all apply it.
"""

Points = Mapping[str, Sequence[float]] | Sequence[Sequence[float]]
"""One point per agent: by agent name, or a sequence in the scenario's agent order."""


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
    synonyms: tuple[str, ...] = ()
    """Other words an instruction may use for it ("pantry", "larder"), besides its function."""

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
class DesignChoice:
    """A choice the published material leaves open, and the one-line reason for what we chose."""

    choice: str
    reason: str


@dataclass(frozen=True)
class DrawRule:
    """How one kind of case draws its agents' starts and goals (uniformly, seeded).

    An agent listed in ``starts`` (``goals``) draws its start (goal) uniformly in that box; any
    other agent starts at its nominal start moved by up to ``jitter`` along each axis, and keeps
    its nominal goal.  A draw is redrawn while the agent's box, grown by the bloat, touches an
    obstacle, a region of a kind in ``clear_of``, the workspace border or an agent drawn before.
    """

    name: str
    starts: tuple[tuple[str, Polytope], ...] = ()
    goals: tuple[tuple[str, Polytope], ...] = ()
    jitter: float = 0.0
    clear_of: tuple[str, ...] = ()
    """Region kinds (besides obstacles, always avoided) that starts and goals keep clear of."""

    def start_area(self, agent: str) -> Polytope | None:
        """The box ``agent`` draws its start in, if this rule gives one."""
        return _lookup(self.starts, agent)

    def goal_area(self, agent: str) -> Polytope | None:
        """The box ``agent`` draws its goal in, if this rule gives one."""
        return _lookup(self.goals, agent)

    def area(self, agent: Agent, goal: bool = False) -> Polytope | None:
        """Where ``agent``'s start (or goal) is drawn: its box, or the jitter box around its nominal
        start; None when it keeps its nominal point."""
        if goal:
            return self.goal_area(agent.name)
        box = self.start_area(agent.name)
        if box is None and self.jitter > 0:
            start = np.asarray(agent.start, dtype=float)
            box = Polytope.box(start - self.jitter, start + self.jitter)
        return box


def _lookup(pairs: tuple[tuple[str, Polytope], ...], agent: str) -> Polytope | None:
    key = agent.casefold()
    return next((box for name, box in pairs if name.casefold() == key), None)


@dataclass(frozen=True)
class TimeLimitRule:
    """A case's hard time limit: the finish time of the gold-spec, time-optimal plan at reduced speed.

    The evaluation plans the gold spec with every agent's vmax scaled by ``speed_factor`` and
    takes the latest finish time of that plan as the case's :attr:`Scenario.time_limit`.
    """

    speed_factor: float = 0.8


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
    reference_spec: str = ""
    """The scenario's reference task as STL text in the project's syntax (empty when none)."""
    choices: tuple[DesignChoice, ...] = ()
    """Every designed choice (what the published material does not fix), each with its reason."""
    sampling: tuple[DrawRule, ...] = ()
    """Rules for case-level start/goal draws (see :mod:`autotamp.world.sampling`)."""
    time_limit_rule: TimeLimitRule | None = None
    """How a case's hard time limit is set, where cases have one that is not fixed here."""
    family: str = ""
    """The environment this scenario is an instance of (``chip`` for ``chip-env2``); empty: itself."""

    @property
    def environment(self) -> str:
        """The environment's name: :attr:`family`, or the scenario's own name."""
        return self.family or self.name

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

    def inside(self, region: str, agent: str) -> Polytope:
        """Where ``agent``'s centre may be for its whole box to lie inside ``region`` (what ``enter``
        means); empty where the box does not fit.  Computed once per region and agent."""
        return self._inside[self.region(region).name, self.agent(agent).name]

    @cached_property
    def _inside(self) -> Mapping[tuple[str, str], Polytope]:
        return {(r.name, a.name): r.shape.shrunk(a.extent) for r in self.regions for a in self.agents}

    # -- clearance ------------------------------------------------------------------------------
    def inflated(self, region: Region | str, agent: str) -> Polytope:
        """Where ``agent``'s centre is when its box, grown by the bloat, touches ``region``."""
        shape = (self.region(region) if isinstance(region, str) else region).shape
        return shape.grown(self.extent(agent), self.bloat)

    def reach(self, agent: str, point: ArrayLike, region: Region | str) -> float:
        """How far ``agent``'s box at ``point``, grown by the bloat, reaches into ``region``.

        Positive: the distance to move it out (past the nearest facet); zero: it touches;
        negative: it keeps at least that far clear.
        """
        return float(self.inflated(region, agent).depth(np.asarray(point, dtype=float)))

    def touched(self, agent: str, point: ArrayLike, regions: Iterable[Region] | None = None) -> Region | None:
        """The first of ``regions`` (default: the obstacles) that ``agent`` at ``point`` reaches into.

        The agent's box grown by the bloat may touch a region's boundary (see :data:`TOUCH_TOL`).
        """
        p = np.asarray(point, dtype=float)
        for region in self.obstacles if regions is None else regions:
            if not self.inflated(region, agent).beyond(p, TOUCH_TOL).any():
                return region
        return None

    def fits(self, agent: str, point: ArrayLike) -> bool:
        """Whether ``agent``'s box at ``point`` lies inside the workspace, border included."""
        room = self.workspace.shrunk(self.extent(agent))
        return not room.is_empty and bool(room.contains(np.asarray(point, dtype=float), TOUCH_TOL))

    def separation(self, first: str, second: str) -> NDArray[np.float64]:
        """Per-axis distance below which two agents' boxes, each grown by the bloat, overlap.

        Two agents are clear of each other when, along some axis, their centres are at least
        this far apart.
        """
        return self.extent(first) + self.extent(second) + 2 * self.bloat

    # -- case helpers ---------------------------------------------------------------------------
    def with_starts(self, starts: Points) -> Scenario:
        """This scenario with the given agents' starts replaced."""
        return self._with_points(starts, "start")

    def with_goals(self, goals: Points) -> Scenario:
        """This scenario with the given agents' hard goals replaced."""
        return self._with_points(goals, "goal")

    def with_time_limit(self, time_limit: float | None) -> Scenario:
        """This scenario with a hard time limit (``None``: none)."""
        if time_limit is not None and not time_limit > 0:
            raise ValueError(f"time limit must be positive, got {time_limit:g}")
        return replace(self, time_limit=None if time_limit is None else float(time_limit))

    def _with_points(self, points: Points, attribute: str) -> Scenario:
        if isinstance(points, Mapping):
            named = {self.agent(name).name: p for name, p in points.items()}
        else:
            if len(points) != len(self.agents):
                raise ValueError(f"{len(points)} {attribute}s given for {len(self.agents)} agents")
            named = {agent.name: p for agent, p in zip(self.agents, points)}
        agents = []
        for agent in self.agents:
            if agent.name in named:
                point = tuple(float(x) for x in named[agent.name])
                if len(point) != self.dim:
                    raise ValueError(
                        f"{attribute} of {agent.name!r} has {len(point)} coordinates; the scenario is {self.dim}D"
                    )
                agent = replace(agent, **{attribute: point})
            agents.append(agent)
        return replace(self, agents=tuple(agents))
