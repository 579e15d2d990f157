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
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.backends import Backend, SolverOptions, SolverResult
from autotamp.planner.build import PlanModel
from autotamp.planner.model import Model

__all__ = ["Outcome", "solve_model", "plan_agent"]

log = logging.getLogger(__name__)

_FIRST_PLAN_GAP = 1.0
"""Relative gap at which a first-plan solve stops: any plan (the objective is a sum of times)."""
_PRIORITY_SHARE = 0.5
"""Share of the time left that the prioritized pass may use."""


@dataclass
class Outcome:
    """The best plan found for one model, and how it was found."""

    x: NDArray[np.float64] | None
    status: str
    message: str
    gap: float | None = None
    rounds: int = 0
    solve_s: float = 0.0


@dataclass
class _Run:
    model: PlanModel
    solver: Backend
    options: SolverOptions
    deadline: float
    solve_s: float = 0.0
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

    def remaining(self) -> float:
        return self.deadline - time.perf_counter()

    def solve(
        self,
        milp: Model,
        limit: float,
        warm: NDArray[np.float64] | None = None,
        cutoff: float | None = None,
        quick: bool = False,
    ) -> SolverResult:
        start = _padded(warm, milp.num_cols) if warm is not None else None
        if start is not None and milp.max_violation(start) > 1e-6:
            start = None
        log.debug("solve: warm start %s, cutoff %s", "yes" if start is not None else "no", cutoff)
        gap = max(self.options.mip_gap, _FIRST_PLAN_GAP) if quick else self.options.mip_gap
        options = replace(self.options, time_limit=max(limit, 0.05), warm_start=start, cutoff=cutoff, mip_gap=gap)
        result = self.solver.solve(milp, options)
        self.solve_s += result.time_s
        return result

    def polish(self, milp: Model, x: NDArray[np.float64]) -> NDArray[np.float64]:
        """``x`` with the integers kept and the continuous part re-solved as an LP (rows exact)."""
        if not milp.integer.any():
            return x
        lp = self.solver.solve(milp.with_integers_fixed(x), replace(self.options, time_limit=10.0, warm_start=None))
        self.solve_s += lp.time_s
        return lp.x if lp.x is not None and milp.max_violation(lp.x) <= milp.max_violation(x) + 1e-12 else x


