"""The built-in scenarios hold the published geometry to the digit, and their reference tasks are possible.

Numbers below are copied from shared/design/scenarios.md.  "Possible" is checked on a fine grid
of places the robot may stand (box inside the workspace, clear of obstacles by extent + bloat).
"""

from __future__ import annotations

import re
from itertools import permutations

import numpy as np
import pytest

from autotamp.world.files import load_scenario
from autotamp.world.geometry import Polytope
from autotamp.world.model import Scenario
from world.grid import UNREACHED, Grid, grid

CHIP_WALLS_1 = [
    (0, 0, 0, 8),
    (8, 8, 0, 8),
    (0, 8, 0, 0),
    (0, 8, 8, 8),
    (0, 7, 6, 6),
    (2, 2, 1, 4),
    (2, 4, 4, 4),
    (4, 4, 4, 6),
    (6, 6, 0, 5),
]
CHIP_WALLS_2 = [
    (0, 0, 0, 8),
    (8, 8, 0, 8),
    (0, 8, 0, 0),
    (0, 8, 8, 8),
    (3.5, 7, 6, 6),
    (0, 2.5, 6, 6),
    (2, 4, 1, 1),
    (5, 6, 1, 1),
    (2, 2, 1, 4),
    (2, 4, 4, 4),
    (4, 4, 4, 6),
    (2, 2, 4, 6),
    (6, 6, 0, 5),
]
CHIP = {
    "chip-env1": {
        "walls": CHIP_WALLS_1,
        "doors": [Polytope.wall(s, 0.1).bounds for s in [(2, 2, 0, 1), (6, 6, 5, 6), (6, 8, 2, 2), (0, 2, 4, 4), (7, 8, 6, 6)]],
        "keys": [(c[0] - 0.55, c[0] + 0.55, c[1] - 0.55, c[1] + 0.55) for c in [(5, 1), (3, 3), (1, 1), (7, 1), (3, 5)]],
        "goals": [(0.5, 1.5, 6.5, 7.5), (6.7, 7.5, 3.7, 4.5)],
    },
    "chip-env2": {
        "walls": CHIP_WALLS_2,
        "doors": [(2.5, 3.5, 5.9, 6.1), (5.9, 6.1, 5, 6), (4, 5, 0.9, 1.1)],
        "keys": [(2.5, 2.9, 4.5, 4.9), (3.4, 3.8, 5.4, 5.8), (6.5, 7.5, 1.5, 2.5)],
        "goals": [(0.5, 1.5, 6.5, 7.5), (2.5, 3.5, 1.7, 2.7), (4.5, 5.5, 2, 3), (0.5, 1.5, 3.5, 4.5)],
    },
    "chip-env3": {
        "walls": CHIP_WALLS_2,
        "doors": [(2.5, 3.5, 5.9, 6.1), (7, 8, 5.9, 6.1), (5.9, 6.1, 5, 6), (4, 5, 0.9, 1.1), (6, 8, 0.9, 1.1), (0, 2, 2.9, 3.1), (0, 2, 1.9, 2.1)],
        "keys": [(2.5, 2.9, 4.5, 4.9), (3.2, 3.8, 7.2, 7.8), (3.4, 3.8, 5.4, 5.8), (6.5, 7.5, 1.5, 2.5), (4.5, 5.5, 6.5, 7.5),
                 (2.2, 2.9, 5.2, 5.9), (7.3, 7.8, 0.2, 0.7)],
        "goals": [(0.5, 1.5, 6.5, 7.5), (2.5, 3.5, 1.7, 2.7), (4.5, 5.5, 2, 3), (0.5, 1.5, 3.5, 4.5), (6.5, 7.1, 0.2, 0.8)],
    },
}  # fmt: skip


def _bounds(scenario: Scenario, kind: str) -> list[tuple[float, ...]]:
    return [r.shape.bounds for r in scenario.regions if r.kind == kind]


def _numbered(scenario: Scenario, kind: str) -> list[str]:
    return [r.name for r in scenario.regions if r.kind == kind]


