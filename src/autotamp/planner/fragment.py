"""The common fragment of specs a discrete first plan handles: visits, orders, avoid-until, stays, deadlines.

A prepared spec (:mod:`autotamp.planner.prepare`) of one agent is in the fragment when each
top-level part is one of

- ``F[a,b] X`` where ``X`` is ``enter(R)``, ``G[0,d] enter(R)`` (a stay), or one of those
  ``& F[c,d] Y`` with ``Y`` again such a visit (an order: ``Y`` within ``[c,d]`` of ``X``);
- ``not_enter(D) U[a,b] X`` (several ``not_enter`` joined by ``&`` too): the visits of ``X``,
  with the ``D`` kept shut until the first of them;
- ``G[a,b] not_enter(R)`` (and conjunctions of them): ``R`` is never entered (stronger than the
  window asks: the discrete plan is a seed, the monitor has the last word);
- ``G[a,b] not_enter(D) | not_enter(D) U[a,b] enter(K)`` (a door a team's robot may leave shut):
  ``D`` shut until ``K`` is visited, the visit optional;
- conjunctions of these.

For several agents, :func:`share_of` cuts out what one agent must do when it does every team
task itself (the others staying where they are, checked by the monitor).

:func:`task_of` reads such a spec into a :class:`Task` of :class:`Chain` s of :class:`Visit` s,
or returns None for anything else (the MILP plans those alone).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from autotamp.stl.ast import (
    TRUE,
    Always,
    And,
    Constant,
    Enter,
    Eventually,
    Formula,
    Interval,
    NotEnter,
    Or,
    Until,
    conjunction,
    disjunction,
)

__all__ = ["Visit", "Chain", "Task", "task_of", "share_of"]


@dataclass(frozen=True)
class Visit:
    """Enter ``region`` within ``[lo, hi]`` of the chain's previous visit (of ``t = 0`` for the first), and stay ``stay`` s."""

    region: str
    lo: float
    hi: float
    stay: float = 0.0


@dataclass(frozen=True)
class Chain:
    """Visits in order; the ``guard`` regions are not entered before the first one."""

    visits: tuple[Visit, ...]
    guard: frozenset[str] = frozenset()
    optional: bool = False
    """The visits may be left out (the guard then holds throughout)."""

    @property
    def needed(self) -> int:
        """Visits a plan must make."""
        return 0 if self.optional else len(self.visits)


@dataclass(frozen=True)
class Task:
    """What one agent must do: every chain, never entering the ``avoid`` regions."""

    agent: str
    chains: tuple[Chain, ...]
    avoid: frozenset[str] = frozenset()

    @property
    def regions(self) -> frozenset[str]:
        """Every region the task names."""
        visits = {v.region for chain in self.chains for v in chain.visits}
        return frozenset(visits | self.avoid | {name for chain in self.chains for name in chain.guard})


def task_of(formulas: Sequence[Formula], agent: str) -> Task | None:
    """The task of the prepared ``formulas`` for ``agent``, or None when they are outside the fragment."""
    if any(atom.agent != agent for formula in formulas for atom in formula.atoms()):
        return None
    chains: list[Chain] = []
    avoid: set[str] = set()
    for formula in formulas:
        if not _read(formula, chains, avoid):
            return None
    return Task(agent, tuple(chains), frozenset(avoid))


def _read(node: Formula, chains: list[Chain], avoid: set[str]) -> bool:
    """Add a root-level part to ``chains`` / ``avoid``; False when it is outside the fragment."""
    match node:
        case Constant(value=True):
            return True
        case And(args=args):
            return all(_read(arg, chains, avoid) for arg in args)
        case Eventually(interval=interval, child=child):
            visits = _visits(interval, child)
            if visits is None:
                return False
            chains.append(Chain(visits))
            return True
        case Until(left=left, interval=interval, right=right):
            guard, visits = _shut(left), _visits(interval, right)
            if guard is None or visits is None:
                return False
            chains.append(Chain(visits, guard))
            return True
        case Always(child=child):
            shut = _shut(child)
            if shut is None:
                return False
            avoid.update(shut)
            return True
        case Or(args=(first, second)):
            chain = _optional(first, second) or _optional(second, first)
            if chain is None:
                return False
            chains.append(chain)
            return True
    return False


def _optional(always: Formula, until: Formula) -> Chain | None:
    """``G not_enter(D) | not_enter(D) U enter(K)`` as an optional one-visit chain; None for anything else."""
    if not isinstance(always, Always) or not isinstance(until, Until):
        return None
    shut, guard, visits = _shut(always.child), _shut(until.left), _visits(until.interval, until.right)
    if shut is None or shut != guard or visits is None or len(visits) != 1:
        return None
    return Chain(visits, guard, optional=True)


def share_of(formula: Formula, agent: str) -> Formula | None:
    """What ``agent`` must do of ``formula`` when it does every team task: the parts about it alone,
    the branches of a team task that are its own; parts about other agents alone are left out
    where standing still may satisfy them (the monitor decides).  None when some part ties
    ``agent`` to others, another agent must go somewhere, or a team task has no branch of its own."""
    agents = {atom.agent for atom in formula.atoms()}
    if agents == {agent} or not agents:
        return formula
    if agent not in agents:
        return TRUE if _still(formula) else None
    match formula:
        case And(args=args):
            parts = [share_of(arg, agent) for arg in args]
            return None if any(p is None for p in parts) else conjunction(*parts)  # type: ignore[arg-type]
        case Or(args=args):
            own = [arg for arg in args if {atom.agent for atom in arg.atoms()} == {agent}]
            return disjunction(*own) if own else None
    return None


def _still(node: Formula) -> bool:
    """Whether an agent that never moves may satisfy ``node``: no visit it must make (an ``F`` or a
    ``U`` outside a choice that has a branch without one)."""
    match node:
        case Eventually() | Until():
            return False
        case Or(args=args):
            return any(_still(arg) for arg in args)
    return all(_still(child) for child in node.children)


def _shut(node: Formula) -> frozenset[str] | None:
    """The regions of ``not_enter(R)`` or a conjunction of them; None for anything else."""
    match node:
        case NotEnter(region=region):
            return frozenset({region})
        case And(args=args):
            parts = [_shut(arg) for arg in args]
            return None if any(p is None for p in parts) else frozenset().union(*parts)  # type: ignore[arg-type]
    return None


def _visits(interval: Interval, node: Formula) -> tuple[Visit, ...] | None:
    """The visits of ``F[interval] node`` in order; None when ``node`` is not a visit (and an order)."""
    here = _here(interval, node)
    if here is not None:
        return (here,)
    if not isinstance(node, And):
        return None
    heres = [h for h in (_here(interval, arg) for arg in node.args) if h is not None]
    later = [arg for arg in node.args if isinstance(arg, Eventually)]
    if len(heres) != 1 or len(later) != 1 or len(node.args) != 2:
        return None
    rest = _visits(later[0].interval, later[0].child)
    return None if rest is None else (heres[0], *rest)


def _here(interval: Interval, node: Formula) -> Visit | None:
    """``enter(R)`` or ``G[0,d] enter(R)`` as a visit within ``interval``; None for anything else."""
    match node:
        case Enter(region=region):
            return Visit(region, interval.lo, interval.hi)
        case Always(interval=Interval(lo=0.0, hi=stay), child=Enter(region=region)):
            return Visit(region, interval.lo, interval.hi, stay)
    return None
