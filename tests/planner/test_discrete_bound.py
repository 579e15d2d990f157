"""The lower bound on the time objective from the cell grid (:mod:`autotamp.planner.bound`).

No plan may finish before the bound: on random small mazes and specs, every verified plan the
MILP finds (proven optimal or not) costs at least it; Chip env1's reference task reports it and
the gap to it; where the argument does not hold there is no bound.
"""

from __future__ import annotations

from dataclasses import replace

import pytest
from hypothesis import HealthCheck, given, settings

from autotamp.planner import SolveOptions, plan
from autotamp.planner.bound import lower_bound, relative_gap
from autotamp.planner.prepare import prepare_parts
from autotamp.stl.parser import parse
from autotamp.world.files import load_scenario
from autotamp.world.maze import Maze, maze_scenario
from autotamp.world.model import Scenario

from conftest import house_world
from mazes import maze_tasks

MARGIN = SolveOptions.margin
TOLERANCE = 1e-6


def _parts(world: Scenario, spec: str) -> tuple:
    return tuple(ready for _, ready in prepare_parts(parse(spec), world))


def _finish(result) -> float:
    return sum(t.times[-1] for t in result.plan.trajectories)


@settings(max_examples=8, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(maze_tasks())
def test_no_plan_of_a_random_maze_finishes_before_the_bound(case):
    world, spec = case
    bound = lower_bound(world, _parts(world, spec), MARGIN)
    result = plan(world, spec, SolveOptions(time_limit=6, diagnose=False, discrete=False))
    if result.ok:
        assert bound is not None, spec
        assert bound <= _finish(result) + TOLERANCE, (spec, bound, _finish(result), result.status)


def test_the_bound_is_the_shortest_l1_path_where_the_milp_proves_its_optimum():
    world = load_scenario("chip-env2")
    spec = "F[0,50] enter(goal1)"  # around two walls and through the open door: the l1 geodesic
    result = plan(world, spec, SolveOptions(time_limit=20, diagnose=False, discrete=False))
    bound = lower_bound(world, _parts(world, spec), MARGIN)
    assert result.status == "optimal" and bound is not None
    assert _finish(result) - 1e-3 <= bound <= _finish(result) + TOLERANCE


def test_chip_env1_reports_its_bound_and_the_gap_to_it():
    world = load_scenario("chip-env1")
    result = plan(world, world.reference_spec, SolveOptions(time_limit=3, diagnose=False))
    assert result.ok and result.lower_bound is not None
    assert result.lower_bound <= _finish(result) + TOLERANCE
    assert result.solver.gap == pytest.approx(relative_gap(_finish(result), result.lower_bound))
    assert result.solver.gap < 0.05 and "lower bound" in result.message
    assert result.to_json()["solver"]["gap"] == pytest.approx(result.solver.gap)


def test_a_first_plan_comes_without_the_bound():
    world = load_scenario("chip-env1")
    result = plan(world, world.reference_spec, SolveOptions(first_plan=True, time_limit=30, diagnose=False))
    assert result.ok and result.lower_bound is None and "lower bound" not in result.message


def test_a_door_shut_until_its_key_raises_the_bound():
    world = maze_scenario(Maze(3, 1, 1, 1, 3))
    free = lower_bound(world, _parts(world, "F[0,9] enter(goal1)"), MARGIN)
    keyed = lower_bound(world, _parts(world, world.reference_spec), MARGIN)
    assert free is not None and keyed is not None and keyed >= free


@pytest.mark.parametrize(
    "world, spec",
    [
        (house_world(), "F[0,50] enter(kitchen) & G[5,50] not_enter(living_room)"),  # a window shorter than a plan
        (house_world(), "F[0,50] (enter(kitchen) | enter(bedroom))"),  # outside the fragment
        (maze_scenario(Maze(4, 1, 1, 2, 1)), "F[0,20] enter(goal1, r1)"),  # two robots
    ],
)
def test_no_bound_where_the_argument_does_not_hold(world, spec):
    assert lower_bound(world, _parts(world, spec), MARGIN) is None


@pytest.mark.parametrize("norm", ["l2", "linf"])
def test_no_bound_for_another_speed_norm(norm):
    world = house_world()
    other = replace(world, settings=replace(world.settings, speed_norm=norm))
    assert lower_bound(world, _parts(world, "F[0,50] enter(kitchen)"), MARGIN) is not None
    assert lower_bound(other, _parts(other, "F[0,50] enter(kitchen)"), MARGIN) is None


def test_the_gap_is_relative_to_the_objective():
    assert relative_gap(10.0, 9.0) == pytest.approx(0.1)
    assert relative_gap(10.0, 10.5) == 0.0 and relative_gap(0.0, 0.0) == 0.0
