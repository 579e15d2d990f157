"""The scene text the LLM reads."""

from __future__ import annotations

from dataclasses import replace

from autotamp.world.describe import describe_scene
from autotamp.world.files import list_scenarios, load_scenario
from autotamp.world.geometry import Polytope
from autotamp.world.model import Region


def test_houseworld_scene_lists_every_region_in_order_with_named_axes() -> None:
    house = load_scenario("houseworld")
    lines = describe_scene(house).splitlines()
    regions = [line for line in lines if line.startswith("- ") and "(room" in line]
    assert len(regions) == len(house.regions)
    assert regions[0] == "- kitchen (room1): cyan, kitchen, x: [-1.2, -0.8], y: [-1.4, -0.7]"
    assert regions[2] == "- master_bedroom (room3): green, master bedroom, x: [0.2, 1.43], y: [0.8, 1.43]"
    assert (
        regions[8]
        == "- wall1 (room9): black, left wall, an obstacle (always avoided), x: [-1.55, -1.45], y: [-1.5, 1.5]"
    )
    assert "- robot: start (1.3, -1.3), must end at (0, 1.3), vmax 1 (l1 norm), half-size 0.055" in lines
    assert lines[-2:] == ["Horizon: 50 s.", "Time limit: none."]
    assert "Workspace: x: [-1.5, 1.5], y: [-1.5, 1.5]." in lines


def test_every_scene_is_deterministic_and_names_every_region_and_agent() -> None:
    for name in list_scenarios():
        scenario = load_scenario(name)
        text = describe_scene(scenario)
        assert text == describe_scene(load_scenario(name))
        for number, region in enumerate(scenario.regions, start=1):
            assert f"- {region.name} (room{number}): {region.colour}, {region.function}" in text
        for agent in scenario.agents:
            assert f"- {agent.name}: start (" in text


def test_3d_boxes_time_limits_and_polygons_are_written_out() -> None:
    drones = load_scenario("drone-window")
    assert "- window (room1): white, window, x: [4.8, 5.2], y: [2.6, 3.4], z: [1.6, 2.4]" in describe_scene(drones)
    wall = load_scenario("wall")
    assert describe_scene(wall).endswith("Time limit: 5 s.")
    assert "Time limit: 12.5 s." in describe_scene(load_scenario("houseworld").with_time_limit(12.5))
    house = load_scenario("houseworld")
    corner = Region("corner", Polytope.polygon([(0, 0), (1, 0), (0, 1)]), "orange", "room", False, "nook")
    text = describe_scene(replace(house, regions=(*house.regions, corner)))
    assert (
        "- corner (room13): orange, nook, polygon with corners (0, 0), (1, 0), (0, 1) (within x: [0, 1], y: [0, 1])"
        in text
    )
