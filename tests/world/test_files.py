"""Scenario files: every built-in loads; round trips; extends; the schema; one test per error class."""

from __future__ import annotations

import copy
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml

from autotamp.world.files import (
    SCHEMA_PATH,
    ScenarioError,
    dump_scenario,
    list_scenarios,
    load_scenario,
    read_scenario,
    scenario_schema,
    schema_text,
)
from autotamp.world.model import Scenario

BUILT_INS = [
    "chip-env1", "chip-env2", "chip-env3",
    "drone-window", "drone-window-v2", "drone-window-v3",
    "houseworld", "houseworld2",
    "overcooked", "overcooked-v2", "overcooked-v3",
    "rover", "rover-v2", "rover-v3",
    "wall", "wall-v2", "wall-v3",
]  # fmt: skip

TINY: dict[str, Any] = {
    "name": "tiny",
    "workspace": [0, 4, 0, 4],
    "horizon": 10,
    "wall_half_width": 0.05,
    "agents": [{"name": "robot", "start": [0.5, 0.5], "extent": 0.1, "vmax": 1}],
    "regions": [
        {"name": "kitchen", "colour": "cyan", "box": [1, 2, 1, 2]},
        {"name": "wall1", "kind": "wall", "segment": [3, 3, 0, 4]},
    ],
}


def write(tmp_path: Path, data: dict[str, Any] | str, name: str = "tiny.yaml") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
    return path


def test_the_built_ins_are_all_there() -> None:
    assert list_scenarios() == BUILT_INS


@pytest.mark.parametrize("name", BUILT_INS)
def test_every_built_in_loads_and_round_trips(name: str) -> None:
    scenario = load_scenario(name)
    assert isinstance(scenario, Scenario) and scenario.name == name
    assert scenario.reference_spec and scenario.choices and scenario.sampling and scenario.description
    assert all(c.choice and c.reason for c in scenario.choices)
    assert read_scenario(dump_scenario(scenario)) == scenario
    assert read_scenario(json.loads(json.dumps(dump_scenario(scenario)))) == scenario


def test_names_are_case_insensitive_and_files_load_by_path(tmp_path: Path) -> None:
    assert load_scenario("HouseWorld") == load_scenario("houseworld")
    as_json = write(tmp_path, json.dumps(dump_scenario(load_scenario("wall"))), "mine.json")
    assert load_scenario(as_json) == load_scenario("wall")
    assert load_scenario(str(write(tmp_path, TINY, "t.yml"))).region("KITCHEN").colour == "cyan"


def test_defaults_fill_kind_function_colour_and_obstacle(tmp_path: Path) -> None:
    scenario = load_scenario(write(tmp_path, TINY))
    kitchen, wall = scenario.regions
    assert (kitchen.kind, kitchen.function, kitchen.obstacle) == ("room", "room", False)
    assert (wall.kind, wall.function, wall.colour, wall.obstacle) == ("wall", "wall", "black", True)
    assert wall.shape.bounds == (2.95, 3.05, 0, 4)
    assert scenario.agent("robot").extent == (0.1, 0.1)
    assert scenario.settings.segments == 20 and scenario.settings.speed_norm == "l1"


def test_a_schema_key_is_accepted(tmp_path: Path) -> None:
    data = {"$schema": "scenario.schema.json", **TINY}
    assert load_scenario(write(tmp_path, data)).name == "tiny"


def test_the_published_schema_file_is_in_sync() -> None:
    assert SCHEMA_PATH.read_text() == schema_text(), "run: python -m autotamp.world.files"
    schema = scenario_schema()
    assert schema["additionalProperties"] is False
    assert {"regions", "agents", "sampling", "reference_spec", "choices", "extends"} <= set(schema["properties"])


# -- extends --------------------------------------------------------------------------------------


def test_extends_replaces_by_name_in_place_appends_and_adds_choices(tmp_path: Path) -> None:
    write(tmp_path, {**TINY, "choices": [{"choice": "base", "reason": "r"}]}, "base.yaml")
    child = {
        "name": "child",
        "extends": "base.yaml",
        "horizon": 20,
        "regions": [
            {"name": "KITCHEN", "colour": "red", "box": [1, 2, 2, 3]},
            {"name": "pantry", "box": [0.5, 1, 3, 3.5]},
        ],
        "choices": [{"choice": "child", "reason": "r"}],
    }
    scenario = load_scenario(write(tmp_path, child, "child.yaml"))
    assert scenario.name == "child" and scenario.horizon == 20
    assert scenario.region_names == ("KITCHEN", "wall1", "pantry")
    assert scenario.region("kitchen").colour == "red"
    assert [c.choice for c in scenario.choices] == ["base", "child"]


