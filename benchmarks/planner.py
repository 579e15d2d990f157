"""Planner benchmark: our encoding against a re-encoding of the reference, same solver, same run.

    .venv/bin/python benchmarks/planner.py            # median of 5, every case (long)
    .venv/bin/python benchmarks/planner.py --quick    # one repeat, shorter limits
    .venv/bin/python benchmarks/planner.py --cases wall,rover --no-reference
    .venv/bin/python benchmarks/planner.py --cases chip,maze --encodings cells,milp --repeats 3

Prints one markdown row per case and encoding: solver, encoding (``cells``: the discrete first
plan from the cell graph, seeding the MILP, where it applies; ``milp``: the MILP alone;
``cell-milp``: the MILP alone with obstacles as cells, :mod:`autotamp.planner.cell_rows`), segments,
build and solve time (medians), status, robustness, the median time to the first plan that
verifies (``first_plan=True``, what an evaluation needs), the reference's status and time, and
our time over the reference's; then, with both encodings, their first-plan and total times side by
side.  The machine is shared and timings are noisy: the ratio within one run is what counts.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reference_encoding import solve_reference  # noqa: E402

from autotamp.planner import PlanResult, SolveOptions, plan  # noqa: E402
from autotamp.world.files import load_scenario  # noqa: E402
from autotamp.world.geometry import Polytope  # noqa: E402
from autotamp.world.maze import Maze, maze_scenario  # noqa: E402
from autotamp.world.model import Agent, Region, Scenario  # noqa: E402

HOUSE_TASKS = {
    "house: sequence + avoid (reference)": "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)",
    "house: three rooms in order": "F[0,50] (enter(kitchen) & F[0,50] (enter(bedroom) & F[0,50] enter(restroom))) & G[0,50] not_enter(living_room)",
    "house: stay 5 s": "F[0,50] G[0,5] enter(bedroom) & G[0,50] not_enter(living_room)",
    "house: not pink until blue": "not_enter(bedroom) U[0,50] enter(living_room) & F[0,50] enter(restroom2)",
    "house: either room, deadline": "F[0,10] (enter(kitchen) | enter(restroom2)) & F[0,50] enter(master_bedroom) & G[0,50] not_enter(exercise_room)",
}


@dataclass(frozen=True)
class Case:
    label: str
    scenario: Callable[[], Scenario]
    spec: Callable[[Scenario], str]


def reference_task(scenario: Scenario) -> str:
    return scenario.reference_spec


def wall8() -> Scenario:
    """Wall scaled to 8 agents: two copies of the 4-agent map side by side (two gaps, 8 goals)."""
    wall = load_scenario("wall")
    half = 0.05

    def box(x0: float, x1: float, y0: float, y1: float) -> Polytope:
        return Polytope.box((x0, y0), (x1, y1))

    walls = [
        box(-half, half, 0, 4), box(20 - half, 20 + half, 0, 4), box(0, 20, -half, half), box(0, 20, 4 - half, 4 + half),
        box(0, 4, 2 - half, 2 + half), box(5, 14, 2 - half, 2 + half), box(15, 20, 2 - half, 2 + half),
    ]
    regions = [Region(f"wall{k + 1}", shape, "black", "wall", obstacle=True) for k, shape in enumerate(walls)]
    regions += [Region(f"g{k + 1}", box(1.5 + 2 * k + (2 if k >= 4 else 0), 2.5 + 2 * k + (2 if k >= 4 else 0), 3, 4), "blue", "goal") for k in range(8)]
    template = wall.agents[0]
    starts = [(2.0 + 2 * k + (2 if k >= 4 else 0), 0.5) for k in range(8)]
    agents = tuple(replace(template, name=f"a{k + 1}", start=start, goal=None) for k, start in enumerate(starts))
    spec = " & ".join(f"any(F[0,5] G[0,5] enter(g{k + 1}))" for k in range(8))
    return replace(wall, name="wall-8", workspace=box(0, 20, 0, 4), regions=tuple(regions), agents=agents, reference_spec=spec)


def cases() -> list[Case]:
    house = [Case(label, lambda: load_scenario("houseworld"), lambda _s, spec=spec: spec) for label, spec in HOUSE_TASKS.items()]
    named = ["chip-env1", "chip-env2", "chip-env3", "overcooked", "rover", "rover-v2", "wall", "drone-window"]
    builtin = [Case(name, lambda name=name: load_scenario(name), reference_task) for name in named]
    mazes = [Case(f"maze {m.size}x{m.size}, {m.doors} doors, {m.goals} goals, {m.robots} robot{'s' if m.robots > 1 else ''}", lambda m=m: maze_scenario(m), reference_task) for m in MAZES]
    return [*house, *builtin, Case("wall-8", wall8, reference_task), *mazes]


MAZES = (Maze(10, 6, 5, 1, 0), Maze(10, 6, 5, 4, 0))
"""Generated mazes of the issue's targets (10 x 10, 6 key-door pairs, 5 goals; 1 and 4 robots)."""
ENCODINGS: dict[str, dict[str, bool]] = {
    "cells": {"discrete": True},
    "milp": {"discrete": False},
    "cell-milp": {"discrete": False, "cell_encoding": True},
}
"""Encoding names and the :class:`SolveOptions` they set: the discrete first plan then the MILP
(the default), the MILP alone with obstacles as wall facets, the MILP alone with obstacles as cells."""


