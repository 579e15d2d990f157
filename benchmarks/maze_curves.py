"""Scaling curves on generated mazes: first-plan and total time against N, D and R (issue 13).

    .venv/bin/python benchmarks/maze_curves.py                  # N 4..12, D 0..8, R 1..4; 30 s limits
    .venv/bin/python benchmarks/maze_curves.py --sizes 4,6,8,10,12 --doors 0,2,4,6,8 --reference-time-limit 20
    .venv/bin/python benchmarks/maze_curves.py --sizes 4 --doors '' --robots '' --time-limit 2 --plot /tmp/c.png

Three axes, each varying one field of :class:`~autotamp.world.maze.Maze` with the others fixed:
N (``size``, at D=2, G=3, R=1), D (``doors``, at N=8, G=3, R=1) and R (``robots``, at N=8, D=2,
G=3).  Three encodings: ``cells`` (the default planner: the discrete first plan, seeding the
MILP), ``milp`` (the MILP alone, ``SolveOptions(discrete=False)``) and ``reference`` (the
re-encoding of the reference planner, benchmarks/reference_encoding.py, same time limit by
default).  For ours, *first plan s* is a ``first_plan=True`` call and *total s* the full search
(optimal, or the limit); the reference has only the full solve (build included).  An encoding that
gets no plan at all at one point of an axis is not run at the larger points of that axis
(``--no-skip`` runs them).  Prints a markdown table and writes a PNG with one panel per axis.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))

from planner import ENCODINGS, _quotient, _warm_up  # noqa: E402
from reference_encoding import solve_reference  # noqa: E402

from autotamp.planner import PlanStatus, SolveOptions, plan  # noqa: E402
from autotamp.world.maze import Maze, MazeError, maze_scenario  # noqa: E402
from autotamp.world.model import Scenario  # noqa: E402

REFERENCE = "reference"
CURVE_ENCODINGS = ("cells", "milp", REFERENCE)
"""What is measured: our default planner, our MILP alone, the reference re-encoding."""
PLOT = Path(__file__).resolve().parents[1] / "docs" / "maze-curves.png"
BASE = Maze(8, 2, 3, 1, 0)
"""The fields every axis leaves fixed: N=8, D=2, G=3, R=1, seed 0."""
COLOURS = {"cells": "tab:blue", "milp": "tab:orange", REFERENCE: "tab:green"}


@dataclass(frozen=True)
class Axis:
    """One curve's x axis: ``field`` of ``base`` takes each of ``values``."""

    label: str
    field: str
    values: tuple[int, ...]
    base: Maze

    def mazes(self) -> list[Maze]:
        return [replace(self.base, **{self.field: value}) for value in self.values]


@dataclass(frozen=True)
class Measure:
    """One timed call: wall seconds and how it ended (``status`` None: not run)."""

    seconds: float
    status: PlanStatus | None

    @property
    def found(self) -> bool:
        return self.status is not None and self.status.found


NOT_RUN = Measure(math.nan, None)


@dataclass(frozen=True)
class Run:
    """An encoding on a maze: the first-plan call (None for the reference) and the full search."""

    maze: Maze
    encoding: str
    first: Measure | None
    total: Measure

    @property
    def timed_out(self) -> bool:
        """No plan at all, for want of time."""
        calls = [m for m in (self.first, self.total) if m is not None]
        return all(m.status is PlanStatus.TIMEOUT for m in calls)


@dataclass(frozen=True)
class Limits:
    ours: float
    reference: float
    repeats: int
    solver: str

    def of(self, encoding: str) -> float:
        return self.reference if encoding == REFERENCE else self.ours


def axes(sizes: Sequence[int], doors: Sequence[int], robots: Sequence[int]) -> list[Axis]:
    """The three axes (an empty one is left out)."""
    chosen = [
        Axis("N (maze size; D=2, G=3, R=1)", "size", tuple(sizes), BASE),
        Axis("D (key-door pairs; N=8, G=3, R=1)", "doors", tuple(doors), BASE),
        Axis("R (robots; N=8, D=2, G=3)", "robots", tuple(robots), BASE),
    ]
    return [axis for axis in chosen if axis.values]


# -- measuring --------------------------------------------------------------------------------------