def test_built_in_variants_move_regions_only() -> None:
    base, variant = load_scenario("overcooked"), load_scenario("overcooked-v2")
    assert base.region_names == variant.region_names
    moved = {r.name for r, s in zip(base.regions, variant.regions) if r != s}
    assert moved == {"ingredients3", "cooking_room"}
    assert variant.agents == base.agents and variant.reference_spec == base.reference_spec


def test_extends_errors_name_the_file_that_wrote_the_entry(tmp_path: Path) -> None:
    write(tmp_path, TINY, "base.yaml")
    child = {"name": "child", "extends": "base.yaml", "regions": [{"name": "pantry", "box": [1, 0.5, 3, 3.5]}]}
    with pytest.raises(ScenarioError) as caught:
        load_scenario(write(tmp_path, child, "child.yaml"))
    assert str(caught.value).endswith("child.yaml: regions[0].box: xmin 1 >= xmax 0.5; swap or correct them")
    broken = copy.deepcopy(TINY)
    broken["regions"][0]["colour"] = "bleu"
    write(tmp_path, broken, "base.yaml")
    with pytest.raises(ScenarioError, match=r"base\.yaml: regions\[0\]\.colour: unknown colour 'bleu'"):
        load_scenario(tmp_path / "child.yaml")


def test_extends_reports_unknown_parents_and_cycles(tmp_path: Path) -> None:
    path = write(tmp_path, {"name": "child", "extends": "housewrld"}, "child.yaml")
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    assert str(caught.value).endswith(
        "child.yaml: extends: 'housewrld': no built-in scenario of that name; did you mean 'houseworld'?"
    )
    write(tmp_path, {"name": "a", "extends": "b.yaml"}, "a.yaml")
    write(tmp_path, {"name": "b", "extends": "a.yaml"}, "b.yaml")
    with pytest.raises(ScenarioError, match="extends: scenarios extend each other in a cycle; break the cycle"):
        load_scenario(tmp_path / "a.yaml")


# -- one test per error class ---------------------------------------------------------------------

Edit = Callable[[dict[str, Any]], None]


def _set(path: str, value: Any) -> Edit:
    """Set ``value`` at a dotted path such as ``regions.0.box`` (``None`` deletes)."""

    def edit(data: dict[str, Any]) -> None:
        *parents, last = [int(p) if p.isdigit() else p for p in path.split(".")]
        target: Any = data
        for part in parents:
            target = target[part]
        if value is None:
            del target[last]
        else:
            target[last] = value

    return edit


def _reshape(index: int, **shape: Any) -> Edit:
    """Give region ``index`` this shape instead of its own."""

    def edit(data: dict[str, Any]) -> None:
        region = data["regions"][index]
        for key in ("box", "polygon", "segment"):
            region.pop(key, None)
        region.update(shape)

    return edit


def _append(key: str, entry: dict[str, Any]) -> Edit:
    return lambda data: data.setdefault(key, []).append(entry)