def solve_model(
    model: PlanModel,
    solver: Backend,
    options: SolverOptions,
    find_limit: float,
    time_limit: float,
    improve: bool = True,
    allocated: bool = False,
    seed: NDArray[np.float64] | None = None,
) -> Outcome:
    """A plan of ``model`` found within ``find_limit`` seconds, then the best one within ``time_limit``.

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
    run = _Run(model, solver, options, time.perf_counter() + time_limit, pins=pins)
    find_by = time.perf_counter() + find_limit
    if seed is not None and _keep_seed(run, seed, find_limit) and improve:
        _refine(run, run.best[0], run.remaining() * _PRIORITY_SHARE)
    first = _lazy(run, find_limit, fixed=(), among=None, warm=None, rounds=1, quick=True)
    if first.status in ("infeasible", "error") or first.x is None:
        return _outcome(run, first)
    clear = first.x if first.status == "settled" else _first_clear(run, first.x, find_by, quick=not improve)
    if clear is None:
        # No plan without collisions in the time to find one: the caller may try more segments.
        return _outcome(run, _Lazy("stopped", first.x))
    if not improve:
        return _outcome(run, first if first.optimal else _Lazy("stopped", clear, message="first plan without collisions"))
    if first.status != "settled":
        _refine(run, clear, run.remaining() * _PRIORITY_SHARE)
    warm = run.best[0] if run.best is not None else first.x
    return _outcome(run, _lazy(run, run.remaining(), fixed=(), among=None, warm=warm))


def _keep_seed(run: _Run, seed: NDArray[np.float64], limit: float) -> bool:
    """Whether the seed's waypoints complete to a solution of the model (every agent pinned),
    which is then kept as the best plan."""
    milp = run.model.model(list(run.model.paths), seed, run.pins)
    result = run.solve(milp, limit, quick=True)
    if result.x is None:
        log.debug("seed: no solution of the model with its waypoints (%s)", result.status)
        return False
    x = run.polish(milp, result.x)
    if run.model.clearance_conflicts(x):
        return False
    run.keep(x)
    return True


def _first_clear(run: _Run, x: NDArray[np.float64], find_by: float, quick: bool) -> NDArray[np.float64] | None:
    """A plan without collisions by ``find_by``: the prioritized pass from ``x``, else joint rounds.

    ``quick``: every stage of the pass stops at its solver's first plan.
    """
    clear = _prioritized(run, x, (find_by - time.perf_counter()) * _PRIORITY_SHARE, quick)
    if clear is None:
        joint = _lazy(run, find_by - time.perf_counter(), fixed=(), among=None, warm=x, quick=True)
        clear = joint.x if joint.status == "settled" else None
    return clear


def _refine(run: _Run, x: NDArray[np.float64], limit: float) -> None:
    """Re-plan one agent at a time against all the others (pinned), keeping every improvement.

    Each agent may keep its trajectory, so the total finish time never gets worse; passes stop
    when one improves nothing or time is up.
    """
    deadline = time.perf_counter() + limit
    fresh = run.model.fresh_copy()
    local = replace(run, model=fresh, deadline=min(run.deadline, deadline), best=None)
    names = list(fresh.paths)
    local.keep(x[: fresh.base_columns])
    improved = True
    while improved:
        improved = False
        for agent in names:
            if time.perf_counter() >= local.deadline:
                break
            others = [n for n in names if n != agent]
            among = fresh.pairs_with(agent, others)
            before = local.best[1]
            stage = _lazy(local, local.deadline - time.perf_counter(), fixed=others, among=among, warm=local.best[0])
            if stage.status == "settled" and stage.x is not None:
                local.keep(stage.x)
                improved |= local.best[1] < before - 1e-6
    run.solve_s, run.rounds = local.solve_s, local.rounds
    run.keep(local.best[0])


def _outcome(run: _Run, last: _Lazy) -> Outcome:
    """The final answer: the last joint rounds if they settled at an optimum, else the best clear plan."""
    if last.optimal:
        return Outcome(last.x, "optimal", last.message, 0.0 if last.gap is None else last.gap, run.rounds, run.solve_s)
    if last.status in ("infeasible", "error") and run.best is None:
        return Outcome(None, last.status, last.message, None, run.rounds, run.solve_s)
    if run.best is None:
        if last.x is None:
            return Outcome(None, "timeout", "time limit reached before a plan", None, run.rounds, run.solve_s)
        return Outcome(None, "timeout", "time limit reached before a plan without collisions", None, run.rounds, run.solve_s)
    told = last.status == "stopped" and last.x is not None and last.message
    message = told or "time limit reached; best collision-free plan so far"
    return Outcome(run.best[0], "feasible", message, run.best_gap(), run.rounds, run.solve_s)


@dataclass
class _Lazy:
    status: str
    """``settled`` (a plan without conflicts), ``stopped`` (out of time), ``infeasible`` or ``error``."""
    x: NDArray[np.float64] | None
    optimal: bool = False
    message: str = ""
    gap: float | None = None


def _lazy(
    run: _Run,
    limit: float,
    fixed: Sequence[str],
    among: list[tuple[str, str]] | None,
    warm: NDArray[np.float64] | None,
    rounds: int | None = None,
    quick: bool = False,
) -> _Lazy:
    """Rounds of solve, check clearance, add rows, until the plan is clear or time (or ``rounds``) is up.

    With ``fixed`` agents pinned, only clearance ``among`` the given agent pairs is checked.
    Joint rounds look only for plans better than the best clear one known; ``quick`` rounds
    stop at the solver's first plan.
    """
    deadline = min(run.deadline, time.perf_counter() + limit)
    x = warm
    joint = not fixed
    done = 0
    while True:
        left = deadline - time.perf_counter()
        if left <= 0 or (rounds is not None and done >= rounds):
            return _Lazy("stopped", x)
        if joint and run.best_gap() is not None and run.best_gap() <= run.options.mip_gap:
            return _Lazy("settled", run.best[0], True, "optimal within the gap", run.best_gap())
        milp = run.model.model(fixed, x, run.pins)
        cutoff = run.best[1] - 1e-6 if joint and run.best is not None else None
        result = run.solve(milp, left, warm=x, cutoff=cutoff, quick=quick)
        if result.x is None and cutoff is not None and result.status == "infeasible":
            if run.pins:
                return _Lazy("settled", run.best[0], False, "no better plan with the guessed allocation")
            return _Lazy("settled", run.best[0], True, "optimal: no plan better than the clear one", 0.0)
        if result.x is None:
            status = result.status if result.status in ("infeasible", "error") else "stopped"
            return _Lazy(status, x if status == "stopped" else None, message=result.message)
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
            proven = not run.pins and result.status == "optimal" and (result.gap or 0.0) <= run.options.mip_gap + 1e-12
            return _Lazy("settled", x, joint and proven, result.message, result.gap)
        run.rounds += 1
        done += 1


def _prioritized(run: _Run, start: NDArray[np.float64], limit: float, quick: bool) -> NDArray[np.float64] | None:
    """A collision-free plan from re-planning agents one at a time (None if a stage fails).

    An agent whose path already keeps clear of the agents before it keeps it.  The stages work
    on a fresh copy of the model (same columns, no clearance rows yet): rows added in the joint
    rounds can tie two pinned agents that collide in ``start``.
    """
    deadline = time.perf_counter() + limit
    fresh = run.model.fresh_copy()
    stages = replace(run, model=fresh, deadline=min(run.deadline, deadline))
    finish = {name: path.finish.value(start) for name, path in fresh.paths.items()}
    order = sorted(fresh.paths, key=lambda name: finish[name])
    x = start[: fresh.base_columns]
    for index, agent in enumerate(order):
        planned = order[:index]
        if not fresh.clearance_conflicts(x, fresh.pairs_with(agent, planned)):
            continue
        budget = (deadline - time.perf_counter()) / (len(order) - index)
        if budget <= 0:
            return None
        # First with everyone else pinned (a small single-agent solve); if that cannot work,
        # the agents still to come may move too.
        others = [n for n in order if n != agent]
        stage = _stage(stages, agent, planned, others, x, budget / 2, quick)
        if stage.status != "settled" or stage.x is None:
            budget = (deadline - time.perf_counter()) / (len(order) - index)
            stage = _stage(stages, agent, planned, planned, x, budget, quick)
        if stage.status != "settled" or stage.x is None:
            log.debug("prioritized pass failed at %s: %s", agent, stage.status)
            return None
        x = stage.x
    run.solve_s, run.rounds = stages.solve_s, stages.rounds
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
    limit: float,
    quick: bool = True,
) -> Outcome:
    """``agent`` planned in ``model`` with every other agent pinned to its waypoints in ``x``,
    clear of the ``avoid`` agents (rows for the segment pairs found too close, added lazily)."""
    run = _Run(model, solver, options, time.perf_counter() + limit)
    others = [name for name in model.paths if name != agent]
    stage = _stage(run, agent, avoid, others, x, limit, quick)
    found = stage.status == "settled" and stage.x is not None
    status = "feasible" if found else {"stopped": "timeout"}.get(stage.status, stage.status)
    return Outcome(stage.x if found else None, status, stage.message, rounds=run.rounds, solve_s=run.solve_s)


def _stage(
    run: _Run, agent: str, avoid: Sequence[str], fixed: Sequence[str], x: NDArray[np.float64], limit: float, quick: bool
) -> _Lazy:
    """Lazy rounds for ``agent`` against the ``avoid`` agents, the ``fixed`` ones pinned to ``x``;
    the pairs ``x`` already brings too close get their rows before the first solve."""
    among = run.model.pairs_with(agent, avoid)
    run.model.add_pairs(run.model.clearance_conflicts(x, among))
    return _lazy(run, limit, fixed=fixed, among=among, warm=x, quick=quick)


def _padded(x: NDArray[np.float64], size: int) -> NDArray[np.float64]:
    """``x`` extended with zeros for columns added since (new clearance binaries)."""
    return x[:size] if x.size >= size else np.concatenate([x, np.zeros(size - x.size)])
