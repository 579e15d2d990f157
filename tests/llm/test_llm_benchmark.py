"""benchmarks/llm_local.py end to end against the loopback server, standing in for a small model that
answers in prose unless a grammar keeps it to STL."""

from __future__ import annotations

import json
import sys

import pytest
from benchmark_scripts import benchmark_script
from llm.fake_openai import completion
from llm.gbnf_reader import Gbnf

PROSE = "1. 20 s - no hard time limit - no restrictions on the robot's behavior"


@pytest.fixture(scope="module")
def bench():
    with benchmark_script("llm_local") as module:
        yield module


def small_model(golds):
    """Prose without a grammar; under one, the first of (prose, the case's gold) that it accepts."""

    def answer(request):
        body = request.body
        if "response_format" in body:  # the semantic check
            return completion('{"matches": true, "reason": "ok", "stl": ""}')
        last = next(m["content"] for m in reversed(body["messages"]) if m["role"] == "user")
        first = next(m["content"] for m in body["messages"] if m["role"] == "user")
        gold = next(g for instruction, g in golds.items() if f"Instruction: {instruction}\n" in first)
        if "grammar" not in body:
            return completion(PROSE)
        grammar = Gbnf(body["grammar"])
        return completion(next(c for c in (PROSE, gold, last) if grammar.accepts(c)))

    return answer


def test_the_benchmark_runs_both_arms_and_reports_every_figure(bench, fake_server, tmp_path, capsys):
    assert [c.suite for c in bench.the_slice(1, 2)] == ["houseworld1", "chip", "chip"]
    assert len(bench.the_slice(20, 10)) == 30 and bench.the_slice(20, 10) == bench.the_slice(20, 10)
    cases = bench.the_slice(2, 0)  # Chip's gold plans take the planner tens of seconds: HouseWorld only here
    fake_server.default = small_model({c.instruction: c.gold for c in cases})
    out = tmp_path / "figures.json"
    code = bench.main(["--model", f"llamacpp:smol@{fake_server.base_url}", "--houseworld", "2", "--chip", "0",
                       "--plan-time", "20", "--json", str(out), "--quiet"])
    assert code == 0
    result = json.loads(out.read_text())
    grammar, free = result["arms"]["grammar"], result["arms"]["none"]
    assert grammar["answers_parsing"] == grammar["answers"] == grammar["answers_scene_names_only"]
    assert grammar["first_answers_passing"] == 2 and grammar["planned"] == 2 and grammar["correct"] == 2
    assert free["answers_parsing"] == 0 and free["repeated"] == 2 and free["planned"] == 0
    assert free["syntax_reprompts_per_case"] == 1.0  # the repeat ends the loop after one re-prompt
    assert grammar["prompt_tokens_per_case"] > 0 and free["seconds_per_case"] >= 0
    printed = capsys.readouterr().out
    assert "| answers that parse | 2/2 (100 %) | 0/4 (0 %) |" in printed
    assert "cases correct (gold checker)" in printed
    assert result["model"] == f"llamacpp:smol@{fake_server.base_url}"


def test_a_kind_without_a_constraint_runs_the_free_arm_only(bench, tmp_path):
    script = tmp_path / "answers.json"
    script.write_text(json.dumps({"*": [PROSE] * 10}))
    result = bench.benchmark(bench.ModelSpec.parse(f"scripted:{script}"), bench.the_slice(1, 1)[:1],
                             plan_time=5, settings=bench.LoopSettings.ablation("full"), cache=False, progress=False)
    assert list(result["arms"]) == ["none"] and result["skipped"]


def test_bad_arguments_are_one_line(bench, capsys):
    assert bench.main(["--model", "nonsense", "--quiet"]) == 2
    assert bench.main(["--model", "llamacpp:m", "--houseworld", "0", "--chip", "0"]) == 2
    errors = capsys.readouterr().err.strip().splitlines()
    assert len(errors) == 2 and all(line.startswith("error: ") for line in errors)


