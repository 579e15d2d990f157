"""The methods of the evaluation and the interface they speak: ``method.run(case, world, tools) -> Attempt``.

The interface (:class:`Case`, :class:`Attempt`, :class:`Tools`, :class:`Method`, the failure
classes) is what :mod:`autotamp.baselines` builds on and :mod:`autotamp.evaluate` runs; the
project's own methods live here too: the AutoTAMP loop and its ablations, the offline translator
and the oracle.  Every method by name, baselines included, is :mod:`autotamp.evaluate.methods`.
"""

from autotamp.methods.case import Case
from autotamp.methods.failures import FAILURE_CLASSES, FailureClass, failure_of_plan_result
from autotamp.methods.interface import Attempt, Method, PlannerFn, Tools
from autotamp.methods.loop import AutoTAMP, Offline, loop_attempt
from autotamp.methods.oracle import Oracle

__all__ = [
    "FAILURE_CLASSES",
    "Attempt",
    "AutoTAMP",
    "Case",
    "FailureClass",
    "Method",
    "Offline",
    "Oracle",
    "PlannerFn",
    "Tools",
    "failure_of_plan_result",
    "loop_attempt",
]
