"""How :func:`autotamp.planner.plan` searches: :class:`SolveOptions`."""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.planner.budget import Budget
from autotamp.planner.build import Objective

__all__ = ["SolveOptions"]


@dataclass(frozen=True)
class SolveOptions:
    """How :func:`~autotamp.planner.plan` searches."""

    solver: str = "highs"
    segments: int | None = None
    """Exactly this many segments per agent; ``None``: start small and grow to ``max_segments``."""
    max_segments: int | None = None
    """Cap of the automatic segment count (default: the scenario's ``settings.segments``)."""
    time_limit: float = 60.0
    """Wall-clock seconds for the whole call (diagnosis excluded)."""
    mip_gap: float = 1e-4
    threads: int = 1
    seed: int = 0
    margin: float = 1e-3
    """Robustness kept by every atom, and clearance kept from obstacles and between agents."""
    first_plan: bool = False
    """Stop at the first plan that verifies (``feasible`` unless the solver happened to prove it
    optimal): enough when any plan that satisfies the spec will do, as in an evaluation."""
    objective: Objective = "time"
    """``time``: minimise the sum of finish times; ``robustness``: maximise the margin every atom
    keeps (at least ``margin``, at most the workspace's size), trying more segments while they
    give more, then the earliest finish among the most robust plans."""
    lazy_collisions: bool = True
    """Add obstacle rows only for obstacles a plan was found to touch, and inter-agent clearance
    rows only for segment pairs found too close (else all of them up front)."""
    order_cuts: bool = True
    cell_encoding: bool = False
    """Obstacles as free cells in the MILP (:mod:`autotamp.planner.cell_rows`): one choice of cell
    per segment instead of a facet per obstacle and segment (experimental)."""
    discrete: bool = True
    """Try a discrete first plan from the cell graph (:mod:`autotamp.planner.route`: one agent, box
    shapes, a spec in the common fragment, no fixed ``segments``, the time objective): in
    first-plan mode the answer when the monitor accepts it, otherwise the MILP's seed."""
    diagnose: bool = True
    """Explain infeasible specs (several more solves, bounded by ``diagnosis_time_limit``)."""
    diagnosis_time_limit: float = 30.0
    verbose: bool = False

    def budget(self) -> Budget:
        """The call's time, starting now: ``time_limit`` seconds, and ``diagnosis_time_limit`` after."""
        return Budget(self.time_limit, diagnosis=self.diagnosis_time_limit)
