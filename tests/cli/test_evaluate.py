"""``autotamp eval``, ``report`` and ``dataset export``: what a user types, what they get."""

import json

import pytest
from typer.testing import CliRunner

from autotamp.cli.main import app

runner = CliRunner()
QUICK = ["--scenarios", "houseworld1", "--limit", "2", "--plan-time-limit", "10"]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    result = runner.invoke(
        app, ["eval", *QUICK, "--methods", "oracle,e2e-motion", "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    return out, result.output


def test_eval_writes_one_record_per_case_and_says_what_it_skipped(run_dir):
    out, output = run_dir
    records = [
        json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()
    ]
    assert [r["method"] for r in records] == ["oracle", "oracle"]
    assert all(r["status"] == "success" and r["plan"] for r in records)
    assert "skipped e2e-motion: needs a language model" in output
    assert "success 2/2" in output


def test_a_second_eval_skips_finished_cases(run_dir):
    out, _ = run_dir
    result = runner.invoke(
        app, ["eval", *QUICK, "--methods", "oracle", "--out", str(out)]
    )
    assert result.exit_code == 0
    assert "resuming: 2 results already" in result.output
    assert len((out / "results.jsonl").read_text().splitlines()) == 2


def test_eval_refuses_to_mix_models_in_one_directory(run_dir, tmp_path):
    out, _ = run_dir
    script = tmp_path / "s.json"
    script.write_text("[]")
    result = runner.invoke(
        app,
        [
            "eval",
            *QUICK,
            "--methods",
            "oracle",
            "--model",
            f"scripted:{script}",
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 2 and "pass another --out" in result.output


def test_report_prints_the_tables_and_writes_the_files(run_dir):
    out, _ = run_dir
    result = runner.invoke(app, ["report", str(out)])
    assert result.exit_code == 0, result.output
    assert "| Oracle (gold STL + planner) | 100.0 |" in result.output
    assert "- LLM end-to-end motion planning: needs a language model" in result.output
    for name in (
        "report.md",
        "table1.csv",
        "table1.tex",
        "failures.csv",
        "costs.csv",
        "success.png",
    ):
        assert (out / "report" / name).is_file()
    assert (out / "report" / "success.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_dataset_export_writes_each_case_with_its_stl_and_trajectory(run_dir, tmp_path):
    out, _ = run_dir
    result = runner.invoke(
        app, ["dataset", "export", str(tmp_path / "cases"), "--results", str(out)]
    )
    assert result.exit_code == 0, result.output
    index = [
        json.loads(line)
        for line in (tmp_path / "cases" / "index.jsonl").read_text().splitlines()
    ]
    assert len(index) == 2
    entry = json.loads((tmp_path / "cases" / index[0]["file"]).read_text())
    assert entry["method"] == "oracle" and entry["stl"] == entry["case"]["gold"]
    assert entry["plan"][0]["waypoints"][0][0] == 0.0
    assert entry["case"]["instruction"] and entry["case"]["seed"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["eval", "--methods", "oracel", "--out", "x"], "unknown method 'oracel'"),
        (
            ["eval", "--scenarios", "houseworld3", "--out", "x"],
            "unknown scenario suite 'houseworld3'",
        ),
        (["eval", "--executor", "slurm", "--out", "x"], "choose local or ray"),
        (["report", "nowhere"], "give the --out directory"),
        (["eval", "--model", "scripted:missing.json", "--out", "x"], "check the path after 'scripted:'"),
        (
            ["dataset", "export", "x", "--results", "nowhere"],
            "give the --out directory",
        ),
    ],
)
def test_bad_input_is_one_line_with_the_fix(args, message):
    result = runner.invoke(app, args)
    assert result.exit_code == 2
    assert message in result.output
    assert "Traceback" not in result.output
