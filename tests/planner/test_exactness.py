"""What the planner plans is what the formula says: the cases the reference encoding gets wrong."""

from __future__ import annotations

import numpy as np
import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.stl.monitor import robustness
from autotamp.stl.parser import parse
from autotamp.trajectory import Plan
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

from conftest import box, house_world

FAST = SolveOptions(time_limit=30)


def inside_times(plan_: Plan, scenario: Scenario, region: str, samples: int = 4001) -> np.ndarray:
    """Sample times at which the robot's box lies inside ``region``."""
    trajectory = plan_.trajectories[0]
    times = np.linspace(0, trajectory.end_time + 10, samples)
    shrunk = scenario.region(region).shape.shrunk(scenario.agents[0].extent)
    return times[shrunk.contains(trajectory.position(times))]


def test_stay_in_the_bedroom_five_seconds_keeps_it_there_five_seconds():
    scenario = house_world(goal=(0.0, 1.3))  # the goal lies outside the bedroom: it must leave again
    result = plan(scenario, "F[0,50] G[0,5] enter(bedroom)", FAST)
    assert result.ok
    times = inside_times(result.plan, scenario, "bedroom")
    assert times.size and times.max() - times.min() >= 5.0 - 0.01
    # The stay is one unbroken interval.
    gaps = np.diff(times)
    assert gaps.max() < 0.05


def test_not_door_until_key_never_touches_the_door_before_the_key():
    # A corridor: the key is behind the start, the door between the start and the goal area.
    half = 0.05
    regions = (
        Region("key1", box(0.2, 0.8, 0.2, 0.8), "yellow", "key"),
        Region("door1", box(4.9, 5.1, 0.0, 1.0), "red", "door"),
        Region("goal1", box(8.5, 9.5, 0.2, 0.8), "blue", "goal"),
    )
    scenario = Scenario(
        "corridor",
        box(0, 10, 0, 1),
        regions,
        (Agent("robot", (3.0, 0.5), (0.1, 0.1), vmax=2.0),),
        horizon=30.0,
        settings=PlannerSettings(segments=6, bloat=half),
    )
    spec = "not_enter(door1) U[0,30] enter(key1) & F[0,30] enter(goal1)"
    result = plan(scenario, spec, FAST)
    assert result.ok
    trajectory = result.plan.trajectories[0]
    times = np.linspace(0, trajectory.end_time, 20001)
    positions = trajectory.position(times)
    key = scenario.region("key1").shape.shrunk(scenario.agents[0].extent)
    door = scenario.region("door1").shape.grown(scenario.agents[0].extent, scenario.bloat)
    first_key = times[np.argmax(key.contains(positions))]
    touching = times[door.depth(positions) >= 0]
    assert touching.size and touching.min() > first_key
    # The shortcut (straight to the goal through the door) would be much faster; it is not taken.
    assert trajectory.end_time > (8.5 - 3.0) / 2.0 + 1.0


def test_a_path_never_cuts_a_wall_corner_between_waypoints():
    # An L-shaped obstacle corner in the way of the straight line from start to goal.
    wall = Region("block", box(1.0, 3.0, 1.0, 3.0), "black", "wall", obstacle=True)
    scenario = Scenario(
        "corner",
        box(0, 4, 0, 4),
        (wall,),
        (Agent("robot", (0.5, 0.5), (0.1, 0.1), vmax=1.0, goal=(3.5, 3.5)),),
        horizon=30.0,
        settings=PlannerSettings(segments=4, bloat=0.05, speed_norm="l2"),
    )
    result = plan(scenario, "true", FAST)
    assert result.ok
    trajectory = result.plan.trajectories[0]
    grown = wall.shape.grown(scenario.agents[0].extent, scenario.bloat)
    for _, _, p0, p1 in trajectory.segments():
        assert grown.segment_overlap(p0, p1) is None or _only_touches(grown, p0, p1)


def _only_touches(shape: Polytope, p0, p1) -> bool:
    s0, s1 = shape.segment_overlap(p0, p1)
    point = np.asarray(p0) + (s0 + s1) / 2 * (np.asarray(p1) - np.asarray(p0))
    return float(shape.depth(point)) <= 1e-7


@pytest.mark.parametrize(
    "spec",
    [
        "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)",
        "not_enter(bedroom) U[0,50] enter(living_room)",
        "F[5,20] enter(restroom2) & G[0,4] not_enter(restroom2)",
        "G (enter(kitchen) -> F[0,3] enter(bedroom)) & F enter(kitchen)",
        "!(not_enter(bedroom) U enter(living_room)) & F enter(bedroom)",
        "F[0,30] (enter(kitchen) & F[0,30] (enter(bedroom) & F[0,30] enter(restroom)))",
    ],
)
def test_plans_satisfy_the_exact_monitor_with_the_margin(spec):
    scenario = house_world()
    result = plan(scenario, spec, FAST)
    assert result.ok, result.message
    assert robustness(parse(spec), result.plan, scenario) >= FAST.margin - 1e-9
