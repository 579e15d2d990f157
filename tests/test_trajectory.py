"""Timed-waypoint trajectories and plans."""

from __future__ import annotations

import math

import numpy as np
import pytest

from autotamp.trajectory import Plan, Trajectory

ROWS = [(0, 0, 0), (2, 2, 0), (4, 2, 3)]


def test_rows_round_trip():
    trajectory = Trajectory.from_waypoints("r1", ROWS)
    assert trajectory.times == (0.0, 2.0, 4.0)
    assert trajectory.points == ((0.0, 0.0), (2.0, 0.0), (2.0, 3.0))
    assert trajectory.waypoints() == [[0.0, 0.0, 0.0], [2.0, 2.0, 0.0], [4.0, 2.0, 3.0]]
    assert trajectory.dim == 2 and trajectory.start_time == 0 and trajectory.end_time == 4


def test_position_interpolates_and_holds_outside_the_waypoints():
    trajectory = Trajectory.from_waypoints("r1", ROWS)
    np.testing.assert_allclose(trajectory.position(1), [1, 0])
    np.testing.assert_allclose(trajectory.position([3, 10, -1]), [[2, 1.5], [2, 3], [0, 0]])


def test_three_dimensional_positions():
    trajectory = Trajectory.from_waypoints("drone", [(0, 0, 0, 0), (1, 1, 2, 3)])
    assert trajectory.dim == 3
    np.testing.assert_allclose(trajectory.position(0.5), [0.5, 1, 1.5])


def test_segments_and_speeds_in_each_norm():
    trajectory = Trajectory.from_waypoints("r1", [(0, 0, 0), (1, 3, 4)])
    (segment,) = list(trajectory.segments())
    t0, t1, p0, p1 = segment
    assert (t0, t1) == (0, 1) and p0.tolist() == [0, 0] and p1.tolist() == [3, 4]
    assert trajectory.speeds(2).tolist() == [5]
    assert trajectory.speeds(1).tolist() == [7]
    assert trajectory.speeds(np.inf).tolist() == [4]
    assert Trajectory.from_waypoints("r1", [(0, 1, 1)]).speeds().size == 0


@pytest.mark.parametrize(
    ("times", "points", "message"),
    [
        ((), (), "no waypoints"),
        ((0, 1), ((0, 0),), "2 times but 1 points"),
        ((0, 1), ((0, 0), (1, 1, 1)), "same dimension, 2 or 3"),
        ((0,), ((1,),), "same dimension, 2 or 3"),
        ((0, math.nan), ((0, 0), (1, 1)), "non-finite"),
        ((0, 1), ((0, 0), (math.inf, 1)), "non-finite"),
        ((0, 1, 1), ((0, 0), (1, 1), (2, 2)), "strictly increase"),
    ],
)
def test_malformed_trajectories_name_the_problem(times, points, message):
    with pytest.raises(ValueError, match=message):
        Trajectory("r1", times, points)


def test_plan_lookup_and_end_time():
    a = Trajectory.from_waypoints("a1", ROWS)
    b = Trajectory.from_waypoints("a2", [(0, 5, 5), (7, 6, 6)])
    plan = Plan((a, b))
    assert plan.agents == ("a1", "a2") and len(plan) == 2
    assert plan["a2"] is b and list(plan) == [a, b]
    assert plan.end_time == 7
    assert Plan.single(a).agents == ("a1",)


def test_plans_need_distinct_agents():
    a = Trajectory.from_waypoints("a1", ROWS)
    with pytest.raises(ValueError, match="at least one trajectory"):
        Plan(())
    with pytest.raises(ValueError, match="two trajectories for one agent"):
        Plan((a, a))
