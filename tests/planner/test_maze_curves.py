"""benchmarks/maze_curves.py: a tiny axis end to end (table and plot), and its skip and ratio rules."""

from __future__ import annotations

from pathlib import Path

import pytest
from benchmark_scripts import benchmark_script

from autotamp.planner import PlanStatus
from autotamp.world.maze import Maze


@pytest.fixture(scope="module")
def curves():
    with benchmark_script("maze_curves") as module:
        yield module


def test_a_tiny_axis_prints_the_table_and_writes_the_plot(curves, tmp_path: Path, capsys) -> None:
    path = tmp_path / "curves.png"
    assert curves.main(["--sizes", "4", "--doors", "", "--robots", "", "--time-limit", "2", "--plot", str(path)]) == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if line.startswith("| N=4 ")]
    assert [row.split(" | ")[1] for row in rows] == ["cells", "milp", "reference"]
    statuses = {row.split(" | ")[4] for row in rows}
    assert statuses <= {"optimal", "feasible", "timeout"}, rows
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_encoding_with_no_plan_is_not_run_further_along_its_axis(curves, monkeypatch) -> None:
    measured = []

    def fake(maze: Maze, encoding: str, limits) -> object:
        measured.append((maze.size, encoding))
        out = curves.Measure(2.0, PlanStatus.TIMEOUT if encoding == "milp" else PlanStatus.OPTIMAL)
        return curves.Run(maze, encoding, None if encoding == "reference" else out, out)

    monkeypatch.setattr(curves, "measure", fake)
    limits = curves.Limits(2.0, 2.0, 1, "highs")
    chosen = curves.axes([4, 5, 6], [], [1])
    runs = curves.measure_axes(chosen, limits)
    assert [size for size, encoding in measured if encoding == "milp"] == [4, 8]  # R=1 is the 8 x 8 maze
    skipped = [r.maze.size for r in runs[chosen[0].label] if r.total.status is None]
    assert skipped == [5, 6]
    assert "| N=5 (5x5, D=2, G=3, R=1) | milp | not run | not run | not run | - |" in curves.table(chosen, runs, limits)


def test_the_ratio_is_a_bound_where_the_reference_ran_out_of_time(curves) -> None:
    limits = curves.Limits(30.0, 20.0, 1, "highs")
    maze = Maze()

    def run(encoding: str, seconds: float, status: PlanStatus):
        return curves.Run(maze, encoding, None, curves.Measure(seconds, status))

    def ratio(ours: tuple[float, PlanStatus], reference: tuple[float, PlanStatus]) -> str:
        return curves._ratio(run("cells", *ours), run("reference", *reference), limits)

    assert ratio((2.0, PlanStatus.OPTIMAL), (8.0, PlanStatus.OPTIMAL)) == "0.250"
    assert ratio((2.0, PlanStatus.FEASIBLE), (20.5, PlanStatus.TIMEOUT)) == "<= 0.100"
    assert ratio((30.1, PlanStatus.FEASIBLE), (20.5, PlanStatus.FEASIBLE)) == "-"
    assert ratio((2.0, PlanStatus.OPTIMAL), (1.0, PlanStatus.ERROR)) == "-"