def _walls(segments: list[tuple[float, ...]], half_width: float) -> list[tuple[float, ...]]:
    return [pytest.approx(Polytope.wall(s, half_width).bounds) for s in segments]


# -- published geometry ----------------------------------------------------------------------------


def test_houseworld_rooms_settings_and_draws() -> None:
    house = load_scenario("houseworld")
    table = {
        "kitchen": ("cyan", "kitchen", (-1.2, -0.8, -1.4, -0.7)),
        "restroom2": ("red", "restroom", (0, 0.9, -1.4, -0.7)),
        "master_bedroom": ("green", "master bedroom", (0.2, 1.43, 0.8, 1.43)),
        "bedroom": ("pink", "bedroom", (0.6, 1.43, 0.2, 0.8)),
        "living_room": ("blue", "living room", (-0.5, 0.5, -0.5, 0.5)),
        "exercise_room": ("blue", "exercise room", (-1.2, -0.7, -0.05, 0.5)),
        "restroom": ("yellow", "restroom", (-1.4, -0.2, 0.8, 1.43)),
        "dining_room": ("purple", "dining room", (-0.7, -0.3, -1.4, -0.8)),
    }
    rooms = {r.name: (r.colour, r.function, r.shape.bounds) for r in house.regions if r.kind == "room"}
    assert rooms == table and list(rooms) == list(table)
    assert house.workspace.bounds == (-1.5, 1.5, -1.5, 1.5)
    assert _bounds(house, "wall") == _walls(
        [(-1.5, -1.5, -1.5, 1.5), (1.5, 1.5, -1.5, 1.5), (-1.5, 1.5, -1.5, -1.5), (-1.5, 1.5, 1.5, 1.5)], 0.05
    )
    assert (house.settings.segments, house.bloat, house.horizon) == (20, 0.05, 50)
    robot = house.agent("robot")
    assert (robot.extent, robot.vmax) == ((0.055, 0.055), 1) and robot.goal is not None
    a, b = house.sampling
    assert a.start_area("robot").bounds == (1.2, 1.41, -1.41, -1.2) and b.start_area("robot").bounds == (
        -1.4,
        -0.6,
        -0.6,
        -0.1,
    )
    assert a.goal_area("robot").bounds == b.goal_area("robot").bounds == (-0.2, 0.2, 1.2, 1.41)
    assert house.time_limit is None and house.time_limit_rule is None


def test_houseworld2_is_houseworld_with_the_hard_limit_rule() -> None:
    one, two = load_scenario("houseworld"), load_scenario("houseworld2")
    assert two.regions == one.regions and two.agents == one.agents and two.sampling == one.sampling
    assert two.time_limit_rule is not None and two.time_limit_rule.speed_factor == 0.8


@pytest.mark.parametrize("name", sorted(CHIP))
def test_chip_maps_to_the_digit(name: str) -> None:
    chip, facts = load_scenario(name), CHIP[name]
    assert chip.workspace.bounds == (0, 8, 0, 8)
    assert _bounds(chip, "wall") == _walls(facts["walls"], 0.1)
    assert _numbered(chip, "wall") == [f"wall{i}" for i in range(1, len(facts["walls"]) + 1)]
    for kind in ("door", "key", "goal"):
        assert _bounds(chip, kind) == [pytest.approx(b) for b in facts[f"{kind}s"]]
        assert _numbered(chip, kind) == [f"{kind}{i}" for i in range(1, len(facts[f"{kind}s"]) + 1)]
    assert all(r.obstacle == (r.kind == "wall") for r in chip.regions)
    assert (chip.settings.segments, chip.bloat, chip.horizon, chip.agents[0].vmax) == (30, 0.18, 50, 3)
    assert chip.sampling[0].jitter == 0.1


