"""Scenario values: case helpers and the clearance rules every part of the project shares."""

from __future__ import annotations

import numpy as np
import pytest

from autotamp.world.files import load_scenario


@pytest.fixture(scope="module")
def house():
    return load_scenario("houseworld")


@pytest.fixture(scope="module")
def wall():
    return load_scenario("wall")


def test_with_starts_and_goals_replace_points_by_name_or_order(house, wall) -> None:
    moved = house.with_starts({"ROBOT": (1.0, -1.0)}).with_goals([(0.05, 1.25)])
    assert moved.agent("robot").start == (1.0, -1.0)
    assert moved.agent("robot").goal == (0.05, 1.25)
    assert house.agent("robot").start == (1.3, -1.3)  # the original is untouched
    shifted = wall.with_starts({"a3": (6.1, 0.5)})
    assert [a.start for a in shifted.agents] == [(2, 0.5), (4, 0.5), (6.1, 0.5), (8, 0.5)]


def test_with_points_rejects_wrong_counts_dimensions_and_names(house, wall) -> None:
    with pytest.raises(ValueError, match="2 starts given for 4 agents"):
        wall.with_starts([(0, 0), (1, 1)])
    with pytest.raises(ValueError, match="has 3 coordinates; the scenario is 2D"):
        house.with_starts({"robot": (0, 0, 0)})
    with pytest.raises(KeyError, match="unknown agent 'robo'"):
        house.with_goals({"robo": (0, 0)})


def test_with_time_limit(house) -> None:
    assert house.with_time_limit(12.5).time_limit == 12.5
    assert house.with_time_limit(12.5).with_time_limit(None).time_limit is None
    with pytest.raises(ValueError, match="must be positive"):
        house.with_time_limit(0)


def test_touched_uses_extent_plus_bloat(house) -> None:
    # wall2 spans x 1.45..1.55; the robot (0.055) plus bloat (0.05) touches it at x = 1.345
    # (allowed) and reaches into it beyond.
    assert house.touched("robot", (1.34, 0.0)) is None
    assert house.touched("robot", (1.345, 0.0)) is None
    assert house.touched("robot", (1.3451, 0.0)).name == "wall2"
    assert house.reach("robot", (1.3451, 0.0), "wall2") == pytest.approx(1e-4)
    assert house.touched("robot", (0.0, 0.0), house.regions).name == "living_room"
    assert house.inflated("kitchen", "robot").bounds == pytest.approx((-1.305, -0.695, -1.505, -0.595))


def test_fits_keeps_the_robot_box_in_the_workspace(house) -> None:
    assert house.fits("robot", (1.44, 0))
    assert not house.fits("robot", (1.46, 0))


def test_inside_is_where_the_whole_box_fits_in_the_region(house) -> None:
    kitchen = house.region("kitchen").shape
    inside = house.inside("Kitchen", "robot")
    assert np.allclose(inside.lower, kitchen.lower + house.extent("robot"))
    assert np.allclose(inside.upper, kitchen.upper - house.extent("robot"))
    assert inside is house.inside("kitchen", "robot")  # computed once
    door = load_scenario("chip-env1")
    assert door.inside("door1", door.agent_names[0]).is_empty  # a door is too narrow to hold the robot
    with pytest.raises(KeyError, match="unknown region"):
        house.inside("attic", "robot")


def test_separation_is_both_extents_plus_twice_the_bloat(wall) -> None:
    np.testing.assert_allclose(wall.separation("a1", "a2"), [0.7, 0.7])


def test_scenario_facts(house, wall) -> None:
    assert house.dim == 2 and not house.is_multi_agent and wall.is_multi_agent
    assert house.environment == "houseworld"
    assert load_scenario("chip-env2").environment == "chip"
    assert [r.name for r in house.obstacles] == ["wall1", "wall2", "wall3", "wall4"]
