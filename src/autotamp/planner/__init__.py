"""The STL planner: verified piecewise-linear timed waypoints for every agent, from a MILP.

``plan(scenario, spec, SolveOptions(...)) -> PlanResult``; see docs/planner.md for the encoding,
the search (its :class:`Budget`, the :class:`PlanStatus` of every layer, the :class:`Attempt`
record of each solver call) and its measured performance.
"""

from autotamp.planner.budget import Budget, Shares
from autotamp.planner.options import SolveOptions
from autotamp.planner.result import Attempt, Diagnosis, PlanFileError, PlanResult, SolverInfo, load_plan_json
from autotamp.planner.solve import plan
from autotamp.planner.status import PlanStatus

__all__ = [
    "plan", "SolveOptions", "PlanResult", "PlanStatus", "Attempt", "Budget", "Shares", "SolverInfo", "Diagnosis",
    "load_plan_json", "PlanFileError",
]
