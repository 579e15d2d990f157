"""The HiGHS back end (highspy): the whole model passed in one call, no licence needed."""

from __future__ import annotations

import time

import highspy
import numpy as np

from autotamp.planner.backends import SolverOptions, SolverResult, infeasible_on_its_face
from autotamp.planner.model import Model
from autotamp.planner.status import PlanStatus

__all__ = ["HighsBackend"]

_STATUS = highspy.HighsModelStatus


class HighsBackend:
    """Solves a :class:`Model` with HiGHS's branch-and-cut (or its simplex for a pure LP)."""

    name = "highs"

    def solve(self, model: Model, options: SolverOptions) -> SolverResult:
        started = time.perf_counter()
        if (answer := infeasible_on_its_face(model)) is not None:
            return answer
        h = _new_highs()
        h.setOptionValue("output_flag", bool(options.verbose))
        h.setOptionValue("time_limit", float(max(options.time_limit, 0.01)))
        h.setOptionValue("mip_rel_gap", float(options.mip_gap))
        h.setOptionValue("random_seed", int(options.seed))
        h.setOptionValue("threads", int(options.threads))
        if options.cutoff is not None and model.integer.any():
            h.setOptionValue("objective_bound", float(options.cutoff))
        h.passModel(_as_lp(model))
        if options.warm_start is not None and model.integer.any():
            solution = highspy.HighsSolution()
            solution.col_value = np.asarray(options.warm_start, dtype=float)
            solution.value_valid = True
            h.setSolution(solution)
        h.run()
        elapsed = time.perf_counter() - started
        return _result(h, model, elapsed)


def _new_highs() -> highspy.Highs:
    """A HiGHS instance that stays quiet until told otherwise.

    The public ``highspy.Highs`` wrapper prints a banner to stdout from its constructor, before any
    option can be set, which would corrupt CLI output; its core class (same solver, no Python
    callbacks, which this back end does not use) does not.
    """
    core = getattr(getattr(highspy, "_core", None), "_Highs", None)
    return core() if core is not None else highspy.Highs()


def _as_lp(model: Model) -> highspy.HighsLp:
    lp = highspy.HighsLp()
    lp.num_col_ = model.num_cols
    lp.num_row_ = model.num_rows
    lp.col_cost_ = model.cost
    lp.offset_ = model.offset
    lp.col_lower_ = model.col_lower
    lp.col_upper_ = model.col_upper
    lp.row_lower_ = model.row_lower
    lp.row_upper_ = model.row_upper
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.num_col_ = model.num_cols
    lp.a_matrix_.num_row_ = model.num_rows
    lp.a_matrix_.start_ = model.start
    lp.a_matrix_.index_ = model.index
    lp.a_matrix_.value_ = model.value
    if model.integer.any():
        kinds = np.where(model.integer, highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous)
        lp.integrality_ = kinds.tolist()
    return lp


def _result(h: highspy.Highs, model: Model, elapsed: float) -> SolverResult:
    status = h.getModelStatus()
    info = h.getInfo()
    is_mip = bool(model.integer.any())
    has_point = int(info.primal_solution_status) == 2  # kSolutionStatusFeasible
    x = np.array(h.getSolution().col_value, dtype=float) if has_point else None
    objective = float(info.objective_function_value) if has_point else None
    gap = float(info.mip_gap) if (is_mip and has_point and np.isfinite(info.mip_gap)) else (0.0 if has_point else None)
    text = h.modelStatusToString(status)
    if status == _STATUS.kOptimal:
        return SolverResult(PlanStatus.OPTIMAL, x, objective, gap, elapsed, text)
    if status in (_STATUS.kInfeasible, _STATUS.kUnboundedOrInfeasible):
        return SolverResult(PlanStatus.INFEASIBLE, None, None, None, elapsed, text)
    limits = (_STATUS.kTimeLimit, _STATUS.kIterationLimit, _STATUS.kSolutionLimit, _STATUS.kInterrupt)
    if status in limits:
        if x is not None:
            return SolverResult(PlanStatus.FEASIBLE, x, objective, gap, elapsed, f"{text}; best plan so far")
        return SolverResult(PlanStatus.TIMEOUT, None, None, None, elapsed, f"{text}; no plan found")
    return SolverResult(PlanStatus.ERROR, x, objective, gap, elapsed, f"HiGHS stopped: {text}")
