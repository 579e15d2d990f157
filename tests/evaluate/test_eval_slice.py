"""A small slice of the real evaluation, its report checked against the results file.

Oracle and offline run on cases of every scenario; the AutoTAMP ablations and the task-planning
baselines run through the scripted back end on HouseWorld cases, with answers written so that
the ablations must differ.
"""

import csv
import io
import json
from collections import Counter

import pytest

from autotamp.evaluate.dataset import generate_cases, select_cases
from autotamp.evaluate.methods import expand_methods
from autotamp.evaluate.report import load_summary, write_report
from autotamp.evaluate.results import read_results
from autotamp.evaluate.runner import RunSettings, run_evaluation

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def cases():
    return generate_cases()


def _check_report_against(records, directory):
    """Every cell of the report equals the count in the results file."""
    summary = load_summary(directory)
    for method in summary.methods:
        for suite in summary.suites:
            mine = [
                r
                for r in records
                if r["method"] == method
                and r["suite"] == suite
                and r["status"] != "not_applicable"
            ]
            cell = summary.cell(method, suite)
            assert (cell.successes, cell.total) == (
                sum(r["status"] == "success" for r in mine),
                len(mine),
            )
        failures = Counter(
            r["failure"]
            for r in records
            if r["method"] == method and r["status"] == "failure"
        )
        assert {k: v for k, v in summary.failures[method].items() if v} == dict(
            failures
        )
    return summary


def test_oracle_and_offline_on_every_scenario(cases, tmp_path):
    chosen = select_cases(cases, [], limit=1)
    plan = run_evaluation(
        chosen,
        expand_methods(["oracle", "offline", "saycan"]),
        RunSettings(plan_time_limit=4.0),
        tmp_path,
    )
    assert "saycan" in plan.skipped and "--model" in plan.skipped["saycan"]
    records = read_results(tmp_path / "results.jsonl")
    assert Counter(r["method"] for r in records) == {"oracle": 6, "offline": 6}
    summary = _check_report_against(records, tmp_path)
    assert summary.cell("oracle", "houseworld1").rate == 100.0
    files = write_report(tmp_path)
    assert {
        "report.md",
        "table1.csv",
        "table2.csv",
        "table1.tex",
        "table2.tex",
        "success.png",
    } <= set(files)
    rows = list(csv.DictReader(io.StringIO(files["table1.csv"].read_text())))
    oracle = next(r for r in rows if r["method"] == "oracle")
    assert oracle["houseworld1_successes"] == "1" and oracle["houseworld1_cases"] == "1"
    assert "skipped" in files["report.md"].read_text()


def _script(path, cases):
    """Answers per instruction: the first case's model is right at once, the second needs the semantic check."""
    right, corrected = cases
    accept = lambda stl: json.dumps(
        {"matches": True, "reason": "all visited", "stl": stl}
    )
    script = {
        right.instruction: [right.gold, accept(right.gold)],
        corrected.instruction: [
            "F[0,inf] enter(kitchen)",
            json.dumps(
                {
                    "matches": False,
                    "reason": "the second room is missing",
                    "stl": corrected.gold,
                }
            ),
            accept(corrected.gold),
        ],
    }
    path.write_text(json.dumps(script))
    return f"scripted:{path}"


def test_autotamp_ablations_through_the_scripted_model(cases, tmp_path):
    chosen = select_cases(cases, ["houseworld1"], limit=2)
    model = _script(tmp_path / "answers.json", chosen)
    methods = expand_methods(["autotamp-none", "autotamp-semantics"])
    run_evaluation(
        chosen,
        methods,
        RunSettings(model=model, plan_time_limit=10.0),
        tmp_path / "run",
    )
    records = read_results(tmp_path / "run" / "results.jsonl")
    status = {(r["method"], r["case"]): (r["status"], r["failure"]) for r in records}
    right, corrected = chosen
    assert status["autotamp-none", right.id] == ("success", None)
    assert status["autotamp-none", corrected.id] == ("failure", "semantic")
    assert status["autotamp-semantics", corrected.id] == ("success", None)
    semantic = next(
        r
        for r in records
        if r["method"] == "autotamp-semantics" and r["case"] == corrected.id
    )
    assert semantic["rounds"]["semantic"] == 2 and semantic["requests"] == 3
    summary = _check_report_against(records, tmp_path / "run")
    assert summary.cell("autotamp-none", "houseworld1").rate == 50.0
    assert summary.cell("autotamp-semantics", "houseworld1").rate == 100.0


def test_task_planning_baselines_through_the_scripted_model(cases, tmp_path):
    chosen = select_cases(cases, ["houseworld1", "wall"], limit=1)
    avoid = ["living_room"]
    answer = json.dumps(
        {
            "steps": [
                {"go_to": "kitchen", "avoid": avoid},
                {"go_to": "bedroom", "avoid": avoid},
            ]
        }
    )
    (tmp_path / "steps.json").write_text(json.dumps({"*": [answer]}))
    methods = expand_methods(["task-naive", "task-feedback"])
    run_evaluation(
        chosen,
        methods,
        RunSettings(model=f"scripted:{tmp_path / 'steps.json'}", plan_time_limit=10.0),
        tmp_path / "run",
    )
    records = {
        (r["method"], r["suite"]): r
        for r in read_results(tmp_path / "run" / "results.jsonl")
    }
    assert records["task-feedback", "wall"]["status"] == "not_applicable"
    assert (
        records["task-naive", "wall"]["failure"] == "syntax"
    )  # the wall has no kitchen
    house = chosen[0]
    assert "kitchen" in house.gold and "not_enter(living_room)" in house.gold
    assert records["task-naive", "houseworld1"]["status"] == "success"
    summary = _check_report_against(list(records.values()), tmp_path / "run")
    assert summary.cell("task-feedback", "wall").text() == "n/a"