BROKEN: list[tuple[str, Edit, str]] = [
    ("typo in a region key", _set("regions.0.colr", "red"), "regions[0].colr: unknown key; did you mean 'colour'?"),
    (
        "typo at the top",
        lambda d: d.update(horizn=d.pop("horizon")),
        "horizn: unknown key; did you mean 'horizon'? (1 more problem after this one)",
    ),
    ("missing field", _set("agents.0.vmax", None), "agents[0].vmax: required but missing; add it"),
    (
        "too few coordinates",
        _set("agents.0.start", [0.5]),
        "agents[0].start: has 1 entry but needs at least 2; add some",
    ),
    (
        "wrong type",
        _set("horizon", "soon"),
        "horizon: should be a valid number, unable to parse string as a number (got 'soon'); correct it",
    ),
    ("out of range", _set("agents.0.vmax", -1), "agents[0].vmax: should be greater than 0 (got -1); correct it"),
    (
        "bounds out of order",
        _set("regions.0.box", [2, 1, 1, 2]),
        "regions[0].box: xmin 2 >= xmax 1; swap or correct them",
    ),
    (
        "box of the wrong dimension",
        _set("regions.0.box", [1, 2, 1, 2, 0, 1]),
        "regions[0].box: 6 numbers for a 2D workspace; give 4",
    ),
    (
        "non-convex polygon",
        _reshape(0, polygon=[[1, 1], [2, 1], [1.5, 1.2], [2, 2], [1, 2]]),
        "regions[0].polygon: polygon is not convex: list the vertices of a convex shape in order",
    ),
    (
        "degenerate polygon",
        _reshape(0, polygon=[[1, 1], [2, 2], [3, 3]]),
        "regions[0].polygon: polygon is degenerate: its vertices enclose no area",
    ),
    (
        "two shapes",
        _set("regions.0.polygon", [[1, 1], [2, 1], [2, 2]]),
        "regions[0]: give exactly one of box, polygon or segment (found box and polygon)",
    ),
    (
        "slanted wall",
        _set("regions.1.segment", [3, 3.5, 0, 4]),
        "regions[1].segment: wall segment (3, 3.5, 0, 4) is not axis-aligned; make x0 == x1 (vertical) or y0 == y1 (horizontal)",
    ),
    (
        "wall without thickness",
        _set("wall_half_width", None),
        "regions[1].segment: no thickness; add half_width here or wall_half_width at the top",
    ),
    (
        "half_width without a segment",
        _set("regions.0.half_width", 0.1),
        "regions[0]: half_width belongs to a segment; drop it or give a segment",
    ),
    (
        "duplicate region",
        _append("regions", {"name": "Kitchen", "box": [0, 1, 3, 4]}),
        "regions[2].name: 'Kitchen' repeats regions[0] ('kitchen'; names ignore case); rename one",
    ),
    (
        "duplicate agent",
        _append("agents", {"name": "robot", "start": [3.5, 3.5], "extent": 0.1, "vmax": 1}),
        "agents[1].name: 'robot' repeats agents[0] ('robot'; names ignore case); rename one",
    ),
    (
        "region outside the workspace",
        _set("regions.0.box", [3.5, 4.5, 1, 2]),
        "regions[0]: kitchen (x: [3.5, 4.5], y: [1, 2]) is not inside the workspace (x: [0, 4], y: [0, 4]); move it inside",
    ),
    (
        "obstacle outside the workspace",
        _set("regions.1.segment", [5, 5, 0, 4]),
        "regions[1]: wall1 (x: [4.95, 5.05], y: [0, 4]) lies entirely outside the workspace (x: [0, 4], y: [0, 4]); move it inside",
    ),
    (
        "start in an obstacle",
        _set("agents.0.start", [2.9, 1]),
        "agents[0].start: (2.9, 1) touches wall wall1 (robot extent plus bloat 0.05); move it",
    ),
    (
        "start outside the workspace",
        _set("agents.0.start", [0.05, 1]),
        "agents[0].start: (0.05, 1) puts the robot's box outside the workspace; move it",
    ),
    (
        "goal in an obstacle",
        _set("agents.0.goal", [3, 3]),
        "agents[0].goal: (3, 3) touches wall wall1 (robot extent plus bloat 0.05); move it",
    ),
    (
        "start of the wrong dimension",
        _set("agents.0.start", [0.5, 0.5, 0.5]),
        "agents[0].start: 3 coordinates for a 2D workspace; give 2",
    ),
    (
        "extent of the wrong dimension",
        _set("agents.0.extent", [0.1, 0.1, 0.1]),
        "agents[0].extent: 3 half-sizes for a 2D workspace; give 1 or 2",
    ),
    (
        "agents too close",
        _append("agents", {"name": "helper", "start": [0.7, 0.5], "extent": 0.1, "vmax": 1}),
        "agents[1].start: (0.7, 0.5) is too close to robot's start (0.5, 0.5); move them apart",
    ),
    (
        "unknown colour",
        _set("regions.0.colour", "bleu"),
        "regions[0].colour: unknown colour 'bleu'; use a colour name such as red, cyan or purple",
    ),
    (
        "reserved name",
        _set("regions.0.name", "until"),
        "regions[0].name: 'until' is a word of the STL syntax; choose another name",
    ),
    (
        "bad name",
        _set("regions.0.name", "living room"),
        "regions[0].name: 'living room' is not allowed here; use letters, digits and _ (not first a digit), as STL names are written",
    ),
    (
        "bad scenario name",
        _set("name", "My Map"),
        "name: 'My Map' is not allowed here; use lower-case letters, digits, - and _",
    ),
    (
        "limit beyond the horizon",
        _set("time_limit", 12),
        "time_limit: 12 exceeds the horizon 10; raise the horizon or lower the limit",
    ),
    (
        "sampling names an unknown agent",
        _append("sampling", {"name": "A", "starts": {"robt": [0.2, 1, 0.2, 1]}}),
        "sampling[0].starts.robt: unknown agent 'robt'; did you mean 'robot'?",
    ),
    (
        "sampling box with no room",
        _append("sampling", {"name": "A", "starts": {"robot": [2.9, 3.1, 1, 2]}}),
        "sampling[0]: no clear start for robot within x: [2.9, 3.1], y: [1, 2]; move the box away from obstacles or enlarge it",
    ),
    (
        "sampling keeps clear of an unknown kind",
        _append("sampling", {"name": "A", "jitter": 0.1, "clear_of": ["rooms"]}),
        "sampling[0].clear_of: no region is of kind 'rooms'; use one of room, wall",
    ),
    (
        "spec names an unknown region",
        _set("reference_spec", "F[0,10] enter(kitchn)"),
        "reference_spec: unknown region 'kitchn' at 14; known: kitchen, wall1; use one of the scenario's region names "
        "instead of 'kitchn'; the closest is 'kitchen'",
    ),
    (
        "spec names an unknown agent",
        _set("reference_spec", "F[0,10] enter(kitchen, robbie)"),
        "reference_spec: unknown agent 'robbie' at 23; known: robot; use one of the scenario's agent names instead of "
        "'robbie'; the closest is 'robot'",
    ),
    (
        "polygon in 3D",
        lambda d: d.update(
            workspace=[0, 4, 0, 4, 0, 4],
            regions=[{"name": "p", "polygon": [[1, 1], [2, 1], [2, 2]]}],
            agents=[{"name": "r", "start": [0.5, 0.5, 0.5], "extent": 0.1, "vmax": 1}],
        ),
        "regions[0]: polygons and segments are 2D only; give a 3D box [xmin, xmax, ymin, ymax, zmin, zmax]",
    ),
]


