"""``autotamp solve`` (STL in, verified timed waypoints out) and ``autotamp verify plan.json``.

Exit status: 0 for a verified plan (``solve``) or a plan that passes (``verify``); 1 when there
is no verified plan (infeasible, timeout, error) or the plan fails; 2 for bad input, in one line
on stderr naming the problem and the fix.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Annotated, NoReturn

import typer
from rich.console import Console
from rich.markup import escape
from rich.table import Table

from autotamp.planner import PlanFileError, PlanResult, PlanStatus, SolveOptions, load_plan_json, plan
from autotamp.planner.backends import BACKENDS
from autotamp.planner.build import Objective
from autotamp.planner.prepare import ModelTooLarge, check_spec_size
from autotamp.shape import MAGNITUDE, ShapeError, number
from autotamp.stl.ast import Formula
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = [
    "MAX_SECONDS", "OBJECTIVES", "MARGIN_HELP", "OBJECTIVE_HELP", "seconds", "margin_option", "objective_option", "with_endpoints", "solve_command",
    "verify_command",
]

_STYLE = {
    PlanStatus.OPTIMAL: "green", PlanStatus.FEASIBLE: "yellow", PlanStatus.INFEASIBLE: "red",
    PlanStatus.TIMEOUT: "red", PlanStatus.ERROR: "red",
}
OBJECTIVES: tuple[Objective, ...] = ("time", "robustness")
"""What ``--objective`` takes: the earliest finish, or the largest robustness."""
MARGIN_HELP = "Robustness every atom of the spec keeps (default 0.001): room a real robot needs to track the plan."
OBJECTIVE_HELP = "time: the earliest finish (default); robustness: the largest robustness within the time limit."


def _usage_error(message: str) -> NoReturn:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(2)


def _load_scenario(name: str) -> Scenario:
    from autotamp.world.files import load_scenario

    try:
        return load_scenario(name)
    except (OSError, ValueError, KeyError) as problem:
        _usage_error(f"cannot load scenario {name!r}: {problem}")


MAX_SECONDS = 86_400.0
"""Longest time limit a command takes (a day); a longer search is better split into several."""


def seconds(value: float, option: str) -> float:
    """A time-limit option's value: finite seconds in (0, MAX_SECONDS]; else a one-line usage error."""
    try:
        return number(value, option, above=0.0, high=MAX_SECONDS)
    except ShapeError as problem:
        _usage_error(f"{problem}; give seconds, e.g. {option} 60")


def margin_option(text: str | None, option: str = "--margin") -> float:
    """A margin option's value: the robustness every atom keeps, finite and above 0 (``None``: the
    planner's default); else a one-line usage error."""
    if text is None:
        return SolveOptions.margin
    try:
        value = float(text)
    except ValueError:
        _usage_error(f"{option} {text!r} is not a number; give the robustness every atom keeps, e.g. {option} 0.05")
    if not 0 < value <= MAGNITUDE:
        _usage_error(
            f"{option} {text} is not a margin a plan can keep; give a finite number above 0 "
            f"(robustness 0 does not satisfy a spec), e.g. {option} 0.05"
        )
    return value


def objective_option(text: str, option: str = "--objective") -> Objective:
    """An objective option's value, one of :data:`OBJECTIVES`; else a one-line usage error."""
    choice = text.strip().lower()
    for objective in OBJECTIVES:
        if choice == objective:
            return objective
    _usage_error(f"{option} {text!r} is not an objective; choose one of: {', '.join(OBJECTIVES)}")


def _point(text: str, dim: int, option: str) -> tuple[float, ...]:
    axes = "X,Y" + (",Z" if dim == 3 else "")
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        _usage_error(f"{option} {text!r} is not a point; write the coordinates as {axes}")
    if len(values) != dim:
        _usage_error(f"{option} {text!r} has {len(values)} coordinates; this scenario is {dim}D")
    for axis, value in zip("XYZ", values):
        try:
            number(value, f"{option} {text!r}: {axis}", low=-MAGNITUDE, high=MAGNITUDE)
        except ShapeError as problem:
            _usage_error(f"{problem}; write the coordinates as {axes} in the scenario's units")
    return values


