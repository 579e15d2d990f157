"""The time of a search, in one value: :class:`Budget` (seconds, deadlines) and :class:`Shares`.

A :func:`~autotamp.planner.plan` call has ``SolveOptions.time_limit`` seconds from its start.  Each
step of the search takes a :class:`Budget` cut from the time left when it starts
(:meth:`Budget.part`): a first plan by :meth:`Budget.first_deadline`, improving it until
:meth:`Budget.deadline`.  Every deadline is an instant of :func:`time.perf_counter` (monotonic),
so a step never runs past the call's end however long the steps before it took.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

__all__ = ["Budget", "Shares"]


@dataclass(frozen=True)
class Shares:
    """How a search shares out its time: each a fraction of the time left when that step starts."""

    short_try: float = 0.25
    """A segment count below the cap, to find a first plan (proving that too few segments cannot
    work is often the expensive part; running out just moves on to more).  The last count gets
    all the time left."""
    below_seed: float = 0.05
    """Full search with a discrete first plan in hand: a segment count too small for its path,
    to find a first plan (where fewer segments can do better, the small model finds it fast)."""
    apart: float = 0.5
    """First-plan search: planning the agents one at a time (:mod:`autotamp.planner.decouple`)."""
    seed: float = 0.25
    """Full search: planning the agents apart, for a plan the joint search starts from."""
    guess: float = 0.1
    """First-plan search: the joint try with every team task given to a guessed agent."""
    priority: float = 0.5
    """Within one model: re-planning agents one at a time, to clear collisions or to improve a
    plan (:mod:`autotamp.planner.rounds`)."""


@dataclass(frozen=True)
class Budget:
    """Seconds for a search or one step of it, counted from ``started``.

    The step finds a first plan within ``first`` seconds (``None``: within ``total``) and may
    improve it until ``total``; an infeasible spec's diagnosis gets ``diagnosis`` more seconds.
    """

    total: float
    """Seconds for the whole step (for a :func:`~autotamp.planner.plan` call: diagnosis excluded)."""
    first: float | None = None
    """Seconds within which to find a first plan; the rest of ``total`` improves it."""
    diagnosis: float = 30.0
    """Seconds for explaining an infeasible spec, after ``total`` (:mod:`autotamp.planner.diagnose`)."""
    shares: Shares = Shares()
    """How the search cuts steps out of the time left."""
    started: float = field(default_factory=time.perf_counter)
    """The :func:`time.perf_counter` instant the seconds count from."""

    def deadline(self) -> float:
        """The instant the step must be done by."""
        return self.started + self.total

    def first_deadline(self) -> float:
        """The instant a first plan must be found by (never after :meth:`deadline`)."""
        return self.started + (self.total if self.first is None else min(self.first, self.total))

    def remaining(self) -> float:
        """Seconds left until :meth:`deadline` (0 once it has passed)."""
        return max(0.0, self.deadline() - time.perf_counter())

    def first_remaining(self) -> float:
        """Seconds left until :meth:`first_deadline` (0 once it has passed)."""
        return max(0.0, self.first_deadline() - time.perf_counter())

    def part(self, share: float = 1.0, first_share: float | None = None) -> Budget:
        """A step starting now with ``share`` of the time left, a first plan due within
        ``first_share`` of the time left (``None``: within the step's own seconds)."""
        left = self.remaining()
        first = None if first_share is None else left * first_share
        return Budget(left * share, first, self.diagnosis, self.shares)

    def until_first(self, share: float = 1.0) -> Budget:
        """A step starting now with ``share`` of the time left until the first plan is due."""
        return Budget(self.first_remaining() * share, None, self.diagnosis, self.shares)

    def diagnosing(self) -> Budget:
        """The diagnosis' own budget, starting now."""
        return Budget(self.diagnosis, None, self.diagnosis, self.shares)