@dataclass
class Row:
    label: str
    solver: str
    encoding: str
    segments: int
    build_s: float
    solve_s: float
    total_s: float
    status: str
    robustness: float | None
    first_s: float
    """Median time to the first plan that verifies (``first_plan=True``)."""
    first_status: str
    ref_status: str = "-"
    ref_s: float | None = None
    ref_verified: bool | None = None


def _timed_plans(scenario: Scenario, spec: str, options: SolveOptions, repeats: int) -> tuple[list[float], list[PlanResult]]:
    """Wall seconds and results of ``repeats`` calls of the planner."""
    seconds, results = [], []
    for _ in range(repeats):
        started = time.perf_counter()
        results.append(plan(scenario, spec, options))
        seconds.append(time.perf_counter() - started)
    return seconds, results


def run_case(case: Case, encoding: str, args: argparse.Namespace, reference: bool) -> Row:
    scenario = case.scenario()
    spec = case.spec(scenario)
    options = SolveOptions(solver=args.solver, time_limit=args.time_limit, diagnose=False, **ENCODINGS[encoding])
    totals, results = _timed_plans(scenario, spec, options, args.total_repeats or args.repeats)
    firsts, first_results = _timed_plans(scenario, spec, replace(options, first_plan=True), args.repeats)
    last, first = results[len(results) // 2], first_results[len(first_results) // 2]
    row = Row(
        case.label, args.solver, encoding, last.solver.segments,
        statistics.median(r.stats.get("build_s", 0.0) for r in results),
        statistics.median(r.stats.get("solve_s", 0.0) for r in results),
        statistics.median(totals), last.status, last.robustness, statistics.median(firsts),
        first.status if first.verified else f"{first.status} (no plan)",
    )
    if reference:
        ref_times, statuses, verified = [], [], []
        for _ in range(args.repeats):
            ref = solve_reference(scenario, spec, scenario.settings.segments, args.reference_time_limit, args.solver)
            ref_times.append(ref.build_s + ref.solve_s)
            statuses.append(ref.status)
            verified.append(ref.verified)
        row.ref_s = statistics.median(ref_times)
        row.ref_status = statuses[len(statuses) // 2]
        row.ref_verified = verified[len(verified) // 2]
    return row


def _ratio(row: Row, limit: float) -> str:
    if row.ref_s is None:
        return "-"
    if row.ref_status in ("timeout", "feasible") and row.ref_s >= limit * 0.99:
        return f"<= {row.total_s / limit:.3f} (ref hit the limit)"
    return f"{row.total_s / row.ref_s:.3f}"


def print_table(rows: list[Row], args: argparse.Namespace) -> None:
    print("| case | solver | encoding | segments | build s | solve s | total s | status | robustness | first plan s | first plan | reference | ref s | ours/ref |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        rho = "-" if r.robustness is None else f"{r.robustness:.3g}"
        ref = r.ref_status if r.ref_verified is None else f"{r.ref_status}{'' if r.ref_verified or r.ref_status in ('timeout', 'infeasible') else ' (fails verify)'}"
        ref_s = "-" if r.ref_s is None else f"{r.ref_s:.2f}"
        print(
            f"| {r.label} | {r.solver} | {r.encoding} | {r.segments} | {r.build_s:.3f} | {r.solve_s:.3f} | {r.total_s:.3f} | {r.status} | "
            f"{rho} | {r.first_s:.3f} | {r.first_status} | {ref} | {ref_s} | {_ratio(r, args.reference_time_limit)} |"
        )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="one repeat, 20 s limits")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--total-repeats", type=int, default=0, help="repeats of the full search (default: --repeats)")
    parser.add_argument("--time-limit", type=float, default=60.0, help="our planner's limit per run")
    parser.add_argument("--reference-time-limit", type=float, default=120.0)
    parser.add_argument("--solver", default="highs")
    parser.add_argument("--cases", default="", help="comma-separated substrings of case names")
    parser.add_argument("--no-reference", action="store_true")
    parser.add_argument("--encodings", default="cells", help=f"comma-separated, of: {', '.join(ENCODINGS)}")
    args = parser.parse_args(argv)
    if args.quick:
        args.repeats, args.time_limit, args.reference_time_limit = 1, 20.0, 20.0
    chosen = [c for c in cases() if not args.cases or any(part and part in c.label for part in args.cases.split(","))]
    encodings = [e for e in args.encodings.split(",") if e]
    unknown = [e for e in encodings if e not in ENCODINGS]
    if unknown or not encodings:
        parser.error(f"unknown encoding(s) {', '.join(unknown) or '(none)'}; choose from {', '.join(ENCODINGS)}")
    _warm_up(args.solver)
    rows = []
    for case in chosen:
        for index, encoding in enumerate(encodings):
            rows.append(run_case(case, encoding, args, reference=not args.no_reference and index == 0))
            print(f"done: {case.label} ({encoding})", file=sys.stderr, flush=True)
    print_table(rows, args)
    if len(encodings) > 1:
        print_comparison(rows, encodings, args.time_limit)
    return 0


def _warm_up(solver: str) -> None:
    """One small plan per encoding, untimed: the first call of a process loads and compiles what the others reuse."""
    house = load_scenario("houseworld")
    for settings in ENCODINGS.values():
        plan(house, HOUSE_TASKS["house: stay 5 s"], SolveOptions(solver=solver, time_limit=10, diagnose=False, **settings))


def print_comparison(rows: list[Row], encodings: list[str], limit: float) -> None:
    """First-plan and total times of each encoding side by side, and the first's over the others'
    (``<=`` where the other found no first plan within the limit, ``-`` where it failed at once)."""
    first, *others = encodings
    head = " | ".join(f"{e} first s | {e} total s" for e in encodings)
    ratios = " | ".join(f"{first}/{e} first | {first}/{e} total" for e in others)
    print(f"\n| case | {head} | {ratios} |")
    print("|---" * (1 + 2 * len(encodings) + 2 * len(others)) + "|")
    for label in dict.fromkeys(r.label for r in rows):
        by = {r.encoding: r for r in rows if r.label == label}
        if not all(e in by for e in encodings):
            continue
        cells = " | ".join(f"{_first(by[e])} | {by[e].total_s:.3f}" for e in encodings)
        quotients = " | ".join(f"{_first_ratio(by[first], by[e], limit)} | {_quotient(by[first].total_s, by[e].total_s)}" for e in others)
        print(f"| {label} | {cells} | {quotients} |")


def _first(row: Row) -> str:
    return f"{row.first_s:.3f}" if "no plan" not in row.first_status else f"no plan ({row.first_s:.1f})"


def _first_ratio(row: Row, other: Row, limit: float) -> str:
    if "no plan" in row.first_status:
        return "-"
    if "no plan" in other.first_status:
        return f"<= {row.first_s / limit:.3f}" if other.first_s >= 0.99 * limit else "-"
    return _quotient(row.first_s, other.first_s)


def _quotient(a: float, b: float) -> str:
    return f"{a / b:.3f}" if b > 0 else "-"


if __name__ == "__main__":
    raise SystemExit(main())