def test_overcooked_kitchen() -> None:
    kitchen = load_scenario("overcooked")
    segments = [(0, 0, 1, 2), (0, 0, 3, 4), (1, 1, 2, 3), (1, 1, 0, 1), (2, 2, 0, 1), (3, 3, 0, 1), (3, 3, 4, 5), (4, 4, 1, 5),
                (1, 3, 0, 0), (0, 1, 1, 1), (3, 4, 1, 1), (0, 1, 2, 2), (0, 1, 3, 3), (0, 3, 4, 4), (3, 4, 5, 5)]  # fmt: skip
    assert _bounds(kitchen, "wall") == _walls(segments, 0.05)
    assert kitchen.region("obstacle").obstacle and kitchen.region("obstacle").shape.bounds == (2, 3, 2, 3)
    assert _bounds(kitchen, "ingredient") == [
        (0.1, 0.9, 1.1, 1.9),
        (0.1, 0.9, 3.1, 3.9),
        (1.1, 1.9, 0.1, 0.9),
        (2.1, 2.9, 0.1, 0.9),
    ]
    assert (
        kitchen.region("cooking_room").shape.bounds == (3.1, 3.9, 4.1, 4.9)
        and kitchen.region("cooking_room").colour == "red"
    )
    assert [a.start for a in kitchen.agents] == [(1.5, 2.5), (2.5, 1.5)]
    assert {a.vmax for a in kitchen.agents} == {5} and kitchen.settings.segments == 10
    assert float(kitchen.separation("a1", "a2")[0]) == pytest.approx(0.42)


def test_rover_map() -> None:
    rover = load_scenario("rover")
    assert rover.workspace.bounds == (0, 12, 0, 11)
    segments = [(0, 0, 0, 11), (12, 12, 0, 11), (0, 12, 0, 0), (0, 12, 11, 11), (3, 3, 3, 4), (3, 3, 7, 8), (9, 9, 3, 4),
                (9, 9, 7, 8), (6, 6, 2, 9), (5, 7, 2, 2), (5, 7, 9, 9)]  # fmt: skip
    assert _bounds(rover, "wall") == _walls(segments, 0.1)
    assert _bounds(rover, "observation") == [
        (0.8, 2.2, 0.8, 2.2),
        (0.8, 2.2, 8.8, 10.2),
        (9.8, 11.2, 0.8, 2.2),
        (9.8, 11.2, 8.8, 10.2),
    ]
    assert _bounds(rover, "transmitter") == [(0.8, 2.2, 4.8, 6.2), (9.8, 11.2, 4.8, 6.2)]
    assert _bounds(rover, "charger") == [(4, 6, 4, 7), (6, 8, 4, 7)]
    assert [a.start for a in rover.agents] == [(4.5, 6.5), (4.5, 4.5), (7.5, 6.5)]
    assert {a.vmax for a in rover.agents} == {5} and rover.settings.segments == 10


def test_wall_bottleneck() -> None:
    wall = load_scenario("wall")
    assert wall.workspace.bounds == (0, 10, 0, 4)
    segments = [(0, 0, 0, 4), (10, 10, 0, 4), (0, 10, 0, 0), (0, 10, 4, 4), (0, 4, 2, 2), (5, 10, 2, 2)]
    assert _bounds(wall, "wall") == _walls(segments, 0.05)
    assert _bounds(wall, "goal") == [(1.5, 2.5, 3, 4), (3.5, 4.5, 3, 4), (5.5, 6.5, 3, 4), (7.5, 8.5, 3, 4)]
    assert [a.start for a in wall.agents] == [(2, 0.5), (4, 0.5), (6, 0.5), (8, 0.5)]
    assert (wall.horizon, wall.settings.segments, wall.bloat, wall.agents[0].vmax) == (5, 6, 0.2, 3)


