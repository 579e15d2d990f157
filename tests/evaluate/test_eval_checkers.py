"""The checker: success only for a plan that satisfies the gold STL and every limit; each failure named."""

from dataclasses import replace

import pytest

from autotamp.evaluate.checkers import FAILURE_CLASSES, judge, judge_missing_plan
from autotamp.evaluate.dataset import SUITES, generate_cases
from autotamp.evaluate.interface import planner_with
from autotamp.methods import loop_attempt
from autotamp.planner import PlanResult
from autotamp.trajectory import Plan, Trajectory
from autotamp.translate.loop import LoopResult


@pytest.fixture(scope="module")
def case():
    """HouseWorld1: kitchen then bedroom, never the living room."""
    return generate_cases(SUITES[:1])[0]


@pytest.fixture(scope="module")
def gold_plan(case):
    result = planner_with(20.0)(case.world(), case.gold)
    assert result.ok
    return result.plan


def _scaled(plan, factor):
    (t,) = plan.trajectories
    return Plan((Trajectory(t.agent, tuple(x * factor for x in t.times), t.points),))


def test_the_gold_plan_succeeds(case, gold_plan):
    verdict = judge(case, gold_plan)
    assert verdict.success and verdict.failure is None and verdict.robustness > 0


def test_a_plan_for_another_task_is_a_semantic_failure(case):
    start, goal = case.starts[0], case.goals[0]
    # straight to the goal: never visits the kitchen
    verdict = judge(case, Plan((Trajectory("robot", (0.0, 10.0), (start, goal)),)))
    assert not verdict.success and verdict.failure == "semantic"


def test_too_fast_is_a_speed_failure(case, gold_plan):
    verdict = judge(case, _scaled(gold_plan, 0.5))
    assert verdict.failure == "speed" and "vmax" in verdict.detail


def test_too_slow_for_the_hard_limit_is_a_time_limit_failure(case, gold_plan):
    limited = replace(case, time_limit=gold_plan.end_time * 1.1)
    assert judge(limited, gold_plan).success
    verdict = judge(limited, _scaled(gold_plan, 2.0))
    assert verdict.failure == "time_limit"


def test_crossing_a_wall_is_a_collision(case, gold_plan):
    (t,) = gold_plan.trajectories
    # a detour through the right wall (x = 1.5) between the last two waypoints
    outside = (1.6, t.points[-1][1])
    times = (*t.times, t.times[-1] + 10, t.times[-1] + 20)
    points = (*t.points, outside, t.points[-1])
    verdict = judge(case, Plan((Trajectory("robot", times, points),)))
    assert verdict.failure == "collision"


def test_two_robots_too_close_collide():
    wall = next(c for c in generate_cases(SUITES[5:6]) if c.task_id == "wall-02")
    agents = wall.world().agents
    # every robot stays put except a1, which drives into a2
    paths = [Trajectory(a.name, (0.0,), (a.start,)) for a in agents]
    paths[0] = Trajectory(
        agents[0].name, (0.0, 4.0), (agents[0].start, agents[1].start)
    )
    verdict = judge(wall, Plan(tuple(paths)))
    assert verdict.failure == "collision"


def test_missing_plans_keep_the_class_the_method_gave():
    for failure in FAILURE_CLASSES:
        verdict = judge_missing_plan(failure, "why")
        assert (
            not verdict.success
            and verdict.failure == failure
            and verdict.detail == "why"
        )


@pytest.mark.parametrize(
    ("outcome", "status", "failure"),
    [
        ("syntax_error", None, "syntax"),
        ("translation_error", None, "syntax"),
        ("infeasible", "infeasible", "infeasible"),
        ("planner_failure", "timeout", "planner_timeout"),
        ("planner_failure", "error", "planner_error"),
        ("llm_error", None, "llm_error"),
    ],
)
def test_each_way_the_loop_stops_without_a_plan_has_its_class(outcome, status, failure):
    plan_result = (
        None if status is None else PlanResult(status, "why", "houseworld", "true")
    )
    attempt = loop_attempt(LoopResult(outcome, "why", None, None, plan_result, ()))
    assert attempt.plan is None and attempt.failure == failure
