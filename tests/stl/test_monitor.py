"""The continuous-time monitor: hand-computed robustness, exactness between waypoints, NNF."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import REGIONS, formulas

from autotamp.stl.ast import (
    FALSE,
    TRUE,
    All,
    Always,
    And,
    Any,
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
from autotamp.stl.monitor import depth_signal, robustness, robustness_signal, satisfies
from autotamp.stl.transform import nnf
from autotamp.trajectory import Plan, Trajectory
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

EXTENT = 0.1
BLOAT = 0.05


def scenario(
    regions: dict[str, Polytope], agents: tuple[str, ...] = ("robot",), dim: int = 2, horizon: float = 20
) -> Scenario:
    """A world of named regions; every agent has half-size 0.1 and starts at the origin."""
    return Scenario(
        name="test",
        workspace=Polytope.box([-10] * dim, [20] * dim),
        regions=tuple(Region(name, shape) for name, shape in regions.items()),
        agents=tuple(Agent(name, (0.0,) * dim, (EXTENT,) * dim, vmax=10.0) for name in agents),
        horizon=horizon,
        settings=PlannerSettings(bloat=BLOAT),
    )


def path(*waypoints: tuple[float, ...], agent: str = "robot") -> Trajectory:
    """A trajectory from rows ``(t, x, y[, z])``."""
    return Trajectory.from_waypoints(agent, waypoints)


def G(lo: float, hi: float, child: Formula) -> Formula:
    return Always(Interval(lo, hi), child)


def F(lo: float, hi: float, child: Formula) -> Formula:
    return Eventually(Interval(lo, hi), child)


ROOM = Polytope.box([4, 0], [6, 2])  # grown by extent + bloat: [3.85, 6.15] x [-0.15, 2.15]
HALL = Polytope.box([0, 0], [4, 2])  # shrunk by extent: [0.1, 3.9] x [0.1, 1.9]
WORLD = scenario({"room": ROOM, "hall": HALL})


# -- exact between waypoints ----------------------------------------------------------------------


def test_a_path_cutting_through_a_region_violates_not_enter():
    plan = Plan.single(path((0, 3, 1), (4, 7, 1)))  # both waypoints 0.85 clear of the grown room
    atom = NotEnter("room")
    signal = robustness_signal(atom, plan, WORLD)
    assert signal.at(0) == pytest.approx(0.85) and signal.at(4) == pytest.approx(0.85)
    # Mid-way the centre is at (5, 1), 1.15 deep inside the grown room.
    assert robustness(G(0, 4, atom), plan, WORLD) == pytest.approx(-1.15)
    assert not satisfies(G(0, 4, atom), plan, WORLD)
    assert signal.intervals_above(0) == [(0.0, pytest.approx(0.85)), (pytest.approx(3.15), math.inf)]


def test_always_enter_fails_when_the_robot_leaves_between_waypoints():
    # Inside the hall at t=0 and t=3; x = 2 + (t - 3) leaves the shrunk hall (x <= 3.9) at t = 4.9.
    plan = Plan.single(path((0, 1, 1), (3, 2, 1), (6, 5, 1)))
    assert robustness(G(0, 5, Enter("hall")), plan, WORLD) == pytest.approx(-0.1)
    assert robustness(G(0, 4.8, Enter("hall")), plan, WORLD) == pytest.approx(0.1)
    assert robustness_signal(Enter("hall"), plan, WORLD).intervals_above(0) == [(0.0, pytest.approx(4.9))]


def test_windows_beyond_the_end_of_the_plan_see_the_final_position():
    plan = Plan.single(path((0, 1, 1), (2, 5, 1)))  # ends 0.9 deep in the shrunk room
    assert robustness(F(5, 8, Enter("room")), plan, WORLD) == pytest.approx(0.9)
    assert robustness(G(1.8, 100, Enter("room")), plan, WORLD) == pytest.approx(0.5)  # x(1.8) = 4.6
    assert robustness(F(10, 20, Enter("hall")), plan, WORLD) < 0
    assert robustness(Enter("room"), plan, WORLD, time=50) == pytest.approx(0.9)


def test_infinite_bound_means_the_scenario_horizon():
    plan = Plan.single(path((0, 1, 1), (30, 5, 1)))  # x(t) = 1 + 4t/30 reaches the room (x >= 4.1) at t = 23.25
    assert robustness(F(0, math.inf, Enter("room")), plan, WORLD) < 0  # horizon 20
    assert robustness(F(0, math.inf, Enter("room")), plan, scenario({"room": ROOM}, horizon=30)) > 0


def test_a_polygon_atom_matches_the_depth_at_every_time():
    triangle = Polytope.polygon([(0, 0), (4, 0), (0, 4)])
    trajectory = path((0, -1, 1), (2, 3, 2), (5, 0.5, -1))
    signal = depth_signal(trajectory, triangle)
    times = np.linspace(0, 6, 601)
    np.testing.assert_allclose(signal.at(times), triangle.depth(trajectory.position(times)), atol=1e-12)


def test_enter_of_a_region_smaller_than_the_robot_is_never_satisfied():
    tiny = scenario({"tiny": Polytope.box([0, 0], [0.15, 0.15])})
    plan = Plan.single(path((0, 0.075, 0.075)))
    assert robustness(Enter("tiny"), plan, tiny) == pytest.approx(-0.025)


# -- operators ------------------------------------------------------------------------------------


def test_propositional_operators():
    plan = Plan.single(path((0, 5, 1)))  # in the room (enter 0.9), far from the hall's clear zone
    a, b = Enter("room"), Enter("hall")
    ra, rb = 0.9, robustness(b, plan, WORLD)
    assert rb == pytest.approx(-1.1)  # x = 5 is 1.1 right of the shrunk hall
    cases = {
        Not(a): -ra,
        And((a, b)): rb,
        Or((a, b)): ra,
        Implies(a, b): max(-ra, rb),
        Iff(a, b): min(max(-ra, rb), max(ra, -rb)),
        TRUE: math.inf,
        FALSE: -math.inf,
        And((a, TRUE)): ra,
        Or((b, FALSE)): rb,
    }
    for formula, expected in cases.items():
        assert robustness(formula, plan, WORLD) == pytest.approx(expected), formula


def test_until_needs_the_left_side_until_the_witness():
    detour = Plan.single(path((0, 2, 1), (1, 2, 3), (3, 5, 3), (4, 5, 1)))  # around the room, then into it
    through = Plan.single(path((0, 8, 1), (2, 5, 1)))  # reaches the room without touching the hall
    straight = Plan.single(path((0, 2, 1), (2, 5, 1)))  # leaves the hall first
    spec = Until(Enter("hall"), Interval(0, 10), Enter("room"))
    # Straight: the hall is left at x = 3.9 (t = 1.27) before the room is entered at x = 4.1 (t = 1.4).
    assert robustness(spec, straight, WORLD) == pytest.approx(-0.1)
    assert robustness(spec, detour, WORLD) < 0  # never in the room while still in the hall
    assert robustness(spec, through, WORLD) < 0  # not in the hall at t = 0
    avoid = Until(NotEnter("room"), Interval(0, 10), Enter("hall"))
    assert robustness(avoid, detour, WORLD) == pytest.approx(0.9)  # in the hall at t = 0
    # Through the room to reach the hall (x = 7 - 2t): the best witness balances the hall's depth
    # 3.9 - x against not_enter(room)'s x - 6.15, at x = 5.025.
    assert robustness(avoid, Plan.single(path((0, 7, 1), (3, 1, 1))), WORLD) == pytest.approx(-1.125)


def test_until_with_a_lower_bound_requires_the_left_side_over_it():
    plan = Plan.single(path((0, 1, 1), (1, 1, 1), (4, 5, 1)))  # leaves the hall at t = 1 + 2.9 * 3/4
    spec = Until(Enter("hall"), Interval(3, 6), Enter("room"))
    # The room is entered at t = 3.325 > 3, but the hall was left at t = 3.175 < 3.325.
    assert robustness(spec, plan, WORLD) < 0
    assert robustness(Until(TRUE, Interval(3, 6), Enter("room")), plan, WORLD) == pytest.approx(0.9)


# -- agents ---------------------------------------------------------------------------------------


TEAM = scenario({"room": ROOM, "hall": HALL}, agents=("a1", "a2"))
TEAM_PLAN = Plan((path((0, 5, 1), agent="a1"), path((0, 1, 1), (2, 1, 5), agent="a2")))


def test_any_and_all_range_over_the_agents():
    in_room = F(0, 5, Enter("room"))
    assert robustness(Any(in_room), TEAM_PLAN, TEAM) == pytest.approx(0.9)
    # a2 stays at x = 1, 3.1 left of the shrunk room; a1 sits 0.9 inside it.
    assert robustness(All(in_room), TEAM_PLAN, TEAM) == pytest.approx(-3.1)
    assert robustness(Enter("room", "a1"), TEAM_PLAN, TEAM) == pytest.approx(0.9)
    assert robustness(Enter("hall", "A2"), TEAM_PLAN, TEAM) == pytest.approx(0.9)  # names are case-insensitive
    # a2 leaves the hall (y <= 1.9) at t = 0.45; an explicit agent inside all() keeps its agent.
    assert robustness(All(G(0, 1, Enter("hall", "a2"))), TEAM_PLAN, TEAM) == pytest.approx(-1.1)


@pytest.mark.parametrize(
    ("formula", "message"),
    [
        (Enter("room"), r"enter\(room\) names no agent in a multi-agent scenario; write e.g. enter\(room, a1\)"),
        (Enter("attic", "a1"), r"unknown region 'attic' in enter\(attic, a1\); known: room, hall"),
        (NotEnter("room", "a3"), r"unknown agent 'a3' in not_enter\(room, a3\); known: a1, a2"),
    ],
)
def test_bad_names_give_one_clear_error(formula, message):
    with pytest.raises(ValueError, match=message):
        robustness(formula, TEAM_PLAN, TEAM)


def test_a_missing_trajectory_is_named():
    with pytest.raises(ValueError, match=r"needs a trajectory for agent 'a2'; the plan has: a1"):
        robustness(Enter("room", "a2"), Plan((path((0, 5, 1), agent="a1"),)), TEAM)


def test_negative_time_is_rejected():
    with pytest.raises(ValueError, match="from t=0"):
        robustness(Enter("room"), Plan.single(path((0, 5, 1))), WORLD, time=-1)


# -- 3D -------------------------------------------------------------------------------------------


def test_three_dimensional_box_flown_over_and_through():
    world = scenario({"tower": Polytope.box([4, 0, 0], [6, 2, 3])}, dim=3)
    over = Plan.single(path((0, 3, 1, 4), (4, 7, 1, 4)))  # z = 4 clears the grown top (3.15) by 0.85
    through = Plan.single(path((0, 3, 1, 1), (4, 7, 1, 1)))
    avoid = G(0, 4, NotEnter("tower"))
    assert robustness(avoid, over, world) == pytest.approx(0.85)
    assert robustness(avoid, through, world) == pytest.approx(-1.15)
    assert robustness(F(0, 4, Enter("tower")), through, world) == pytest.approx(0.9)


# -- properties -----------------------------------------------------------------------------------


BOXES = {
    "kitchen": Polytope.box([0, 0], [2, 2]),
    "bedroom": Polytope.box([3, 0], [5, 2]),
    "living_room": Polytope.polygon([(0, 3), (3, 3), (1.5, 5)]),
    "restroom2": Polytope.box([3, 3], [5, 5]),
}
PROPERTY_WORLD = scenario(BOXES, horizon=12)


@st.composite
def trajectories(draw: st.DrawFn, agent: str = "robot") -> Trajectory:
    """Random PWL paths over the property world, starting at t = 0."""
    n = draw(st.integers(1, 6))
    steps = draw(st.lists(st.floats(0.25, 4), min_size=n - 1, max_size=n - 1))
    coordinate = st.floats(-1, 6, allow_nan=False)
    points = draw(st.lists(st.tuples(coordinate, coordinate), min_size=n, max_size=n))
    return Trajectory(agent, tuple(np.concatenate([[0.0], np.cumsum(steps)])), tuple(points))


def same_robustness(a: float, b: float) -> bool:
    return a == b or math.isclose(a, b, abs_tol=1e-9)


@settings(max_examples=150, deadline=None)
@given(formulas(REGIONS, max_leaves=6), trajectories())
def test_nnf_preserves_robustness(formula, trajectory):
    plan = Plan.single(trajectory)
    original = robustness_signal(formula, plan, PROPERTY_WORLD)
    normal = robustness_signal(nnf(formula), plan, PROPERTY_WORLD)
    for t in (0.0, 1.0, 3.5, 11.0):
        assert same_robustness(float(original.at(t)), float(normal.at(t))), (formula, t)


@settings(max_examples=100, deadline=None)
@given(st.sampled_from(sorted(BOXES)), trajectories())
def test_atoms_equal_the_geometric_depth_at_every_time(name, trajectory):
    plan, shape = Plan.single(trajectory), BOXES[name]
    times = np.linspace(0, trajectory.end_time + 1, 257)
    positions = trajectory.position(times)
    enter = robustness_signal(Enter(name), plan, PROPERTY_WORLD).at(times)
    avoid = robustness_signal(NotEnter(name), plan, PROPERTY_WORLD).at(times)
    np.testing.assert_allclose(enter, shape.shrunk(EXTENT).depth(positions), atol=1e-9)
    np.testing.assert_allclose(avoid, -shape.grown(EXTENT, BLOAT).depth(positions), atol=1e-9)
