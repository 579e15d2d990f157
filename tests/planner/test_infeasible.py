"""Infeasible specs come back infeasible, quickly, with a diagnosis naming the conflicting parts."""

from __future__ import annotations

from dataclasses import replace

from autotamp.planner import SolveOptions, plan

from conftest import house_world

QUICK = SolveOptions(time_limit=20, max_segments=8, diagnosis_time_limit=20)


def test_reaching_a_room_in_a_tenth_of_a_second_is_the_speed_limit():
    result = plan(house_world(), "F[0,0.1] enter(kitchen)", QUICK)
    assert result.status == "infeasible"
    assert result.plan is None and not result.verified
    assert result.diagnosis is not None
    assert result.diagnosis.conflict == ("F[0,0.1] enter(kitchen)",)
    assert "speed limit" in result.diagnosis.limits
    assert "speed limit" in result.message


def test_enter_and_never_enter_the_same_room_names_both_parts():
    spec = "F[0,50] enter(kitchen) & F[0,50] enter(bedroom) & G[0,50] not_enter(kitchen)"
    result = plan(house_world(), spec, QUICK)
    assert result.status == "infeasible"
    assert set(result.diagnosis.conflict) == {"F[0,50] enter(kitchen)", "G[0,50] not_enter(kitchen)"}
    assert "F[0,50] enter(bedroom)" not in result.message


def test_a_hard_time_limit_is_named_when_it_is_the_cause():
    scenario = house_world(time_limit=2.0)
    result = plan(scenario, "F[0,50] enter(kitchen)", QUICK)
    assert result.status == "infeasible"
    assert "time limit" in result.diagnosis.limits


def test_a_scenario_without_any_plan_says_so():
    scenario = house_world(goal=(1.3, 1.3), time_limit=0.5)  # the goal is 2.6 away at speed 1
    result = plan(scenario, "true", QUICK)
    assert result.status == "infeasible"
    assert result.diagnosis.conflict == ()
    assert "whatever the spec" in result.message


def test_diagnosis_can_be_switched_off():
    result = plan(house_world(), "F[0,0.1] enter(kitchen)", replace(QUICK, diagnose=False))
    assert result.status == "infeasible" and result.diagnosis is None


def test_implied_deadlines_leave_the_one_that_conflicts():
    # The kitchen is at least 2.1 s from the start; F[0,1] implies every later deadline.
    spec = " & ".join(f"F[0,{k}] enter(kitchen)" for k in range(1, 200))
    result = plan(house_world(), spec, QUICK)
    assert result.status == "infeasible"
    assert result.diagnosis.conflict == ("F[0,1] enter(kitchen)",)
    assert "may not be minimal" not in result.message
