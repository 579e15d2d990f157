"""The exact continuous-time STL monitor: robustness of a formula over a plan.

Atoms are computed from the exact geometry.  Along one straight piece of a trajectory the centre
moves linearly, so each facet distance ``b_i - a_i . p(t)`` is a linear function of time and the
signed depth ``min_i (b_i - a_i . p(t))`` is their lower envelope: piecewise linear, with kinks
where two facet lines cross.  Those times are computed exactly (:mod:`autotamp.stl.signal`), so
nothing happens "between samples": a path that cuts through a region between two waypoints is
seen.  The operators then act on these signals exactly.

Semantics (shared with the planner):

- ``enter(R)``: depth of the centre in ``R.shrunk(extent)`` (the robot's box lies inside R);
- ``not_enter(R)``: ``max_i (a_i . p - b_i)`` over ``R.grown(extent, bloat)`` (the box grown by the
  bloat keeps clear of R);
- ``!``, ``&``, ``|``, ``->``, ``<->``, ``F``, ``G``, ``U``: the standard robust semantics, with
  ``inf`` meaning the scenario's horizon;
- ``any``/``all``: max/min over the scenario's agents; an atom without an agent means the agent
  bound by the nearest ``any``/``all``, or the only agent of a single-agent scenario.

Signals live on ``[0, inf)``; trajectories hold their position before their first and after their
last waypoint, so windows that reach past the end of a plan are exact too.

Boundary convention: a plan *satisfies* a formula when its robustness is strictly positive.  Zero
means "on the boundary" (touching a region it must avoid, or just reaching one it must enter),
which does not count, so a plan reported as satisfying keeps a positive margin.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from autotamp.stl.ast import (
    All,
    Always,
    And,
    Any,
    Atom,
    Constant,
    Enter,
    Eventually,
    Formula,
    Iff,
    Implies,
    Interval,
    Not,
    NotEnter,
    Or,
    Until,
)
from autotamp.stl.printer import to_text
from autotamp.stl.signal import Signal, lower_envelope, maximum, minimum, until
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.geometry import Polytope
from autotamp.world.model import Region, Scenario

__all__ = ["robustness_signal", "robustness", "satisfies", "depth_signal", "path_grid"]


def robustness_signal(formula: Formula, plan: Plan, scenario: Scenario) -> Signal:
    """Robustness of ``formula`` at every time ``t >= 0``, exact for the continuous plan.

    Raises ValueError naming the problem when the formula names an unknown region or agent, or
    the plan lacks a trajectory the formula needs.
    """
    return _Monitor(plan, scenario).signal(formula, None)


def robustness(formula: Formula, plan: Plan, scenario: Scenario, time: float = 0.0) -> float:
    """Robustness of ``formula`` at ``time`` (default 0): positive when satisfied with that margin."""
    if time < 0:
        raise ValueError(f"robustness is defined from t=0 on, got time {time:g}")
    return float(robustness_signal(formula, plan, scenario).at(time))


def satisfies(formula: Formula, plan: Plan, scenario: Scenario, time: float = 0.0) -> bool:
    """Whether the plan satisfies ``formula`` at ``time``: robustness strictly above 0."""
    return robustness(formula, plan, scenario, time) > 0


def path_grid(trajectory: Trajectory) -> tuple[np.ndarray, np.ndarray]:
    """Times from 0 on where the path may turn (0 and every later waypoint) and the positions there.

    Between consecutive grid times the centre moves in a straight line at constant speed.
    """
    later = trajectory.t[trajectory.t > 0]
    times = np.concatenate([[0.0], later])
    return times, trajectory.position(times)


def depth_signal(trajectory: Trajectory, shape: Polytope) -> Signal:
    """Signed depth ``min_i (b_i - a_i . p(t))`` of the centre in ``shape``, for ``t >= 0``.

    Positive inside, zero on the boundary, negative outside; exact along the straight pieces.
    """
    if trajectory.dim != shape.dim:
        raise ValueError(f"trajectory of {trajectory.agent!r} is {trajectory.dim}D but the region is {shape.dim}D")
    times, points = path_grid(trajectory)
    facet_distances = shape.b[:, None] - shape.A @ points.T  # facets x times
    return lower_envelope(times, facet_distances)


@dataclass
class _Monitor:
    """One evaluation: the plan, the scenario, and caches of what was already computed."""

    plan: Plan
    scenario: Scenario
    _signals: dict[tuple[Formula, str | None], Signal] = field(default_factory=dict)

    def signal(self, node: Formula, agent: str | None) -> Signal:
        if isinstance(node, Atom) and node.agent is not None:
            agent = None  # an atom that names its agent does not depend on the binding
        key = (node, agent)
        if key not in self._signals:
            self._signals[key] = self._compute(node, agent)
        return self._signals[key]

    def _compute(self, node: Formula, agent: str | None) -> Signal:
        match node:
            case Constant(value=value):
                return Signal.constant(np.inf if value else -np.inf)
            case Enter() | NotEnter():
                return self._atom(node, agent)
            case Not(child=child):
                return -self.signal(child, agent)
            case And(args=args):
                return minimum(*(self.signal(a, agent) for a in args))
            case Or(args=args):
                return maximum(*(self.signal(a, agent) for a in args))
            case Implies(left=left, right=right):
                return maximum(-self.signal(left, agent), self.signal(right, agent))
            case Iff(left=left, right=right):
                a, b = self.signal(left, agent), self.signal(right, agent)
                return minimum(maximum(-a, b), maximum(a, -b))
            case Eventually(interval=interval, child=child):
                return self.signal(child, agent).sup_window(*self._window(interval))
            case Always(interval=interval, child=child):
                return self.signal(child, agent).inf_window(*self._window(interval))
            case Until(left=left, interval=interval, right=right):
                return until(self.signal(left, agent), self.signal(right, agent), *self._window(interval))
            case Any(child=child):
                return maximum(*(self.signal(child, a) for a in self.scenario.agent_names))
            case All(child=child):
                return minimum(*(self.signal(child, a) for a in self.scenario.agent_names))
        raise TypeError(f"not an STL formula node: {node!r}")

    def _window(self, interval: Interval) -> tuple[float, float]:
        return interval.resolve(self.scenario.horizon)

    def _atom(self, atom: Atom, bound: str | None) -> Signal:
        agent_name = self._agent_of(atom, bound)
        agent = self.scenario.agent(agent_name)
        region = self._region(atom)
        trajectory = self._trajectory(agent_name, atom)
        if isinstance(atom, Enter):
            return depth_signal(trajectory, self.scenario.inside(region.name, agent_name))
        return -depth_signal(trajectory, region.shape.grown(agent.extent, self.scenario.bloat))

    def _agent_of(self, atom: Atom, bound: str | None) -> str:
        if atom.agent is not None:
            try:
                return self.scenario.agent(atom.agent).name
            except KeyError:
                raise ValueError(
                    f"unknown agent {atom.agent!r} in {to_text(atom)}; known: {', '.join(self.scenario.agent_names)}"
                ) from None
        if bound is not None:
            return bound
        if len(self.scenario.agents) == 1:
            return self.scenario.agents[0].name
        raise ValueError(
            f"{to_text(atom)} names no agent in a multi-agent scenario; write e.g. "
            f"{to_text(type(atom)(atom.region, self.scenario.agent_names[0]))} or wrap it in any(...)/all(...)"
        )

    def _region(self, atom: Atom) -> Region:
        try:
            return self.scenario.region(atom.region)
        except KeyError:
            raise ValueError(
                f"unknown region {atom.region!r} in {to_text(atom)}; known: {', '.join(self.scenario.region_names)}"
            ) from None

    def _trajectory(self, agent: str, atom: Atom) -> Trajectory:
        by_key = {name.casefold(): tr for name, tr in self.plan.by_agent.items()}
        try:
            return by_key[agent.casefold()]
        except KeyError:
            raise ValueError(
                f"{to_text(atom)} needs a trajectory for agent {agent!r}; the plan has: {', '.join(self.plan.agents)}"
            ) from None
