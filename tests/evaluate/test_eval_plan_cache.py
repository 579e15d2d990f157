"""The run's plan cache: an identical problem is planned once and answered the same way."""

from __future__ import annotations

import autotamp.evaluate.plan_cache as plan_cache
from autotamp.evaluate.plan_cache import CachedPlanner
from autotamp.planner import SolveOptions, plan
from autotamp.world.files import load_scenario

SPEC = "F[0,inf] (enter(kitchen) & F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room)"
SAME_SPEC = "F[0, inf] (enter(kitchen) and F[0,inf] enter(bedroom)) & G[0,inf] not_enter(living_room) "
OPTIONS = SolveOptions(time_limit=20, first_plan=True)


def _counting(monkeypatch) -> list[str]:
    calls: list[str] = []

    def counted(world, spec, options):
        calls.append(str(spec))
        return plan(world, spec, options)

    monkeypatch.setattr(plan_cache, "plan", counted)
    return calls


def test_the_same_problem_is_planned_once_and_answered_alike(tmp_path, monkeypatch):
    calls = _counting(monkeypatch)
    planner = CachedPlanner(tmp_path, OPTIONS)
    house = load_scenario("houseworld")
    first = planner(house, SPEC)
    again = CachedPlanner(tmp_path, OPTIONS)(house, SAME_SPEC)  # another worker, another spelling
    assert len(calls) == 1
    assert first.ok and again.ok
    assert again.status == first.status and again.message == first.message and again.spec == first.spec
    assert [t.waypoints() for t in again.plan] == [t.waypoints() for t in first.plan]


def test_another_world_spec_or_option_is_another_problem(tmp_path, monkeypatch):
    calls = _counting(monkeypatch)
    house = load_scenario("houseworld")
    CachedPlanner(tmp_path, OPTIONS)(house, SPEC)
    CachedPlanner(tmp_path, OPTIONS)(house, "F[0,inf] enter(bedroom)")
    CachedPlanner(tmp_path, SolveOptions(time_limit=10, first_plan=True))(house, SPEC)
    CachedPlanner(tmp_path, OPTIONS)(load_scenario("houseworld2"), SPEC)
    assert len(calls) == 4


def test_the_diagnosis_of_an_infeasible_spec_survives_the_cache(tmp_path):
    spec = "F[0,inf] enter(kitchen) & G[0,inf] not_enter(kitchen)"
    options = SolveOptions(time_limit=20)
    first = CachedPlanner(tmp_path, options)(load_scenario("houseworld"), spec)
    again = CachedPlanner(tmp_path, options)(load_scenario("houseworld"), spec)
    assert first.status == again.status == "infeasible"
    assert first.diagnosis is not None and str(again.diagnosis) == str(first.diagnosis)


def test_a_damaged_entry_is_planned_again(tmp_path, monkeypatch):
    calls = _counting(monkeypatch)
    house = load_scenario("houseworld")
    CachedPlanner(tmp_path, OPTIONS)(house, SPEC)
    (entry,) = tmp_path.glob("*/*.json")
    entry.write_text('{"result": {"status": "optim', encoding="utf-8")
    assert CachedPlanner(tmp_path, OPTIONS)(house, SPEC).ok
    assert len(calls) == 2


def test_text_that_is_not_stl_goes_to_the_planner_uncached(tmp_path):
    result = CachedPlanner(tmp_path, OPTIONS)(load_scenario("houseworld"), "go to the kitchen")
    assert result.status == "error"
    assert not list(tmp_path.glob("*/*.json"))
