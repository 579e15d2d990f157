"""Preparing a formula binds its agents and pushes negation down, never weakening it."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from autotamp.planner.prepare import SpecError, prepare, prepare_parts
from autotamp.stl.ast import Always, And, Enter, Eventually, Interval, Not, NotEnter, Or, Until, conjunction
from autotamp.stl.monitor import robustness
from autotamp.stl.parser import parse
from autotamp.trajectory import Plan, Trajectory

from conftest import house_world, wall_world
from strategies import formulas, intervals, team_formulas

HOUSE = house_world()
WALL = wall_world(agents=2)
ROOMS = ("kitchen", "bedroom", "living_room")
GOALS = ("g1", "g2", "g3")


def test_single_agent_atoms_get_the_agent_and_the_scenario_spelling():
    assert prepare(parse("F[0,5] enter(KITCHEN)"), HOUSE) == Eventually(Interval(0, 5), Enter("kitchen", "robot"))


def test_team_tasks_become_choices_over_the_agents():
    prepared = prepare(parse("any(F[0,5] enter(g1))"), WALL)
    assert prepared == Or((Eventually(Interval(0, 5), Enter("g1", "a1")), Eventually(Interval(0, 5), Enter("g1", "a2"))))


def test_negated_until_becomes_a_positive_formula():
    prepared = prepare(parse("!(not_enter(bedroom) U[0,10] enter(kitchen))"), HOUSE)
    assert not any(isinstance(n, Not) and isinstance(n.child, Until) for n in prepared.walk())


def test_inf_becomes_the_horizon():
    prepared = prepare(parse("G not_enter(kitchen)"), HOUSE)
    assert prepared == Always(Interval(0, 50), NotEnter("kitchen", "robot"))


@pytest.mark.parametrize(
    "spec, problem",
    [
        ("F enter(garage)", "unknown region 'garage'"),
        ("F enter(g1)", "names no agent"),
        ("F enter(g1, a9)", "unknown agent 'a9'"),
        ("any(any(enter(g1)))", "quantify over agents once"),
    ],
)
def test_specs_that_cannot_be_planned_say_what_to_change(spec, problem):
    scenario = HOUSE if "garage" in spec else WALL
    with pytest.raises(SpecError, match=problem):
        prepare(parse(spec) if "garage" not in spec else parse(spec), scenario)


def random_plans(scenario, horizon: float = 12.0):
    """Plans of random waypoints inside the workspace (speed is irrelevant to the monitor)."""
    lo, hi = scenario.workspace.lower, scenario.workspace.upper

    def build(seed: int) -> Plan:
        rng = np.random.default_rng(seed)
        trajectories = []
        for agent in scenario.agents:
            n = int(rng.integers(2, 6))
            times = np.concatenate([[0.0], np.sort(rng.uniform(0.1, horizon, n - 1))])
            times = np.unique(np.round(times, 3))
            points = rng.uniform(lo, hi, (times.size, scenario.dim))
            points[0] = agent.start
            trajectories.append(Trajectory(agent.name, tuple(times), tuple(map(tuple, points))))
        return Plan(tuple(trajectories))

    return st.integers(0, 2**31 - 1).map(build)


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(formulas(ROOMS, max_leaves=6, max_bound=8.0), random_plans(HOUSE))
def test_prepared_formula_is_never_more_robust_than_the_original(formula, plan_):
    assert robustness(prepare(formula, HOUSE), plan_, HOUSE) <= robustness(formula, plan_, HOUSE) + 1e-9


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(team_formulas(GOALS, max_leaves=5, max_bound=4.0), random_plans(WALL, horizon=4.0))
def test_prepared_team_formula_is_never_more_robust_than_the_original(formula, plan_):
    assert robustness(prepare(formula, WALL), plan_, WALL) <= robustness(formula, plan_, WALL) + 1e-9


def test_conjuncts_another_one_implies_are_left_out():
    spec = parse(" & ".join(f"F[0,{k}] enter(kitchen)" for k in range(1, 200)) + " & G[0,5] not_enter(bedroom)")
    parts = prepare_parts(spec, HOUSE)
    assert [str(part) for part, _ in parts] == ["F[0,1] enter(kitchen)", "G[0,5] not_enter(bedroom)"]
    assert parts[0][1] == prepare(parts[0][0], HOUSE)


def same_shape_conjunctions():
    """Conjunctions of one temporal operator over one child with several windows, and more."""
    kind = st.sampled_from((Eventually, Always))
    child = formulas(ROOMS, max_leaves=3, max_bound=4.0)
    chain = st.builds(lambda k, ws, p: [k(w, p) for w in ws], kind, st.lists(intervals(4.0), min_size=2, max_size=4), child)
    return st.builds(lambda parts, more: And((*parts, *more)), chain, st.lists(child, max_size=2))


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(same_shape_conjunctions(), random_plans(HOUSE))
def test_leaving_implied_conjuncts_out_keeps_the_robustness(formula, plan_):
    every = conjunction(*(prepare(part, HOUSE) for part in formula.args))
    kept = conjunction(*(ready for _, ready in prepare_parts(formula, HOUSE)))
    assert robustness(kept, plan_, HOUSE) == pytest.approx(robustness(every, plan_, HOUSE), abs=1e-9)
