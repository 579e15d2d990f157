"""The discrete first plan: the spec fragment, the product-graph search, the waypoint LP, and soundness.

Whatever :func:`~autotamp.planner.route.discrete_plan` returns must pass the exact monitor with
the margin (the pipeline checks again, and falls back on the MILP when it does not), on random
small mazes and specs: doors used (shut until their key) and unused (shut throughout), stays
inside goals, orders and deadlines.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from autotamp.planner import SolveOptions, plan
from autotamp.planner.backends import SolverOptions, backend
from autotamp.planner.cells import decompose
from autotamp.planner.discrete import search
from autotamp.planner.fragment import Chain, Visit, share_of, task_of
from autotamp.planner.prepare import prepare_parts
from autotamp.planner.route import ENCODING, discrete_plan
from autotamp.stl.parser import parse
from autotamp.verify import verify_plan
from autotamp.world.files import load_scenario
from autotamp.world.maze import Maze, maze_scenario
from autotamp.world.model import Scenario

from conftest import house_world
from mazes import maze_tasks, maze_world, team_mazes
from strategies import formulas

MARGIN = 1e-3
HIGHS = backend("highs")
LP = SolverOptions(time_limit=10)


def _parts(world: Scenario, spec: str) -> tuple:
    return tuple(ready for _, ready in prepare_parts(parse(spec), world))


def _sound(world: Scenario, spec: str) -> bool:
    """Whether a discrete plan was found; when one is, it must verify with the margin."""
    found = discrete_plan(world, _parts(world, spec), MARGIN, HIGHS, LP)
    if found is None or found.plan is None:
        return False
    verdict = verify_plan(found.plan, world, parse(spec))
    assert verdict.ok, (spec, [v.message for v in verdict.violations])
    assert verdict.robustness >= MARGIN - 1e-6, spec
    return True


# -- the fragment -------------------------------------------------------------------------------
def test_the_fragment_reads_visits_orders_guards_stays_and_avoids():
    world = house_world(goal=None)
    spec = "F[0,50] (enter(kitchen) & F[1,20] G[0,2] enter(bedroom)) & not_enter(bedroom) U[0,30] enter(restroom2) & G[0,50] not_enter(living_room)"
    task = task_of(_parts(world, spec), "robot")
    assert task is not None and task.avoid == {"living_room"}
    assert Chain((Visit("kitchen", 0, 50), Visit("bedroom", 1, 20, 2.0))) in task.chains
    assert Chain((Visit("restroom2", 0, 30),), frozenset({"bedroom"})) in task.chains


@pytest.mark.parametrize("spec", [
    "F[0,10] (enter(kitchen) | enter(bedroom))",  # a choice
    "G[0,50] enter(kitchen)",  # always inside
    "F[0,50] (enter(kitchen) & enter(bedroom))",  # two regions at once
    "F[0,50] (enter(kitchen) & F[0,5] enter(bedroom) & F[0,5] enter(restroom))",  # a branch, not an order
])
def test_specs_outside_the_fragment_are_left_to_the_milp(spec):
    world = house_world(goal=None)
    assert task_of(_parts(world, spec), "robot") is None


def test_a_team_maze_gives_one_robot_every_visit_and_each_door_an_optional_key():
    world = maze_scenario(Maze(5, 2, 2, 3, 0))
    shares = [share_of(part, "r1") for part in _parts(world, world.reference_spec)]
    task = task_of(shares, "r1")
    assert task is not None
    keys = [chain for chain in task.chains if chain.guard]
    assert len(keys) == 2 and all(chain.optional and chain.needed == 0 for chain in keys)
    assert sum(chain.needed for chain in task.chains) == 2  # the two goals


def test_no_robot_does_it_alone_when_every_robot_must_go_somewhere():
    world = maze_scenario(Maze(5, 1, 1, 2, 4))
    parts = _parts(world, "all(F[0,50] enter(goal1))")
    assert all(share_of(part, "r1") is None for part in parts)
    assert discrete_plan(world, parts, MARGIN, HIGHS, LP) is None
    # Kept out of a door (or through it after its key) asks nothing of a robot that stays put.
    assert share_of(_parts(world, "all(G[0,50] not_enter(door1)) & any(F[0,50] enter(goal1))")[0], "r1") is not None


# -- the search ---------------------------------------------------------------------------------
def test_the_route_enters_a_door_cell_only_after_its_key():
    world = maze_scenario(Maze(5, 2, 2, 1, 3))
    parts = _parts(world, world.reference_spec)
    task = task_of(parts, world.agents[0].name)
    cells = decompose(world, task.agent, MARGIN, sorted(task.regions))
    agent = world.agents[0]
    route = search(cells, task, agent.start, agent.goal, agent.vmax, "l1")
    assert route is not None
    done = [0] * len(task.chains)
    for step in route.steps:
        if step.visit is not None:
            assert task.chains[step.visit].visits[done[step.visit]].region in cells.cells[step.cell].inside
            done[step.visit] += 1
            continue
        for chain, k in zip(task.chains, done):
            assert k > 0 or not cells.cells[step.cell].touches & chain.guard
    assert done == [len(chain.visits) for chain in task.chains]


def test_a_door_kept_shut_cuts_off_what_its_key_opens():
    cut_off = 0
    for seed in range(6):
        world = maze_scenario(Maze(3, 1, 2, 1, seed))
        for goal in (r.name for r in world.regions if r.kind == "goal"):
            shut = _sound(world, f"F[0,100] enter({goal}) & G[0,100] not_enter(door1)")
            opened = _sound(world, f"F[0,100] enter({goal}) & not_enter(door1) U[0,100] enter(key1)")
            assert opened
            cut_off += not shut
    assert cut_off  # some goal lies behind its maze's door


# -- soundness on random mazes ------------------------------------------------------------------
@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(maze_tasks())
def test_every_discrete_plan_on_a_random_maze_verifies(case):
    world, spec = case
    _sound(world, spec)


@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(formulas(("kitchen", "bedroom", "living_room", "restroom2"), max_leaves=6, max_bound=12.0))
def test_every_discrete_plan_of_a_random_house_spec_verifies(formula):
    world = house_world(goal=None)
    try:
        parts = tuple(ready for _, ready in prepare_parts(formula, world))
    except ValueError:
        return
    found = discrete_plan(world, parts, MARGIN, HIGHS, LP)
    if found is not None and found.plan is not None:
        verdict = verify_plan(found.plan, world, formula)
        assert verdict.ok and verdict.robustness >= MARGIN - 1e-6, [v.message for v in verdict.violations]


@settings(max_examples=15, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(team_mazes)
def test_every_discrete_plan_of_a_random_team_maze_verifies(maze):
    world = maze_world(maze)
    assert _sound(world, world.reference_spec), maze.name  # robot 1 can always do it, the others kept clear


def test_cells_work_in_3d_with_the_other_drones_parked():
    world = load_scenario("drone-window")
    assert _sound(world, "F[0,20] enter(window, d1) & F[0,20] G[0,2] enter(pad3, d1)")


def test_the_reference_mazes_have_a_discrete_plan_that_verifies():
    for maze in (Maze(4, 2, 2, 1, 7), Maze(6, 3, 3, 1, 5)):
        world = maze_scenario(maze)
        assert _sound(world, world.reference_spec), maze.name


# -- in the pipeline ----------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["chip-env1", "chip-env2", "chip-env3"])
def test_chip_first_plans_come_from_the_cell_graph_and_verify(name):
    world = load_scenario(name)
    result = plan(world, world.reference_spec, SolveOptions(first_plan=True, time_limit=30, diagnose=False))
    assert result.ok and result.verified and result.status == "feasible"
    assert [a.encoding for a in result.attempts] == [ENCODING]
    assert result.solver.segments <= world.settings.segments


def test_the_discrete_plan_seeds_the_full_search_and_stands_when_nothing_better_comes():
    world = maze_scenario(Maze(5, 1, 2, 1, 1))  # about 1,100 binaries at the segment cap: seeded
    first = plan(world, world.reference_spec, SolveOptions(first_plan=True, time_limit=20, diagnose=False))
    full = plan(world, world.reference_spec, SolveOptions(time_limit=5, diagnose=False))
    assert first.ok and full.ok and full.verified
    assert full.attempts[0].encoding == ENCODING
    assert full.plan.end_time <= first.plan.end_time + 1e-6


def test_a_team_maze_too_large_for_the_milp_still_gets_its_discrete_plan():
    world = maze_scenario(Maze(8, 6, 5, 4, 2))
    result = plan(world, world.reference_spec, SolveOptions(first_plan=True, time_limit=30, diagnose=False))
    assert result.ok and result.verified and "too large" in result.message
    parked = [t for t in result.plan.trajectories if len(t.times) == 1]
    assert len(parked) == 3
    without = plan(world, world.reference_spec, SolveOptions(first_plan=True, time_limit=30, diagnose=False, discrete=False))
    assert without.status == "error" and "too large" in without.message


def test_the_full_search_of_a_small_model_does_without_it():
    world = house_world()
    result = plan(world, "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom))", SolveOptions(time_limit=10, diagnose=False))
    assert result.status == "optimal" and ENCODING not in {a.encoding for a in result.attempts}


def test_a_deadline_the_route_cannot_meet_leaves_its_lp_in_the_record_and_the_milp_decides():
    world = house_world(goal=None)
    result = plan(world, "F[0,0.5] enter(bedroom)", SolveOptions(first_plan=True, time_limit=20, diagnose=False))
    assert result.status == "infeasible"
    lp = result.attempts[0]
    assert lp.encoding == ENCODING and lp.status == "infeasible"
    assert sum(a.seconds for a in result.attempts) == pytest.approx(result.stats["solve_s"])


def test_without_the_option_the_milp_plans_alone():
    world = house_world()
    spec = "F[0,50] (enter(kitchen) & F[0,50] enter(bedroom)) & G[0,50] not_enter(living_room)"
    result = plan(world, spec, SolveOptions(first_plan=True, discrete=False, diagnose=False))
    assert result.ok and ENCODING not in {a.encoding for a in result.attempts}
    assert np.isfinite(result.plan.end_time)
