"""The result never lies, and plan.json round-trips."""

from __future__ import annotations

import json

import pytest

import autotamp.verify
from autotamp.planner import PlanFileError, SolveOptions, load_plan_json, plan
from autotamp.verify import Verification, Violation

from conftest import house_world

SPEC = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"


def test_a_plan_that_fails_verification_is_never_a_success(monkeypatch):
    def failing(plan_, scenario, spec=None):
        return Verification(-1.0, (Violation("speed", "agent robot moves too fast (planted)"),))

    monkeypatch.setattr(autotamp.verify, "verify_plan", failing)
    result = plan(house_world(), SPEC)
    assert result.status == "error"
    assert not result.verified and not result.ok
    assert "planted" in result.message


def test_plan_json_has_exactly_the_documented_fields():
    result = plan(house_world(), SPEC)
    data = result.to_json()
    assert set(data) == {"scenario", "spec", "status", "message", "agents", "robustness", "verified", "solver"}
    assert set(data["solver"]) == {"name", "time_s", "segments", "gap"}
    assert data["status"] == "optimal" and data["verified"] is True
    assert data["spec"] == SPEC
    waypoints = data["agents"][0]["waypoints"]
    assert waypoints[0] == [0.0, 1.3, -1.3] and all(len(w) == 3 for w in waypoints)
    json.dumps(data)  # plain JSON types only


def test_plan_json_round_trips(tmp_path):
    result = plan(house_world(), SPEC)
    path = tmp_path / "plan.json"
    result.save(path)
    again = load_plan_json(path)
    assert again.to_json() == result.to_json()
    assert load_plan_json(path.read_text()).plan == result.plan


def test_the_plan_file_autotamp_plan_writes_loads_with_its_reading():
    """``autotamp plan`` adds the instruction, its reading and the skipped words; ``verify`` reads past them."""
    result = plan(house_world(), SPEC)
    described = {**result.to_json(), "instruction": "visit the kitchen", "understood_as": "Visit the kitchen.",
                 "skipped": ["kindly"]}
    assert load_plan_json(described).to_json() == result.to_json()
    with pytest.raises(PlanFileError, match="skipped: must be a list of words"):
        load_plan_json({**described, "skipped": "kindly"})


def test_an_infeasible_result_serialises_without_agents():
    result = plan(house_world(), "F[0,0.1] enter(kitchen)", SolveOptions(max_segments=4, diagnose=False))
    data = result.to_json()
    assert data["agents"] == [] and data["robustness"] is None and data["verified"] is False
    assert load_plan_json(data).status == "infeasible"


@pytest.mark.parametrize(
    "text, problem",
    [
        ("{not json", "not valid JSON"),
        ('{"status": "optimal"}', "lacks the field"),
        ('{"status": "great", "scenario": "x", "spec": "true", "agents": []}', "not one of"),
        ('{"status": "optimal", "scenario": "x", "spec": "true", "agents": [{"name": "r", "waypoints": [[1, 0, 0], [0, 1, 1]]}]}', "increase"),
    ],
)
def test_bad_plan_files_get_one_line_errors(text, problem):
    with pytest.raises(PlanFileError, match=problem):
        load_plan_json(text)


def test_missing_plan_file_says_where_to_get_one(tmp_path):
    with pytest.raises(PlanFileError, match="autotamp solve --out"):
        load_plan_json(tmp_path / "nope.json")


def test_unknown_region_is_a_clear_error():
    result = plan(house_world(), "F enter(garage)")
    assert result.status == "error" and "garage" in result.message and "kitchen" in result.message


def test_a_start_inside_an_obstacle_is_a_clear_error():
    result = plan(house_world(start=(-1.48, 0.0)), "true")
    assert result.status == "error" and "start" in result.message and "move it" in result.message