def test_every_row_keeps_the_answers_and_is_written_as_its_case_finishes(bench, fake_server, tmp_path):
    cases = bench.the_slice(2, 0)
    fake_server.default = small_model({c.instruction: c.gold for c in cases})
    rows_file = tmp_path / "rows.jsonl"
    out = tmp_path / "figures.json"
    assert bench.main(["--model", f"llamacpp:smol@{fake_server.base_url}", "--houseworld", "2", "--chip", "0",
                       "--plan-time", "20", "--rows", str(rows_file), "--json", str(out), "--quiet"]) == 0
    lines = [json.loads(line) for line in rows_file.read_text().splitlines()]
    assert [(line["case"], line["mode"]) for line in lines] == [
        (case.id, mode) for case in cases for mode in ("grammar", "none")]  # interleaved: both arms per case
    figures = json.loads(out.read_text())["rows"]
    assert [{k: v for k, v in line.items() if k != "run"} for line in lines[::2]] == figures["grammar"]
    assert [{k: v for k, v in line.items() if k != "run"} for line in lines[1::2]] == figures["none"]
    constrained, free = lines[0], lines[1]
    stl_answers = [a for a in constrained["replies"] if a["purpose"] == "stl"]
    assert stl_answers[0]["text"] == cases[0].gold and stl_answers[0]["stl"] is not None
    assert [a["text"] for a in free["replies"]] == [PROSE, PROSE] and all(a["stl"] is None for a in free["replies"])
    assert all(a["finish_reason"] for line in lines for a in line["replies"])


def _fake_row(bench, mode, case, outcome="success"):
    answer = bench.Answer("stl", f"answer of {case.id}", "stop", 3, None)
    return bench.CaseRow(mode, case.id, case.suite, outcome, 1, 0, 0, False, 0, 0, False, False, False, 1.0, 10,
                         (answer,))


def _counting_run_case(bench, calls, stop_after=None):
    def run_case(spec, mode, case, planner, run):
        if stop_after is not None and len(calls) == stop_after:
            raise KeyboardInterrupt  # the run is stopped here
        calls.append((mode, case.id))
        return _fake_row(bench, mode, case)

    return run_case


def test_a_stopped_run_resumes_from_its_rows_file_without_redoing_cases(bench, tmp_path, monkeypatch):
    spec = bench.ModelSpec.parse("llamacpp:smol@http://127.0.0.1:9/v1")
    cases = bench.the_slice(2, 1)
    rows_file = tmp_path / "rows.jsonl"
    run = dict(plan_time=5, settings=bench.LoopSettings.ablation("full"), cache=False, progress=False,
               rows_path=rows_file)
    first: list = []
    monkeypatch.setattr(bench, "run_case", _counting_run_case(bench, first, stop_after=3))
    with pytest.raises(KeyboardInterrupt):
        bench.benchmark(spec, cases, **run)
    order = [(mode, case.id) for case in bench.spread(cases) for mode in ("grammar", "none")]
    assert first == order[:3]
    assert [(r["mode"], r["case"]) for r in map(json.loads, rows_file.read_text().splitlines())] == order[:3]

    with rows_file.open("a") as file:
        file.write('{"run": {"model": "cut short by a cr')  # a crash in the middle of a line
    second: list = []
    monkeypatch.setattr(bench, "run_case", _counting_run_case(bench, second))
    result = bench.benchmark(spec, cases, **run)
    assert second == order[3:]  # only the cases not yet done
    assert [(r["mode"], r["case"]) for r in map(json.loads, rows_file.read_text().splitlines())] == order
    assert result["arms"]["grammar"]["cases"] == result["arms"]["none"]["cases"] == 3
    assert result["rows"]["grammar"][0]["replies"][0]["text"] == f"answer of {order[0][1]}"


def test_a_rows_file_of_another_run_is_refused(bench, tmp_path, monkeypatch, capsys):
    rows_file = tmp_path / "rows.jsonl"
    case = bench.the_slice(1, 0)[0]
    other = bench.RunSettings("llamacpp:other", 5.0, bench.LoopSettings.ablation("full"), False)
    bench.RowStore(rows_file, other).append(_fake_row(bench, "grammar", case))
    calls: list = []
    monkeypatch.setattr(bench, "run_case", _counting_run_case(bench, calls))
    assert bench.main(["--model", "llamacpp:smol", "--houseworld", "1", "--chip", "0", "--plan-time", "5",
                       "--rows", str(rows_file), "--quiet"]) == 2
    assert calls == [] and "another run" in capsys.readouterr().err


def test_the_suites_are_spread_through_the_run(bench):
    cases = bench.the_slice(20, 10)
    suites = [case.suite[0] for case in bench.spread(cases)]
    assert "".join(suites) == "hhc" * 10
    assert sorted(c.id for c in bench.spread(cases)) == sorted(c.id for c in cases)
    assert [c for c in bench.spread(cases) if c.suite == "chip"] == [c for c in cases if c.suite == "chip"]
