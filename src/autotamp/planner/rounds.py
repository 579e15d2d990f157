"""Solving one model, with clearance between agents added where it is needed.

Writing every pairwise clearance disjunction up front makes multi-agent models large and slow
(they are about half of all binaries in the reference model), so rows are added lazily: solve,
check every pair of agents exactly in continuous time, add rows for the segment pairs found too
close, solve again.  Each round can move the trajectories just enough to collide elsewhere, so
when the rounds do not settle quickly a prioritized pass finds a collision-free plan first:

1. the joint model without clearance gives every agent a trajectory and the team's allocation;
2. agents are re-planned one at a time (earliest finisher first), the others' waypoints fixed,
   with lazy clearance rows against the agents already re-planned: small single-agent solves
   (an agent already clear of those keeps its path; :func:`plan_agent` is one such stage);
3. the joint lazy rounds go on from there with the rest of the time, warm-started from that
   plan, and the best collision-free plan wins; only a joint solve that settles is optimal.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.backends import Backend, SolverOptions, SolverResult
from autotamp.planner.budget import Budget
from autotamp.planner.build import PlanModel
from autotamp.planner.model import Model
from autotamp.planner.result import Attempt
from autotamp.planner.status import PlanStatus

__all__ = ["Outcome", "solve_model", "plan_agent"]

log = logging.getLogger(__name__)

_FIRST_PLAN_GAP = {"time": 1.0, "robustness": 1e12}
"""Relative gap at which a first-plan solve stops: any plan.  A sum of times is >= 0, so its gap
is at most 1; minus a margin is negative, and its relative gap has no bound."""
_POLISH_S = 10.0
"""Seconds for the LP that re-solves a solution with its integers fixed."""


@dataclass(frozen=True)
class Outcome:
    """The best plan found for one model, and how it was found."""

    x: NDArray[np.float64] | None
    status: PlanStatus
    message: str
    gap: float | None = None
    rounds: int = 0
    attempts: tuple[Attempt, ...] = ()
    """Every solver call made for it, in order."""

    @property
    def solve_s(self) -> float:
        """Seconds spent in the solver."""
        return sum(attempt.seconds for attempt in self.attempts)


@dataclass
class _Run:
    """The state of one model's solves: its time, its best clear plan, its solver calls.

    Copies made with :func:`dataclasses.replace` (a pass on a fresh copy of the model, with its
    own budget) share the ``attempts`` list, so every solver call is recorded once, in order.
    """

    model: PlanModel
    solver: Backend
    options: SolverOptions
    budget: Budget
    attempts: list[Attempt] = field(default_factory=list)
    rounds: int = 0
    bound: float | None = None
    """A lower bound on the objective: the optimum of a model with fewer clearance rows."""
    best: tuple[NDArray[np.float64], float] | None = None
    """The best plan without conflicts so far, and its objective."""
    pins: dict[int, float] | None = None
    """Columns fixed in every solve (the team's allocation): plans are plans of the model, but
    the solver's bounds and optimality are not the model's."""

    def best_gap(self) -> float | None:
        """Relative gap between the best clear plan and the lower bound, when both are known."""
        if self.best is None or self.bound is None:
            return None
        return max(0.0, (self.best[1] - self.bound) / max(abs(self.best[1]), 1e-9))

    def keep(self, x: NDArray[np.float64]) -> None:
        objective = self.model.objective_value(x)
        if self.best is None or objective < self.best[1] - 1e-9:
            self.best = (x, objective)

    @property
    def solve_s(self) -> float:
        """Seconds spent in the solver so far."""
        return sum(attempt.seconds for attempt in self.attempts)

    def remaining(self) -> float:
        return self.budget.remaining()

    def encoding(self, fixed: Sequence[str]) -> str:
        """What a solve with the ``fixed`` agents pinned solves (see :attr:`Attempt.encoding`)."""
        free = [name for name in self.model.paths if name not in fixed]
        what = "all agents" if not fixed else ("seed" if not free else f"agent {', '.join(free)}")
        return f"{what}, guessed allocation" if self.pins else what

    def solve(
        self,
        milp: Model,
        limit: float,
        encoding: str,
        warm: NDArray[np.float64] | None = None,
        cutoff: float | None = None,
        quick: bool = False,
    ) -> SolverResult:
        start = _padded(warm, milp.num_cols) if warm is not None else None
        if start is not None and milp.max_violation(start) > 1e-6:
            start = None
        log.debug("solve: warm start %s, cutoff %s", "yes" if start is not None else "no", cutoff)
        gap = max(self.options.mip_gap, _FIRST_PLAN_GAP[self.model.settings.objective]) if quick else self.options.mip_gap
        options = replace(self.options, time_limit=max(limit, 0.05), warm_start=start, cutoff=cutoff, mip_gap=gap)
        return self._record(milp, encoding, options, self.solver.solve(milp, options))

    def polish(self, milp: Model, x: NDArray[np.float64]) -> NDArray[np.float64]:
        """``x`` with the integers kept and the continuous part re-solved as an LP (rows exact)."""
        if not milp.integer.any():
            return x
        options = replace(self.options, time_limit=_POLISH_S, warm_start=None)
        lp = self._record(milp, "polish", options, self.solver.solve(milp.with_integers_fixed(x), options))
        return lp.x if lp.x is not None and milp.max_violation(lp.x) <= milp.max_violation(x) + 1e-12 else x

    def _record(self, milp: Model, encoding: str, options: SolverOptions, result: SolverResult) -> SolverResult:
        """``result``, its :class:`Attempt` added to the run's record."""
        self.attempts.append(Attempt(
            encoding, self.model.settings.segments, milp.num_binaries, options.time_limit, result.status,
            result.objective, result.gap, result.time_s,
        ))
        return result


def solve_model(
    model: PlanModel,
    solver: Backend,
    options: SolverOptions,
    budget: Budget,
    improve: bool = True,
    allocated: bool = False,
    seed: NDArray[np.float64] | None = None,
) -> Outcome:
    """A plan of ``model`` found by the budget's first deadline, then the best one by its deadline.

    The first solve stops at the solver's first plan (finding one is often the hard part, and
    the caller may rather try more segments); the rest of the time improves it, with the
    plan as warm start and cutoff, and proves it optimal where it can.  Without ``improve``
    the first plan without collisions is the answer (``optimal`` only if the solver proved it).
    ``allocated``: every team task goes to the agent a greedy guess picks
    (:mod:`autotamp.planner.allocate`), and the answer is at best ``feasible``.
    ``seed``: the waypoints of a plan without collisions (in the model's columns), the best plan
    until a better one is found.
    """
    pins = model.allocation_pins() if allocated else None
    run = _Run(model, solver, options, budget, pins=pins)
    priority = budget.shares.priority
    if seed is not None and _keep_seed(run, seed) and improve and len(model.paths) > 1:
        # One agent at a time against the others pinned (for one agent that is the joint solve below).
        _refine(run, run.best[0], budget.part(priority))
    first = _lazy(run, budget.until_first(), fixed=(), among=None, warm=None, rounds=1, quick=True)
    if first.x is None and first.status is PlanStatus.TIMEOUT and run.best is not None and improve:
        # No better plan than the seed by the first deadline: the rest of the time improves the seed.
        return _outcome(run, _lazy(run, budget.part(), fixed=(), among=None, warm=run.best[0]))
    if first.status in (PlanStatus.INFEASIBLE, PlanStatus.ERROR) or first.x is None:
        return _outcome(run, first)
    clear = first.x if first.status.found else _first_clear(run, first.x, quick=not improve)
    if clear is None:
        # No plan without collisions in the time to find one: the caller may try more segments.
        return _outcome(run, _Lazy(PlanStatus.TIMEOUT, first.x))
    if not improve:
        return _outcome(run, first, told="" if first.status is PlanStatus.OPTIMAL else "first plan without collisions")
    if not first.status.found:
        _refine(run, clear, budget.part(priority))
    warm = run.best[0] if run.best is not None else first.x
    return _outcome(run, _lazy(run, budget.part(), fixed=(), among=None, warm=warm))


def _keep_seed(run: _Run, seed: NDArray[np.float64]) -> bool:
    """Whether the seed's waypoints complete to a solution of the model (every agent pinned),
    which is then kept as the best plan."""
    fixed = list(run.model.paths)
    milp = run.model.model(fixed, seed, run.pins)
    result = run.solve(milp, run.budget.first_remaining(), run.encoding(fixed), quick=True)
    if result.x is None:
        log.debug("seed: no solution of the model with its waypoints (%s)", result.status)
        return False
    x = run.polish(milp, result.x)
    if run.model.clearance_conflicts(x):
        return False
    run.keep(x)
    return True


def _first_clear(run: _Run, x: NDArray[np.float64], quick: bool) -> NDArray[np.float64] | None:
    """A plan without collisions by the first deadline: the prioritized pass from ``x``, else joint rounds.

    ``quick``: every stage of the pass stops at its solver's first plan.
    """
    clear = _prioritized(run, x, run.budget.until_first(run.budget.shares.priority), quick)
    if clear is None:
        joint = _lazy(run, run.budget.until_first(), fixed=(), among=None, warm=x, quick=True)
        clear = joint.x if joint.status.found else None
    return clear


def _refine(run: _Run, x: NDArray[np.float64], budget: Budget) -> None:
    """Re-plan one agent at a time against all the others (pinned), keeping every improvement.

    Each agent may keep its trajectory, so the objective never gets worse; passes stop
    when one improves nothing or the ``budget`` is spent.
    """
    fresh = run.model.fresh_copy()
    local = replace(run, model=fresh, budget=budget, best=None)
    names = list(fresh.paths)
    local.keep(x[: fresh.base_columns])
    improved = True
    while improved:
        improved = False
        for agent in names:
            if local.remaining() <= 0:
                break
            others = [n for n in names if n != agent]
            among = fresh.pairs_with(agent, others)
            before = local.best[1]
            stage = _lazy(local, budget.part(), fixed=others, among=among, warm=local.best[0])
            if stage.status.found and stage.x is not None:
                local.keep(stage.x)
                improved |= local.best[1] < before - 1e-6
    run.rounds = local.rounds
    run.keep(local.best[0])


def _outcome(run: _Run, last: _Lazy, told: str = "") -> Outcome:
    """The final answer: the last joint rounds if they settled at an optimum, else the best clear plan.

    ``told``: the message for a plan that stands as found (else the rounds' own, or "time limit").
    """
    attempts = tuple(run.attempts)
    if last.status is PlanStatus.OPTIMAL:
        return Outcome(last.x, last.status, last.message, 0.0 if last.gap is None else last.gap, run.rounds, attempts)
    if last.status in (PlanStatus.INFEASIBLE, PlanStatus.ERROR) and run.best is None:
        return Outcome(None, last.status, last.message, None, run.rounds, attempts)
    if run.best is None:
        why = "time limit reached before a plan" + ("" if last.x is None else " without collisions")
        return Outcome(None, PlanStatus.TIMEOUT, why, None, run.rounds, attempts)
    stopped = last.status is PlanStatus.TIMEOUT and last.x is not None and last.message
    message = told or stopped or "time limit reached; best collision-free plan so far"
    return Outcome(run.best[0], PlanStatus.FEASIBLE, message, run.best_gap(), run.rounds, attempts)


@dataclass(frozen=True)
class _Lazy:
    """How rounds of lazy clearance ended."""

    status: PlanStatus
    """``optimal`` or ``feasible``: a plan without conflicts (optimal only for joint rounds that
    proved it); ``timeout``: out of time or rounds (``x``: the last plan, conflicts and all);
    ``infeasible`` or ``error``: the solver's answer."""
    x: NDArray[np.float64] | None
    message: str = ""
    gap: float | None = None


def _lazy(
    run: _Run,
    budget: Budget,
    fixed: Sequence[str],
    among: list[tuple[str, str]] | None,
    warm: NDArray[np.float64] | None,
    rounds: int | None = None,
    quick: bool = False,
) -> _Lazy:
    """Rounds of solve, check clearance, add rows, until the plan is clear or time (or ``rounds``) is up.

    The rounds end by the ``budget``'s deadline or the run's, whichever comes first.  With
    ``fixed`` agents pinned, only clearance ``among`` the given agent pairs is checked.
    Joint rounds look only for plans better than the best clear one known; ``quick`` rounds
    stop at the solver's first plan.
    """
    deadline = min(run.budget.deadline(), budget.deadline())
    x = warm
    joint = not fixed
    encoding = run.encoding(fixed)
    done = 0
    while True:
        left = deadline - time.perf_counter()
        if left <= 0 or (rounds is not None and done >= rounds):
            return _Lazy(PlanStatus.TIMEOUT, x)
        if joint and run.best_gap() is not None and run.best_gap() <= run.options.mip_gap:
            return _Lazy(PlanStatus.OPTIMAL, run.best[0], "optimal within the gap", run.best_gap())
        milp = run.model.model(fixed, x, run.pins)
        cutoff = run.best[1] - 1e-6 if joint and run.best is not None else None
        result = run.solve(milp, left, encoding, warm=x, cutoff=cutoff, quick=quick)
        if result.x is None and cutoff is not None and result.status is PlanStatus.INFEASIBLE:
            if run.pins:
                return _Lazy(PlanStatus.FEASIBLE, run.best[0], "no better plan with the guessed allocation")
            return _Lazy(PlanStatus.OPTIMAL, run.best[0], "optimal: no plan better than the clear one", 0.0)
        if result.x is None:
            failed = result.status in (PlanStatus.INFEASIBLE, PlanStatus.ERROR)
            return _Lazy(result.status if failed else PlanStatus.TIMEOUT, None if failed else x, message=result.message)
        x = run.polish(milp, result.x)
        log.debug("%s round: %s in %.2fs, objective %.4f, %d binaries", "joint" if joint else f"stage {list(set(run.model.paths) - set(fixed))}", result.status, result.time_s, result.objective, milp.num_binaries)
        if joint and not run.pins and result.objective is not None and result.gap is not None:
            # The model has fewer clearance rows than the real problem: its dual bound is valid.
            run.bound = max(run.bound or -np.inf, result.objective - abs(result.objective) * result.gap)
        close = run.model.clearance_conflicts(x, among)
        log.debug("  %d segment pairs too close", len(close))
        if not close or run.model.add_pairs(close) == 0:
            if joint:
                run.keep(x)
            proven = not run.pins and result.status is PlanStatus.OPTIMAL and (result.gap or 0.0) <= run.options.mip_gap + 1e-12
            status = PlanStatus.OPTIMAL if joint and proven else PlanStatus.FEASIBLE
            return _Lazy(status, x, result.message, result.gap)
        run.rounds += 1
        done += 1


def _prioritized(run: _Run, start: NDArray[np.float64], budget: Budget, quick: bool) -> NDArray[np.float64] | None:
    """A collision-free plan from re-planning agents one at a time within ``budget`` (None if a stage fails).

    An agent whose path already keeps clear of the agents before it keeps it.  The stages work
    on a fresh copy of the model (same columns, no clearance rows yet): rows added in the joint
    rounds can tie two pinned agents that collide in ``start``.
    """
    fresh = run.model.fresh_copy()
    stages = replace(run, model=fresh, budget=budget)
    finish = {name: path.finish.value(start) for name, path in fresh.paths.items()}
    order = sorted(fresh.paths, key=lambda name: finish[name])
    x = start[: fresh.base_columns]
    for index, agent in enumerate(order):
        planned = order[:index]
        if not fresh.clearance_conflicts(x, fresh.pairs_with(agent, planned)):
            continue
        if budget.remaining() <= 0:
            return None
        # An even share of the time left for each agent still to come: first half of it with
        # everyone else pinned (a small single-agent solve); if that cannot work, the agents
        # still to come may move too.
        share = 1 / (len(order) - index)
        others = [n for n in order if n != agent]
        stage = _stage(stages, agent, planned, others, x, budget.part(share / 2), quick)
        if not stage.status.found or stage.x is None:
            stage = _stage(stages, agent, planned, planned, x, budget.part(share), quick)
        if not stage.status.found or stage.x is None:
            log.debug("prioritized pass failed at %s: %s", agent, stage.status)
            return None
        x = stage.x
    run.rounds = stages.rounds
    if fresh.clearance_conflicts(x):
        return None
    run.keep(x)
    return x


def plan_agent(
    model: PlanModel,
    solver: Backend,
    options: SolverOptions,
    agent: str,
    avoid: Sequence[str],
    x: NDArray[np.float64],
    budget: Budget,
    quick: bool = True,
) -> Outcome:
    """``agent`` planned in ``model`` with every other agent pinned to its waypoints in ``x``,
    clear of the ``avoid`` agents (rows for the segment pairs found too close, added lazily)."""
    run = _Run(model, solver, options, budget)
    others = [name for name in model.paths if name != agent]
    stage = _stage(run, agent, avoid, others, x, budget, quick)
    found = stage.status.found and stage.x is not None
    status = PlanStatus.FEASIBLE if found else stage.status
    return Outcome(stage.x if found else None, status, stage.message, rounds=run.rounds, attempts=tuple(run.attempts))


def _stage(
    run: _Run, agent: str, avoid: Sequence[str], fixed: Sequence[str], x: NDArray[np.float64], budget: Budget, quick: bool
) -> _Lazy:
    """Lazy rounds for ``agent`` against the ``avoid`` agents, the ``fixed`` ones pinned to ``x``;
    the pairs ``x`` already brings too close get their rows before the first solve."""
    among = run.model.pairs_with(agent, avoid)
    run.model.add_pairs(run.model.clearance_conflicts(x, among))
    return _lazy(run, budget, fixed=fixed, among=among, warm=x, quick=quick)


def _padded(x: NDArray[np.float64], size: int) -> NDArray[np.float64]:
    """``x`` extended with zeros for columns added since (new clearance binaries)."""
    return x[:size] if x.size >= size else np.concatenate([x, np.zeros(size - x.size)])
