"""Seeded case-level draws of agents' starts and goals, by the scenario's :class:`DrawRule` s.

A draw is uniform in the rule's box for the agent (or within ``jitter`` of its nominal start)
and is redrawn, a bounded number of times, while the agent would stand where it may not: its box
outside the workspace, or its box grown by the bloat touching an obstacle, a region of a kind the
rule keeps clear of, or an agent drawn before it.  The published code skipped this check and
could start a robot inside a wall.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import product

import numpy as np
from numpy.typing import NDArray

from autotamp.world.describe import box_text
from autotamp.world.geometry import Polytope
from autotamp.world.model import DrawRule, Region, Scenario

__all__ = ["SamplingError", "CaseDraw", "draw", "draws", "sample_case", "check_rule", "is_clear", "rule_named"]

ATTEMPTS = 1000
"""Draws tried per point before giving up."""
_PROBES = 9
"""Probe points per axis with which :func:`check_rule` looks for room in a box."""

Seed = int | Sequence[int]


class SamplingError(ValueError):
    """No clear point could be drawn (or a rule names nothing to draw from)."""


@dataclass(frozen=True)
class CaseDraw:
    """Starts and goals drawn for one case, in the scenario's agent order (goal None: none)."""

    rule: str
    seed: tuple[int, ...]
    starts: tuple[tuple[float, ...], ...]
    goals: tuple[tuple[float, ...] | None, ...]

    def apply(self, scenario: Scenario) -> Scenario:
        """``scenario`` with these starts and goals."""
        named = {a.name: g for a, g in zip(scenario.agents, self.goals) if g is not None}
        return scenario.with_starts(self.starts).with_goals(named)


def rule_named(scenario: Scenario, rule: str | int) -> DrawRule:
    """The scenario's draw rule by name (case-insensitive) or index."""
    if not scenario.sampling:
        raise SamplingError(f"{scenario.name}: has no sampling rules; add a 'sampling' entry to its file")
    if isinstance(rule, int):
        if not 0 <= rule < len(scenario.sampling):
            raise SamplingError(f"{scenario.name}: no sampling rule {rule}; it has {len(scenario.sampling)}")
        return scenario.sampling[rule]
    for candidate in scenario.sampling:
        if candidate.name.casefold() == rule.casefold():
            return candidate
    known = ", ".join(r.name for r in scenario.sampling)
    raise SamplingError(f"{scenario.name}: no sampling rule {rule!r}; known: {known}")


DRAW_CLEARANCE = 0.002
"""Room a drawn point keeps beyond touching distance, more than any planner margin, so every draw can be planned."""


def _avoided(scenario: Scenario, rule: DrawRule | None) -> tuple[Region, ...]:
    if rule is None:
        return scenario.obstacles
    return tuple(r for r in scenario.regions if r.obstacle or r.kind in rule.clear_of)


@dataclass(frozen=True)
class _Footing:
    """Where one agent may stand under one rule, with the inflated shapes computed once."""

    room: Polytope
    blockers: tuple[Polytope, ...]

    @classmethod
    def of(cls, scenario: Scenario, agent: str, rule: DrawRule | None) -> _Footing:
        room = scenario.workspace.shrunk(scenario.extent(agent))
        return cls(room, tuple(scenario.inflated(r, agent) for r in _avoided(scenario, rule)))

    def allows(self, point: NDArray[np.float64]) -> bool:
        return bool(self.room.depth(point) >= DRAW_CLEARANCE) and all(
            shape.depth(point) < -DRAW_CLEARANCE for shape in self.blockers
        )


def _apart(
    scenario: Scenario, agent: str, point: NDArray[np.float64], others: Sequence[tuple[str, Sequence[float]]]
) -> bool:
    return all(
        np.any(np.abs(point - np.asarray(q)) >= scenario.separation(agent, name) + DRAW_CLEARANCE) for name, q in others
    )


