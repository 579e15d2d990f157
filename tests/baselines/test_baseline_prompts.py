"""The baselines' worked examples are right in their scene, and the prompts carry them."""

import pytest

from autotamp.baselines.common import (
    plan_sequence,
    plan_team_sequences,
    steps_from_json,
)
from autotamp.baselines.e2e_motion import plan_from_answer
from autotamp.baselines.prompts import (
    CHOICE_EXAMPLES,
    SEQUENCE_EXAMPLES,
    WAYPOINT_EXAMPLES,
    choice_messages,
    choice_options,
    example_scene,
    option_label,
    sequence_messages,
    waypoint_messages,
)
from autotamp.evaluate.interface import planner_with
from autotamp.stl.parser import parse
from autotamp.verify import verify_plan


@pytest.mark.parametrize("example", WAYPOINT_EXAMPLES, ids=lambda e: e.instruction[:30])
def test_every_waypoint_example_satisfies_its_task_and_the_rules(example):
    plan = plan_from_answer(example.answer, example.scene)
    verdict = verify_plan(plan, example.scene, parse(example.gold))
    assert verdict.ok, verdict.summary()


@pytest.mark.parametrize("example", SEQUENCE_EXAMPLES, ids=lambda e: e.instruction[:30])
def test_every_sequence_example_plans_into_its_task(example):
    steps = steps_from_json(example.answer, example.scene)
    planner = planner_with(20.0)
    outcome = (plan_team_sequences if example.team else plan_sequence)(
        example.scene, steps, planner
    )
    assert outcome.plan is not None
    assert verify_plan(outcome.plan, example.scene, parse(example.gold)).ok


def test_choice_examples_name_real_options_and_the_sequence_they_continue():
    options = choice_options(example_scene())
    assert options[-1] == "done" and "pillar" not in options
    for example in CHOICE_EXAMPLES:
        assert example.choice in options
        assert all(step in options for step in example.done)


@pytest.mark.parametrize("build", [waypoint_messages, sequence_messages])
def test_prompts_hold_five_worked_examples_then_the_case(build, houseworld):
    messages = build(houseworld, "Go to the kitchen.")
    assert [m.role for m in messages] == ["system"] + ["user", "assistant"] * 5 + [
        "user"
    ]
    assert (
        "kitchen" in messages[-1].content
        and "Go to the kitchen." in messages[-1].content
    )
    assert all("houseworld" not in m.content for m in messages[:-1])


def test_choice_prompt_letters_every_option_of_the_case(houseworld):
    messages = choice_messages(houseworld, "Go to the kitchen.", ("bedroom",))
    question = messages[-1].content
    options = choice_options(houseworld)
    assert len(messages) == 1 + 2 * len(CHOICE_EXAMPLES) + 1
    for i, option in enumerate(options):
        assert f"{option_label(i)}) " in question
    assert "Done so far: go to bedroom" in question
    assert "wall1" not in options


def test_option_letters_stop_at_z():
    assert option_label(25) == "Z"
    with pytest.raises(ValueError, match="26"):
        option_label(26)
