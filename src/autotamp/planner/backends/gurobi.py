"""The Gurobi back end (optional: ``pip install 'autotamp[gurobi]'`` and a licence that fits the model).

gurobipy from PyPI carries a size-limited licence (2000 variables and 2000 linear constraints);
a model over that limit comes back as status ``error`` with a message saying so, never as a
crash.
"""

from __future__ import annotations

import math
import time

import numpy as np

from autotamp.planner.backends import SolverOptions, SolverResult, infeasible_on_its_face
from autotamp.planner.model import Model
from autotamp.planner.status import PlanStatus

__all__ = ["GurobiBackend"]

_SIZE_LIMIT_ERROR = 10010


class GurobiBackend:
    name = "gurobi"

    def solve(self, model: Model, options: SolverOptions) -> SolverResult:
        started = time.perf_counter()
        if (answer := infeasible_on_its_face(model)) is not None:
            return answer
        try:
            import gurobipy as gp
        except ImportError:
            return SolverResult(PlanStatus.ERROR, message="gurobipy is not installed: pip install 'autotamp[gurobi]', or use --solver highs")
        try:
            with gp.Env(empty=True) as env:
                env.setParam("OutputFlag", int(options.verbose))
                env.start()
                with gp.Model(env=env) as m:
                    x = _load(gp, m, model, options)
                    m.optimize()
                    return _result(gp, m, x, model, time.perf_counter() - started)
        except gp.GurobiError as problem:
            if getattr(problem, "errno", None) == _SIZE_LIMIT_ERROR or "size-limited" in str(problem).lower():
                return SolverResult(
                    PlanStatus.ERROR,
                    time_s=time.perf_counter() - started,
                    message=(
                        f"Gurobi's licence is too small for this model ({model.num_cols} variables, {model.num_rows} rows; "
                        "the pip licence allows 2000 of each): install a full licence or use --solver highs"
                    ),
                )
            return SolverResult(PlanStatus.ERROR, time_s=time.perf_counter() - started, message=f"Gurobi failed: {problem}")


def _load(gp, m, model: Model, options: SolverOptions):
    m.Params.TimeLimit = max(options.time_limit, 0.01)
    m.Params.MIPGap = options.mip_gap
    m.Params.Threads = options.threads
    m.Params.Seed = options.seed
    if options.cutoff is not None and model.integer.any():
        m.Params.Cutoff = options.cutoff
    kinds = np.where(model.integer, gp.GRB.BINARY, gp.GRB.CONTINUOUS)
    for j in np.flatnonzero(model.integer):
        if model.col_lower[j] != 0.0 or model.col_upper[j] != 1.0:
            kinds[j] = gp.GRB.INTEGER
    x = m.addMVar(model.num_cols, lb=model.col_lower, ub=model.col_upper, vtype=kinds.tolist()).tolist()
    for r in range(model.num_rows):
        lo, hi = model.row_lower[r], model.row_upper[r]
        span = slice(model.start[r], model.start[r + 1])
        expr = gp.LinExpr(model.value[span].tolist(), [x[i] for i in model.index[span]])
        if lo == hi:
            m.addLConstr(expr, gp.GRB.EQUAL, lo)
            continue
        if math.isfinite(hi):
            m.addLConstr(expr, gp.GRB.LESS_EQUAL, hi)
        if math.isfinite(lo):
            m.addLConstr(expr, gp.GRB.GREATER_EQUAL, lo)
    nonzero = np.flatnonzero(model.cost)
    m.setObjective(gp.LinExpr(model.cost[nonzero].tolist(), [x[i] for i in nonzero]) + model.offset, gp.GRB.MINIMIZE)
    if options.warm_start is not None:
        for var, value in zip(x, options.warm_start):
            var.Start = float(value)
    return x


def _result(gp, m, x, model: Model, elapsed: float) -> SolverResult:
    status = m.Status
    has_point = m.SolCount > 0
    values = np.array([v.X for v in x]) if has_point else None
    objective = float(m.ObjVal) if has_point else None
    gap = (float(m.MIPGap) if model.integer.any() else 0.0) if has_point else None
    if status == gp.GRB.OPTIMAL:
        return SolverResult(PlanStatus.OPTIMAL, values, objective, gap, elapsed, "Optimal")
    if status in (gp.GRB.INFEASIBLE, gp.GRB.INF_OR_UNBD, gp.GRB.CUTOFF):
        return SolverResult(PlanStatus.INFEASIBLE, None, None, None, elapsed, "Infeasible")
    if status in (gp.GRB.TIME_LIMIT, gp.GRB.INTERRUPTED, gp.GRB.NODE_LIMIT, gp.GRB.SOLUTION_LIMIT):
        if has_point:
            return SolverResult(PlanStatus.FEASIBLE, values, objective, gap, elapsed, "Time limit reached; best plan so far")
        return SolverResult(PlanStatus.TIMEOUT, None, None, None, elapsed, "Time limit reached; no plan found")
    return SolverResult(PlanStatus.ERROR, values, objective, gap, elapsed, f"Gurobi stopped with status {status}")
