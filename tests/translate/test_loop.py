"""The AutoTAMP loop on realistic scripted LLM answers, with the real checker, planner and monitor."""

from __future__ import annotations

import pytest
from loop_scripts import GOOD, INSTRUCTION, Spy, planner

from autotamp.llm import Recorder, ScriptedBackend
from autotamp.llm.record import ObservedBackend
from autotamp.translate.loop import LoopSettings, run_loop
from autotamp.translate.offline import translate
from autotamp.world.files import load_scenario

ACCEPT = '{"matches": true, "reason": "kitchen then bedroom, living room avoided", "stl": "' + GOOD + '"}'


@pytest.fixture(scope="module")
def house():
    return load_scenario("houseworld")


def stages(result):
    return [(step.stage, step.ok) for step in result.steps]


def test_answer_in_prose_and_fences_is_planned_and_accepted(house):
    answer = f"Sure! The specification is:\n```\n{GOOD}\n```\nThis visits both rooms."
    result = run_loop(INSTRUCTION, house, planner, backend=ScriptedBackend([answer, ACCEPT]))
    assert result.succeeded and result.stl == GOOD
    assert stages(result) == [("translate", True), ("syntax", True), ("plan", True), ("semantic", True)]
    assert result.plan_result.verified


def test_wrong_region_name_is_fixed_in_round_two(house):
    wrong = GOOD.replace("bedroom", "bed_room")
    spy = Spy([wrong, GOOD, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded
    assert stages(result)[:3] == [("translate", True), ("syntax", False), ("syntax", True)]
    assert "unknown region 'bed_room'" in spy.asked[1] and "bedroom" in spy.asked[1]


def test_missing_parenthesis_is_reported_and_fixed(house):
    broken = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom) & G[0,50] not_enter(living_room)"
    spy = Spy([broken, GOOD, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded and result.rounds("syntax") == 2
    assert "')'" in spy.asked[1]


def test_five_bad_rounds_end_in_a_clean_syntax_failure(house):
    bad = [f"F[0,{k}] enter(attic" for k in range(1, 7)]  # six different wrong answers
    backend = ScriptedBackend(bad)
    result = run_loop(INSTRUCTION, house, planner, backend=backend)
    assert result.outcome == "syntax_error" and result.plan_result is None
    assert result.rounds("syntax") == 6  # the first check and five corrections
    assert backend.remaining == 0
    assert "syntax errors" in result.message and "repeats" not in result.message


def test_semantic_mismatch_is_fixed_in_round_one(house):
    only_kitchen = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"
    reject = '{"matches": false, "reason": "the bedroom is never visited", "stl": "' + GOOD + '"}'
    spy = Spy([only_kitchen, reject, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded and result.stl == GOOD
    assert [s for s, _ in stages(result)] == ["translate", "syntax", "plan", "semantic", "syntax", "plan", "semantic"]
    assert "in(" in spy.asked[1] and "kitchen" in spy.asked[1]  # the state sequence went to the checker


def test_unchanged_stl_ends_the_loop(house):
    only_kitchen = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"
    repeat = '{"matches": false, "reason": "not sure", "stl": "' + only_kitchen + '"}'
    backend = ScriptedBackend([only_kitchen, repeat])
    result = run_loop(INSTRUCTION, house, planner, backend=backend)
    assert result.succeeded and result.stl == only_kitchen
    assert "repeated" in result.message and result.rounds("semantic") == 1


def test_semantic_rounds_are_capped(house):
    a = "F[0,50] enter(kitchen)"
    b = "F[0,50] enter(bedroom)"
    rejects = [
        '{"matches": false, "reason": "no", "stl": "%s"}' % (b if i % 2 == 0 else a) for i in range(3)
    ]
    result = run_loop(INSTRUCTION, house, planner, backend=ScriptedBackend([a, *rejects]))
    assert result.rounds("semantic") == 3 and result.rounds("plan") == 4


def test_infeasible_diagnosis_goes_back_to_the_llm(house):
    impossible = "F[0,0.1] enter(bedroom)"
    spy = Spy([impossible, GOOD, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded
    assert ("infeasible", False) in stages(result)
    assert "no trajectory" in spy.asked[1]


def test_paper_ablation_without_corrections_plans_the_first_answer_only(house):
    wrong = GOOD.replace("kitchen", "cooking_room")
    backend = ScriptedBackend([wrong])
    result = run_loop(INSTRUCTION, house, planner, backend=backend, settings=LoopSettings.ablation("none"))
    assert result.outcome == "syntax_error" and result.rounds("syntax") == 1


def test_paper_ablation_syntax_only_skips_the_semantic_check(house):
    result = run_loop(INSTRUCTION, house, planner, backend=ScriptedBackend([GOOD]), settings=LoopSettings.ablation("syntax"))
    assert result.succeeded and result.rounds("semantic") == 0


def test_llm_failure_is_an_outcome_not_a_crash(house):
    backend = ScriptedBackend([{"error": "openai:gpt-4o: HTTP 500 after 4 tries; retry later"}])
    result = run_loop(INSTRUCTION, house, planner, backend=backend)
    assert result.outcome == "llm_error" and "HTTP 500" in result.message


def test_offline_first_translation_without_model(house):
    result = run_loop(INSTRUCTION, house, planner, offline=lambda instruction, scenario: GOOD)
    assert result.succeeded and stages(result) == [("translate", True), ("syntax", True), ("plan", True)]


def test_offline_translation_error_is_reported(house):
    def refuse(instruction, scenario):
        raise ValueError("could not understand 'juggle'")

    result = run_loop("juggle", house, planner, offline=refuse)
    assert result.outcome == "translation_error" and "juggle" in result.message


def test_multi_agent_prompt_carries_agent_names():
    wall = load_scenario("wall")
    recorder = Recorder()
    answer = "F[0,5] enter(g2, a2) & any(F[0,5] enter(g3))"
    backend = ObservedBackend(ScriptedBackend([answer]), (recorder,))
    result = run_loop("Robot a2 goes to g2 and some robot to g3.", wall, planner, backend=backend,
                      settings=LoopSettings.ablation("syntax"))
    prompt = recorder.exchanges[0].request.messages[-1].content
    assert all(agent in prompt for agent in wall.agent_names)
    assert result.succeeded, result.message


def test_a_run_needs_a_model_or_an_offline_translator(house):
    with pytest.raises(ValueError, match="language model"):
        run_loop(INSTRUCTION, house, planner)


AVOID_ONLY = "G[0,50] not_enter(living_room)"


def test_trivial_answer_is_sent_back_and_the_correction_planned(house):
    spy = Spy([AVOID_ONLY, GOOD, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded and result.stl == GOOD
    assert stages(result) == [("translate", True), ("syntax", True), ("trivial", False), ("syntax", True),
                              ("plan", True), ("semantic", True)]
    assert AVOID_ONLY in spy.asked[1] and "which place should the robot go to?" in spy.asked[1]


def test_trivial_answer_repeated_ends_as_a_translation_error(house):
    backend = ScriptedBackend([AVOID_ONLY, AVOID_ONLY])
    result = run_loop(INSTRUCTION, house, planner, backend=backend)
    assert result.outcome == "translation_error" and result.plan_result is None and result.stl == AVOID_ONLY
    assert "asks for no visit" in result.message and backend.remaining == 0


def test_trivial_answer_without_semantic_rounds_ends_the_run(house):
    backend = ScriptedBackend(["F[0,50] enter(kitchen) | true"])
    result = run_loop(INSTRUCTION, house, planner, backend=backend, settings=LoopSettings.ablation("syntax"))
    assert result.outcome == "translation_error" and result.rounds("plan") == 0
    assert "which place should the robot go to?" in result.message


def test_trivial_offline_translation_ends_with_the_question(house):
    result = run_loop(INSTRUCTION, house, planner, offline=lambda instruction, scenario: AVOID_ONLY)
    assert result.outcome == "translation_error" and result.plan_result is None
    assert result.message == (
        "the STL asks for no visit at all (it only avoids places): which place should the robot go to?"
    )
    assert stages(result) == [("translate", True), ("syntax", True), ("trivial", False)]


def test_trivial_semantic_correction_is_caught_before_planning(house):
    only_kitchen = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"
    reject = '{"matches": false, "reason": "the kitchen is not needed", "stl": "' + AVOID_ONLY + '"}'
    result = run_loop(INSTRUCTION, house, planner, backend=ScriptedBackend([only_kitchen, reject, GOOD, ACCEPT]))
    assert result.succeeded and result.stl == GOOD
    assert [s for s, _ in stages(result)] == ["translate", "syntax", "plan", "semantic", "syntax", "trivial",
                                              "syntax", "plan", "semantic"]


def test_real_task_has_no_trivial_step(house):
    deadline = "F[0,20] enter(bedroom) & G[0,50] not_enter(kitchen)"
    result = run_loop(INSTRUCTION, house, planner, backend=ScriptedBackend([deadline]),
                      settings=LoopSettings.ablation("syntax"))
    assert result.succeeded and stages(result) == [("translate", True), ("syntax", True), ("plan", True)]


def test_offline_translation_is_taken_as_a_formula_with_its_skipped_words(house):
    seen = []
    result = run_loop("Kindly go to the kitchen pronto, then the bedroom.", house, planner, offline=translate,
                      on_step=seen.append)
    assert result.succeeded and result.skipped == ("pronto",)
    assert result.formula == translate("Kindly go to the kitchen pronto, then the bedroom.", house).formula
    assert result.understood_as == "Visit the cyan kitchen, then the pink bedroom."
    assert stages(result) == [("translate", True), ("syntax", True), ("plan", True)]
    assert "skipped: 'pronto'" in result.steps[0].detail
    assert seen == list(result.steps)  # each step seen as it was done, in order


def test_semantic_check_shows_the_explanation(house):
    spy = Spy([GOOD, ACCEPT])
    result = run_loop(INSTRUCTION, house, planner, backend=spy)
    assert result.succeeded
    assert "which reads: Visit the cyan kitchen, then the pink bedroom; never enter the blue living room." in spy.asked[1]
