"""Plan verification: one test per violation kind, exact on the continuous path, and a clean plan."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from itertools import pairwise

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autotamp.stl.ast import Always, And, Enter, Eventually, Interval, NotEnter
from autotamp.trajectory import Plan, Trajectory
from autotamp.verify import CONTACT_TOL, verify_plan
from autotamp.world.geometry import Polytope
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

# Half-size 0.2, bloat 0.1: the pillar's no-go zone for a centre is [3.7, 6.3]^2, and two robots
# need 0.6 between centres on some axis (both boxes, each grown by the bloat).
WORLD = Scenario(
    name="yard",
    workspace=Polytope.box([0, 0], [10, 10]),
    regions=(
        Region("pillar", Polytope.box([4, 4], [6, 6]), colour="grey", obstacle=True),
        Region("dock", Polytope.box([8, 8], [10, 10]), colour="green"),
    ),
    agents=(Agent("a1", (1.0, 1.0), (0.2, 0.2), vmax=2.0), Agent("a2", (9.0, 1.0), (0.2, 0.2), vmax=2.0)),
    horizon=20,
    settings=PlannerSettings(bloat=0.1, speed_norm="l1"),
    time_limit=20,
)
PARKED = Trajectory.from_waypoints("a2", [(0, 9, 1)])


def plan(*a1_waypoints: tuple[float, ...], a2: Trajectory = PARKED) -> Plan:
    return Plan((Trajectory.from_waypoints("a1", a1_waypoints), a2))


def kinds(result) -> set[str]:
    return {v.kind for v in result.violations}


DOCK_SPEC = And((Eventually(Interval(0, 20), Enter("dock", "a1")), Always(Interval(0, 20), NotEnter("dock", "a2"))))
CLEAN = plan((0, 1, 1), (4, 1, 7), (10, 9, 9))


def test_a_clean_plan_has_no_violations():
    result = verify_plan(CLEAN, WORLD, DOCK_SPEC)
    assert result.ok and result.violations == () and result.summary() == "ok"
    assert result.robustness == pytest.approx(0.8)  # a1 ends 0.8 inside the shrunk dock
    assert verify_plan(CLEAN, WORLD).robustness is None


def test_spec_violation_names_the_failing_conjunct():
    result = verify_plan(plan((0, 1, 1), (4, 1, 7)), WORLD, DOCK_SPEC)
    assert kinds(result) == {"spec"} and not result.ok
    (violation,) = result.violations
    assert violation.message.startswith("spec conjunct F[0,20] enter(dock, a1) is not satisfied: robustness -")
    assert result.robustness < 0


def test_robustness_exactly_zero_is_a_violation():
    # a1 ends with its box flush against the dock's shrunk boundary: enter(dock) has robustness 0.
    result = verify_plan(
        plan((0, 1, 1), (4, 1, 7), (10, 8.2, 8.2)), WORLD, Eventually(Interval(0, 20), Enter("dock", "a1"))
    )
    assert result.robustness == 0.0
    assert kinds(result) == {"spec"}


def test_speed_in_the_scenario_norm():
    fast_diagonal = plan((0, 1, 1), (1, 2.2, 2.2))  # l1 speed 2.4, l2 speed 1.7
    result = verify_plan(fast_diagonal, WORLD)
    assert kinds(result) == {"speed"}
    assert result.violations[0].message == "agent a1 moves at 2.4 (l1) between t=0 and t=1, above its vmax 2"
    l2 = dataclasses.replace(WORLD, settings=PlannerSettings(bloat=0.1, speed_norm="l2"))
    assert verify_plan(fast_diagonal, l2).ok
    assert verify_plan(plan((0, 1, 1), (1, 2 + 1e-7, 2)), WORLD).ok  # within the relative tolerance 1e-6


def test_obstacle_crossed_between_waypoints():
    # Along y = 5 from x = 1 to x = 9 over t in [4, 9]: no waypoint is near the pillar.
    result = verify_plan(plan((0, 1, 1), (4, 1, 5), (9, 9, 5), (13, 9, 9)), WORLD)
    assert kinds(result) == {"obstacle"}
    (violation,) = result.violations
    assert violation.agent == "a1"
    assert violation.time == pytest.approx(4 + 2.7 * 5 / 8)  # centre reaches x = 3.7
    assert "grey pillar from t=5.688 to t=7.312" in violation.message
    assert "reaches 1.3 into it" in violation.message


def test_touching_an_obstacle_within_the_tolerance_is_allowed():
    def skim(y: float) -> Plan:
        return plan((0, 1, 1), (4, 1, y), (9, 9, y), (13, 9, 9))

    assert verify_plan(skim(6.3 - CONTACT_TOL / 2), WORLD).ok
    assert kinds(verify_plan(skim(6.3 - 10 * CONTACT_TOL), WORLD)) == {"obstacle"}


def test_collision_between_waypoints():
    # Head-on along y = 1: |x1 - x2| = |8 - 2t| drops below 0.6 for t in (3.7, 4.3).
    swap = plan((0, 1, 1), (8, 9, 1), a2=Trajectory.from_waypoints("a2", [(0, 9, 1), (8, 1, 1)]))
    result = verify_plan(swap, WORLD)
    assert kinds(result) == {"collision"}
    (violation,) = result.violations
    assert violation.time == pytest.approx(3.7)
    assert "agents a1 and a2 come too close from t=3.7 to t=4.3" in violation.message
    side_by_side = plan((0, 1, 1), (8, 9, 1), a2=Trajectory.from_waypoints("a2", [(0, 9, 1.6), (8, 1, 1.6)]))
    assert kinds(verify_plan(side_by_side, WORLD)) == {"start"}  # 0.6 apart in y: touching is allowed
    closer = plan((0, 1, 1), (8, 9, 1), a2=Trajectory.from_waypoints("a2", [(0, 9, 1.55), (8, 1, 1.55)]))
    assert "collision" in kinds(verify_plan(closer, WORLD))  # 0.55 apart: the grown boxes overlap


def test_workspace_counts_the_whole_box():
    result = verify_plan(plan((0, 1, 1), (5, 1, 9.9)), WORLD)  # the centre stays inside, the box does not
    assert kinds(result) == {"workspace"}
    assert result.violations[0].time == pytest.approx(5 * 8.8 / 8.9)
    assert "from t=4.944 on (by up to 0.1)" in result.violations[0].message


def test_start_time_and_position():
    late = verify_plan(plan((0.5, 1, 1), (4, 1, 7)), WORLD)
    elsewhere = verify_plan(plan((0, 1.5, 1), (4, 1, 7)), WORLD)
    assert kinds(late) == {"start"} and "first waypoint is at t=0.5, not at t=0" in late.violations[0].message
    assert kinds(elsewhere) == {"start"}
    assert elsewhere.violations[0].message == "agent a1 starts at (1.5, 1), not at its start (1, 1)"


def test_goal_is_the_last_waypoint():
    with_goal = dataclasses.replace(
        WORLD, agents=(dataclasses.replace(WORLD.agents[0], goal=(9.0, 9.0)), WORLD.agents[1])
    )
    assert verify_plan(CLEAN, with_goal).ok
    result = verify_plan(plan((0, 1, 1), (4, 1, 7)), with_goal)
    assert kinds(result) == {"goal"}
    assert result.violations[0].message == "agent a1 ends at (1, 7), not at its goal (9, 9)"


def test_time_limit_counts_the_last_motion():
    slow = verify_plan(plan((0, 1, 1), (25, 1, 7)), WORLD)
    assert kinds(slow) == {"time_limit"}
    assert slow.violations[0].message == "agent a1 finishes at t=25, after the time limit 20"
    assert verify_plan(plan((0, 1, 1), (10, 1, 7), (30, 1, 7)), WORLD).ok  # resting after t=10 is not moving
    assert verify_plan(plan((0, 1, 1), (10, 1, 7), (30, 1, 7 + 1e-9)), WORLD).ok  # nor is solver noise


def test_plan_must_cover_every_agent_of_the_scenario():
    result = verify_plan(Plan((Trajectory.from_waypoints("a1", [(0, 1, 1)]),)), WORLD, DOCK_SPEC)
    assert kinds(result) == {"plan"} and result.robustness is None
    assert result.violations[0].message == "the plan has no trajectory for agent a2; it has: a1"
    stranger = Plan((*CLEAN.trajectories, Trajectory.from_waypoints("a3", [(0, 5, 5)])))
    assert "a3, which is not an agent of yard" in verify_plan(stranger, WORLD).violations[0].message


def test_every_problem_is_reported_together():
    result = verify_plan(plan((1, 2, 2), (2, 5, 5), (30, 5, 9.95)), WORLD, DOCK_SPEC)
    assert kinds(result) == {"start", "speed", "obstacle", "workspace", "time_limit", "spec"}
    assert len(result.of_kind("start")) == 2


# -- against dense sampling -----------------------------------------------------------------------

coordinates = st.tuples(st.floats(0.5, 9.5), st.floats(0.5, 9.5))


@st.composite
def wanderings(draw: st.DrawFn, agent: str, start: tuple[float, float]) -> Trajectory:
    """Slow random paths from the agent's start (no speed violations), waypoints 1-3 s apart."""
    points = [start, *draw(st.lists(coordinates, min_size=1, max_size=4))]
    times = [0.0]
    for p, q in pairwise(points):
        times.append(times[-1] + max(1.0, (abs(q[0] - p[0]) + abs(q[1] - p[1])) / 2) + draw(st.floats(0, 2)))
    return Trajectory(agent, tuple(times), tuple(points))


