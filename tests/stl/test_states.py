"""State sequences: exact entry times, grazes, the paper's text form."""

from __future__ import annotations

from itertools import pairwise

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autotamp.stl.states import StateInterval, agent_states, format_state_sequence, state_sequence
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, Region, Scenario

EXTENT = 0.25  # exact in binary, so the grown and shrunk boundaries below are exact


def world(agents: tuple[str, ...] = ("robot",)) -> Scenario:
    regions = (
        Region("kitchen", Polytope.box([2, 0], [4, 2]), colour="cyan"),
        Region("restroom2", Polytope.box([3, 0], [6, 2]), colour="red"),
        Region("pantry", Polytope.polygon([(7, 0), (9, 0), (8, 2)]), colour="yellow"),
    )
    return Scenario(
        name="corridor",
        workspace=Polytope.box([-1, -1], [12, 5]),
        regions=regions,
        agents=tuple(Agent(a, (0.0, 1.0), (EXTENT, EXTENT), vmax=2.0) for a in agents),
        horizon=20,
    )


WORLD = world()


def states(*waypoints: tuple[float, ...], relation: str = "overlap") -> list[tuple[tuple[str, ...], float]]:
    """(regions, start) pairs, starts rounded to 1e-12 (crossing times are exact up to rounding)."""
    trajectory = Trajectory.from_waypoints("robot", waypoints)
    return [(s.regions, round(s.start, 12)) for s in agent_states(trajectory, WORLD, relation)]  # type: ignore[arg-type]


def test_overlap_changes_where_the_box_edges_cross_region_edges():
    # x = t along y = 1; no waypoint is inside any region.
    assert states((0, 0, 1), (6.5, 6.5, 1)) == [
        ((), 0.0),
        (("kitchen",), 1.75),
        (("kitchen", "restroom2"), 2.75),
        (("restroom2",), 4.25),
        ((), 6.25),
    ]


def test_inside_needs_the_whole_box():
    assert states((0, 0, 1), (6.5, 6.5, 1), relation="inside") == [
        ((), 0.0),
        (("kitchen",), 2.25),
        (("kitchen", "restroom2"), 3.25),
        (("restroom2",), 3.75),
        ((), 5.75),
    ]


def test_crossing_times_scale_with_the_segment_timing():
    # Same path, half as fast after a waypoint at (3, 1), t = 3, where the box overlaps both rooms.
    assert states((0, 0, 1), (3, 3, 1), (10, 6.5, 1)) == [
        ((), 0.0),
        (("kitchen",), 1.75),
        (("kitchen", "restroom2"), 2.75),
        (("restroom2",), 5.5),
        ((), 9.5),
    ]


def test_polygon_crossing_between_waypoints():
    # The triangle's slanted facets, grown by the box, move out by (|nx| + |ny|) * 0.25: the exact
    # entry and exit times put the centre on the grown polygon's boundary.
    seq = states((0, 6.5, 1), (3.5, 10, 1))
    assert [regions for regions, _ in seq] == [(), ("pantry",), ()]
    shape = WORLD.region("pantry").shape.grown(EXTENT)
    entry, exit_ = seq[1][1], seq[2][1]
    assert shape.depth([6.5 + entry, 1]) == pytest.approx(0, abs=1e-12)
    assert shape.depth([6.5 + exit_, 1]) == pytest.approx(0, abs=1e-12)


def test_grazing_a_region_is_not_being_in_it():
    along_the_top = states((0, 0, 2.25), (10, 10, 2.25))  # box bottom slides along the kitchen's top edge
    through_a_corner = states((0, 1.75 - 1, 2.25 - 1), (2, 1.75 + 1, 2.25 + 1))  # touches one corner only
    assert along_the_top == [((), 0.0)]
    assert through_a_corner == [((), 0.0)]


def test_a_robot_that_ends_inside_stays_there():
    assert states((0, 0, 1), (2, 2.5, 1)) == [((), 0.0), (("kitchen",), 1.4)]
    assert states((0, 2.5, 1)) == [(("kitchen",), 0.0)]
    assert states((0, 2.5, 1), (1, 2.5, 1), (2, 5, 1)) == [
        (("kitchen",), 0.0),
        (("kitchen", "restroom2"), 1.1),
        (("restroom2",), 1.7),
    ]


def test_unknown_relation_or_agent_is_rejected():
    with pytest.raises(ValueError, match="unknown relation 'near'; use 'overlap' or 'inside'"):
        states((0, 0, 1), relation="near")
    with pytest.raises(ValueError, match="unknown agent 'ghost'; known: robot"):
        agent_states(Trajectory.from_waypoints("ghost", [(0, 0, 1)]), WORLD)


def test_paper_text_form():
    seq = (StateInterval((), 0.0), StateInterval(("kitchen",), 0.5213), StateInterval(("kitchen", "restroom2"), 1.2))
    assert format_state_sequence(seq, WORLD) == (
        "[[in(road), 0], [in(cyan kitchen), 0.52], [in(cyan kitchen) and in(red restroom2), 1.2]]"
    )
    assert format_state_sequence(seq[:1], WORLD, none_label="hallway") == "[[in(hallway), 0]]"


def test_one_line_per_agent_for_a_team():
    team = world(("a1", "a2"))
    plan = Plan(
        (Trajectory.from_waypoints("a1", [(0, 2.5, 1)]), Trajectory.from_waypoints("a2", [(0, 0, 1), (1, 2, 1)]))
    )
    seq = state_sequence(plan, team)
    assert list(seq) == ["a1", "a2"]
    assert (
        format_state_sequence(seq, team) == "a1: [[in(cyan kitchen), 0]]\na2: [[in(road), 0], [in(cyan kitchen), 0.88]]"
    )
    assert format_state_sequence({"a1": seq["a1"]}, team) == "[[in(cyan kitchen), 0]]"


ZONES = {
    "overlap": {r.name: r.shape.grown(EXTENT) for r in WORLD.regions},
    "inside": {r.name: r.shape.shrunk(EXTENT) for r in WORLD.regions},
}


@st.composite
def trajectories(draw: st.DrawFn) -> Trajectory:
    n = draw(st.integers(2, 5))
    steps = draw(st.lists(st.floats(0.5, 3), min_size=n - 1, max_size=n - 1))
    points = draw(st.lists(st.tuples(st.floats(0, 10), st.floats(-1, 3)), min_size=n, max_size=n))
    return Trajectory("robot", tuple(np.concatenate([[0.0], np.cumsum(steps)])), tuple(points))


@settings(max_examples=150, deadline=None)
@given(trajectories(), st.sampled_from(["overlap", "inside"]))
def test_each_state_holds_between_its_start_and_the_next(trajectory, relation):
    seq = agent_states(trajectory, WORLD, relation)
    assert seq[0].start == 0.0
    starts = [s.start for s in seq] + [trajectory.end_time + 1]
    assert all(a < b for a, b in pairwise(starts))
    assert all(a.regions != b.regions for a, b in pairwise(seq))
    for state, end in zip(seq, starts[1:]):
        for t in np.linspace(state.start, end, 7)[1:-1]:
            p = trajectory.position(t)
            zones = ZONES[relation]
            expected = tuple(name for name, zone in zones.items() if zone.depth(p) > 1e-6)
            maybe = tuple(name for name, zone in zones.items() if zone.depth(p) > -1e-6)
            assert set(expected) <= set(state.regions) <= set(maybe), (t, state)
