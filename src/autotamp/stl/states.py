"""The state sequence of a plan: which regions each robot is in, and from when.

For each agent, an ordered list of :class:`StateInterval`: the set of regions the robot's box
overlaps (or lies inside) changes exactly at the listed start times.  Each straight piece of the
path is clipped against each region's Minkowski-grown (or shrunk) polytope, so crossing times are
exact, including crossings between waypoints.  The semantic checker shows the sequence to the
LLM in the paper's form ``[[in(road), 0], [in(cyan kitchen), 0.52], [in(red restroom2), 1.2]]``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from autotamp.stl.printer import format_number
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.geometry import Polytope
from autotamp.world.model import Scenario

__all__ = ["StateInterval", "Relation", "agent_states", "state_sequence", "format_state_sequence"]

Relation = Literal["overlap", "inside"]

_GRAZE = 1e-9
"""Depth below which a robot counts as touching a region's boundary rather than being in it."""


@dataclass(frozen=True)
class StateInterval:
    """From ``start`` until the next interval's start, the robot is in exactly ``regions``."""

    regions: tuple[str, ...]
    start: float


def state_sequence(
    plan: Plan, scenario: Scenario, relation: Relation = "overlap"
) -> dict[str, tuple[StateInterval, ...]]:
    """Each agent's state sequence, in the plan's agent order."""
    return {trajectory.agent: agent_states(trajectory, scenario, relation) for trajectory in plan}


def agent_states(
    trajectory: Trajectory, scenario: Scenario, relation: Relation = "overlap"
) -> tuple[StateInterval, ...]:
    """The state sequence of one robot, from its first waypoint on.

    ``relation="overlap"``: the robot's box and the region share interior points (touching the
    boundary does not count).  ``relation="inside"``: the whole box lies in the region.
    """
    try:
        extent = scenario.extent(trajectory.agent)
    except KeyError as error:
        raise ValueError(error.args[0]) from None
    zones = {region.name: _zone(region.shape, extent, relation) for region in scenario.regions}
    stays = {name: _stays(trajectory, zone) for name, zone in zones.items()}
    changes = sorted({trajectory.start_time, *(t for spans in stays.values() for span in spans for t in span)})
    changes = [t for t in changes if t <= trajectory.end_time]
    states: list[StateInterval] = []
    for start, after in zip(changes, [*changes[1:], trajectory.end_time + 1.0]):
        probe = (start + after) / 2
        regions = tuple(name for name, spans in stays.items() if any(a < probe < b for a, b in spans))
        if not states or states[-1].regions != regions:
            states.append(StateInterval(regions, start))
    return tuple(states)


def _zone(shape: Polytope, extent: np.ndarray, relation: Relation) -> Polytope:
    """Where the centre is when the box overlaps (or lies inside) ``shape``."""
    if relation == "overlap":
        return shape.grown(extent)
    if relation == "inside":
        return shape.shrunk(extent)
    raise ValueError(f"unknown relation {relation!r}; use 'overlap' or 'inside'")


def _stays(trajectory: Trajectory, zone: Polytope) -> list[tuple[float, float]]:
    """Maximal time intervals of positive length during which the centre is inside ``zone``.

    The last one ends at ``inf`` when the robot finishes inside.
    """
    spans: list[tuple[float, float]] = []
    if len(trajectory.times) == 1:
        inside = float(zone.depth(trajectory.p[0])) > _GRAZE
        return [(trajectory.start_time, np.inf)] if inside else []
    for t0, t1, p0, p1 in trajectory.segments():
        clip = zone.segment_overlap(p0, p1)
        if clip is None:
            continue
        s0, s1 = clip
        # A chord of a convex set whose midpoint lies on the boundary runs along a facet: a graze.
        if float(zone.depth(p0 + (s0 + s1) / 2 * (p1 - p0))) <= _GRAZE:
            continue
        a = t0 if s0 == 0 else t0 + s0 * (t1 - t0)
        b = t1 if s1 == 1 else t0 + s1 * (t1 - t0)
        if spans and spans[-1][1] == a:
            spans[-1] = (spans[-1][0], b)
        else:
            spans.append((a, b))
    if spans and spans[-1][1] == trajectory.end_time:
        spans[-1] = (spans[-1][0], np.inf)
    return spans


def format_state_sequence(
    states: Mapping[str, Sequence[StateInterval]] | Sequence[StateInterval],
    scenario: Scenario,
    none_label: str = "road",
) -> str:
    """The paper's text form, e.g. ``[[in(road), 0], [in(cyan kitchen), 0.52]]``.

    Regions appear by colour and name; several at once read ``in(a) and in(b)``; no region reads
    ``in(road)`` (``none_label``).  Times are rounded to two decimals.  For several agents, one
    line ``agent: [...]`` each; a mapping with one agent gives just its list.
    """
    if isinstance(states, Mapping):
        if len(states) == 1:
            return format_state_sequence(next(iter(states.values())), scenario, none_label)
        return "\n".join(
            f"{agent}: {format_state_sequence(seq, scenario, none_label)}" for agent, seq in states.items()
        )
    items = []
    for state in states:
        labels = [scenario.region(name).label for name in state.regions] or [none_label]
        where = " and ".join(f"in({label})" for label in labels)
        items.append(f"[{where}, {format_number(round(state.start, 2))}]")
    return f"[{', '.join(items)}]"
