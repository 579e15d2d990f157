"""``--margin``, ``--objective`` (``solve`` and ``plan``) and ``--start``/``--goal`` (``plan``) through the CLI."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from llm.fake_openai import isolate_llm_environment
from typer.testing import CliRunner

from autotamp.cli.main import app

README = Path(__file__).resolve().parents[2] / "README.md"
INSTRUCTION = re.search(r'autotamp plan "([^"]+)" --scenario houseworld', README.read_text(encoding="utf-8")).group(1)
"""The README's first command: the task every new user runs."""


@pytest.fixture(autouse=True)
def _isolated(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    isolate_llm_environment(monkeypatch, tmp_path)


def invoke(*args: str):
    return CliRunner().invoke(app, list(args))


def planned(out: Path, *options: str) -> dict:
    """``plan.json`` of the README task planned offline with ``options``."""
    result = invoke("plan", INSTRUCTION, "--scenario", "houseworld", "--translator", "offline", "--out", str(out), *options)
    assert result.exit_code == 0, result.output
    return json.loads((out / "plan.json").read_text())


def solved(out: Path, *options: str) -> dict:
    result = invoke("solve", "--scenario", "houseworld", "--out", str(out), *options)
    assert result.exit_code == 0, result.output
    return json.loads(out.read_text())


def one_line_error(result, *words: str) -> None:
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and "Traceback" not in result.output, result.output
    for word in words:
        assert word in lines[0]


def test_plan_keeps_the_margin_on_the_readme_task(tmp_path: Path) -> None:
    data = planned(tmp_path / "run", "--margin", "0.05")
    assert data["verified"] and data["robustness"] >= 0.05 - 1e-6
    assert "margin 0.05 asked" in data["message"]


def test_plan_with_the_robustness_objective_is_at_least_as_robust(tmp_path: Path) -> None:
    fastest = planned(tmp_path / "time")
    robust = planned(tmp_path / "robust", "--objective", "robustness")
    assert robust["verified"] and robust["robustness"] >= fastest["robustness"]
    assert robust["robustness"] > 0.1 > fastest["robustness"]


def test_plan_takes_starts_and_goals_as_solve_does(tmp_path: Path) -> None:
    data = planned(tmp_path / "run", "--start", "1.0,-1.0", "--goal", "robot=0.5,1.2")
    waypoints = data["agents"][0]["waypoints"]
    assert waypoints[0] == [0.0, 1.0, -1.0] and waypoints[-1][1:] == [0.5, 1.2]


def test_solve_keeps_the_margin_and_the_robustness_objective_beats_it(tmp_path: Path) -> None:
    kept = solved(tmp_path / "margin.json", "--margin", "0.05")
    robust = solved(tmp_path / "robust.json", "--margin", "0.05", "--objective", "robustness")
    assert kept["verified"] and kept["robustness"] >= 0.05 - 1e-6
    assert robust["verified"] and robust["robustness"] >= kept["robustness"]


@pytest.mark.parametrize("command", ["solve", "plan"])
@pytest.mark.parametrize(
    ("option", "value", "words"),
    [
        ("--margin", "-0.05", ("--margin -0.05", "above 0")),
        ("--margin", "0", ("above 0",)),
        ("--margin", "nan", ("above 0",)),
        ("--margin", "wide", ("is not a number", "--margin 0.05")),
        ("--objective", "speed", ("'speed'", "time, robustness")),
        ("--start", "1,2,3", ("3 coordinates", "2D")),
        ("--goal", "nobody=0,1", ("--goal",)),
    ],
)
def test_bad_values_are_one_line_errors(command: str, option: str, value: str, words: tuple[str, ...], tmp_path: Path) -> None:
    task = ("--spec", "F[0,50] enter(kitchen)") if command == "solve" else (INSTRUCTION, "--out", str(tmp_path / "x"))
    one_line_error(invoke(command, "--scenario", "houseworld", *task, f"{option}={value}"), *words)
