"""The loop notices a model that repeats itself, and asks constraining back ends for STL over the scene."""

from __future__ import annotations

import pytest
from loop_scripts import GOOD, INSTRUCTION, Spy, planner
from llm.fake_openai import FakeChatServer, completion, isolate_llm_environment

from autotamp.llm import ScriptedBackend, make_backend
from autotamp.translate.loop import REPEATED, LoopSettings, run_loop
from autotamp.world.files import load_scenario

ACCEPT = '{"matches": true, "reason": "ok", "stl": "' + GOOD + '"}'


@pytest.fixture(scope="module")
def house():
    return load_scenario("houseworld")


def test_the_same_wrong_answer_twice_ends_the_syntax_loop(house):
    backend = ScriptedBackend(["F[0,50] enter(attic"] * 6)
    result = run_loop(INSTRUCTION, house, planner, backend=backend)
    assert result.outcome == "syntax_error"
    assert result.message.startswith(REPEATED) and "syntax errors" in result.message
    assert result.rounds("syntax") == 2 and backend.remaining == 4  # four requests not paid for
    assert result.steps[-1].detail.startswith(REPEATED)


def test_the_same_formula_written_differently_is_a_repeat(house):
    backend = ScriptedBackend(["F[0,50] enter(attic)", "F[0, 50]   enter( attic )", "F[0,50] enter(kitchen)"])
    result = run_loop(INSTRUCTION, house, planner, backend=backend, settings=LoopSettings(5, 0, 0))
    assert result.outcome == "syntax_error" and REPEATED in result.message
    assert result.rounds("syntax") == 2


def test_an_answer_given_two_rounds_earlier_is_a_repeat_too(house):
    a, b = "F[0,50] enter(attic)", "F[0,50] enter(cellar)"
    backend = ScriptedBackend([a, b, a, GOOD])
    result = run_loop(INSTRUCTION, house, planner, backend=backend, settings=LoopSettings(5, 0, 0))
    assert result.outcome == "syntax_error" and result.rounds("syntax") == 3


def test_different_wrong_answers_use_every_round_as_before(house):
    backend = ScriptedBackend([f"F[0,50] enter(room{k})" for k in range(10, 16)])
    result = run_loop(INSTRUCTION, house, planner, backend=backend, settings=LoopSettings.ablation("syntax"))
    assert result.outcome == "syntax_error" and REPEATED not in result.message
    assert result.rounds("syntax") == 6 and backend.remaining == 0


def test_a_fixed_answer_after_a_wrong_one_still_succeeds(house):
    result = run_loop(INSTRUCTION, house, planner, backend=ScriptedBackend(["F[0,50] enter(attic)", GOOD, ACCEPT]))
    assert result.succeeded and result.rounds("syntax") == 2


def test_stl_requests_carry_the_scene_and_the_verdict_request_does_not(house):
    spy = Spy(["F[0,50] enter(attic)", GOOD, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded
    translate, correct, verdict = spy.requests
    for request in (translate, correct):
        assert request.stl_scope is not None and request.response_format is None
        assert request.stl_scope.regions == house.region_names and request.stl_scope.horizon == house.horizon
    assert verdict.stl_scope is None and verdict.response_format is not None


def test_over_the_loopback_server_a_repeating_model_costs_two_requests(house, monkeypatch, tmp_path):
    isolate_llm_environment(monkeypatch, tmp_path)
    with FakeChatServer() as server:
        server.default = lambda request: completion("1. 20 s - no hard time limit")
        backend = make_backend(f"llamacpp:smol@{server.base_url}#constrain=none", cache=False)
        result = run_loop(INSTRUCTION, house, planner, backend=backend)
        assert result.outcome == "syntax_error" and REPEATED in result.message
        assert server.calls == 2


def test_over_the_loopback_server_the_grammar_goes_with_every_stl_request(house, monkeypatch, tmp_path):
    isolate_llm_environment(monkeypatch, tmp_path)
    with FakeChatServer() as server:
        server.plan(completion(GOOD), completion(ACCEPT))
        backend = make_backend(f"llamacpp:smol@{server.base_url}", cache=False)
        result = run_loop(INSTRUCTION, house, planner, backend=backend)
        assert result.succeeded
        first, verdict = (r.body for r in server.received)
        assert '"living_room"' in first["grammar"] and "grammar" not in verdict
