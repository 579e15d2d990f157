"""The one status of a plan, a solver call and every layer between: :class:`PlanStatus`.

A :class:`~enum.StrEnum`: each member *is* its text (``PlanStatus.OPTIMAL == "optimal"``), so the
``status`` field of ``plan.json``, result records and log lines read as before, and code that
compares with the plain words keeps working.
"""

from __future__ import annotations

from enum import StrEnum

__all__ = ["PlanStatus", "STATUSES"]


class PlanStatus(StrEnum):
    """How a search (or one solver call) ended."""

    OPTIMAL = "optimal"
    """A plan, proven optimal within the gap."""
    FEASIBLE = "feasible"
    """A plan, not proven optimal."""
    INFEASIBLE = "infeasible"
    """Proven to have no plan."""
    TIMEOUT = "timeout"
    """Out of time before a plan."""
    ERROR = "error"
    """Something failed (the solver, the input, or the plan's verification)."""

    @property
    def found(self) -> bool:
        """Whether this status comes with a plan: optimal or feasible."""
        return self in (PlanStatus.OPTIMAL, PlanStatus.FEASIBLE)

    @classmethod
    def of(cls, value: str) -> PlanStatus:
        """The member for ``value`` (a member or its text); a ValueError names the valid ones."""
        try:
            return cls(value)
        except ValueError:
            raise ValueError(f"status {value!r} is not one of {', '.join(STATUSES)}") from None


STATUSES: tuple[str, ...] = tuple(status.value for status in PlanStatus)
"""The statuses' texts, in order: what a ``plan.json`` ``status`` may be."""