def hit_measures(plan_: Plan) -> dict[tuple[str, str], Callable[[np.ndarray], np.ndarray]]:
    """Per check, a function of time that exceeds CONTACT_TOL exactly when the check is violated."""
    pillar = WORLD.region("pillar").shape.grown(WORLD.agents[0].extent, WORLD.bloat)
    a1, a2 = plan_["a1"].position, plan_["a2"].position
    return {
        ("obstacle", "a1"): lambda t: np.asarray(pillar.depth(a1(t))),
        ("obstacle", "a2"): lambda t: np.asarray(pillar.depth(a2(t))),
        ("collision", "a1"): lambda t: np.min(0.6 - np.abs(a1(t) - a2(t)), axis=-1),  # < 0.6 apart on every axis
    }


@settings(max_examples=60, deadline=None)
@given(wanderings("a1", (1.0, 1.0)), wanderings("a2", (9.0, 1.0)))
def test_obstacle_and_collision_reports_match_dense_sampling(path1, path2):
    plan_ = Plan((path1, path2))
    result = verify_plan(plan_, WORLD)
    times = np.linspace(0, plan_.end_time + 1, 2001)
    for (kind, agent), measure in hit_measures(plan_).items():
        reported = [v for v in result.of_kind(kind) if v.agent == agent]
        hits = times[measure(times) > CONTACT_TOL + 1e-9]
        if hits.size:  # every sampled hit is reported, no later than it happens
            assert reported and min(v.time for v in reported) <= hits[0] + 1e-9, (kind, agent)
        for violation in reported:  # each report starts exactly where the hit begins
            assert violation.time == 0 or measure(np.array(violation.time)) == pytest.approx(CONTACT_TOL, abs=1e-9)
