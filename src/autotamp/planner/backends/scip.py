"""The SCIP back end (optional: ``pip install pyscipopt``): a second open-source opinion."""

from __future__ import annotations

import math
import time

import numpy as np

from autotamp.planner.backends import SolverOptions, SolverResult, infeasible_on_its_face
from autotamp.planner.model import Model
from autotamp.planner.status import PlanStatus

__all__ = ["ScipBackend"]


class ScipBackend:
    name = "scip"

    def solve(self, model: Model, options: SolverOptions) -> SolverResult:
        started = time.perf_counter()
        if (answer := infeasible_on_its_face(model)) is not None:
            return answer
        try:
            import pyscipopt
        except ImportError:
            return SolverResult(PlanStatus.ERROR, message="pyscipopt is not installed: pip install pyscipopt, or use --solver highs")
        m = pyscipopt.Model()
        m.hideOutput(not options.verbose)
        m.setParam("limits/time", max(options.time_limit, 0.01))
        m.setParam("limits/gap", options.mip_gap)
        m.setParam("randomization/randomseedshift", int(options.seed))
        m.setParam("parallel/maxnthreads", int(options.threads))
        x = [
            m.addVar(
                lb=_finite(model.col_lower[j]),
                ub=_finite(model.col_upper[j]),
                vtype="I" if model.integer[j] else "C",
            )
            for j in range(model.num_cols)
        ]
        for r in range(model.num_rows):
            span = slice(model.start[r], model.start[r + 1])
            expr = pyscipopt.quicksum(float(c) * x[i] for c, i in zip(model.value[span], model.index[span]))
            lo, hi = model.row_lower[r], model.row_upper[r]
            if math.isfinite(lo) and math.isfinite(hi):
                m.addCons(expr == lo if lo == hi else (lo <= expr) <= hi)
            elif math.isfinite(hi):
                m.addCons(expr <= hi)
            elif math.isfinite(lo):
                m.addCons(expr >= lo)
        m.setObjective(pyscipopt.quicksum(float(model.cost[j]) * x[j] for j in np.flatnonzero(model.cost)) + model.offset, "minimize")
        if options.cutoff is not None and model.integer.any():
            m.setObjlimit(options.cutoff)
        if options.warm_start is not None:
            sol = m.createSol()
            for var, value in zip(x, options.warm_start):
                m.setSolVal(sol, var, float(value))
            m.addSol(sol, free=True)
        m.optimize()
        return _result(m, x, model, time.perf_counter() - started)


def _finite(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def _result(m, x, model: Model, elapsed: float) -> SolverResult:
    status = m.getStatus()
    has_point = m.getNSols() > 0
    values = None
    objective = gap = None
    if has_point:
        best = m.getBestSol()
        values = np.array([m.getSolVal(best, v) for v in x])
        objective = float(m.getSolObjVal(best))
        gap = float(m.getGap()) if model.integer.any() else 0.0
    if status in ("optimal", "gaplimit"):
        return SolverResult(PlanStatus.OPTIMAL, values, objective, gap, elapsed, "Optimal")
    if status in ("infeasible", "inforunbd"):
        return SolverResult(PlanStatus.INFEASIBLE, None, None, None, elapsed, "Infeasible")
    if status in ("timelimit", "userinterrupt", "nodelimit", "sollimit", "bestsollimit"):
        if has_point:
            return SolverResult(PlanStatus.FEASIBLE, values, objective, gap, elapsed, "Time limit reached; best plan so far")
        return SolverResult(PlanStatus.TIMEOUT, None, None, None, elapsed, "Time limit reached; no plan found")
    return SolverResult(PlanStatus.ERROR, values, objective, gap, elapsed, f"SCIP stopped with status {status}")
