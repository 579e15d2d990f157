"""One planning model: waypoint variables for every agent, the spec, obstacles, clearance, objective.

:class:`PlanModel` owns a :class:`ModelBuilder` so that clearance rows can be added after a solve
(lazy collisions) and the model rebuilt in one go.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.allocate import greedy_choice, pins
from autotamp.planner.cell_rows import CellPicks, pick_cells
from autotamp.planner.collisions import conflicts, separation
from autotamp.planner.cover import cover
from autotamp.planner.encode import Encoder
from autotamp.planner.model import Expr, Model, ModelBuilder, total
from autotamp.planner.paths import PathVars, build_path, extract_trajectory, set_waypoints, waypoint_values
from autotamp.planner.prepare import check_model_size
from autotamp.stl.ast import Formula, NotEnter
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = ["Objective", "EncodingSettings", "PlanModel", "time_cap"]

Objective = Literal["time", "robustness"]

SPEED_FACTOR = 1 - 1e-5
"""The planned speed stays this fraction under vmax, so solver round-off never exceeds it."""

Pair = tuple[str, int, str, int]
Waypoints = tuple[NDArray[np.float64], NDArray[np.float64]]
"""One agent's waypoint times ``(N+1,)`` and points ``(N+1, dim)``."""


@dataclass(frozen=True)
class EncodingSettings:
    """How one model is built."""

    segments: int
    margin: float = 1e-3
    """Robustness every atom of the spec keeps, and clearance kept beyond obstacles and agents."""
    objective: Objective = "time"
    order_cuts: bool = True
    lazy: bool = True
    """Add inter-agent clearance rows only once a solution is found violating them."""
    cells: bool = False
    """Obstacles as free cells (:mod:`autotamp.planner.cell_rows`) where the shapes allow, for the
    time objective: one cell per segment instead of a facet per obstacle and segment."""


def time_cap(scenario: Scenario) -> float:
    """Latest finish time a plan may have: just inside the hard time limit, else the horizon."""
    if scenario.time_limit is not None:
        return float(scenario.time_limit) * (1 - 1e-9) - 1e-9
    return float(scenario.horizon)


