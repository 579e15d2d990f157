"""``plan(scenario, spec)``: timed waypoints for every agent, verified, or an honest reason why not.

One call:

1. prepares the spec (:mod:`autotamp.planner.prepare`); a spec that cannot be planned is an
   ``error`` with a one-line message;
2. where the spec is in the common fragment, finds a discrete first plan on the cell graph
   (:mod:`autotamp.planner.route`): the answer in first-plan mode, else the MILP's seed;
3. tries growing segment counts (or the one given), each a MILP (:mod:`autotamp.planner.build`)
   solved by the chosen back end; with several agents, clearance rows are added lazily: solve,
   check every pair of agents exactly, add the segment pairs that come too close, solve again;
4. polishes the solution (integers fixed, the LP re-solved) so the waypoints satisfy every row
   to the LP's precision;
5. re-checks the plan with :func:`autotamp.verify.verify_plan`; a plan that fails is reported as
   ``error`` with the violations, never as a success (a discrete plan that fails is dropped, and
   the MILP plans alone);
6. for an infeasible spec, names the conjuncts that conflict (:mod:`autotamp.planner.diagnose`).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import replace

from autotamp import verify
from autotamp.planner.backends import Backend, BackendUnavailable, backend
from autotamp.planner.bound import lower_bound, relative_gap
from autotamp.planner.budget import Budget
from autotamp.planner.build import Waypoints
from autotamp.planner.decouple import plan_apart
from autotamp.planner.diagnose import diagnose
from autotamp.planner.options import SolveOptions
from autotamp.planner.prepare import (
    ModelTooLarge,
    SpecError,
    check_model_size,
    conjuncts,
    estimate_size,
    is_team_task,
    prepare_parts,
)
from autotamp.planner.result import Attempt, PlanResult, SolverInfo
from autotamp.planner.route import discrete_plan, padded
from autotamp.planner.status import PlanStatus
from autotamp.planner.tries import Try, encoding_settings, solve_once, solver_options
from autotamp.stl.ast import Eventually, Formula, Or, Until
from autotamp.stl.printer import to_text
from autotamp.trajectory import Plan
from autotamp.world.model import Scenario

__all__ = ["SolveOptions", "plan", "Attempt", "Try", "solve_once", "segment_schedule", "MARGIN_TOLERANCE"]

MARGIN_TOLERANCE = 1e-6
"""How far under the asked margin a verified plan's robustness may come (the LP's precision)."""
_CELL_LP_S = 10.0
"""Seconds at most for the waypoint LP of the discrete first plan."""
SEED_FROM_BINARIES = 1_000
"""The full search starts from a discrete first plan where the model at the segment cap has at
least this many binaries (estimated): a smaller MILP (HouseWorld's, under 500) finds its optimum in
less time than the discrete plan takes (20-50 ms), the key-door mazes' (1,700 and more) do not."""

_OBJECTIVES = ("time", "robustness")


def plan(scenario: Scenario, spec: Formula | str, options: SolveOptions = SolveOptions()) -> PlanResult:
    """Plan ``spec`` in ``scenario``; the result's status never claims more than was verified."""
    budget = options.budget()
    try:
        formula = _parse(spec)
    except ValueError as problem:
        return PlanResult(PlanStatus.ERROR, str(problem), scenario.name, str(spec), solver=SolverInfo(options.solver))
    text = to_text(formula)
    try:
        _check_options(options)
        _check_endpoints(scenario)
        solver = backend(options.solver)
        parts = tuple(ready for _, ready in prepare_parts(formula, scenario, sized=False))
        too_large = _too_large(scenario, parts)
    except (SpecError, BackendUnavailable, ValueError) as problem:
        return PlanResult(PlanStatus.ERROR, str(problem), scenario.name, text, solver=SolverInfo(options.solver))
    if too_large is not None:
        # No MILP of this size is built: the discrete first plan is the only way to a plan.
        tried = _cell_plan(scenario, parts, options, solver, budget)
        if tried is None or tried.found is None:
            return PlanResult(PlanStatus.ERROR, str(too_large), scenario.name, text, solver=SolverInfo(options.solver))
        found = _answer(scenario, formula, text, replace(tried, message=f"{tried.message}; the MILP would be too large to improve it"), options, solver, budget)
        return _bounded(found, scenario, parts, options)
    tried = _search(scenario, parts, options, solver, budget)
    result = _answer(scenario, formula, text, tried, options, solver, budget)
    if result.status is PlanStatus.ERROR and tried.found is not None:
        # The monitor rejected the discrete first plan: the MILP plans alone (never seen so far).
        again = _search(scenario, parts, replace(options, discrete=False), solver, budget)
        result = _answer(scenario, formula, text, replace(again, attempts=tried.attempts + again.attempts), options, solver, budget)
    return _bounded(result, scenario, parts, options)


def _bounded(result: PlanResult, scenario: Scenario, parts: Sequence[Formula], options: SolveOptions) -> PlanResult:
    """``result`` with the cell grid's lower bound on the time objective (:mod:`autotamp.planner.bound`) where
    one is proven, and the gap to it as the solver's gap where it is the smaller.  Not for a proven
    optimum (nothing to add) nor in first-plan mode (the caller wants a verified plan fast, not its
    quality: an evaluation would pay 0.05-0.35 s per Chip case)."""
    if not result.ok or options.objective != "time" or options.first_plan or result.status is PlanStatus.OPTIMAL:
        return result
    bound = lower_bound(scenario, parts, options.margin)
    if bound is None:
        return result
    gap = relative_gap(sum(t.times[-1] for t in result.plan.trajectories), bound)  # type: ignore[union-attr]
    info = replace(result.solver, gap=gap if result.solver.gap is None else min(result.solver.gap, gap))
    message = f"{result.message}; within {gap:.2%} of the lower bound {bound:.4g} s"
    return replace(result, message=message, solver=info, lower_bound=bound)


def _answer(
    scenario: Scenario, formula: Formula, text: str, tried: Try, options: SolveOptions, solver: Backend, budget: Budget
) -> PlanResult:
    """The result of a search: its plan checked by the monitor, or why there is none."""
    info = SolverInfo(solver.name, time.perf_counter() - budget.started, tried.segments, tried.gap)
    stats = {"tries": dict(tried.sizes), "rounds": tried.rounds, "build_s": tried.build_s, "solve_s": tried.solve_s}
    plan_ = tried.planned
    if plan_ is None:
        return _no_plan(scenario, formula, text, tried, info, stats, options, solver, budget)
    info = replace(info, time_s=time.perf_counter() - budget.started)
    return _checked(scenario, formula, text, plan_, tried, info, stats, options)


def _large(scenario: Scenario, parts: Sequence[Formula], segments: int) -> bool:
    """Whether the model of ``segments`` (the search's last count) is large enough for the full search to start from a discrete plan."""
    return estimate_size(scenario, parts, segments).binaries >= SEED_FROM_BINARIES


def _too_large(scenario: Scenario, parts: Sequence[Formula]) -> ModelTooLarge | None:
    """Why the MILP at the scenario's segment cap is above the planner's size bounds, if it is."""
    try:
        check_model_size(scenario, parts, scenario.settings.segments)
    except ModelTooLarge as problem:
        return problem
    return None


def _check_options(options: SolveOptions) -> None:
    """A ValueError naming the first option the search cannot use, and the fix."""
    if not 0 < options.margin < float("inf"):
        raise ValueError(
            f"margin {options.margin:g} is not a robustness a plan can keep; give a finite margin > 0 "
            f"(robustness 0 does not satisfy a spec), e.g. 0.05"
        )
    if options.objective not in _OBJECTIVES:
        raise ValueError(f"objective {options.objective!r} is unknown; choose one of: {', '.join(_OBJECTIVES)}")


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


def _search(scenario: Scenario, formulas: Sequence[Formula], options: SolveOptions, solver: Backend, budget: Budget) -> Try:
    """The first segment count with a plan (or the last answer when none has one).

    A try below the cap gets a share of the remaining time to find a first plan (proving that
    too few segments cannot work is often the expensive part); running out of it just moves on
    to more segments.  A try whose plans all keep colliding moves on as well: agents that must
    give way need waypoints to wait at.  With the robustness objective (and not ``first_plan``)
    the search goes on to more segments while each count gives a larger margin than the one
    before, and keeps the most robust plan.
    """
    schedule = segment_schedule(scenario, formulas, options)
    shares = budget.shares
    last = Try(schedule[0], PlanStatus.INFEASIBLE, "no segment count tried")
    build_s = 0.0
    attempts: list[Attempt] = []
    seed: Try | None = None
    starts: dict[int, Mapping[str, Waypoints]] = {}
    """Waypoints of a plan to start a segment count's try from."""
    seeded = 0
    """Counts below this get the ``below_seed`` share: the discrete plan needs more segments."""
    # The discrete first plan: the answer in first-plan mode, else the seed of the first count it fits.
    cells = _cell_plan(scenario, formulas, options, solver, budget) if options.first_plan or _large(scenario, formulas, schedule[-1]) else None
    if cells is not None:
        attempts.extend(cells.attempts)
        fits = cells.found is not None and (options.segments is None or cells.segments <= options.segments)
        if fits and options.first_plan:
            segments = options.segments or cells.segments
            return replace(cells, segments=segments, sizes={str(segments): 0}, attempts=tuple(attempts))
        if fits:
            seed = cells
            seeded = next((n for n in schedule if n >= cells.segments), 0)
            if seeded:
                starts[seeded] = _waypoints(cells.found, seeded)
    if options.first_plan:
        # Apart, agents are small models: the most segments cost little and leave room to give way.
        for shortcut, segments in ((_agents_apart, schedule[-1]), (_guessed_allocation, schedule[0])):
            early = shortcut(scenario, formulas, segments, options, solver, budget)
            if early is None:
                continue
            build_s += early.build_s
            attempts.extend(early.attempts)
            if early.x is not None:
                binaries = {str(segments): early.sizes.get("binaries", 0)}
                return replace(early, sizes=binaries, build_s=build_s, attempts=tuple(attempts))
    else:
        # A plan found apart seeds the try at the cap, and stands if the search finds nothing better.
        apart = _agents_apart(scenario, formulas, schedule[-1], options, solver, budget, shares.seed)
        if apart is not None:
            seed = apart if seed is None or _finish(apart) < _finish(seed) else seed
            build_s += apart.build_s
            attempts.extend(apart.attempts)
            if apart.model is not None and apart.x is not None:
                starts[schedule[-1]] = apart.model.waypoints(apart.x)
    sizes: dict[str, int] = {}
    best: Try | None = None
    """The most robust plan so far, once the robustness objective goes on to more segments."""
    for index, n in enumerate(schedule):
        if budget.remaining() <= 0:
            if best is None:
                last = replace(last, status=PlanStatus.TIMEOUT if last.x is None else last.status, message="time limit reached")
            break
        final = index == len(schedule) - 1
        step = budget.part(1.0, None if final else shares.short_try if n >= seeded else shares.below_seed)
        last = solve_once(scenario, formulas, n, options, solver, step, seed=starts.get(n))
        build_s += last.build_s
        attempts.extend(last.attempts)
        sizes[str(n)] = last.sizes.get("binaries", 0)
        if best is not None:
            if last.x is None or not _more_robust(last, best):
                break
            best = last
        elif last.x is not None and options.objective == "robustness" and not options.first_plan:
            # More segments give a path more room from every boundary: go on while they do.
            best = last
        elif last.x is not None or last.status is PlanStatus.ERROR or (final and last.status is PlanStatus.TIMEOUT):
            break
    if best is not None:
        last = best
    if seed is not None and (last.planned is None or _finish(seed) < _finish(last) - 1e-6):
        how = "found no other plan in time" if last.planned is None else "found no better plan"
        last = replace(seed, message=f"{seed.message}; the joint search {how}")
    return replace(last, sizes=sizes, build_s=build_s, attempts=tuple(attempts))


def _more_robust(tried: Try, than: Try) -> bool:
    """Whether ``tried``'s plan keeps a larger margin (the model's robustness variable) than ``than``'s."""
    return _margin_of(tried) > _margin_of(than) + MARGIN_TOLERANCE


def _margin_of(tried: Try) -> float:
    """The margin a try's plan keeps in its model (-inf without a plan)."""
    if tried.model is None or tried.x is None:
        return -float("inf")
    return tried.model.margin.value(tried.x)


def _agents_apart(
    scenario: Scenario,
    formulas: Sequence[Formula],
    segments: int,
    options: SolveOptions,
    solver: Backend,
    budget: Budget,
    share: float | None = None,
) -> Try | None:
    """A first plan found one agent at a time (:mod:`autotamp.planner.decouple`), where the spec
    allows, with ``share`` of the time left (default: the budget's ``apart`` share)."""
    step = budget.part(budget.shares.apart if share is None else share)
    apart = plan_apart(scenario, formulas, encoding_settings(options, segments), solver, solver_options(options, step.total), step)
    if apart is None:
        return None
    how = "agents planned one at a time" + (", team tasks given to guessed agents" if _has_team_tasks(formulas) else "")
    return Try(
        segments, PlanStatus.FEASIBLE, f"first plan without collisions, {how}", apart.model, apart.x,
        build_s=apart.build_s, rounds=apart.rounds, sizes={"binaries": apart.binaries}, attempts=tuple(apart.attempts),
    )


def _guessed_allocation(
    scenario: Scenario, formulas: Sequence[Formula], segments: int, options: SolveOptions, solver: Backend, budget: Budget
) -> Try | None:
    """A first plan with every team task of the spec given to a guessed agent (None: no team task).

    Choosing the agents is most of the search for a first plan of a team task; with them fixed
    one comes fast.  The try uses the search's first segment count (a guess that does not fit
    is then refuted quickly) and the budget's ``guess`` share of the time; when it finds
    nothing, the full search goes on.
    """
    if not _has_team_tasks(formulas):
        return None
    tried = solve_once(scenario, formulas, segments, options, solver, budget.part(budget.shares.guess), allocated=True)
    if tried.x is None:
        return tried
    return replace(tried, status=PlanStatus.FEASIBLE, message="first plan without collisions, with a guessed allocation of the team tasks")


def _cell_plan(scenario: Scenario, formulas: Sequence[Formula], options: SolveOptions, solver: Backend, budget: Budget) -> Try | None:
    """The discrete first plan (:mod:`autotamp.planner.route`) as a try (``found``: its plan, which
    the monitor checks like any other); None where it does not apply (see :attr:`SolveOptions.discrete`)."""
    if not options.discrete or options.objective != "time":
        return None
    limit = min(budget.remaining(), _CELL_LP_S)
    found = discrete_plan(scenario, formulas, options.margin, solver, solver_options(options, limit))
    if found is None:
        return None
    how = f"first plan from the cell graph ({found.cells} cells, one LP)"
    if found.plan is None:
        return Try(found.segments, PlanStatus.INFEASIBLE, f"{how}: the LP has no solution", attempts=(found.attempt,))
    segments = max(1, *(len(t.times) - 1 for t in found.plan.trajectories))
    return Try(segments, PlanStatus.FEASIBLE, how, attempts=(found.attempt,), found=found.plan)


def _finish(tried: Try) -> float:
    """The sum of the agents' finish times in a try's plan (what the time objective minimises; inf without a plan)."""
    plan_ = tried.planned
    return float("inf") if plan_ is None else sum(t.times[-1] for t in plan_.trajectories)


def _waypoints(plan_: Plan, segments: int) -> dict[str, Waypoints]:
    """Every agent's waypoints of ``plan_``, each path given ``segments`` segments."""
    return {t.agent: padded((t.t, t.p), segments) for t in plan_.trajectories}


def _has_team_tasks(formulas: Sequence[Formula]) -> bool:
    return any(is_team_task(part) for formula in formulas for part in conjuncts(formula))


# -- outcomes -----------------------------------------------------------------------------------
def _checked(
    scenario: Scenario, formula: Formula, text: str, plan_: Plan, tried: Try, info: SolverInfo, stats: dict,
    options: SolveOptions,
) -> PlanResult:
    """The plan, reported as a success only when the independent verifier agrees, and it keeps
    at least the margin asked for."""
    verdict = verify.verify_plan(plan_, scenario, formula)
    rho = verdict.robustness
    problems = "; ".join(v.message for v in verdict.violations)
    if verdict.ok and rho is not None and rho < options.margin - MARGIN_TOLERANCE:
        problems = f"robustness {rho:.6g} is under the margin {options.margin:g} asked for"
    if problems:
        return PlanResult(
            PlanStatus.ERROR, f"the planned path failed verification: {problems}", scenario.name, text, plan_, rho,
            False, info, stats=stats, attempts=tried.attempts,
        )
    status = PlanStatus.OPTIMAL if tried.status is PlanStatus.OPTIMAL else PlanStatus.FEASIBLE
    done = f"every agent done by t={plan_.end_time:.3f} s{_robustness_note(rho, options)}"
    if status is PlanStatus.OPTIMAL:
        message = f"{'most robust' if options.objective == 'robustness' else 'optimal'} plan: {done}"
    else:
        message = f"plan found, not proven optimal ({tried.message}); {done}"
    return PlanResult(status, message, scenario.name, text, plan_, rho, True, info, stats=stats, attempts=tried.attempts)


def _robustness_note(rho: float | None, options: SolveOptions) -> str:
    """What a message says of the robustness: only when a margin or the robustness objective was asked for."""
    if rho is None or (options.margin == SolveOptions.margin and options.objective == "time"):
        return ""
    return f", robustness {rho:.4g} (margin {options.margin:g} asked)"


def _no_plan(
    scenario: Scenario,
    formula: Formula,
    text: str,
    tried: Try,
    info: SolverInfo,
    stats: dict,
    options: SolveOptions,
    solver: Backend,
    budget: Budget,
) -> PlanResult:
    status = tried.status if tried.status in (PlanStatus.INFEASIBLE, PlanStatus.TIMEOUT, PlanStatus.ERROR) else PlanStatus.ERROR
    attempts = tried.attempts
    if status is PlanStatus.TIMEOUT:
        message = f"no plan within the time limit ({options.time_limit:g} s): {tried.message}"
        return PlanResult(status, message, scenario.name, text, solver=info, stats=stats, attempts=attempts)
    if status is PlanStatus.ERROR:
        return PlanResult(status, tried.message or "the solver failed", scenario.name, text, solver=info, stats=stats, attempts=attempts)
    diagnosis = None
    message = f"no plan exists with up to {tried.segments} segments"
    if options.diagnose:
        diagnosis = diagnose(scenario, formula, tried.segments, options, solver, budget.diagnosing())
        message = f"{message}: {diagnosis}"
    return PlanResult(status, message, scenario.name, text, solver=info, diagnosis=diagnosis, stats=stats, attempts=attempts)