def _with_points(scenario: Scenario, values: list[str], attribute: str, option: str) -> Scenario:
    """The scenario with agents' starts or goals set from ``NAME=X,Y`` (or ``X,Y`` for one agent)."""
    agents = {a.name: a for a in scenario.agents}
    for value in values:
        name, _, coords = value.rpartition("=")
        if not name:
            if scenario.is_multi_agent:
                _usage_error(f"{option} {value!r}: say which agent, e.g. {option} {scenario.agents[0].name}={coords}")
            name = scenario.agents[0].name
        try:
            agent = scenario.agent(name.strip())
        except KeyError as problem:
            _usage_error(f"{option}: {problem.args[0]}")
        agents[agent.name] = replace(agents[agent.name], **{attribute: _point(coords, scenario.dim, option)})
    return replace(scenario, agents=tuple(agents[a.name] for a in scenario.agents))


def _formula(text: str, scenario: Scenario) -> Formula:
    from autotamp.stl.check import check

    result = check(text, scenario.region_names, scenario.agent_names)
    if not result.valid or result.formula is None:
        first = result.errors[0]
        hint = f" ({first.hint})" if first.hint else ""
        more = f"; {len(result.errors) - 1} more (see 'autotamp check')" if len(result.errors) > 1 else ""
        _usage_error(f"the spec is not valid STL for {scenario.name}: {first.message}{hint}{more}")
    try:  # planning and checking a plan grow fast with the atoms: refuse a spec above the bound
        check_spec_size(result.formula)
    except ModelTooLarge as problem:
        _usage_error(str(problem))
    return result.formula


def with_endpoints(scenario: Scenario, starts: list[str], goals: list[str]) -> Scenario:
    """The scenario with the ``--start`` and ``--goal`` values (``[AGENT=]X,Y``) set; a bad one is a
    one-line usage error."""
    scenario = _with_points(scenario, starts, "start", "--start")
    return _with_points(scenario, goals, "goal", "--goal")


def _scenario_for(name: str, starts: list[str], goals: list[str]) -> Scenario:
    return with_endpoints(_load_scenario(name), starts, goals)


def _plot(scenario: Scenario, plan_: Plan, path: Path) -> None:
    from autotamp.viz import plot_plan, save_figure

    ax = plot_plan(scenario, plan_)
    save_figure(ax.figure, path)


def _print_result(console: Console, result: PlanResult) -> None:
    style = _STYLE[result.status]
    console.print(f"[bold {style}]{result.status}[/] {escape(result.message)}")
    console.print(f"spec: {escape(result.spec)}")
    info = result.solver
    gap = "-" if info.gap is None else f"{info.gap:.2%}"
    rho = "-" if result.robustness is None else f"{result.robustness:.4g}"
    console.print(
        f"solver {info.name}: {info.time_s:.2f} s, {info.segments} segments, gap {gap}; "
        f"robustness {rho}; verified {'yes' if result.verified else 'no'}"
    )
    if result.plan is None:
        return
    table = Table(show_header=True, header_style="bold", box=None, pad_edge=False)
    table.add_column("agent")
    table.add_column("finish", justify="right")
    table.add_column("waypoints (t: x, y)")
    for trajectory in result.plan:
        waypoints = "  ".join(
            f"{t:.2f}: " + ", ".join(f"{x:.2f}" for x in p) for t, p in zip(trajectory.times, trajectory.points)
        )
        table.add_row(trajectory.agent, f"{trajectory.end_time:.2f}", waypoints)
    console.print(table)


