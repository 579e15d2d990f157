"""``autotamp scenarios`` (list the built-in scenarios) and ``autotamp show`` (print or draw one)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console
from rich.table import Table

from autotamp.world.describe import describe_scene
from autotamp.world.files import ScenarioError, dump_scenario, list_scenarios, load_scenario
from autotamp.world.maze import Maze, MazeError, maze_text
from autotamp.world.model import Scenario

__all__ = ["maze_command", "scenarios_command", "show_command"]


def _fail(message: str) -> typer.Exit:
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(code=1)


def _load(name: str) -> Scenario:
    try:
        return load_scenario(name)
    except ScenarioError as error:
        raise _fail(str(error)) from None


def scenarios_command() -> None:
    """List the built-in scenarios: name, dimension, agents, regions, horizon, description."""
    table = Table(title="Built-in scenarios (autotamp show NAME)", show_lines=False)
    for column in ("name", "dim", "agents", "regions", "horizon", "description"):
        table.add_column(
            column, justify="right" if column in ("agents", "regions", "horizon") else "left", no_wrap=column == "name"
        )
    for name in list_scenarios():
        scenario = _load(name)
        table.add_row(
            name,
            f"{scenario.dim}D",
            str(len(scenario.agents)),
            str(len(scenario.regions)),
            f"{scenario.horizon:g} s",
            scenario.description,
        )
    Console().print(table)


def show_command(
    name: Annotated[str, typer.Argument(help="A built-in scenario name, or a .yaml/.yml/.json scenario file.")],
    as_json: Annotated[
        bool, typer.Option("--json", help="Print the scenario as a complete JSON scenario file.")
    ] = False,
    plot: Annotated[
        Path | None, typer.Option("--plot", help="Draw the scene into this image file (.png, .svg, .pdf).")
    ] = None,
) -> None:
    """Print a scenario's scene description (what the LLM reads), or its JSON, or draw it."""
    scenario = _load(name)
    if plot is not None:
        _draw(scenario, plot)
    if as_json:
        typer.echo(json.dumps(dump_scenario(scenario), indent=2))
    elif plot is None:
        typer.echo(describe_scene(scenario))


def _draw(scenario: Scenario, path: Path) -> None:
    from autotamp.viz import plot_scene, save_figure  # matplotlib only when drawing

    ax = plot_scene(scenario)
    formats = ax.figure.canvas.get_supported_filetypes()
    suffix = path.suffix.lower().lstrip(".")
    if suffix not in formats:
        raise _fail(f"{path}: cannot draw a .{suffix or '(none)'} file; use .png, .svg or .pdf")
    try:
        save_figure(ax.figure, path)
    except OSError as error:
        raise _fail(f"{path}: cannot be written ({error.strerror or error}); check the folder") from None
    typer.echo(f"wrote {path}", err=True)


_MAZE = Maze()
"""The generator's defaults, shown as the command's."""


def maze_command(
    size: Annotated[int, typer.Option("--size", help="Cells per side (N x N).")] = _MAZE.size,
    doors: Annotated[int, typer.Option("--doors", help="Key-door pairs.")] = _MAZE.doors,
    goals: Annotated[int, typer.Option("--goals", help="Goals to visit.")] = _MAZE.goals,
    robots: Annotated[int, typer.Option("--robots", help="Robots.")] = _MAZE.robots,
    seed: Annotated[int, typer.Option("--seed", help="The same arguments always give the same maze.")] = _MAZE.seed,
    out: Annotated[
        Path | None, typer.Option("--out", help="Write the scenario file here (.yaml, .yml or .json); else print YAML.")
    ] = None,
) -> None:
    """Generate a key-door maze as a scenario file, for every command that takes one (docs/planner.md)."""
    as_json = out is not None and out.suffix.lower() == ".json"
    if out is not None and out.suffix.lower() not in {".yaml", ".yml", ".json"}:
        raise _fail(f"--out {out}: a scenario file ends in .yaml, .yml or .json; give one of those")
    try:
        text = maze_text(Maze(size, doors, goals, robots, seed), as_json=as_json)
    except MazeError as problem:
        raise _fail(str(problem)) from None
    if out is None:
        typer.echo(text, nl=False)
        return
    try:
        out.write_text(text, encoding="utf-8")
    except OSError as problem:
        raise _fail(f"could not write {out}: {problem.strerror or problem}; choose a writable path") from None
    typer.echo(f"wrote {out}")
