"""The runner: worker processes agree with one process; n/a and harness errors become records."""

from dataclasses import dataclass

from autotamp.evaluate import runner
from autotamp.evaluate.dataset import SUITES, generate_cases, select_cases
from autotamp.evaluate.methods import expand_methods
from autotamp.evaluate.results import read_results
from autotamp.evaluate.runner import RunSettings, run_case, run_evaluation


def _verdicts(directory):
    return {
        (r["case"], r["method"]): (r["status"], r["failure"])
        for r in read_results(directory / "results.jsonl")
    }


def test_worker_processes_give_the_same_verdicts(tmp_path):
    cases = select_cases(generate_cases(), ["houseworld1", "houseworld2"], limit=2)
    methods = expand_methods(["oracle", "offline"])
    settings = RunSettings(plan_time_limit=10.0)
    run_evaluation(cases, methods, settings, tmp_path / "one")
    run_evaluation(cases, methods, settings, tmp_path / "two", jobs=2)
    assert _verdicts(tmp_path / "two") == _verdicts(tmp_path / "one")
    assert len(_verdicts(tmp_path / "two")) == 8


def test_single_agent_methods_are_not_applicable_to_teams():
    wall = generate_cases(SUITES[5:])[-1]
    record = run_case(wall, "saycan", RunSettings())
    assert record["status"] == "not_applicable" and "single-agent" in record["detail"]


@dataclass(frozen=True)
class Broken:
    name: str = "oracle"
    title: str = "broken"
    needs_llm: bool = False
    single_agent_only: bool = False

    def unavailable(self, tools):
        return None

    def run(self, case, world, tools):
        raise RuntimeError("boom")


def test_a_method_that_crashes_becomes_an_error_record(monkeypatch):
    monkeypatch.setattr(runner, "method_named", lambda name: Broken())
    record = run_case(generate_cases(SUITES[:1])[0], "oracle", RunSettings())
    assert record["status"] == "error" and record["detail"] == "RuntimeError: boom"


def test_a_run_plans_each_distinct_problem_once(tmp_path):
    suite = [c for c in select_cases(generate_cases(), ["houseworld1"]) if c.task_id == "houseworld-01"]
    cases = [c for c in suite if c.id.endswith("/d0")][:3] + [c for c in suite if c.id.endswith("/d1")][:1]
    problems = {(c.task_id, c.starts, c.goals) for c in cases}
    assert len(problems) < len(cases)  # wordings of a task share their draws
    run_evaluation(cases, expand_methods(["oracle"]), RunSettings(plan_time_limit=10.0), tmp_path / "run")
    assert len(list((tmp_path / "run" / "plans").glob("*/*.json"))) == len(problems)
    reused = RunSettings(plan_time_limit=10.0, reuse_plans=False)
    run_evaluation(cases, expand_methods(["oracle"]), reused, tmp_path / "fresh")
    assert not (tmp_path / "fresh" / "plans").exists()
    assert _verdicts(tmp_path / "fresh") == _verdicts(tmp_path / "run")
