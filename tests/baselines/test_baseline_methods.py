"""The LLM baselines' mechanics: parsing, feedback rounds, SayCan's scoring, the NL2TL plug-in."""

import json

import pytest
from fakes import FunctionBackend, letters, refusing

from autotamp.baselines import NL2TL, E2EMotion, SayCan, TaskFeedback, TaskNaive
from autotamp.baselines.common import AnswerError, json_answer, steps_from_json
from autotamp.baselines.nl2tl import lift, lower
from autotamp.baselines.prompts import example_scene
from autotamp.evaluate.dataset import SUITES, generate_cases
from autotamp.evaluate.interface import Tools, planner_with
from autotamp.llm import ChatResponse, ScriptedBackend
from autotamp.stl.parser import parse
from autotamp.verify import verify_plan

PLANNER = planner_with(20.0)


@pytest.fixture(scope="module")
def case():
    return generate_cases(SUITES[:1])[0]


def _waypoints(*rows):
    return json.dumps(
        {"agents": [{"name": "robot", "waypoints": [list(r) for r in rows]}]}
    )


def test_json_answer_finds_the_object_inside_prose_and_fences():
    assert json_answer('Sure!\n```json\n{"steps": [{"go_to": "lab"}]}\n```') == {
        "steps": [{"go_to": "lab"}]
    }
    with pytest.raises(AnswerError):
        json_answer("no JSON here {")


def test_steps_name_real_regions_and_agents():
    steps = steps_from_json(
        {"steps": [{"go_to": "LAB", "avoid": ["office"], "stay": 2}]}, example_scene()
    )
    assert (steps[0].region, steps[0].avoid, steps[0].stay) == ("lab", ("office",), 2.0)
    with pytest.raises(AnswerError, match="kitchen"):
        steps_from_json({"steps": [{"go_to": "kitchen"}]}, example_scene())


def test_e2e_motion_feeds_violations_back_until_the_waypoints_pass(case):
    too_fast = _waypoints((0, 1.25, 1.25), (1, 8, 8))
    fine = _waypoints((0, 1.25, 1.25), (7, 8, 8))
    backend = ScriptedBackend([too_fast, fine])
    attempt = E2EMotion().run(case, example_scene(), Tools(PLANNER, backend))
    assert attempt.plan is not None and attempt.rounds == {"feedback": 1}
    assert verify_plan(attempt.plan, example_scene()).ok
    assert backend.remaining == 0


def test_e2e_motion_gives_up_after_five_feedback_rounds(case):
    backend = FunctionBackend(
        lambda request: ChatResponse(_waypoints((0, 1.25, 1.25), (1, 8, 8)))
    )
    attempt = E2EMotion().run(case, example_scene(), Tools(PLANNER, backend))
    assert len(backend.seen) == 6
    assert "above its vmax" in backend.seen[-1].last_user_message
    assert (
        attempt.plan is not None and not verify_plan(attempt.plan, example_scene()).ok
    )


def test_task_naive_plans_the_written_sequence(case):
    backend = ScriptedBackend(
        [json.dumps({"steps": [{"go_to": "office"}, {"go_to": "storage"}]})]
    )
    attempt = TaskNaive().run(case, example_scene(), Tools(PLANNER, backend))
    assert attempt.plan is not None
    assert verify_plan(
        attempt.plan,
        example_scene(),
        parse("F[0,inf] (enter(office) & F[0,inf] enter(storage))"),
    ).ok


def test_task_naive_reports_an_unreadable_sequence_as_syntax(case):
    attempt = TaskNaive().run(
        case, example_scene(), Tools(PLANNER, ScriptedBackend(["go to the office"]))
    )
    assert attempt.plan is None and attempt.failure == "syntax"


def test_task_feedback_re_prompts_with_the_infeasible_step(case):
    first = json.dumps({"steps": [{"go_to": "office"}, {"go_to": "lab"}]})
    second = json.dumps({"steps": [{"go_to": "storage"}]})
    backend = FunctionBackend(
        lambda request: ChatResponse(first if len(backend.seen) == 1 else second)
    )
    attempt = TaskFeedback().run(
        case, example_scene(), Tools(refusing(PLANNER, "lab"), backend)
    )
    assert attempt.plan is not None and attempt.rounds == {"feedback": 1}
    assert "Step 2 (go to lab)" in backend.seen[1].last_user_message
    assert "out of reach" in backend.seen[1].last_user_message


def test_saycan_takes_the_likeliest_feasible_option_by_log_probabilities(case):
    # options in the example scene: A charger, B paint_shop, C storage, D office, E lab, F done
    def answer(request):
        done = request.last_user_message.split("Done so far: ")[1].split("\n")[0]
        if done == "nothing yet":
            return letters(("D", -0.1), ("E", -1.0), ("C", -3.0))
        return letters(("F", -0.2), ("A", -2.0))

    backend = FunctionBackend(answer)
    attempt = SayCan().run(
        case, example_scene(), Tools(refusing(PLANNER, "office"), backend)
    )
    assert attempt.plan is not None
    assert attempt.rounds == {
        "steps": 1,
        "rejected": 1,
    }  # office refused, lab taken, then done
    assert verify_plan(
        attempt.plan, example_scene(), parse("F[0,inf] G[0,inf] enter(lab)")
    ).ok
    assert all(r.logprobs for r in backend.seen)


def test_saycan_falls_back_to_multiple_choice_by_elimination(case):
    # office (D) is refused; re-asked without it, D is lab; the next step lists every option again: F is done
    backend = ScriptedBackend(["D", "D", "F"])
    attempt = SayCan().run(
        case, example_scene(), Tools(refusing(PLANNER, "office"), backend)
    )
    assert attempt.plan is not None and attempt.rounds == {"steps": 1, "rejected": 1}
    assert verify_plan(
        attempt.plan, example_scene(), parse("F[0,inf] G[0,inf] enter(lab)")
    ).ok


def test_lifting_replaces_region_mentions_and_lowering_restores_them(houseworld):
    text, props = lift(
        "Visit the Kitchen, then the blue living room, then the kitchen again.",
        houseworld,
    )
    assert text == "Visit the prop_1, then the prop_2, then the prop_1 again."
    assert props == {"prop_1": "kitchen", "prop_2": "living_room"}
    assert (
        lower("F ( prop_1 & F prop_2 ) & prop_9", props)
        == "F ( enter(kitchen) & F enter(living_room) ) & prop_9"
    )


def test_a_plugged_in_translator_takes_the_llms_place(case):
    seen = []

    def make(model_dir):
        def translate(instruction, scenario):
            seen.append((model_dir, instruction))
            return case.gold

        return translate

    method = NL2TL(make_translator=make)
    assert "--nl2tl-model" in method.unavailable(Tools(PLANNER))
    tools = Tools(PLANNER, None, "models/t5-nl2tl")
    assert method.unavailable(tools) is None
    attempt = method.run(case, case.world(), tools)
    assert seen == [("models/t5-nl2tl", case.instruction)]
    assert attempt.plan is not None and attempt.stl == str(parse(case.gold))


def test_the_baselines_import_before_the_evaluation_package():
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-c", "import autotamp.baselines.saycan"],
        check=False,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stderr
