"""Solver back ends behind one interface: ``Backend.solve(model, options) -> SolverResult``.

HiGHS (via highspy) is the default and always available; Gurobi and SCIP are optional and
imported only when asked for.  :func:`backend` picks one by name.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from autotamp.planner.model import Model
from autotamp.planner.status import PlanStatus

__all__ = ["SolverOptions", "SolverResult", "Backend", "BackendUnavailable", "backend", "BACKENDS", "infeasible_on_its_face"]

@dataclass(frozen=True)
class SolverOptions:
    """What every back end understands."""

    time_limit: float = 60.0
    """Wall-clock seconds for this one solve."""
    mip_gap: float = 1e-4
    """Relative optimality gap at which a solve counts as optimal."""
    threads: int = 1
    seed: int = 0
    verbose: bool = False
    warm_start: NDArray[np.float64] | None = field(default=None, compare=False)
    """A full solution vector to start from (ignored when infeasible for the model)."""
    cutoff: float | None = None
    """Only solutions with a smaller objective are wanted (a plan of that value is known)."""


@dataclass(frozen=True)
class SolverResult:
    """The outcome of one solve.  ``x`` is set for ``optimal`` and ``feasible``."""

    status: PlanStatus
    x: NDArray[np.float64] | None = field(default=None, compare=False)
    objective: float | None = None
    gap: float | None = None
    time_s: float = 0.0
    message: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", PlanStatus.of(self.status))

    @property
    def has_solution(self) -> bool:
        return self.x is not None


def infeasible_on_its_face(model: Model) -> SolverResult | None:
    """The answer every back end gives, without solving, when the model's rows contradict each other."""
    if model.contradiction:
        return SolverResult(PlanStatus.INFEASIBLE, message=f"infeasible on its face: {model.contradiction}")
    return None


class BackendUnavailable(RuntimeError):
    """The requested solver is not installed or not licensed; the message says how to fix it."""


class Backend(Protocol):
    name: str

    def solve(self, model: Model, options: SolverOptions) -> SolverResult: ...


def _highs() -> Backend:
    from autotamp.planner.backends.highs import HighsBackend

    return HighsBackend()


def _gurobi() -> Backend:
    from autotamp.planner.backends.gurobi import GurobiBackend

    return GurobiBackend()


def _scip() -> Backend:
    from autotamp.planner.backends.scip import ScipBackend

    return ScipBackend()


BACKENDS: dict[str, Callable[[], Backend]] = {"highs": _highs, "gurobi": _gurobi, "scip": _scip}


def backend(name: str) -> Backend:
    """The back end called ``name`` (highs, gurobi or scip).

    Raises BackendUnavailable with a one-line fix when it is unknown or not installed.
    """
    key = name.strip().lower()
    if key not in BACKENDS:
        raise BackendUnavailable(f"unknown solver {name!r}; choose one of: {', '.join(BACKENDS)}")
    return BACKENDS[key]()