def test_drone_window_is_a_3d_wall_of_coloured_panels_around_one_window() -> None:
    drones = load_scenario("drone-window")
    assert drones.dim == 3 and len(drones.agents) == 4
    panels = {r.colour: r for r in drones.regions if r.obstacle}
    window = drones.region("window")
    assert set(panels) == {"red", "blue", "yellow", "green"} and not window.obstacle
    assert panels["yellow"].shape.lower[2] == window.shape.upper[2]  # above
    assert panels["green"].shape.upper[2] == window.shape.lower[2]  # below
    assert (
        panels["red"].shape.upper[1] == window.shape.lower[1] and panels["blue"].shape.lower[1] == window.shape.upper[1]
    )


# -- the reference tasks are possible ----------------------------------------------------------------


def _key_door_closure(chip: Scenario, start: tuple[float, ...]) -> tuple[set[str], set[str]]:
    """Keys and goals the robot can enter, a door opening once its key is entered."""
    cells = grid(chip)
    source = np.zeros_like(cells.free)
    source[cells.index(start)] = True
    doors = {r.name: cells.inflated(r) for r in chip.regions if r.kind == "door"}
    keys = {r.name: cells.inside(r) for r in chip.regions if r.kind == "key"}
    have: set[str] = set()
    while True:
        closed = np.zeros_like(cells.free)
        for door, cells_touching in doors.items():
            if door.replace("door", "key") not in have:
                closed |= cells_touching
        reach = cells.reachable(source, closed)
        found = {key for key, inside in keys.items() if np.any(reach & inside)}
        if found <= have:
            goals = {r.name for r in chip.regions if r.kind == "goal" and np.any(reach & cells.inside(r))}
            return have, goals
        have |= found


@pytest.mark.parametrize("name", sorted(CHIP))
def test_every_chip_map_is_solvable_from_its_start(name: str) -> None:
    chip = load_scenario(name)
    keys, goals = _key_door_closure(chip, chip.agents[0].start)
    assert keys == set(_numbered(chip, "key")) and goals == set(_numbered(chip, "goal"))


@pytest.mark.parametrize("name", ["chip-env2", "chip-env3"])
def test_the_published_start_shuts_the_robot_in_on_maps_2_and_3(name: str) -> None:
    keys, goals = _key_door_closure(load_scenario(name), (4.5, 2))
    assert keys == set() and "goal1" not in goals


def test_a_robot_of_the_published_size_could_not_enter_the_small_keys() -> None:
    chip = load_scenario("chip-env2")
    assert chip.region("key1").shape.shrunk(0.22).is_empty
    assert not chip.region("key1").shape.shrunk(chip.extent("robot")).is_empty


def _reach(cells: Grid, start: tuple[float, ...], region: str, blocked: np.ndarray | None = None) -> bool:
    source = np.zeros_like(cells.free)
    source[cells.index(start)] = True
    return bool(np.any(cells.reachable(source, blocked) & cells.inside(region)))


def test_houseworld_reference_task_is_possible_from_both_draw_boxes() -> None:
    house = load_scenario("houseworld")
    cells = grid(house)
    avoid = cells.inflated("living_room")
    for start in [(1.3, -1.3), (-1.0, -0.4)]:  # clear points of draw boxes A and B
        assert _reach(cells, start, "kitchen", avoid) and _reach(cells, start, "bedroom", avoid)
    assert cells.free[cells.index(house.agent("robot").goal)]


def _closest(distances: np.ndarray, mask: np.ndarray, step: float) -> float:
    values = distances[mask & (distances != UNREACHED)]
    return float(values.min() * step) if values.size else np.inf


@pytest.mark.parametrize("name", ["overcooked", "overcooked-v2", "overcooked-v3"])
def test_overcooked_ingredients_and_cooking_room_are_reachable_and_hold_two(name: str) -> None:
    kitchen = load_scenario(name)
    cells = grid(kitchen, "a1")
    for agent in kitchen.agents:
        for region in [r.name for r in kitchen.regions if not r.obstacle]:
            assert _reach(cells, agent.start, region), f"{agent.name} cannot enter {region}"
    # Two agents fit in the cooking room at once, kept apart.
    room = cells.free & cells.inside("cooking_room")
    xs = cells.xs[np.nonzero(room.any(axis=0))[0]]
    ys = cells.ys[np.nonzero(room.any(axis=1))[0]]
    gap = kitchen.separation("a1", "a2")
    assert np.ptp(xs) >= gap[0] or np.ptp(ys) >= gap[1]


