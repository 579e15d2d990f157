"""Scenarios built in code for the planner tests (HouseWorld and Wall from design/scenarios.md)."""

from __future__ import annotations

import pytest

from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

HOUSE_ROOMS = {
    "kitchen": ("cyan", (-1.2, -0.8, -1.4, -0.7)),
    "restroom2": ("red", (0.0, 0.9, -1.4, -0.7)),
    "master_bedroom": ("green", (0.2, 1.43, 0.8, 1.43)),
    "bedroom": ("pink", (0.6, 1.43, 0.2, 0.8)),
    "living_room": ("blue", (-0.5, 0.5, -0.5, 0.5)),
    "exercise_room": ("blue", (-1.2, -0.7, -0.05, 0.5)),
    "restroom": ("yellow", (-1.4, -0.2, 0.8, 1.43)),
    "dining_room": ("purple", (-0.7, -0.3, -1.4, -0.8)),
}


def box(x0: float, x1: float, y0: float, y1: float) -> Polytope:
    return Polytope.box((x0, y0), (x1, y1))


def border_walls(x0: float, x1: float, y0: float, y1: float, half: float) -> list[Region]:
    """Four walls on the border of a rectangle: left, right, bottom, top."""
    shapes = [
        box(x0 - half, x0 + half, y0, y1),
        box(x1 - half, x1 + half, y0, y1),
        box(x0, x1, y0 - half, y0 + half),
        box(x0, x1, y1 - half, y1 + half),
    ]
    return [Region(f"wall{k + 1}", s, "black", "wall", obstacle=True) for k, s in enumerate(shapes)]


def house_world(start=(1.3, -1.3), goal=(0.0, 1.3), segments: int = 12, time_limit=None) -> Scenario:
    rooms = [Region(name, box(*bounds), colour, "room") for name, (colour, bounds) in HOUSE_ROOMS.items()]
    agent = Agent("robot", tuple(start), (0.055, 0.055), vmax=1.0, goal=None if goal is None else tuple(goal))
    return Scenario(
        "houseworld-test",
        box(-1.5, 1.5, -1.5, 1.5),
        tuple(rooms + border_walls(-1.5, 1.5, -1.5, 1.5, 0.05)),
        (agent,),
        horizon=50.0,
        settings=PlannerSettings(segments=segments, bloat=0.05),
        time_limit=time_limit,
    )


def wall_world(agents: int = 4, segments: int = 6) -> Scenario:
    """Wall: a divider with a gap at x in [4, 5]; goals on the top wall."""
    half = 0.05
    walls = border_walls(0, 10, 0, 4, half)
    walls.append(Region("wall5", box(0, 4, 2 - half, 2 + half), "black", "wall", obstacle=True))
    walls.append(Region("wall6", box(5, 10, 2 - half, 2 + half), "black", "wall", obstacle=True))
    goals = [Region(f"g{k + 1}", box(1.5 + 2 * k, 2.5 + 2 * k, 3, 4), "blue", "goal") for k in range(4)]
    starts = [(2.0, 0.5), (4.0, 0.5), (6.0, 0.5), (8.0, 0.5)][:agents]
    team = tuple(Agent(f"a{k + 1}", s, (0.1, 0.1), vmax=3.0) for k, s in enumerate(starts))
    return Scenario(
        "wall-test",
        box(0, 10, 0, 4),
        tuple(walls + goals),
        team,
        horizon=5.0,
        settings=PlannerSettings(segments=segments, bloat=0.2),
    )


@pytest.fixture
def house() -> Scenario:
    return house_world()


@pytest.fixture
def wall() -> Scenario:
    return wall_world()
