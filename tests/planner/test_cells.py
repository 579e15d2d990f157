"""The free space as convex cells, alone: cells cover it exactly, never overlap, adjacency is symmetric."""

from __future__ import annotations

import itertools
from dataclasses import replace

import numpy as np
from hypothesis import HealthCheck, given, settings

from autotamp.planner.cells import CellMap, decompose
from autotamp.world.files import load_scenario
from autotamp.world.geometry import Polytope
from autotamp.world.maze import Maze
from autotamp.world.model import Region, Scenario

from conftest import house_world
from mazes import maze_world, mazes

MARGIN = 1e-3


def _labelled(world: Scenario) -> list[str]:
    return [r.name for r in world.regions if not r.obstacle]


def _cells(world: Scenario) -> CellMap:
    cells = decompose(world, world.agents[0].name, MARGIN, _labelled(world))
    assert cells is not None
    return cells


def _free(world: Scenario, point: np.ndarray, tol: float = 0.0) -> bool:
    """Inside the room the robot's centre may use and outside every obstacle's interior (margin kept)."""
    agent = world.agents[0].name
    room = world.workspace.shrunk(world.extent(agent), MARGIN)
    if not room.contains(point, tol):
        return False
    return all(np.any(world.inflated(r, agent).grown(0.0, MARGIN).beyond(point, tol)) for r in world.obstacles)


def _probe(world: Scenario, cells: CellMap, points: np.ndarray) -> None:
    for point in points:
        assert _free(world, point) == bool(cells.containing(point)), point


@settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(mazes)
def test_cells_cover_the_free_space_exactly_and_only_it(maze: Maze):
    world = maze_world(maze)
    cells = _cells(world)
    rng = np.random.default_rng(maze.seed)
    _probe(world, cells, rng.uniform(world.workspace.lower, world.workspace.upper, size=(400, 2)))
    # Every corner of a cell is free (so, the cell being convex, all of it is).
    for cell in cells.cells:
        for corner in itertools.product(*zip(cell.lower, cell.upper)):
            assert _free(world, np.array(corner), 1e-9)


@settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(mazes)
def test_cells_have_disjoint_interiors_and_symmetric_adjacency(maze: Maze):
    cells = _cells(maze_world(maze))
    lower = np.array([c.lower for c in cells.cells])
    upper = np.array([c.upper for c in cells.cells])
    assert np.all(upper > lower)
    overlap = np.minimum(upper[:, None], upper[None]) - np.maximum(lower[:, None], lower[None])
    inner = np.all(overlap > 1e-12, axis=2)
    assert np.array_equal(inner, np.eye(len(cells.cells), dtype=bool))
    for a, near in enumerate(cells.neighbours):
        assert a not in near
        for b in near:
            assert a in cells.neighbours[b]
            lo, hi = cells.portal(a, b)
            assert np.sum(hi - lo <= 1e-12) == 1 and np.all(hi - lo >= -1e-12)  # a facet piece of positive length


@settings(max_examples=20, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(mazes)
def test_regions_are_unions_of_cells(maze: Maze):
    world = maze_world(maze)
    cells = _cells(world)
    agent = world.agents[0].name
    for name in _labelled(world):
        inside = world.region(name).shape.shrunk(world.extent(agent), MARGIN)
        grown = world.inflated(name, agent).grown(0.0, MARGIN)
        for cell in cells.cells:
            box = Polytope.box(cell.lower, cell.upper)
            assert (name in cell.inside) == (not inside.is_empty and box.within(inside))
            centre = np.asarray(cell.centre)
            meets = bool(grown.depth(centre) > 0)
            assert (name in cell.touches) == meets
            if not meets:  # clear of it: beyond one facet of the grown region, the whole cell
                assert any(np.all(box.vertices @ n >= b - 1e-9) for n, b in zip(grown.A, grown.b))


def test_the_chip_maps_and_houseworld_decompose_and_the_start_lies_in_a_cell():
    for name in ("chip-env1", "chip-env2", "chip-env3", "houseworld"):
        world = load_scenario(name)
        cells = _cells(world)
        assert 10 < len(cells.cells) < 200
        assert cells.containing(world.agents[0].start)


def test_a_polygon_obstacle_gives_no_decomposition():
    world = house_world()
    triangle = Region("rock", Polytope.polygon([(0.0, 0.0), (0.3, 0.0), (0.0, 0.3)]), "black", "wall", obstacle=True)
    assert decompose(replace(world, regions=(*world.regions, triangle)), "robot", MARGIN) is None
