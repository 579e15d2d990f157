"""A ``generator:`` entry in a scenario file: the generated maze, its overrides, and one-line errors."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest
import yaml

from autotamp.world.files import (
    GeneratorSpec,
    ScenarioError,
    dump_scenario,
    load_scenario,
    read_scenario,
    scenario_schema,
)
from autotamp.world.maze import Maze, maze_scenario

ENTRY = {"kind": "maze", "size": 10, "doors": 6, "goals": 5, "robots": 4, "seed": 3}


def write(tmp_path: Path, data: dict[str, Any], name: str = "maze.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_a_generator_entry_loads_to_exactly_the_maze_scenario(tmp_path: Path) -> None:
    assert load_scenario(write(tmp_path, {"generator": ENTRY})) == maze_scenario(Maze(10, 6, 5, 4, 3))


def test_fields_left_out_take_the_mazes_defaults() -> None:
    assert read_scenario({"generator": {"kind": "maze"}}) == maze_scenario(Maze())
    assert read_scenario({"generator": {"kind": "maze", "doors": 0}}) == maze_scenario(Maze(doors=0))


def test_the_entry_has_the_maze_dataclass_fields() -> None:
    assert set(GeneratorSpec.model_fields) - {"kind"} == {field.name for field in dataclasses.fields(Maze)}
    assert GeneratorSpec(kind="maze").maze() == Maze()


def test_other_keys_override_the_generated_file_as_extends_does(tmp_path: Path) -> None:
    data = {
        "name": "my-maze",
        "generator": {"kind": "maze", "size": 5, "doors": 1, "goals": 2, "seed": 4},
        "horizon": 80,
        "planner": {"segments": 40, "bloat": 0.1},
        "regions": [{"name": "dock", "kind": "charger", "box": [0.1, 0.3, 4.7, 4.9]}],
    }
    scenario = load_scenario(write(tmp_path, data))
    plain = maze_scenario(Maze(5, 1, 2, 1, 4))
    settings = scenario.settings
    assert (scenario.name, scenario.horizon, settings.segments, settings.bloat) == ("my-maze", 80, 40, 0.1)
    assert scenario.regions[:-1] == plain.regions and scenario.region("dock").kind == "charger"
    assert scenario.agents == plain.agents and scenario.reference_spec == plain.reference_spec
    assert read_scenario(dump_scenario(scenario)) == scenario


def test_a_file_may_extend_a_generated_one(tmp_path: Path) -> None:
    write(tmp_path, {"generator": {"kind": "maze", "size": 4, "seed": 1}}, "base.yaml")
    child = load_scenario(write(tmp_path, {"name": "child", "extends": "base.yaml", "horizon": 50}, "child.yaml"))
    assert child.horizon == 50 and child.regions == maze_scenario(Maze(4, seed=1)).regions


def test_the_schema_publishes_the_entry() -> None:
    schema = scenario_schema()
    assert {"required": ["generator"]} in schema["anyOf"]
    spec = schema["$defs"]["GeneratorSpec"]
    assert spec["properties"]["kind"]["enum"] == ["maze"] and spec["additionalProperties"] is False


@pytest.mark.parametrize(
    ("entry", "message"),
    [
        ({"kind": "cave"}, "generator.kind: unknown generator kind 'cave'; use one of maze"),
        ({"kind": "maz"}, "generator.kind: unknown generator kind 'maz'; did you mean 'maze'?"),
        ({"size": 4}, "generator.kind: required but missing; add it"),
        ({"kind": "maze", "sise": 4}, "generator.sise: unknown key; did you mean 'size'?"),
        ({"kind": "maze", "size": "4"}, "generator.size: should be a valid integer (got '4'); correct it"),
        ({"kind": "maze", "robots": True}, "generator.robots: should be a valid integer (got True); correct it"),
        ({"kind": "maze", "size": 1}, "generator: maze size 1 is out of range; give a whole number in [2, 30]"),
        (
            {"kind": "maze", "size": 2, "doors": 3},
            "generator: a 2 x 2 maze has 4 cells, fewer than its 1 robot(s), 3 key(s) and 2 goal(s) need; "
            "make it larger or ask for fewer",
        ),
        (
            {"kind": "maze", "size": 2, "doors": 1, "goals": 1, "robots": 2},
            "generator: no placement of 1 door(s) in a 2 x 2 maze leaves room for the keys and robots in 200 tries; "
            "make it larger or ask for fewer doors or robots",
        ),
        ("maze", "generator: must be a mapping such as {kind: maze, size: 6, doors: 2}; write its keys"),
    ],
)
def test_bad_entries_get_one_line_errors(tmp_path: Path, entry: object, message: str) -> None:
    path = write(tmp_path, {"generator": entry})
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    assert str(caught.value) == f"{path}: {message}"
    assert "\n" not in str(caught.value)


def test_generator_and_extends_together_are_refused(tmp_path: Path) -> None:
    data = {"name": "both", "extends": "wall", "generator": {"kind": "maze"}}
    with pytest.raises(ScenarioError, match=r"maze.yaml: generator: a file gives extends or generator, not both; keep one"):
        load_scenario(write(tmp_path, data))


def test_an_override_is_checked_and_reported_in_the_users_file(tmp_path: Path) -> None:
    data = {"generator": {"kind": "maze"}, "agents": [{"name": "r1", "start": [0.5, 0.05], "extent": 0.1, "vmax": 1}]}
    with pytest.raises(ScenarioError, match=r"maze.yaml: agents\[0\].start: \(0.5, 0.05\) puts the robot's box"):
        load_scenario(write(tmp_path, data))
    with pytest.raises(ScenarioError, match=r"maze.yaml: horizon: should be greater than 0 \(got -1\); correct it$"):
        load_scenario(write(tmp_path, {"generator": {"kind": "maze"}, "horizon": -1}))
