"""``autotamp check``: is a formula well-formed for a scenario?

Exit status 0 with the canonical formula on stdout when it is; 1 with every error (a caret
under its position, and a hint) when it is not; 2 for a usage error, in one line on stderr.
``--json`` prints ``{"valid", "formula", "errors": [{"message", "position", "hint"}]}`` instead.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.text import Text

from autotamp.stl.check import CheckResult, check, is_prefix_form
from autotamp.stl.errors import Diagnostic
from autotamp.stl.lexer import is_name

__all__ = ["check_command"]


def _usage_error(message: str) -> NoReturn:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _names(value: str, option: str) -> tuple[str, ...]:
    """The comma-separated names of ``option``; each must be a word of the syntax."""
    names = tuple(name.strip() for name in value.split(",") if name.strip())
    if not names:
        _usage_error(f"{option} needs at least one name, e.g. {option} kitchen,bedroom")
    for name in names:
        if not is_name(name):
            _usage_error(f"{option}: {name!r} is not a name; use letters, digits and '_' (e.g. living_room)")
    return names


def _scenario_names(name: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The region and agent names of a built-in scenario or a scenario file."""
    try:
        from autotamp.world.files import load_scenario
    except ImportError:
        _usage_error("--scenario needs the scenario library, which this installation lacks; "
                     "give the names with --regions a,b,c instead")
    try:
        scenario = load_scenario(name)
    except (OSError, ValueError) as error:
        _usage_error(f"cannot load scenario {name!r}: {error}")
    return scenario.region_names, scenario.agent_names


def _scope(scenario: str | None, regions: str | None, agents: str | None) -> tuple[tuple[str, ...], tuple[str, ...]]:
    if (scenario is None) == (regions is None):
        _usage_error("give either --scenario NAME or --regions a,b,c (exactly one of them)")
    if scenario is not None:
        if agents is not None:
            _usage_error("--agents goes with --regions; a scenario names its own agents")
        return _scenario_names(scenario)
    assert regions is not None
    return _names(regions, "--regions"), () if agents is None else _names(agents, "--agents")


def _excerpt(spec: str, position: int) -> tuple[str, int]:
    """The line of ``spec`` holding character ``position``, and the column of it in that line."""
    start = spec.rfind("\n", 0, position) + 1
    end = spec.find("\n", position)
    line = spec[start : len(spec) if end < 0 else end]
    return line.replace("\t", " "), position - start


def _print_errors(console: Console, spec: str, errors: Sequence[Diagnostic]) -> None:
    # Positions of the prefix form are token indices: there is no character to point at.
    point = not is_prefix_form(spec)
    for error in errors:
        console.print(Text.assemble(("error", "bold red"), ": ", error.message))
        if point and error.position is not None:
            line, column = _excerpt(spec, error.position)
            console.print(Text("  " + line))
            console.print(Text("  " + " " * column + "^", style="bold red"))
        if error.hint:
            console.print(Text.assemble(("  hint", "cyan"), ": ", error.hint))
    count = len(errors)
    console.print(Text(f"{count} error{'s' if count != 1 else ''}", style="bold"))


def _report(result: CheckResult, spec: str, as_json: bool) -> None:
    if as_json:
        typer.echo(json.dumps(result.to_dict()))
    elif result.valid:
        typer.echo(result.text)
    else:
        _print_errors(Console(highlight=False, soft_wrap=True), spec, result.errors)


def check_command(
    spec: Annotated[str, typer.Argument(
        help="The formula, in the text syntax or as a prefix token list ['and', 'finally', ...].",
        metavar="SPEC", show_default=False,
    )],
    scenario: Annotated[str | None, typer.Option(
        "--scenario", metavar="NAME", help="Built-in scenario name or scenario file whose names the formula uses.",
    )] = None,
    regions: Annotated[str | None, typer.Option(
        "--regions", metavar="A,B,C", help="Region names, comma-separated (instead of --scenario).",
    )] = None,
    agents: Annotated[str | None, typer.Option(
        "--agents", metavar="A1,A2", help="Agent names, comma-separated (with --regions).",
    )] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as one JSON object.")] = False,
) -> None:
    """Check an STL formula against a scenario's region and agent names; list every error."""
    region_names, agent_names = _scope(scenario, regions, agents)
    result = check(spec, region_names, agent_names)
    _report(result, spec, as_json)
    raise typer.Exit(0 if result.valid else 1)