def is_clear(
    scenario: Scenario,
    agent: str,
    point: Sequence[float] | NDArray[np.float64],
    rule: DrawRule | None = None,
    others: Sequence[tuple[str, Sequence[float]]] = (),
) -> bool:
    """Whether ``agent`` may stand at ``point``: in the workspace, clear of what ``rule`` avoids and of ``others``."""
    p = np.asarray(point, dtype=float)
    return _Footing.of(scenario, agent, rule).allows(p) and _apart(scenario, agent, p, others)


def _draw_point(
    scenario: Scenario,
    rule: DrawRule,
    agent: str,
    area: Polytope,
    others: Sequence[tuple[str, Sequence[float]]],
    rng: np.random.Generator,
    what: str,
    attempts: int,
) -> tuple[float, ...]:
    footing = _Footing.of(scenario, agent, rule)
    for _ in range(attempts):
        point = area.lower + rng.random(area.dim) * (area.upper - area.lower)
        if footing.allows(point) and _apart(scenario, agent, point, others):
            return tuple(float(x) for x in point)
    raise SamplingError(
        f"{scenario.name}: rule {rule.name!r}: no clear {what} for {agent} in {attempts} draws within "
        f"{box_text(area)}; enlarge the box or move it away from obstacles"
    )


def _draw_all(
    scenario: Scenario, rule: DrawRule, rng: np.random.Generator, goal: bool, attempts: int
) -> tuple[tuple[float, ...] | None, ...]:
    """Every agent's start (or goal), in agent order, each clear of those drawn before it."""
    what = "goal" if goal else "start"
    placed: list[tuple[str, tuple[float, ...]]] = []
    result: list[tuple[float, ...] | None] = []
    for agent in scenario.agents:
        area = rule.area(agent, goal)
        nominal = agent.goal if goal else agent.start
        point = nominal if area is None else _draw_point(scenario, rule, agent.name, area, placed, rng, what, attempts)
        if point is not None:
            placed.append((agent.name, tuple(point)))
        result.append(point)
    return tuple(result)


def draw(scenario: Scenario, seed: Seed, rule: str | int | None = None, attempts: int = ATTEMPTS) -> CaseDraw:
    """One case's starts and goals, drawn with ``seed`` by ``rule`` (default: a rule chosen by the seed)."""
    rng = np.random.default_rng(seed)
    if rule is None:
        rule = int(rng.integers(len(scenario.sampling))) if scenario.sampling else 0
    chosen = rule_named(scenario, rule)
    starts = _draw_all(scenario, chosen, rng, goal=False, attempts=attempts)
    goals = _draw_all(scenario, chosen, rng, goal=True, attempts=attempts)
    seeds = (seed,) if isinstance(seed, int) else tuple(seed)
    return CaseDraw(chosen.name, seeds, tuple(p for p in starts if p is not None), goals)


def draws(scenario: Scenario, count: int, seed: int = 0, attempts: int = ATTEMPTS) -> list[CaseDraw]:
    """``count`` cases taking the rules in turn (A, B, A, ...), case ``k`` seeded by ``(seed, k)``."""
    if not scenario.sampling:
        raise SamplingError(f"{scenario.name}: has no sampling rules; add a 'sampling' entry to its file")
    return [draw(scenario, (seed, k), k % len(scenario.sampling), attempts) for k in range(count)]


def sample_case(scenario: Scenario, seed: Seed, rule: str | int | None = None, attempts: int = ATTEMPTS) -> Scenario:
    """``scenario`` with one case's starts and goals drawn (see :func:`draw`)."""
    return draw(scenario, seed, rule, attempts).apply(scenario)


def check_rule(scenario: Scenario, rule: DrawRule) -> None:
    """Raise :class:`SamplingError` when a box of ``rule`` has no clear point on a probe grid."""
    for goal in (False, True):
        for agent in scenario.agents:
            area = rule.area(agent, goal)
            if area is None:
                continue
            axes = [np.linspace(lo, hi, _PROBES) for lo, hi in zip(area.lower, area.upper)]
            footing = _Footing.of(scenario, agent.name, rule)
            if not any(footing.allows(np.array(p)) for p in product(*axes)):
                what = "goal" if goal else "start"
                raise SamplingError(
                    f"no clear {what} for {agent.name} within {box_text(area)}; "
                    "move the box away from obstacles or enlarge it"
                )