def _deadlines(spec: str) -> tuple[float, float]:
    """td and tc of the rover task: F[0,td] before the transmitters, F[0,tc] before the stations."""
    td = float(re.search(r"F\[0,([\d.]+)\] \(enter\(t1\)", spec).group(1))
    tc = float(re.search(r"F\[0,([\d.]+)\] \(enter\(c1\)", spec).group(1))
    return td, tc


@pytest.mark.parametrize("name", ["rover", "rover-v2", "rover-v3"])
def test_rover_deadlines_can_be_met_at_reduced_speed(name: str) -> None:
    rover = load_scenario(name)
    td, tc = _deadlines(rover.reference_spec)
    speed = rover.time_limit_rule.speed_factor * rover.agents[0].vmax
    cells = grid(rover, step=0.05)
    inside = {r.name: cells.inside(r) for r in rover.regions if not r.obstacle}
    transmitters = inside["t1"] | inside["t2"]
    stations = inside["c1"] | inside["c2"]
    to_transmitter = cells.distances(transmitters)
    to_station = cells.distances(stations)
    for spot in ("o1", "o2", "o3", "o4"):
        spot_to_transmitter = _closest(to_transmitter, inside[spot], cells.step)
        assert spot_to_transmitter / speed < td
        # Leave a station, observe, transmit, and be back within tc.
        from_spot = cells.distances(inside[spot])
        best = min(
            _closest(to_station, inside[t], cells.step) + _closest(from_spot, inside[t], cells.step)
            for t in ("t1", "t2")
            if _closest(from_spot, inside[t], cells.step) / speed < td
        )
        assert (_closest(to_station, inside[spot], cells.step) + best) / speed < tc


@pytest.mark.parametrize("name", ["wall", "wall-v2", "wall-v3"])
def test_wall_goals_are_reachable_in_time_and_the_gap_passes_one_at_a_time(name: str) -> None:
    wall = load_scenario(name)
    cells = grid(wall, step=0.05)
    goals = [r.name for r in wall.regions if r.kind == "goal"]
    times = np.array(
        [
            [_closest(cells.from_point(a.start), cells.inside(g), cells.step) / a.vmax for g in goals]
            for a in wall.agents
        ]
    )
    assert np.all(np.isfinite(times))
    # Some assignment of agents to goals gets everyone there before the time limit.
    assert min(max(times[i, j] for i, j in enumerate(p)) for p in permutations(range(4))) < wall.time_limit
    # In the gap, the free band across x is narrower than two agents' separation.
    band = cells.free[np.argmin(np.abs(cells.ys - 2.0))]
    assert 0 < band.sum() * cells.step < wall.separation("a1", "a2")[0]


@pytest.mark.parametrize("name", ["drone-window", "drone-window-v2", "drone-window-v3"])
def test_every_drone_fits_in_the_window_and_on_every_pad(name: str) -> None:
    drones = load_scenario(name)
    agent = drones.agents[0].name
    for region in [r for r in drones.regions if not r.obstacle]:
        room = region.shape.shrunk(drones.extent(agent))
        axes = [np.linspace(lo, hi, 9) for lo, hi in zip(room.lower, room.upper)]
        points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        assert any(drones.fits(agent, p) and drones.touched(agent, p) is None for p in points), region.name


@pytest.mark.parametrize("name", ["houseworld", "chip-env3", "overcooked", "rover", "wall", "drone-window"])
def test_reference_specs_pass_the_syntax_checker_in_canonical_form(name: str) -> None:
    from autotamp.stl.check import check

    scenario = load_scenario(name)
    agents = scenario.agent_names if scenario.is_multi_agent else ()
    result = check(scenario.reference_spec, scenario.region_names, agents)
    assert result.valid, result.errors
    assert result.text == scenario.reference_spec
