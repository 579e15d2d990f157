"""Clearance between agents: the exact pair check, and plans that keep it."""

from __future__ import annotations

import numpy as np
import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.planner.collisions import conflicts
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

from conftest import box, wall_world

GAP = np.array([0.5, 0.5])


def path(times, points):
    return np.asarray(times, dtype=float), np.asarray(points, dtype=float)


def test_crossing_at_the_same_time_is_a_conflict():
    a = path([0, 2], [[0, 0], [2, 2]])
    b = path([0, 2], [[2, 0], [0, 2]])
    assert conflicts(a, b, GAP) == [(0, 0)]


def test_crossing_the_same_place_at_different_times_is_not():
    a = path([0, 1, 10], [[0, 0], [2, 2], [2, 2]])
    b = path([0, 5, 6], [[2, 0], [2, 0], [0, 2]])
    assert conflicts(a, b, GAP) == []


def test_resting_robots_are_checked_after_they_finish():
    a = path([0, 1], [[0, 0], [1, 1]])
    b = path([0, 3], [[3, 3], [1.2, 1.2]])  # ends next to where a rests
    # a's tail (segment 1) meets b's last move (segment 0) and b's tail (segment 1).
    assert conflicts(a, b, GAP) == [(1, 0), (1, 1)]


def test_touching_exactly_at_the_separation_is_allowed():
    a = path([0, 1], [[0, 0], [1, 0]])
    b = path([0, 1], [[0, 0.5], [1, 0.5]])
    assert conflicts(a, b, GAP) == []


def swap() -> Scenario:
    """Two robots swap ends of a corridor wide enough for both."""
    regions = (Region("west", box(0.2, 1.0, 0.2, 1.8), "blue", "room"), Region("east", box(5.0, 5.8, 0.2, 1.8), "red", "room"))
    agents = (
        Agent("a1", (0.6, 1.0), (0.1, 0.1), vmax=2.0, goal=(5.4, 1.0)),
        Agent("a2", (5.4, 1.0), (0.1, 0.1), vmax=2.0, goal=(0.6, 1.0)),
    )
    return Scenario("swap", box(0, 6, 0, 2), regions, agents, horizon=10.0, settings=PlannerSettings(segments=4, bloat=0.1))


def test_a_head_on_swap_is_planned_without_collision():
    result = plan(swap(), "true", SolveOptions(time_limit=30))
    assert result.ok, result.message
    a1, a2 = result.plan.trajectories
    times = np.linspace(0, result.plan.end_time, 4001)
    apart = np.max(np.abs(a1.position(times) - a2.position(times)), axis=1)
    assert apart.min() >= 0.1 + 0.1 + 2 * 0.1 - 1e-6


def test_writing_every_pair_up_front_gives_the_same_answer():
    lazy = plan(swap(), "true", SolveOptions(time_limit=30))
    eager = plan(swap(), "true", SolveOptions(time_limit=30, lazy_collisions=False))
    assert eager.ok and lazy.ok
    if lazy.status == eager.status == "optimal":
        # The objective is the sum of finish times (plans of equal sum may differ).
        total = [sum(tr.end_time for tr in result.plan) for result in (lazy, eager)]
        assert total[0] == pytest.approx(total[1], rel=1e-3)


def test_wall_team_task_with_a_fixed_assignment_goes_through_the_gap_in_turn():
    scenario = wall_world(agents=2, segments=5)
    spec = "F[0,5] G[0,5] enter(g1, a1) & F[0,5] G[0,5] enter(g2, a2)"
    result = plan(scenario, spec, SolveOptions(time_limit=30))
    assert result.ok, result.message
