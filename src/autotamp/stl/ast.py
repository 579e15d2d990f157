"""The STL abstract syntax tree: immutable values, compared structurally.

Every formula the project handles (typed by a user, produced by an LLM, stored in a dataset,
planned, monitored) is a tree of these frozen dataclasses.  The text syntax is defined in
``shared/design/stl-syntax.md``; :mod:`autotamp.stl.printer` writes the canonical text and
:mod:`autotamp.stl.parser` reads it back, so that ``parse(to_text(f)) == f``.

Intervals are relative to the evaluation time, as in standard STL.  An upper bound of
``math.inf`` stands for the scenario's horizon (written ``inf``), which is also what an
operator written without an interval means.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field

__all__ = [
    "HORIZON",
    "Interval",
    "UNBOUNDED",
    "Formula",
    "Constant",
    "TRUE",
    "FALSE",
    "Atom",
    "Enter",
    "NotEnter",
    "Not",
    "Chain",
    "And",
    "Or",
    "Connective",
    "Implies",
    "Iff",
    "Temporal",
    "Eventually",
    "Always",
    "Until",
    "Quantifier",
    "Any",
    "All",
    "conjunction",
    "disjunction",
]

HORIZON = math.inf
"""Upper bound that means "up to the scenario's horizon" (printed ``inf``)."""


@dataclass(frozen=True)
class Interval:
    """A closed time window ``[lo, hi]`` relative to the evaluation time.

    ``hi == math.inf`` means the scenario's horizon.  Bounds are non-negative and ordered.
    """

    lo: float
    hi: float

    def __post_init__(self) -> None:
        lo, hi = float(self.lo), float(self.hi)
        if math.isnan(lo) or math.isnan(hi):
            raise ValueError("interval bounds must be numbers, not NaN")
        if not math.isfinite(lo):
            raise ValueError(f"interval lower bound must be finite, got {lo}")
        if lo < 0:
            raise ValueError(f"interval lower bound must be >= 0, got {lo:g}")
        if lo > hi:
            raise ValueError(f"interval [{lo:g},{hi:g}] has lower bound above upper bound")
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)

    @property
    def is_bounded(self) -> bool:
        """Whether the upper bound is a number rather than the horizon."""
        return math.isfinite(self.hi)

    def resolve(self, horizon: float) -> tuple[float, float]:
        """The window with ``inf`` replaced by ``horizon`` (clipped so that lo <= hi)."""
        hi = self.hi if self.is_bounded else max(float(horizon), self.lo)
        return self.lo, hi


UNBOUNDED = Interval(0.0, HORIZON)
"""``[0, inf]``: the interval of an operator written without one."""


class Formula:
    """Base class of every STL node.  Subclasses are frozen dataclasses.

    Combine formulas with ``&``, ``|`` and ``~``; iterate a tree with :meth:`walk`.
    """

    __slots__ = ()

    @property
    def children(self) -> tuple[Formula, ...]:
        """Direct sub-formulas, left to right."""
        return ()

    def walk(self) -> Iterator[Formula]:
        """Every node of the tree, pre-order (this node first)."""
        stack: list[Formula] = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children))

    def atoms(self) -> Iterator[Atom]:
        """Every ``enter``/``not_enter`` atom, pre-order."""
        return (node for node in self.walk() if isinstance(node, Atom))

    def __and__(self, other: Formula) -> Formula:
        return conjunction(self, other)

    def __or__(self, other: Formula) -> Formula:
        return disjunction(self, other)

    def __invert__(self) -> Formula:
        return Not(self)

    def __str__(self) -> str:
        from autotamp.stl.printer import to_text

        return to_text(self)


@dataclass(frozen=True, repr=False)
class Constant(Formula):
    """``true`` or ``false``."""

    value: bool

    def __repr__(self) -> str:
        return "TRUE" if self.value else "FALSE"


TRUE = Constant(True)
FALSE = Constant(False)


@dataclass(frozen=True)
class Atom(Formula):
    """A predicate about one region; ``agent`` is None for the single agent or inside any/all."""

    region: str
    agent: str | None = None


@dataclass(frozen=True)
class Enter(Atom):
    """The robot, with its extent, is inside the region."""


@dataclass(frozen=True)
class NotEnter(Atom):
    """The robot, grown by its extent and the bloat margin, does not touch the region."""


@dataclass(frozen=True)
class Not(Formula):
    child: Formula

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.child,)


@dataclass(frozen=True)
class Chain(Formula):
    """Base of the n-ary connectives: two or more operands, kept in order."""

    args: tuple[Formula, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "args", tuple(self.args))
        kind = type(self).__name__
        if len(self.args) < 2:
            raise ValueError(f"{kind} needs at least two operands, got {len(self.args)}")
        for arg in self.args:
            if not isinstance(arg, Formula):
                raise TypeError(f"{kind} operand is not a Formula: {arg!r}")

    @property
    def children(self) -> tuple[Formula, ...]:
        return self.args


@dataclass(frozen=True)
class And(Chain):
    """Conjunction (``a & b & c`` is one node)."""


@dataclass(frozen=True)
class Or(Chain):
    """Disjunction (``a | b | c`` is one node)."""


@dataclass(frozen=True)
class Connective(Formula):
    """Base of the binary connectives."""

    left: Formula
    right: Formula

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True)
class Implies(Connective):
    """``left -> right``."""


@dataclass(frozen=True)
class Iff(Connective):
    """``left <-> right``."""


@dataclass(frozen=True)
class Temporal(Formula):
    """Base of the unary temporal operators: a window and the formula it ranges over."""

    interval: Interval
    child: Formula

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.child,)


@dataclass(frozen=True)
class Eventually(Temporal):
    """``F[a,b] child``: child holds at some time in the window."""


@dataclass(frozen=True)
class Always(Temporal):
    """``G[a,b] child``: child holds at every time in the window."""


@dataclass(frozen=True)
class Until(Formula):
    """``left U[a,b] right``: right holds at some t' in the window and left holds on [t, t']."""

    left: Formula
    interval: Interval
    right: Formula

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True)
class Quantifier(Formula):
    """A team task over the agents; the atoms of ``child`` carry no agent."""

    child: Formula = field()

    @property
    def children(self) -> tuple[Formula, ...]:
        return (self.child,)


@dataclass(frozen=True)
class Any(Quantifier):
    """``any(phi)``: some agent satisfies phi."""


@dataclass(frozen=True)
class All(Quantifier):
    """``all(phi)``: every agent satisfies phi."""


def _chain(kind: type[Chain], args: tuple[Formula, ...]) -> Formula:
    if not args:
        raise ValueError(f"{kind.__name__} needs at least one operand")
    flat: list[Formula] = []
    for arg in args:
        flat.extend(arg.args if isinstance(arg, kind) else (arg,))
    return flat[0] if len(flat) == 1 else kind(tuple(flat))


def conjunction(*args: Formula) -> Formula:
    """``a & b & ...`` flattened into one :class:`And` (one operand is returned as is)."""
    return _chain(And, args)


def disjunction(*args: Formula) -> Formula:
    """``a | b | ...`` flattened into one :class:`Or` (one operand is returned as is)."""
    return _chain(Or, args)