def solve_command(
    scenario: Annotated[str, typer.Option("--scenario", metavar="NAME", help="Built-in scenario name or scenario file.")],
    spec: Annotated[str | None, typer.Option(
        "--spec", metavar="STL", help="The task in STL (text or prefix form); default: the scenario's reference task.",
    )] = None,
    start: Annotated[list[str], typer.Option(
        "--start", metavar="[AGENT=]X,Y", help="Start of an agent (repeat for several agents).",
    )] = [],  # noqa: B006 - typer reads the default, never mutates it
    goal: Annotated[list[str], typer.Option(
        "--goal", metavar="[AGENT=]X,Y", help="Hard end point of an agent (repeat for several agents).",
    )] = [],  # noqa: B006
    solver: Annotated[str, typer.Option("--solver", help=f"MILP solver: {', '.join(BACKENDS)}.")] = "highs",
    time_limit: Annotated[float, typer.Option("--time-limit", metavar="S", help="Seconds for the whole solve.")] = 60.0,
    segments: Annotated[int | None, typer.Option(
        "--segments", metavar="N", help="Segments per agent (default: grow from a few to the scenario's setting).",
    )] = None,
    first_plan: Annotated[bool, typer.Option(
        "--first-plan", help="Stop at the first plan that verifies instead of proving the earliest finish.",
    )] = False,
    margin: Annotated[str | None, typer.Option("--margin", metavar="M", help=MARGIN_HELP)] = None,
    objective: Annotated[str, typer.Option("--objective", metavar="time|robustness", help=OBJECTIVE_HELP)] = "time",
    out: Annotated[Path | None, typer.Option("--out", metavar="PLAN.JSON", help="Write the result as plan.json.")] = None,
    plot: Annotated[Path | None, typer.Option("--plot", metavar="PLAN.PNG", help="Draw the plan to an image.")] = None,
) -> None:
    """Plan an STL task in a scenario: verified, timed waypoints for every agent."""
    if solver.strip().lower() not in BACKENDS:
        _usage_error(f"unknown solver {solver!r}; choose one of: {', '.join(BACKENDS)}")
    seconds(time_limit, "--time-limit")
    if segments is not None and segments < 1:
        _usage_error(f"--segments must be at least 1, got {segments}")
    kept, goal_of_search = margin_option(margin), objective_option(objective)
    world = _scenario_for(scenario, start, goal)
    text = spec if spec is not None else world.reference_spec
    if not text.strip():
        _usage_error(f"scenario {world.name} has no reference task; give one with --spec")
    formula = _formula(text, world)
    options = SolveOptions(
        solver=solver, time_limit=time_limit, segments=segments, first_plan=first_plan, margin=kept,
        objective=goal_of_search,
    )
    try:
        result = plan(world, formula, options)
    except ModelTooLarge as problem:  # --segments above the scenario's cap: refused before building
        _usage_error(str(problem))
    console = Console(highlight=False, soft_wrap=True)
    _print_result(console, result)
    if out is not None:
        result.save(out)
        console.print(f"wrote {escape(str(out))}")
    if plot is not None and result.plan is not None:
        _plot(world, result.plan, plot)
        console.print(f"drew {escape(str(plot))}")
    raise typer.Exit(0 if result.ok else 1)


def verify_command(
    plan_file: Annotated[Path, typer.Argument(metavar="PLAN.JSON", help="A plan written by 'autotamp solve --out'.")],
    scenario: Annotated[str | None, typer.Option(
        "--scenario", metavar="NAME", help="Scenario to check against (default: the one the plan names).",
    )] = None,
    start: Annotated[list[str], typer.Option("--start", metavar="[AGENT=]X,Y", help="Start the plan was made for.")] = [],  # noqa: B006
    goal: Annotated[list[str], typer.Option("--goal", metavar="[AGENT=]X,Y", help="Goal the plan was made for.")] = [],  # noqa: B006
    as_json: Annotated[bool, typer.Option("--json", help="Print the verdict as one JSON object.")] = False,
) -> None:
    """Re-check a plan file on the continuous path: spec, speed, obstacles, collisions, limits."""
    from autotamp.verify import verify_plan

    try:
        saved = load_plan_json(plan_file)
    except PlanFileError as problem:
        _usage_error(str(problem))
    if saved.plan is None:
        _usage_error(f"{plan_file} holds no plan (status {saved.status}): nothing to verify")
    world = _scenario_for(scenario or saved.scenario, start, goal)
    formula = _formula(saved.spec, world) if saved.spec.strip() else None
    verdict = verify_plan(saved.plan, world, formula)
    if as_json:
        typer.echo(json.dumps({
            "ok": verdict.ok,
            "robustness": verdict.robustness,
            "violations": [{"kind": v.kind, "message": v.message, "agent": v.agent, "time": v.time} for v in verdict.violations],
        }))
    else:
        console = Console(highlight=False, soft_wrap=True)
        rho = "-" if verdict.robustness is None else f"{verdict.robustness:.4g}"
        if verdict.ok:
            console.print(f"[bold green]ok[/] the plan satisfies {escape(saved.spec)} in {world.name} (robustness {rho})")
        else:
            console.print(f"[bold red]fails[/] {len(verdict.violations)} violation(s) in {world.name} (robustness {rho}):")
            for violation in verdict.violations:
                console.print(f"  [red]{violation.kind}[/]: {escape(violation.message)}")
    raise typer.Exit(0 if verdict.ok else 1)
