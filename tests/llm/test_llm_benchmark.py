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
