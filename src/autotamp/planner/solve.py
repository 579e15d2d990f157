"""``plan(scenario, spec)``: timed waypoints for every agent, verified, or an honest reason why not.

One call:

1. prepares the spec (:mod:`autotamp.planner.prepare`); a spec that cannot be planned is an
   ``error`` with a one-line message;
2. tries growing segment counts (or the one given), each a MILP (:mod:`autotamp.planner.build`)
   solved by the chosen back end; with several agents, clearance rows are added lazily: solve,
   check every pair of agents exactly, add the segment pairs that come too close, solve again;
3. polishes the solution (integers fixed, the LP re-solved) so the waypoints satisfy every row
   to the LP's precision;
4. re-checks the plan with :func:`autotamp.verify.verify_plan`; a plan that fails is reported as
   ``error`` with the violations, never as a success;
5. for an infeasible spec, names the conjuncts that conflict (:mod:`autotamp.planner.diagnose`).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.backends import Backend, BackendUnavailable, SolverOptions, backend
from autotamp.planner.build import EncodingSettings, Objective, PlanModel, Waypoints
from autotamp.planner.decouple import plan_apart
from autotamp.planner.prepare import SpecError, conjuncts, is_team_task, prepare_parts
from autotamp.planner.result import PlanResult, SolverInfo
from autotamp.planner.rounds import solve_model
from autotamp.stl.ast import Eventually, Formula, Or, Until
from autotamp.stl.printer import to_text
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = ["SolveOptions", "plan", "Attempt", "solve_once", "segment_schedule"]

_TRY_SHARE = 0.25
"""Share of the remaining time a try below the segment cap may spend looking for a first plan."""
_APART_SHARE = 0.5
"""Share of the time a first-plan search gives planning the agents one at a time."""
_SEED_SHARE = 0.25
"""Share of the time a full search gives planning the agents apart, for a plan to start from."""
_GUESS_SHARE = 0.1
"""Share of the time a first-plan search gives the joint try with a guessed allocation of the team tasks."""


@dataclass(frozen=True)
class SolveOptions:
    """How :func:`plan` searches."""

    solver: str = "highs"
    segments: int | None = None
    """Exactly this many segments per agent; ``None``: start small and grow to ``max_segments``."""
    max_segments: int | None = None
    """Cap of the automatic segment count (default: the scenario's ``settings.segments``)."""
    time_limit: float = 60.0
    """Wall-clock seconds for the whole call (diagnosis excluded)."""
    mip_gap: float = 1e-4
    threads: int = 1
    seed: int = 0
    margin: float = 1e-3
    """Robustness kept by every atom, and clearance kept from obstacles and between agents."""
    first_plan: bool = False
    """Stop at the first plan that verifies (``feasible`` unless the solver happened to prove it
    optimal): enough when any plan that satisfies the spec will do, as in an evaluation."""
    objective: Objective = "time"
    """``time``: minimise the sum of finish times; ``robustness``: maximise the spec's margin."""
    lazy_collisions: bool = True
    """Add obstacle rows only for obstacles a plan was found to touch, and inter-agent clearance
    rows only for segment pairs found too close (else all of them up front)."""
    order_cuts: bool = True
    diagnose: bool = True
    """Explain infeasible specs (several more solves, bounded by ``diagnosis_time_limit``)."""
    diagnosis_time_limit: float = 30.0
    verbose: bool = False


@dataclass
class Attempt:
    """One segment count: the model, the solver's last answer and the polished solution."""

    segments: int
    status: str
    message: str = ""
    model: PlanModel | None = None
    x: NDArray[np.float64] | None = None
    gap: float | None = None
    solve_s: float = 0.0
    build_s: float = 0.0
    rounds: int = 0
    sizes: dict[str, int] = field(default_factory=dict)



def plan(scenario: Scenario, spec: Formula | str, options: SolveOptions = SolveOptions()) -> PlanResult:
    """Plan ``spec`` in ``scenario``; the result's status never claims more than was verified."""
    started = time.perf_counter()
    try:
        formula = _parse(spec)
    except ValueError as problem:
        return PlanResult("error", str(problem), scenario.name, str(spec), solver=SolverInfo(options.solver))
    text = to_text(formula)
    try:
        _check_endpoints(scenario)
        solver = backend(options.solver)
        parts = tuple(ready for _, ready in prepare_parts(formula, scenario))
    except (SpecError, BackendUnavailable, ValueError) as problem:
        return PlanResult("error", str(problem), scenario.name, text, solver=SolverInfo(options.solver))
    deadline = started + options.time_limit
    attempt = _search(scenario, parts, options, solver, deadline)
    info = SolverInfo(solver.name, time.perf_counter() - started, attempt.segments, attempt.gap)
    stats = {"tries": attempt.sizes, "rounds": attempt.rounds, "build_s": attempt.build_s, "solve_s": attempt.solve_s}
    if attempt.x is None or attempt.model is None:
        return _no_plan(scenario, formula, text, attempt, info, stats, options, solver)
    plan_ = attempt.model.plan(attempt.x)
    return _checked(scenario, formula, text, plan_, attempt, replace(info, time_s=time.perf_counter() - started), stats)


def _check_endpoints(scenario: Scenario) -> None:
    """Starts and goals must leave room for the robot: a ValueError says which does not, and why.

    The rule is the scenario's (:meth:`Scenario.fits`, :meth:`Scenario.touched`), which the
    model applies to given waypoints too: a box may touch the border or an obstacle, not cross it.
    """
    for agent in scenario.agents:
        for what, point in (("start", agent.start), ("goal", agent.goal)):
            if point is not None:
                _check_point(scenario, agent.name, what, point)


def _check_point(scenario: Scenario, agent: str, what: str, point: Sequence[float]) -> None:
    """A ValueError when ``agent``'s ``what`` (start or goal) at ``point`` leaves no room for its box."""
    where = "(" + ", ".join(f"{x:g}" for x in point) + ")"
    if len(point) != scenario.dim:
        raise ValueError(f"agent {agent}'s {what} {where} is not {scenario.dim}D; give {scenario.dim} coordinates")
    if not scenario.fits(agent, point):
        raise ValueError(f"agent {agent}'s {what} {where} puts its box outside the workspace; move it inside")
    region = scenario.touched(agent, point)
    if region is not None:
        raise ValueError(
            f"agent {agent}'s {what} {where} reaches {scenario.reach(agent, point, region):.3g} into obstacle "
            f"{region.name} (box plus bloat {scenario.bloat:g}); move it at least that far out"
        )


def _parse(spec: Formula | str) -> Formula:
    if isinstance(spec, Formula):
        return spec
    from autotamp.stl.parser import parse

    return parse(spec)


# -- the search over segment counts -------------------------------------------------------------
def segment_schedule(scenario: Scenario, formulas: Sequence[Formula], options: SolveOptions) -> list[int]:
    """Segment counts to try, smallest first.

    Automatic: start from the visits each agent must make (the spec's visits shared out among
    the agents) plus two, and grow by half each time up to the cap.
    """
    if options.segments is not None:
        if options.segments < 1:
            raise ValueError(f"segments must be at least 1, got {options.segments}")
        return [options.segments]
    cap = max(1, options.max_segments or scenario.settings.segments)
    visits = sum(_visits(f) for f in formulas)
    n = min(cap, max(3, -(-visits // len(scenario.agents)) + 2))
    schedule = [n]
    while n < cap:
        n = min(cap, n + max(2, n // 2))
        schedule.append(n)
    return schedule


def _visits(node: Formula) -> int:
    """Visits a formula asks for: one per ``F``/``U``, the most of any one operand of ``|``."""
    match node:
        case Or(args=args):
            return max(_visits(arg) for arg in args)
        case Eventually() | Until():
            return 1 + sum(_visits(child) for child in node.children)
    return sum(_visits(child) for child in node.children)


def _search(scenario: Scenario, formulas: Sequence[Formula], options: SolveOptions, solver: Backend, deadline: float) -> Attempt:
    """The first segment count with a plan (or the last answer when none has one).

    A try below the cap gets a share of the remaining time (proving that too few segments
    cannot work is often the expensive part); running out of it just moves on to more segments.
    A try whose plans all keep colliding moves on as well: agents that must give way need
    waypoints to wait at.
    """
    sizes: dict[str, int] = {}
    schedule = segment_schedule(scenario, formulas, options)
    last = Attempt(schedule[0], "infeasible", "no segment count tried")
    build_s = solve_s = 0.0
    seed: Attempt | None = None
    if options.first_plan:
        # Apart, agents are small models: the most segments cost little and leave room to give way.
        for shortcut, segments in ((_agents_apart, schedule[-1]), (_guessed_allocation, schedule[0])):
            early = shortcut(scenario, formulas, segments, options, solver, deadline)
            build_s, solve_s = build_s + early.build_s, solve_s + early.solve_s
            if early.x is not None:
                early.sizes = {str(segments): early.sizes.get("binaries", 0)}
                early.build_s, early.solve_s = build_s, solve_s
                return early
    else:
        # A plan found apart seeds the try at the cap, and stands if the search finds nothing better.
        found = _agents_apart(scenario, formulas, schedule[-1], options, solver, deadline, _SEED_SHARE)
        build_s, solve_s = build_s + found.build_s, solve_s + found.solve_s
        seed = found if found.x is not None else None
    for index, n in enumerate(schedule):
        remaining = deadline - time.perf_counter()
        if remaining <= 0:
            last = replace(last, status="timeout" if last.x is None else last.status, message="time limit reached")
            break
        final = index == len(schedule) - 1
        budget = remaining if final else remaining * _TRY_SHARE
        start = seed.model.waypoints(seed.x) if seed is not None and final else None
        last = solve_once(scenario, formulas, n, options, solver, budget, remaining, seed=start)
        build_s += last.build_s
        solve_s += last.solve_s
        sizes[str(n)] = last.sizes.get("binaries", 0)
        if last.x is not None or last.status == "error" or (final and last.status == "timeout"):
            break
    if seed is not None and last.x is None:
        last = replace(seed, message=f"{seed.message}; the joint search found no other plan in time")
    last.sizes = sizes
    last.build_s, last.solve_s = build_s, solve_s
    return last


def _agents_apart(
    scenario: Scenario,
    formulas: Sequence[Formula],
    segments: int,
    options: SolveOptions,
    solver: Backend,
    deadline: float,
    share: float = _APART_SHARE,
) -> Attempt:
    """A first plan found one agent at a time (:mod:`autotamp.planner.decouple`), where the spec allows."""
    budget = (deadline - time.perf_counter()) * share
    solver_options = _solver_options(options, budget)
    apart = plan_apart(scenario, formulas, _settings(options, segments), solver, solver_options, budget)
    if apart is None:
        return Attempt(segments, "skipped")
    how = "agents planned one at a time" + (", team tasks given to guessed agents" if _has_team_tasks(formulas) else "")
    attempt = Attempt(segments, "feasible", f"first plan without collisions, {how}", apart.model, apart.x)
    attempt.build_s, attempt.solve_s, attempt.rounds = apart.build_s, apart.solve_s, apart.rounds
    attempt.sizes = {"binaries": apart.binaries}
    return attempt


def _guessed_allocation(
    scenario: Scenario, formulas: Sequence[Formula], segments: int, options: SolveOptions, solver: Backend, deadline: float
) -> Attempt:
    """A first plan with every team task of the spec given to a guessed agent.

    Choosing the agents is most of the search for a first plan of a team task; with them fixed
    one comes fast.  The try uses the search's first segment count (a guess that does not fit
    is then refuted quickly) and a share of the time; when it finds nothing, the full search
    goes on.
    """
    if not _has_team_tasks(formulas):
        return Attempt(segments, "skipped")
    budget = (deadline - time.perf_counter()) * _GUESS_SHARE
    attempt = solve_once(scenario, formulas, segments, options, solver, budget, allocated=True)
    if attempt.x is not None:
        attempt.status, attempt.message = "feasible", "first plan without collisions, with a guessed allocation of the team tasks"
    return attempt


def _has_team_tasks(formulas: Sequence[Formula]) -> bool:
    return any(is_team_task(part) for formula in formulas for part in conjuncts(formula))


def solve_once(
    scenario: Scenario,
    formulas: Sequence[Formula],
    segments: int,
    options: SolveOptions,
    solver: Backend,
    find_limit: float,
    time_limit: float | None = None,
    allocated: bool = False,
    seed: Mapping[str, Waypoints] | None = None,
) -> Attempt:
    """One segment count: build the model, find a plan within ``find_limit``, improve it within ``time_limit``.

    ``seed``: every agent's waypoints of a plan without collisions, kept unless a better one is found.
    """
    started = time.perf_counter()
    model = PlanModel(scenario, formulas, _settings(options, segments))
    build_s = time.perf_counter() - started
    total_limit = find_limit if time_limit is None else time_limit
    outcome = solve_model(
        model, solver, _solver_options(options, find_limit), find_limit - build_s, total_limit - build_s,
        improve=not options.first_plan, allocated=allocated, seed=None if seed is None else model.with_waypoints(seed),
    )
    attempt = Attempt(segments, outcome.status, outcome.message, model, outcome.x, build_s=build_s)
    attempt.gap, attempt.solve_s, attempt.rounds = outcome.gap, outcome.solve_s, outcome.rounds
    attempt.sizes = dict(model.size)
    return attempt


def _settings(options: SolveOptions, segments: int) -> EncodingSettings:
    return EncodingSettings(
        segments=segments,
        margin=options.margin,
        objective=options.objective,
        order_cuts=options.order_cuts,
        lazy=options.lazy_collisions,
    )


def _solver_options(options: SolveOptions, time_limit: float, warm: NDArray[np.float64] | None = None) -> SolverOptions:
    return SolverOptions(
        time_limit=time_limit,
        mip_gap=options.mip_gap,
        threads=options.threads,
        seed=options.seed,
        verbose=options.verbose,
        warm_start=warm,
    )


# -- outcomes -----------------------------------------------------------------------------------
def _checked(
    scenario: Scenario, formula: Formula, text: str, plan_: Plan, attempt: Attempt, info: SolverInfo, stats: dict
) -> PlanResult:
    """The plan, reported as a success only when the independent verifier agrees."""
    from autotamp.verify import verify_plan

    verdict = verify_plan(plan_, scenario, formula)
    if not verdict.ok:
        problems = "; ".join(v.message for v in verdict.violations)
        return PlanResult(
            "error", f"the planned path failed verification: {problems}", scenario.name, text, plan_, verdict.robustness,
            False, info, stats=stats,
        )
    status = "optimal" if attempt.status == "optimal" else "feasible"
    message = {
        "optimal": f"optimal plan: every agent done by t={plan_.end_time:.3f} s",
        "feasible": f"plan found, not proven optimal ({attempt.message}); every agent done by t={plan_.end_time:.3f} s",
    }[status]
    return PlanResult(status, message, scenario.name, text, plan_, verdict.robustness, True, info, stats=stats)


def _no_plan(
    scenario: Scenario,
    formula: Formula,
    text: str,
    attempt: Attempt,
    info: SolverInfo,
    stats: dict,
    options: SolveOptions,
    solver: Backend,
) -> PlanResult:
    status = attempt.status if attempt.status in ("infeasible", "timeout", "error") else "error"
    if status == "timeout":
        return PlanResult("timeout", f"no plan within the time limit ({options.time_limit:g} s): {attempt.message}", scenario.name, text, solver=info, stats=stats)
    if status == "error":
        return PlanResult("error", attempt.message or "the solver failed", scenario.name, text, solver=info, stats=stats)
    diagnosis = None
    message = f"no plan exists with up to {attempt.segments} segments"
    if options.diagnose:
        from autotamp.planner.diagnose import diagnose

        diagnosis = diagnose(scenario, formula, attempt.segments, options, solver)
        message = f"{message}: {diagnosis}"
    return PlanResult("infeasible", message, scenario.name, text, solver=info, diagnosis=diagnosis, stats=stats)
