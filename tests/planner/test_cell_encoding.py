"""The MILP with obstacles as cells (``cell_encoding``): every plan it finds verifies, doors used and unused.

``plan`` re-verifies every plan and reports a failure as ``error``, so an ``error`` here is an
unsound encoding.  The discrete first plan is off, so the MILP plans alone.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings

from autotamp.planner import SolveOptions, plan
from autotamp.planner.build import EncodingSettings, PlanModel
from autotamp.planner.prepare import prepare_parts
from autotamp.stl.parser import parse
from autotamp.world.maze import Maze, maze_scenario

from conftest import house_world
from mazes import maze_tasks

CELLS = SolveOptions(first_plan=True, time_limit=20, diagnose=False, discrete=False, cell_encoding=True)


@settings(max_examples=12, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(maze_tasks())
def test_every_plan_of_the_cell_encoding_verifies(case):
    world, spec = case
    result = plan(world, spec, CELLS)
    assert result.status != "error", (spec, result.message)
    if result.ok:
        assert result.verified


def test_a_maze_plans_through_a_door_after_its_key_and_around_a_shut_one():
    world = maze_scenario(Maze(4, 2, 2, 1, 7))
    used = plan(world, world.reference_spec, CELLS)
    assert used.ok and used.verified, used.message
    shut = "F[0,100] enter(key1) & G[0,100] not_enter(door1) & G[0,100] not_enter(door2)"
    result = plan(world, shut, CELLS)
    assert result.status != "error", result.message


def test_a_stay_inside_a_cell_verifies():
    world = house_world(goal=None)
    result = plan(world, "F[0,50] G[0,3] enter(bedroom) & G[0,50] not_enter(living_room)", CELLS)
    assert result.ok and result.verified, result.message


def test_the_cells_replace_the_obstacle_facets():
    world = maze_scenario(Maze(4, 1, 1, 1, 3))
    parts = [ready for _, ready in prepare_parts(parse(world.reference_spec), world)]
    facets = PlanModel(world, parts, EncodingSettings(segments=12))
    cells = PlanModel(world, parts, EncodingSettings(segments=12, cells=True))
    assert world.agents[0].name in cells.encoder.cells and not facets.encoder.cells
    assert cells.size["binaries"] != facets.size["binaries"]
