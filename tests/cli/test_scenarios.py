"""``autotamp scenarios`` and ``autotamp show``."""

from __future__ import annotations

import json
from pathlib import Path

from PIL import Image
from typer.testing import CliRunner

from autotamp.cli.main import app
from autotamp.world.describe import describe_scene
from autotamp.world.files import list_scenarios, load_scenario, read_scenario

runner = CliRunner()


def test_scenarios_lists_every_built_in_with_its_shape() -> None:
    result = runner.invoke(app, ["scenarios"], env={"COLUMNS": "200"})
    assert result.exit_code == 0, result.output
    for name in list_scenarios():
        assert name in result.output
    wall_row = next(line for line in result.output.splitlines() if line.startswith("│ wall "))
    assert [cell.strip() for cell in wall_row.split("│")[1:6]] == ["wall", "2D", "4", "10", "5 s"]
    assert "3D" in next(line for line in result.output.splitlines() if "drone-window " in line)


def test_show_prints_the_scene_description() -> None:
    result = runner.invoke(app, ["show", "houseworld"])
    assert result.exit_code == 0
    assert result.output.strip() == describe_scene(load_scenario("houseworld"))


def test_show_json_is_a_complete_scenario_file(tmp_path: Path) -> None:
    result = runner.invoke(app, ["show", "rover-v2", "--json"])
    assert result.exit_code == 0
    assert read_scenario(json.loads(result.stdout)) == load_scenario("rover-v2")
    path = tmp_path / "mine.json"
    path.write_text(result.stdout)
    assert runner.invoke(app, ["show", str(path)]).exit_code == 0


def test_show_plot_draws_the_scene(tmp_path: Path) -> None:
    target = tmp_path / "figs" / "chip.png"
    result = runner.invoke(app, ["show", "chip-env1", "--plot", str(target)])
    assert result.exit_code == 0, result.output
    with Image.open(target) as image:
        assert image.format == "PNG" and min(image.size) > 300


def test_bad_input_is_one_clear_line_and_exit_code_1(tmp_path: Path) -> None:
    result = runner.invoke(app, ["show", "housewrld"])
    assert result.exit_code == 1
    assert result.output.strip() == "error: housewrld: no built-in scenario of that name; did you mean 'houseworld'?"
    broken = tmp_path / "broken.yaml"
    broken.write_text("name: broken\nworkspace: [0, 1, 0, 1]\nhorizon: 5\nagents: []\n")
    result = runner.invoke(app, ["show", str(broken)])
    assert result.exit_code == 1 and "Traceback" not in result.output
    assert result.output.strip() == f"error: {broken}: agents: has 0 entries but needs at least 1; add some"
    result = runner.invoke(app, ["show", "wall", "--plot", str(tmp_path / "wall.bmp2")])
    assert result.exit_code == 1
    assert result.output.strip().endswith("wall.bmp2: cannot draw a .bmp2 file; use .png, .svg or .pdf")


def test_maze_writes_a_scenario_file_that_loads_and_plans(tmp_path) -> None:
    out = tmp_path / "maze.yaml"
    result = CliRunner().invoke(app, ["maze", "--size", "4", "--doors", "1", "--goals", "2", "--seed", "3", "--out", str(out)])
    assert result.exit_code == 0, result.output
    scenario = load_scenario(out)
    assert {"door1", "key1", "goal1", "goal2"} <= set(scenario.region_names)
    again = CliRunner().invoke(app, ["maze", "--size", "4", "--doors", "1", "--goals", "2", "--seed", "3"])
    assert again.exit_code == 0 and again.output == out.read_text()  # the same arguments, the same maze


def test_maze_refuses_bad_arguments_in_one_line(tmp_path) -> None:
    result = CliRunner().invoke(app, ["maze", "--size", "1"])
    assert result.exit_code != 0 and "Traceback" not in result.output
    wrong = CliRunner().invoke(app, ["maze", "--out", str(tmp_path / "maze.txt")])
    assert wrong.exit_code != 0 and ".yaml, .yml or .json" in wrong.output
