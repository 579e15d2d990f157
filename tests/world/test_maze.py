"""Generated key-door mazes: deterministic, valid scenario files, every key and goal reachable, plannable."""

from __future__ import annotations

import math

import pytest
import yaml

from autotamp.planner import SolveOptions, plan
from autotamp.world.files import load_scenario
from autotamp.world.maze import Maze, MazeError, main, maze_file, maze_scenario
from autotamp.world.model import Scenario

SIZES = [Maze(3, 1, 1, 1, 1), Maze(4, 2, 2, 1, 7), Maze(5, 3, 3, 2, 0), Maze(6, 4, 4, 3, 11), Maze(8, 6, 5, 4, 2)]


def _cell(point) -> tuple[int, int]:
    return (math.floor(point[0]), math.floor(point[1]))


def _reachable(world: Scenario, start: tuple[int, int], collect: bool = True) -> tuple[set[tuple[int, int]], set[str]]:
    """Cells a robot can reach from ``start`` and keys it can collect, read off the scenario's own
    regions: a passage is open where no wall covers the middle of the cell edge, a door once its
    key is held (``collect=False``: no key is ever held)."""
    size = round(world.workspace.upper[0])
    walls = [r.shape for r in world.regions if r.obstacle]
    doors = {r.name: r.shape for r in world.regions if r.kind == "door"}
    keys = {_cell(r.shape.center): r.name for r in world.regions if r.kind == "key"}

    def shut(middle: tuple[float, float], held: set[str]) -> bool:
        if any(wall.contains(middle) for wall in walls):
            return True
        return any(shape.contains(middle) and f"key{name[4:]}" not in held for name, shape in doors.items())

    held: set[str] = set()
    while True:
        seen, stack = {start}, [start]
        while stack:
            x, y = stack.pop()
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                nxt = (x + dx, y + dy)
                middle = (x + 0.5 + dx / 2, y + 0.5 + dy / 2)
                if 0 <= nxt[0] < size and 0 <= nxt[1] < size and nxt not in seen and not shut(middle, held):
                    seen.add(nxt)
                    stack.append(nxt)
        more = {keys[cell] for cell in seen if cell in keys and collect} - held
        if not more:
            return seen, held
        held |= more


def test_the_same_arguments_give_the_same_maze_and_another_seed_another():
    assert maze_file(Maze(6, 3, 3, 2, 5)) == maze_file(Maze(6, 3, 3, 2, 5))
    assert maze_file(Maze(6, 3, 3, 2, 5))["regions"] != maze_file(Maze(6, 3, 3, 2, 6))["regions"]


@pytest.mark.parametrize("maze", SIZES, ids=lambda m: m.name)
def test_generated_mazes_are_scenario_files_the_loader_reads(maze: Maze, tmp_path):
    path = tmp_path / f"{maze.name}.yaml"
    path.write_text(yaml.safe_dump(maze_file(maze), sort_keys=False))
    world = load_scenario(path)
    assert world == maze_scenario(maze)
    assert world.name == maze.name and len(world.agents) == maze.robots
    kinds = [r.kind for r in world.regions]
    assert (kinds.count("goal"), kinds.count("key"), kinds.count("door")) == (maze.goals, maze.doors, maze.doors)
    assert world.workspace.bounds == (0.0, maze.size, 0.0, maze.size)


@pytest.mark.parametrize("maze", SIZES, ids=lambda m: m.name)
def test_every_key_and_goal_is_reachable_and_no_robot_is_shut_in(maze: Maze):
    world = maze_scenario(maze)
    cells, held = _reachable(world, _cell(world.agents[0].start))
    assert held == {f"key{k + 1}" for k in range(maze.doors)}
    assert {_cell(r.shape.center) for r in world.regions if r.kind == "goal"} <= cells
    assert len(cells) == maze.size**2  # a spanning tree: every cell, once every door is open
    keyless, _ = _reachable(world, _cell(world.agents[0].start), collect=False)
    assert all(_cell(agent.start) in keyless for agent in world.agents)


def test_the_oracle_spec_plans_on_a_small_maze():
    world = maze_scenario(Maze(3, 1, 1, 1, 1))
    result = plan(world, world.reference_spec, SolveOptions(first_plan=True, time_limit=60, diagnose=False))
    assert result.ok and result.verified, result.message


@pytest.mark.parametrize(
    ("arguments", "words"),
    [
        ({"size": 1}, "size 1 is out of range"),
        ({"size": 3, "doors": 9}, "fewer than its"),
        ({"goals": 0}, "goals 0 is out of range"),
        ({"robots": 2.5}, "robots 2.5 is out of range"),
        ({"seed": "x"}, "seed 'x' is not a whole number"),
    ],
)
def test_bad_arguments_are_one_line_errors(arguments: dict, words: str):
    with pytest.raises(MazeError, match=words) as problem:
        Maze(**arguments)
    assert "\n" not in str(problem.value)


def test_the_command_writes_yaml_and_refuses_bad_arguments_in_one_line(capsys):
    assert main(["--size", "3", "--doors", "1", "--goals", "1", "--seed", "1"]) == 0
    assert yaml.safe_load(capsys.readouterr().out) == maze_file(Maze(3, 1, 1, 1, 1))
    assert main(["--size", "2", "--doors", "3"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error:") and err.count("\n") == 1
