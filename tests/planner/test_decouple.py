"""Planning agents one at a time: who gets which part of the spec, and plans that end up clear."""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from autotamp.planner import SolveOptions, plan
from autotamp.planner.backends import SolverOptions, backend
from autotamp.planner.build import EncodingSettings, PlanModel
from autotamp.planner.collisions import conflicts, separation
from autotamp.planner.decouple import plan_apart, shares
from autotamp.planner.budget import Budget
from autotamp.planner.rounds import solve_model
from autotamp.planner.prepare import conjuncts, prepare
from autotamp.stl.parser import parse
from autotamp.stl.printer import to_text
from autotamp.world.model import Agent, PlannerSettings, Region, Scenario

from conftest import box, wall_world
from test_clearance import swap

FIRST = SolveOptions(first_plan=True, time_limit=30, diagnose=False)


def _shares(world: Scenario, spec: str) -> dict[str, list[str]] | None:
    found = shares(world, [prepare(part, world) for part in conjuncts(parse(spec))])
    return None if found is None else {name: [to_text(part) for part in parts] for name, parts in found.items()}


def test_team_tasks_go_to_the_guessed_agents_and_the_rest_to_their_own():
    got = _shares(wall_world(), "any(F[0,5] enter(g1)) & any(F[0,5] enter(g4)) & F[0,5] enter(g3, a2)")
    assert got == {"a1": ["F[0,5] enter(g1, a1)"], "a2": ["F[0,5] enter(g3, a2)"], "a3": [], "a4": ["F[0,5] enter(g4, a4)"]}


def test_a_part_that_ties_agents_together_cannot_be_shared_out():
    assert _shares(wall_world(), "any(F[0,5] enter(g1)) & F[0,5] (enter(g2, a1) & enter(g2, a2))") is None


def test_an_agent_that_must_hold_a_goal_is_not_given_a_second_one():
    world = wall_world(agents=2)
    far = replace(world.agents[1], start=(9.5, 0.5))
    world = replace(world, agents=(world.agents[0], far))
    # a1 is nearest to both goals; held for 5 s, the second one goes to a2 instead.
    assert _shares(world, "any(F[0,5] enter(g1)) & any(F[0,5] enter(g2))") == {
        "a1": ["F[0,5] enter(g1, a1)", "F[0,5] enter(g2, a1)"], "a2": [],
    }
    assert _shares(world, "any(F[0,5] G[0,5] enter(g1)) & any(F[0,5] G[0,5] enter(g2))") == {
        "a1": ["F[0,5] G[0,5] enter(g1, a1)"], "a2": ["F[0,5] G[0,5] enter(g2, a2)"],
    }


def test_agents_whose_own_plans_collide_are_made_clear_one_at_a_time():
    world = swap()
    alone = [plan(replace(world, agents=(agent,)), "true", FIRST).plan.trajectories[0] for agent in world.agents]
    paths = [(np.asarray(t.times), np.asarray(t.points)) for t in alone]
    assert conflicts(*paths, separation(*world.agents, world.bloat))  # head on: their own plans collide
    result = plan(world, "true", FIRST)
    assert result.ok and result.verified, result.message
    assert result.status == "feasible"
    assert "one at a time" in result.message


def blocker() -> Scenario:
    """a1 must park in a small pad on a2's straight way within 1 s; a2 is slow and finishes late."""
    regions = (Region("pad", box(2.8, 3.2, 1.8, 2.2), "green", "pad"),)
    agents = (
        Agent("a1", (1.2, 2.0), (0.1, 0.1), vmax=2.0),
        Agent("a2", (0.3, 2.0), (0.1, 0.1), vmax=1.0, goal=(5.7, 2.0)),
    )
    return Scenario("blocker", box(0, 6, 0, 4), regions, agents, horizon=12.0, settings=PlannerSettings(segments=5, bloat=0.1))


def test_an_agent_that_cannot_give_way_is_planned_first(caplog):
    with caplog.at_level(logging.DEBUG, logger="autotamp.planner.decouple"):
        result = plan(blocker(), "F[0,1] G[0,10] enter(pad, a1)", FIRST)
    assert result.ok and result.verified, result.message
    assert "one at a time" in result.message
    # The slow a2 finishes last and goes first; a1 cannot keep clear of it while parked, so the
    # next try puts a1 first and a2 goes round it.
    assert "a1 finds no plan clear of ['a2']" in caplog.text
    a2 = result.plan.trajectories[1]
    assert max(abs(y - 2.0) for _, y in a2.points) > 0.3


def test_a_full_search_keeps_the_plan_found_apart_until_it_finds_a_better_one():
    world = wall_world()
    spec = "any(F[0,5] G[0,5] enter(g1)) & any(F[0,5] G[0,5] enter(g2)) & any(F[0,5] G[0,5] enter(g3))"
    parts = [prepare(part, world) for part in conjuncts(parse(spec))]
    settings = EncodingSettings(segments=6)
    apart = plan_apart(world, parts, settings, backend("highs"), SolverOptions(time_limit=30), Budget(30))
    assert apart is not None
    seed = apart.model.waypoints(apart.x)
    model = PlanModel(world, parts, settings)
    # Far too little time for the joint model to find a plan of its own: the seed is the answer.
    rushed = solve_model(model, backend("highs"), SolverOptions(time_limit=0.05), Budget(0.05), seed=model.with_waypoints(seed))
    assert rushed.x is not None and rushed.status == "feasible"
    assert not model.clearance_conflicts(rushed.x)
    assert model.objective_value(rushed.x) <= apart.model.objective_value(apart.x) + 1e-6
