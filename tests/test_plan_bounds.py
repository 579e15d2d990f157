"""The bounds on a plan hold in one place: ``verify_plan`` on a hand-built plan and the plan-file loader.

A plan too large to check (too many trajectories or waypoints, times or coordinates past
+-MAGNITUDE) is one ``plan`` violation from :func:`verify_plan`, before anything walks it (no
overflow, no minutes of work), and the same plan as a file is a one-line ``PlanFileError``.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path
from typing import Any

import pytest

from autotamp.planner import PlanFileError, load_plan_json
from autotamp.stl.ast import Enter, Eventually, Interval
from autotamp.trajectory import Plan, Trajectory
from autotamp.verify import MAGNITUDE, MAX_AGENTS, MAX_WAYPOINTS, verify_plan
from autotamp.world.files import load_scenario

HOUSE = load_scenario("houseworld")
SPEC = Eventually(Interval(0, 50), Enter("kitchen"))
START = HOUSE.agents[0].start


def _line(agent: str, count: int, far: float = 1.0) -> Trajectory:
    """``count`` waypoints from the robot's start, one second apart, the last at ``far`` times the start."""
    rows = [(float(k), START[0], START[1]) for k in range(count - 1)]
    return Trajectory.from_waypoints(agent, [*rows, (float(count), START[0] * far, START[1] * far)])


def _only_violation(plan: Plan) -> str:
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # an overflow warning would be a failure too
        verdict = verify_plan(plan, HOUSE, SPEC)
    assert not verdict.ok and verdict.robustness is None
    (violation,) = verdict.violations
    assert violation.kind == "plan" and "\n" not in violation.message
    return violation.message


@pytest.mark.parametrize("far", [1e300, -1e300, MAGNITUDE * 10])
def test_a_hand_built_plan_far_out_is_one_plan_violation(far: float) -> None:
    message = _only_violation(Plan((_line("robot", 3, far),)))
    assert "beyond +-1e+12" in message and "robot" in message


def test_a_hand_built_plan_with_too_many_waypoints_is_one_plan_violation() -> None:
    message = _only_violation(Plan((_line("robot", MAX_WAYPOINTS + 1),)))
    assert f"{MAX_WAYPOINTS + 1} waypoints, more than {MAX_WAYPOINTS}" in message


def test_a_hand_built_plan_with_too_many_agents_is_one_plan_violation() -> None:
    crowd = Plan(tuple(Trajectory.from_waypoints(f"r{k}", [(0, 0, 0)]) for k in range(MAX_AGENTS + 1)))
    message = _only_violation(crowd)
    assert f"{MAX_AGENTS + 1} trajectories, more than {MAX_AGENTS}" in message


def test_a_plan_inside_the_bounds_is_checked_as_before() -> None:
    verdict = verify_plan(Plan((_line("robot", 3),)), HOUSE, SPEC)
    assert verdict.of_kind("spec") and not verdict.of_kind("plan")


def _plan_file(agents: list[dict[str, Any]]) -> dict[str, Any]:
    return {"scenario": "houseworld", "spec": "F[0,50] enter(kitchen)", "status": "feasible", "agents": agents}


@pytest.mark.parametrize(
    "agents, problem",
    [
        ([{"name": f"r{k}", "waypoints": [[0, 0, 0]]} for k in range(MAX_AGENTS + 1)],
         f"agents: has {MAX_AGENTS + 1} entries, more than {MAX_AGENTS}"),
        ([{"name": "robot", "waypoints": [[k, 0, 0] for k in range(MAX_WAYPOINTS + 1)]}],
         f"agents[0].waypoints: has {MAX_WAYPOINTS + 1} entries, more than {MAX_WAYPOINTS}"),
        ([{"name": "robot", "waypoints": [[0, 0, 0], [1, 1e300, 0]]}],
         "agents[0].waypoints[1][1]: 1e+300 is out of range"),
    ],
)
def test_the_plan_file_loader_applies_the_same_bounds(tmp_path: Path, agents: list[dict[str, Any]],
                                                      problem: str) -> None:
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(_plan_file(agents)))
    with pytest.raises(PlanFileError) as error:
        load_plan_json(path)
    message = str(error.value)
    assert message.startswith(f"{path}: {problem}") and "autotamp solve --out" in message and "\n" not in message


@pytest.mark.parametrize(
    "data, problem",
    [
        ({"status": "optimal"}, "plan file: lacks the field 'agents'"),
        (_plan_file([{"name": "robot", "waypoints": [[0, 0]]}]),
         "agents[0].waypoints[0]: must be [t, x, y] or [t, x, y, z]"),
        (_plan_file([{"name": "", "waypoints": [[0, 0, 0]]}]), "agents[0].name: must not be empty"),
        ({**_plan_file([]), "status": "error", "solver": {"segments": 2.5}},
         "solver.segments: must be a whole number, got 2.5"),
        ({**_plan_file([]), "status": "error", "understood_as": 3}, "understood_as: must be a string, got 3"),
    ],
)
def test_plan_file_fields_are_checked_with_the_shared_helpers(data: dict[str, Any], problem: str) -> None:
    with pytest.raises(PlanFileError) as error:
        load_plan_json(data)
    assert problem in str(error.value) and "autotamp solve --out" in str(error.value)


@pytest.mark.parametrize(
    "content, problem",
    [
        (b"\xff\xfe{}", "not UTF-8 text"),
        (b"[" * 100_000, "not valid JSON (nested too deeply)"),
        (b'{"a": ', "not valid JSON (Expecting value at line 1, column 7)"),
        (b"[1, 2]", "must be a JSON object (a plan file), got a list of 2"),
    ],
)
def test_a_broken_plan_file_is_a_one_line_error(tmp_path: Path, content: bytes, problem: str) -> None:
    path = tmp_path / "plan.json"
    path.write_bytes(content)
    with pytest.raises(PlanFileError) as error:
        load_plan_json(path)
    assert str(error.value).startswith(f"{path}: {problem}") and "\n" not in str(error.value)