class PlanModel:
    """The MILP of one scenario, a list of prepared formulas and a segment count."""

    def __init__(
        self,
        scenario: Scenario,
        formulas: Sequence[Formula],
        settings: EncodingSettings,
        movers: Collection[str] | None = None,
    ) -> None:
        """``movers``: the agents kept clear of obstacles (default all); the others are meant to be
        pinned to paths known to be clear (:meth:`model` with ``fixed``).

        ModelTooLarge (a SpecError) before anything is built when the estimate is above the bounds
        (:func:`~autotamp.planner.prepare.check_model_size`)."""
        check_model_size(scenario, formulas, settings.segments, settings.lazy)
        self.scenario = scenario
        self.formulas = tuple(formulas)
        self.settings = settings
        self.builder = b = ModelBuilder()
        cap = time_cap(scenario)
        self.paths: dict[str, PathVars] = {
            agent.name: build_path(b, scenario, agent, settings.segments, cap, SPEED_FACTOR, settings.margin)
            for agent in scenario.agents
        }
        if settings.objective == "robustness":
            scale = float(np.max(scenario.workspace.upper - scenario.workspace.lower))
            self.margin: Expr = b.continuous(settings.margin, max(scale, settings.margin))
        else:
            self.margin = Expr(const=settings.margin)
        self.encoder = Encoder(b, scenario, self.paths, self.margin, settings.margin, settings.order_cuts)
        for agent in self.paths if movers is None else movers:
            picks = self._cell_picks(agent, formulas) if settings.cells else None
            if picks is not None:
                self.encoder.cells[agent] = picks
                continue
            for region in scenario.obstacles:
                self.encoder.avoid_obstacle(agent, region.name)
        for formula in formulas:
            self.encoder.require(formula)
        finish = total(path.finish for path in self.paths.values())
        self.objective: Expr = finish
        """What the model minimises: the total finish time, or for ``robustness`` minus the margin
        plus a small share of the finish time (the earliest among the most robust plans)."""
        if settings.objective == "robustness":
            self.objective = finish * (1e-3 / max(cap * len(self.paths), 1.0)) - self.margin
        b.minimise(self.objective)
        self.base_columns = b.num_cols
        """Columns of everything but the lazily added rows' binaries: the same in every copy."""
        self.pairs: set[Pair] = set()
        if not settings.lazy:
            self.add_pairs(self._every_pair())

    def _cell_picks(self, agent: str, formulas: Sequence[Formula]) -> CellPicks | None:
        """The cell rows of ``agent`` on maximal free boxes (:mod:`autotamp.planner.cover`), labelled by the
        regions its ``not_enter`` atoms name; None where not exact."""
        if self.settings.objective != "time":
            return None
        shut = frozenset(atom.region for f in formulas for atom in f.atoms() if isinstance(atom, NotEnter) and atom.agent == agent)
        cells = cover(self.scenario, agent, self.settings.margin, sorted(shut))
        return None if cells is None else pick_cells(self.builder, self.paths[agent], cells, shut)

    def fresh_copy(self) -> PlanModel:
        """The same model without the clearance rows added so far (same columns up to ``base_columns``)."""
        return PlanModel(self.scenario, self.formulas, self.settings)

    # -- clearance ------------------------------------------------------------------------------
    def _every_pair(self) -> list[Pair]:
        names = list(self.paths)
        out = []
        for x, first in enumerate(names):
            for second in names[x + 1 :]:
                for i in range(self.settings.segments + 1):
                    for j in range(self.settings.segments + 1):
                        out.append((first, i, second, j))
        return out

    def add_pairs(self, pairs: Iterable[Pair]) -> int:
        """Clearance rows for segment pairs not yet constrained; how many were new."""
        new = 0
        for pair in pairs:
            if pair not in self.pairs:
                self.pairs.add(pair)
                self.encoder.separate(*pair)
                new += 1
        return new

    def agent_pairs(self) -> list[tuple[str, str]]:
        names = list(self.paths)
        return [(a, b) for k, a in enumerate(names) for b in names[k + 1 :]]

    def pairs_with(self, agent: str, others: Iterable[str]) -> list[tuple[str, str]]:
        """The agent pairs of ``agent`` with each of ``others``, each in the model's agent order."""
        names = list(self.paths)
        return [(agent, other) if names.index(agent) < names.index(other) else (other, agent) for other in others]

    def clearance_conflicts(self, x: NDArray[np.float64], among: Iterable[tuple[str, str]] | None = None) -> list[Pair]:
        """Segment pairs of the solution ``x`` whose agents come too close (exact, continuous time).

        Too close means within the separation plus half the margin, so a pair that already has
        its rows (which keep the whole margin) is never reported again.  ``among`` restricts the
        check to some pairs of agents.
        """
        values = self.waypoints(x)
        out: list[Pair] = []
        for first, second in self.agent_pairs() if among is None else among:
            agents = self.paths[first].agent, self.paths[second].agent
            gap = separation(*agents, self.scenario.bloat) + self.settings.margin / 2
            for i, j in conflicts(values[first], values[second], gap):
                out.append((first, i, second, j))
        return out

    # -- model and solution ---------------------------------------------------------------------
    def model(
        self, fixed: Iterable[str] = (), x: NDArray[np.float64] | None = None, pins: Mapping[int, float] | None = None
    ) -> Model:
        """The MILP; ``fixed`` agents' waypoints pinned to their values in ``x``, ``pins`` columns to theirs."""
        model = self.builder.build()
        if pins:
            columns = np.fromiter(pins, dtype=np.int64, count=len(pins))
            model = model.with_columns_at(columns, np.fromiter(pins.values(), dtype=float, count=len(pins)))
        names = list(fixed)
        if not names:
            return model
        columns = np.concatenate([self.paths[name].columns for name in names])
        return model.with_columns_fixed(columns, x)

    def allocation_pins(self) -> dict[int, float]:
        """Column values that give every team task to the agent a greedy guess picks."""
        allocations = self.encoder.allocations
        return pins(allocations, greedy_choice(self.scenario, allocations))

    def objective_value(self, x: NDArray[np.float64]) -> float:
        """The model's objective at the solution ``x`` (:attr:`objective`)."""
        return self.objective.value(x)

    def waypoints(self, x: NDArray[np.float64]) -> dict[str, Waypoints]:
        """Every agent's waypoint times and points in the solution ``x``."""
        return {name: waypoint_values(path, x) for name, path in self.paths.items()}

    def with_waypoints(self, waypoints: Mapping[str, Waypoints]) -> NDArray[np.float64]:
        """A vector of this model's columns holding the given agents' waypoints (zeros elsewhere).

        Waypoints carry over between models of one scenario and segment count whatever their
        formulas: a plan found in one model pins agents in another.
        """
        x = np.zeros(self.builder.num_cols)
        for name, (times, points) in waypoints.items():
            set_waypoints(self.paths[name], times, points, x)
        return x

    def plan(self, x: NDArray[np.float64]) -> Plan:
        return Plan(tuple(extract_trajectory(path, x) for path in self.paths.values()))

    @property
    def size(self) -> dict[str, int]:
        b = self.builder
        return {"variables": b.num_cols, "binaries": b.num_binaries, "rows": b.num_rows}
