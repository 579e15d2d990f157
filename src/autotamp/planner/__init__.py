"""The STL planner: verified piecewise-linear timed waypoints for every agent, from a MILP.

``plan(scenario, spec, SolveOptions(...)) -> PlanResult``; see docs/planner.md for the encoding
and its measured performance.
"""

from autotamp.planner.result import Diagnosis, PlanFileError, PlanResult, SolverInfo, load_plan_json
from autotamp.planner.solve import SolveOptions, plan

__all__ = ["plan", "SolveOptions", "PlanResult", "SolverInfo", "Diagnosis", "load_plan_json", "PlanFileError"]