@pytest.mark.parametrize(("edit", "message"), [(e, m) for _, e, m in BROKEN], ids=[case for case, _, _ in BROKEN])
def test_a_broken_file_gets_one_line_naming_file_field_and_fix(tmp_path: Path, edit: Edit, message: str) -> None:
    data = copy.deepcopy(TINY)
    edit(data)
    path = write(tmp_path, data)
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    assert str(caught.value) == f"{path}: {message}"


@pytest.mark.parametrize(
    ("content", "name", "message"),
    [
        ("name: [tiny\n", "tiny.yaml", "line 2: not valid YAML"),
        ("- 1\n- 2\n", "tiny.yaml", "a scenario file must be a mapping of keys"),
        ('{"name": ', "tiny.json", "line 1: not valid JSON"),
    ],
)
def test_unreadable_files_say_where(tmp_path: Path, content: str, name: str, message: str) -> None:
    path = write(tmp_path, content, name)
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    assert str(caught.value).startswith(f"{path}: {message}")
    assert "\n" not in str(caught.value)


def test_unknown_names_missing_files_and_wrong_suffixes(tmp_path: Path) -> None:
    with pytest.raises(
        ScenarioError, match="^overcookd: no built-in scenario of that name; did you mean 'overcooked'\\?$"
    ):
        load_scenario("overcookd")
    with pytest.raises(ScenarioError, match="no such file; check the path$"):
        load_scenario(tmp_path / "absent.yaml")
    with pytest.raises(ScenarioError, match="not a scenario file; give a .yaml, .yml or .json file$"):
        load_scenario(tmp_path / "notes.txt")


def test_the_world_package_exports_the_readers_lazily() -> None:
    import autotamp.world as world

    assert world.load_scenario is load_scenario and world.ScenarioError is ScenarioError
    assert world.describe_scene(load_scenario("wall")).startswith("Scenario: wall (2D).")
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        world.nothing  # noqa: B018


def test_read_scenario_resolves_extends_too() -> None:
    variant = read_scenario({"name": "my-wall", "extends": "wall", "horizon": 4, "time_limit": 4})
    assert variant.regions == load_scenario("wall").regions and variant.horizon == 4


def test_regions_may_carry_synonyms_and_they_round_trip() -> None:
    data = {**TINY, "regions": [{**TINY["regions"][0], "synonyms": ["galley", "cookhouse"]}, TINY["regions"][1]]}
    scenario = read_scenario(data)
    assert scenario.region("kitchen").synonyms == ("galley", "cookhouse")
    assert scenario.region("wall1").synonyms == ()
    assert read_scenario(dump_scenario(scenario)) == scenario
    assert "synonyms" not in dump_scenario(read_scenario(TINY))["regions"][0]