def _median(measures: Sequence[Measure]) -> Measure:
    """The measure of median time (the upper one of an even count), with its status."""
    return sorted(measures, key=lambda m: m.seconds)[len(measures) // 2]


def _repeat(call: Callable[[], PlanStatus], repeats: int) -> Measure:
    measures = []
    for _ in range(repeats):
        started = time.perf_counter()
        status = call()
        measures.append(Measure(time.perf_counter() - started, status))
    return _median(measures)


def _ours(scenario: Scenario, options: SolveOptions) -> PlanStatus:
    result = plan(scenario, scenario.reference_spec, options)
    return result.status if result.verified or not result.status.found else PlanStatus.ERROR


def _reference(scenario: Scenario, limits: Limits) -> PlanStatus:
    segments = scenario.settings.segments
    result = solve_reference(scenario, scenario.reference_spec, segments, limits.reference, limits.solver)
    status = PlanStatus.of(result.status)
    return status if result.verified or not status.found else PlanStatus.ERROR


def measure(maze: Maze, encoding: str, limits: Limits) -> Run:
    """``encoding`` on ``maze``: medians of ``limits.repeats`` calls each."""
    scenario = maze_scenario(maze)
    if encoding == REFERENCE:
        return Run(maze, encoding, None, _repeat(lambda: _reference(scenario, limits), limits.repeats))
    options = SolveOptions(solver=limits.solver, time_limit=limits.ours, diagnose=False, **ENCODINGS[encoding])
    first = _repeat(lambda: _ours(scenario, replace(options, first_plan=True)), limits.repeats)
    total = _repeat(lambda: _ours(scenario, options), limits.repeats)
    return Run(maze, encoding, first, total)


def measure_axes(chosen: Sequence[Axis], limits: Limits, skip: bool = True) -> dict[str, list[Run]]:
    """Every encoding at every point of every axis (a maze on two axes is measured once)."""
    done: dict[tuple[Maze, str], Run] = {}
    curves: dict[str, list[Run]] = {}
    for axis in chosen:
        dead: set[str] = set()
        runs = curves.setdefault(axis.label, [])
        for maze in axis.mazes():
            for encoding in CURVE_ENCODINGS:
                if encoding in dead:
                    runs.append(Run(maze, encoding, None if encoding == REFERENCE else NOT_RUN, NOT_RUN))
                    continue
                if (maze, encoding) not in done:
                    done[maze, encoding] = measure(maze, encoding, limits)
                    print(f"done: {maze.name} ({encoding})", file=sys.stderr, flush=True)
                run = done[maze, encoding]
                runs.append(run)
                if skip and run.timed_out:
                    dead.add(encoding)
    return curves


# -- reporting --------------------------------------------------------------------------------------


def _first_text(run: Run) -> str:
    if run.first is None:
        return "-"
    if run.first.status is None:
        return "not run"
    return f"{run.first.seconds:.3f}" if run.first.found else f"no plan ({run.first.seconds:.1f})"


def _ratio(run: Run, reference: Run, limits: Limits) -> str:
    """Our total time over the reference's; ``<=`` where the reference ran to its limit and ours did not."""
    ours, ref = run.total, reference.total
    if run.encoding == REFERENCE or ours.status is None or ref.status is None or ref.status is PlanStatus.ERROR:
        return "-"
    if ref.status is PlanStatus.OPTIMAL:
        return _quotient(ours.seconds, ref.seconds)
    ref_limit = limits.reference
    return f"<= {ours.seconds / ref_limit:.3f}" if ours.found and ours.seconds < 0.99 * ref_limit else "-"


def _case(axis: Axis, maze: Maze) -> str:
    value = getattr(maze, axis.field)
    return f"{axis.label.split()[0]}={value} ({maze.size}x{maze.size}, D={maze.doors}, G={maze.goals}, R={maze.robots})"


def table(chosen: Sequence[Axis], curves: dict[str, list[Run]], limits: Limits) -> str:
    """The markdown table: one row per axis point and encoding."""
    lines = [
        "| case | encoding | first plan s | total s | status | ours/ref (total) |",
        "|---|---|---|---|---|---|",
    ]
    for axis in chosen:
        runs = curves[axis.label]
        for run in runs:
            reference = next(r for r in runs if r.maze == run.maze and r.encoding == REFERENCE)
            total = "not run" if run.total.status is None else f"{run.total.seconds:.2f}"
            status = "not run" if run.total.status is None else str(run.total.status)
            lines.append(
                f"| {_case(axis, run.maze)} | {run.encoding} | {_first_text(run)} | {total} | {status} | "
                f"{_ratio(run, reference, limits)} |"
            )
    return "\n".join(lines)


Point = tuple[int, float, PlanStatus]
"""x, seconds, status."""


def _points(runs: Sequence[Run], field: str, pick: Callable[[Run], Measure | None], limit: float) -> list[Point]:
    """(x, seconds, status) of the calls measured and not failed; a time-out at the limit."""
    points = []
    for run in runs:
        call = pick(run)
        if call is None or call.status is None or call.status is PlanStatus.ERROR:
            continue
        seconds = limit if call.status is PlanStatus.TIMEOUT else call.seconds
        points.append((getattr(run.maze, field), seconds, call.status))
    return points


def _marks(panel: plt.Axes, points: Sequence[Point], status: PlanStatus, **style: object) -> None:
    chosen = [(x, y) for x, y, s in points if s is status]
    if chosen:
        panel.plot(*zip(*chosen), linestyle="none", **style)


CALLS: tuple[tuple[Callable[[Run], Measure | None], str, str, str], ...] = (
    (lambda run: run.total, "-", "o", "total"),
    (lambda run: run.first, "--", "^", "first plan"),
)
"""Which call of a run each plotted line shows: how to pick it, line style, marker, legend word."""


def plot(chosen: Sequence[Axis], curves: dict[str, list[Run]], limits: Limits, path: Path) -> Path:
    """One panel per axis, log time, a solid line (total) and a dashed one (first plan) per encoding;
    open markers: a plan not proven optimal, black crosses: no plan (drawn at the limit)."""
    figure, panels = plt.subplots(1, len(chosen), figsize=(5 * len(chosen), 4.4), sharey=True, squeeze=False)
    for panel, axis in zip(panels[0], chosen):
        for encoding in CURVE_ENCODINGS:
            runs = [r for r in curves[axis.label] if r.encoding == encoding]
            colour = COLOURS[encoding]
            for pick, line, marker, what in CALLS:
                points = _points(runs, axis.field, pick, limits.of(encoding))
                if not points:
                    continue
                xs, ys, _ = zip(*points)
                panel.plot(xs, ys, line, marker=marker, color=colour, label=f"{encoding} {what}", markersize=5)
                hollow = {"marker": marker, "color": colour, "markerfacecolor": "white", "markersize": 5}
                _marks(panel, points, PlanStatus.FEASIBLE, **hollow)
                _marks(panel, points, PlanStatus.TIMEOUT, marker="x", color="black", markersize=9)
        for limit in {limits.ours, limits.reference}:
            panel.axhline(limit, color="grey", linestyle=":", linewidth=1)
        panel.set_yscale("log")
        panel.set_xlabel(axis.label)
        panel.set_xticks(list(axis.values))
        panel.grid(True, which="both", alpha=0.3)
    panels[0][0].set_ylabel("seconds (open: not proven optimal; x: no plan, at the limit)", fontsize=8)
    handles, labels = panels[0][0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    figure.tight_layout(rect=(0, 0.12, 1, 1))
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


# -- command line -----------------------------------------------------------------------------------


def _values(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(part) for part in text.split(",") if part.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a comma-separated list of whole numbers") from None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=_values, default=tuple(range(4, 13)), help="N axis (default 4..12)")
    parser.add_argument("--doors", type=_values, default=tuple(range(0, 9)), help="D axis (default 0..8)")
    parser.add_argument("--robots", type=_values, default=tuple(range(1, 5)), help="R axis (default 1..4)")
    parser.add_argument("--time-limit", type=float, default=30.0, help="our planner's limit per call")
    parser.add_argument("--reference-time-limit", type=float, default=None, help="default: --time-limit")
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--solver", default="highs")
    parser.add_argument("--no-skip", action="store_true", help="run an encoding past a point where it got no plan")
    parser.add_argument("--plot", type=Path, default=PLOT, help=f"the PNG to write (default {PLOT})")
    args = parser.parse_args(argv)
    if args.repeats < 1 or args.time_limit <= 0:
        parser.error("--repeats must be at least 1 and --time-limit positive")
    chosen = axes(args.sizes, args.doors, args.robots)
    if not chosen:
        parser.error("every axis is empty; give --sizes, --doors or --robots")
    try:
        for axis in chosen:
            for maze in axis.mazes():
                maze_scenario(maze)
    except MazeError as problem:
        parser.error(str(problem))
    reference_limit = args.time_limit if args.reference_time_limit is None else args.reference_time_limit
    limits = Limits(args.time_limit, reference_limit, args.repeats, args.solver)
    _warm_up(args.solver)
    started = time.perf_counter()
    curves = measure_axes(chosen, limits, skip=not args.no_skip)
    print(table(chosen, curves, limits))
    print(f"\nplot: {plot(chosen, curves, limits, args.plot)}; measured in {time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
