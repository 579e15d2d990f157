"""The success checker (the paper's "hard-coded checkers", made general).

A case succeeds exactly when the method's plan passes :func:`autotamp.verify.verify_plan` in the
case's scenario (its starts, goals and hard time limit) against the case's GOLD STL: the gold
spec holds under the exact continuous-time monitor, no agent exceeds vmax, no robot box touches
an obstacle, leaves the workspace or comes within the clearance of another robot on the
continuous path, and every agent finishes within the limit.  The STL the method planned for is
never trusted: a plan for the wrong task is a ``semantic`` failure.  The failure classes are
:mod:`autotamp.methods.failures` (re-exported here).
"""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.methods.case import Case
from autotamp.methods.failures import FAILURE_CLASSES, FailureClass
from autotamp.stl.parser import parse
from autotamp.trajectory import Plan
from autotamp.verify import Verification, verify_plan

__all__ = [
    "FAILURE_CLASSES",
    "FailureClass",
    "Judgement",
    "judge",
    "judge_missing_plan",
]

# Violation kinds by the failure they show, in the order a plan's failure is named.
_BY_VIOLATION: tuple[tuple[FailureClass, frozenset[str]], ...] = (
    ("collision", frozenset({"obstacle", "collision", "workspace"})),
    ("speed", frozenset({"speed"})),
    ("semantic", frozenset({"spec", "start", "goal", "plan"})),
    ("time_limit", frozenset({"time_limit"})),
)


@dataclass(frozen=True)
class Judgement:
    """The verdict on one case: success, or the failure class and what was wrong."""

    success: bool
    failure: FailureClass | None
    detail: str
    robustness: float | None = None


def judge(case: Case, plan: Plan) -> Judgement:
    """Check ``plan`` against the case's gold STL in the case's scenario (see module doc)."""
    verification = verify_plan(plan, case.world(), parse(case.gold))
    return _verdict(verification)


def _verdict(verification: Verification) -> Judgement:
    if verification.ok:
        return Judgement(
            True,
            None,
            "satisfies the gold STL and every limit",
            verification.robustness,
        )
    kinds = {v.kind for v in verification.violations}
    failure = next(name for name, shown in _BY_VIOLATION if kinds & shown)
    shown = next(shown for name, shown in _BY_VIOLATION if name == failure)
    first = next(v for v in verification.violations if v.kind in shown)
    return Judgement(False, failure, first.message, verification.robustness)


def judge_missing_plan(failure: FailureClass, detail: str) -> Judgement:
    """The verdict on a case whose method produced no plan."""
    return Judgement(False, failure, detail)
