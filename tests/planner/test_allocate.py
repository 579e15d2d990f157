"""The guessed allocation of team tasks: who gets what, and what it does to the model."""

from __future__ import annotations

import numpy as np

from autotamp.planner import SolveOptions, plan
from autotamp.planner.build import EncodingSettings, PlanModel
from autotamp.planner.prepare import conjuncts, prepare
from autotamp.stl.parser import parse

from conftest import wall_world

TEAM = "any(F[0,5] enter(g1)) & any(F[0,5] enter(g4)) & any(F[0,5] enter(g2))"


def _model(spec: str) -> PlanModel:
    world = wall_world()
    parts = [prepare(part, world) for part in conjuncts(parse(spec))]
    return PlanModel(world, parts, EncodingSettings(segments=4))


def test_each_team_task_is_an_allocation_over_every_agent():
    model = _model(TEAM)
    allocations = model.encoder.allocations
    assert len(allocations) == 3
    assert all(a.agents == ("a1", "a2", "a3", "a4") for a in allocations)
    assert not _model("all(F[0,5] enter(g1))").encoder.allocations


def test_the_guess_gives_each_goal_to_the_agent_that_gets_there_first():
    model = _model(TEAM)
    from autotamp.planner.allocate import greedy_choice

    choice = greedy_choice(model.scenario, model.encoder.allocations)
    picked = [a.agents[k] for a, k in zip(model.encoder.allocations, choice)]
    # Agents start below g1..g4 (x = 2, 4, 6, 8), goals are at x = 2, 4, 6, 8: nearest first.
    assert picked == ["a1", "a4", "a2"]


def test_pins_make_exactly_the_chosen_branch_active():
    model = _model(TEAM)
    pins = model.allocation_pins()
    milp = model.model(pins=pins)
    x = np.zeros(milp.num_cols)
    for column, value in pins.items():
        assert milp.col_lower[column] == milp.col_upper[column] == value
        x[column] = value
    for allocation in model.encoder.allocations:
        assert sorted(branch.value(x) for branch in allocation.branches) == [0.0, 0.0, 0.0, 1.0]


def test_a_plan_with_a_guessed_allocation_is_verified_and_never_called_optimal():
    # A part about two agents at once: they cannot be planned apart, the joint model plans the guess.
    spec = f"{TEAM} & F[0,5] (!enter(g1, a3) & !enter(g4, a2))"
    # The MILP's guess (with the discrete first plan on, robot a1 would make every visit alone).
    result = plan(wall_world(), spec, SolveOptions(first_plan=True, segments=6, time_limit=30, diagnose=False, discrete=False))
    assert result.ok and result.verified
    assert result.status == "feasible"
    assert "guessed allocation" in result.message
