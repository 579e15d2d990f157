"""A solver-neutral mixed-integer linear model: bounded variables, sparse rows, one objective.

The encoder talks to a :class:`ModelBuilder` in terms of :class:`Expr` (sparse linear
expressions) and builds the whole model in one go with :meth:`ModelBuilder.build`, which returns
an immutable :class:`Model` holding compressed sparse row (CSR) arrays.  Back ends pass those
arrays to a solver in a single call.

Two helpers carry the modelling idioms the encoder relies on:

- :meth:`ModelBuilder.implies` writes "``active = 1`` forces ``expr <= rhs``" with a big-M taken
  from the variables' bounds for that one row, and drops the row when the bounds already decide it;
- :meth:`ModelBuilder.choice` splits an activation into ``n`` branches with ``n - 1`` binaries.

Activations are linear expressions that take integer values at most 1 at integer points, and
equal 1 exactly when the constraint they guard must hold.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

__all__ = ["Expr", "ModelBuilder", "Model", "INF"]

INF = math.inf
_TOL = 1e-9


class Expr:
    """``sum(coef * x[var]) + const``: an immutable sparse linear expression."""

    __slots__ = ("terms", "const")

    def __init__(self, terms: Mapping[int, float] | None = None, const: float = 0.0) -> None:
        self.terms: dict[int, float] = dict(terms) if terms else {}
        self.const = float(const)

    @classmethod
    def var(cls, index: int) -> Expr:
        return cls({index: 1.0})

    @property
    def is_constant(self) -> bool:
        return not self.terms

    def _combine(self, other: Expr | float, sign: float) -> Expr:
        if not isinstance(other, Expr):
            return Expr(self.terms, self.const + sign * float(other))
        terms = dict(self.terms)
        for index, coef in other.terms.items():
            value = terms.get(index, 0.0) + sign * coef
            if value == 0.0:
                terms.pop(index, None)
            else:
                terms[index] = value
        return Expr(terms, self.const + sign * other.const)

    def __add__(self, other: Expr | float) -> Expr:
        return self._combine(other, 1.0)

    __radd__ = __add__

    def __sub__(self, other: Expr | float) -> Expr:
        return self._combine(other, -1.0)

    def __rsub__(self, other: Expr | float) -> Expr:
        return (-self)._combine(other, 1.0)

    def __mul__(self, factor: float) -> Expr:
        factor = float(factor)
        if factor == 0.0:
            return Expr()
        return Expr({i: c * factor for i, c in self.terms.items()}, self.const * factor)

    __rmul__ = __mul__

    def __neg__(self) -> Expr:
        return self * -1.0

    def value(self, x: NDArray[np.float64]) -> float:
        """The expression's value at the solution vector ``x``."""
        return self.const + sum(coef * float(x[i]) for i, coef in self.terms.items())

    def __repr__(self) -> str:
        parts = [f"{c:+g}*x{i}" for i, c in sorted(self.terms.items())]
        return " ".join(parts + [f"{self.const:+g}"])


def total(exprs: Iterable[Expr | float]) -> Expr:
    """The sum of several expressions."""
    terms: dict[int, float] = {}
    const = 0.0
    for e in exprs:
        if not isinstance(e, Expr):
            const += float(e)
            continue
        const += e.const
        for index, coef in e.terms.items():
            terms[index] = terms.get(index, 0.0) + coef
    return Expr({i: c for i, c in terms.items() if c != 0.0}, const)


@dataclass(frozen=True)
class Model:
    """A MILP ``min c.x + offset`` s.t. ``row_lower <= A x <= row_upper``, ``col_lower <= x <= col_upper``.

    ``A`` is stored row-wise (CSR: ``start``, ``index``, ``value``); ``integer[j]`` marks
    integer columns (all of them binaries here).
    """

    col_lower: NDArray[np.float64]
    col_upper: NDArray[np.float64]
    integer: NDArray[np.bool_]
    cost: NDArray[np.float64]
    offset: float
    row_lower: NDArray[np.float64]
    row_upper: NDArray[np.float64]
    start: NDArray[np.int64]
    index: NDArray[np.int64]
    value: NDArray[np.float64]
    contradiction: str | None = None
    """Why the model is infeasible on its face (a constant row that fails), if it is."""

    @property
    def num_cols(self) -> int:
        return int(self.col_lower.size)

    @property
    def num_rows(self) -> int:
        return int(self.row_lower.size)

    @property
    def num_binaries(self) -> int:
        return int(np.count_nonzero(self.integer))

    @property
    def num_nonzeros(self) -> int:
        return int(self.value.size)

    def row_activity(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        """``A x`` for a solution vector."""
        rows = np.repeat(np.arange(self.num_rows), np.diff(self.start))
        activity = np.zeros(self.num_rows)
        np.add.at(activity, rows, self.value * x[self.index])
        return activity

    def max_violation(self, x: NDArray[np.float64]) -> float:
        """Largest bound or row violation of ``x`` (0 when feasible)."""
        activity = self.row_activity(x)
        return float(max(
            np.max(self.row_lower - activity, initial=0.0),
            np.max(activity - self.row_upper, initial=0.0),
            np.max(self.col_lower - x, initial=0.0),
            np.max(x - self.col_upper, initial=0.0),
        ))

    def with_columns_fixed(self, columns: NDArray[np.int64], x: NDArray[np.float64]) -> Model:
        """The same model with the given columns fixed to their values in ``x``."""
        return self.with_columns_at(columns, x[columns])

    def with_columns_at(self, columns: NDArray[np.int64], values: NDArray[np.float64]) -> Model:
        """The same model with ``columns`` fixed to ``values`` (clipped to their bounds)."""
        lower, upper = self.col_lower.copy(), self.col_upper.copy()
        values = np.clip(values, lower[columns], upper[columns])
        lower[columns] = values
        upper[columns] = values
        return replace(self, col_lower=lower, col_upper=upper)

    def objective_value(self, x: NDArray[np.float64]) -> float:
        return float(self.cost @ x + self.offset)

    def with_integers_fixed(self, x: NDArray[np.float64]) -> Model:
        """The same model with every integer column fixed to ``x`` rounded: a pure LP."""
        lower, upper = self.col_lower.copy(), self.col_upper.copy()
        rounded = np.round(x[self.integer])
        lower[self.integer] = rounded
        upper[self.integer] = rounded
        return Model(lower, upper, np.zeros_like(self.integer), self.cost, self.offset, self.row_lower,
                     self.row_upper, self.start, self.index, self.value, self.contradiction)


class ModelBuilder:
    """Accumulates variables, rows and an objective, then builds a :class:`Model` in one go."""

    def __init__(self) -> None:
        self._lower: list[float] = []
        self._upper: list[float] = []
        self._integer: list[bool] = []
        self._cost: dict[int, float] = {}
        self._offset = 0.0
        self._row_index: list[NDArray[np.int64]] = []
        self._row_value: list[NDArray[np.float64]] = []
        self._row_lower: list[float] = []
        self._row_upper: list[float] = []
        self.contradiction: str | None = None

    # -- variables ------------------------------------------------------------------------------
    def continuous(self, lower: float, upper: float) -> Expr:
        """A new continuous variable within ``[lower, upper]``."""
        if lower > upper + _TOL:
            raise ValueError(f"variable bounds out of order: [{lower:g}, {upper:g}]")
        self._lower.append(float(lower))
        self._upper.append(float(max(lower, upper)))
        self._integer.append(False)
        return Expr.var(len(self._lower) - 1)

    def binary(self) -> Expr:
        """A new 0/1 variable."""
        expr = self.continuous(0.0, 1.0)
        self._integer[-1] = True
        return expr

    @property
    def num_cols(self) -> int:
        return len(self._lower)

    @property
    def num_binaries(self) -> int:
        return sum(self._integer)

    @property
    def num_rows(self) -> int:
        return len(self._row_lower)

    def bounds(self, expr: Expr) -> tuple[float, float]:
        """Smallest and largest value of ``expr`` over the variables' bounds."""
        lo = hi = expr.const
        for index, coef in expr.terms.items():
            a, b = self._lower[index], self._upper[index]
            if coef > 0:
                lo += coef * a
                hi += coef * b
            else:
                lo += coef * b
                hi += coef * a
        return lo, hi

    # -- rows -----------------------------------------------------------------------------------
    def add_row(self, expr: Expr, lower: float = -INF, upper: float = INF, why: str = "row") -> None:
        """``lower <= expr <= upper``; a row the bounds already satisfy is dropped."""
        lo, hi = self.bounds(expr)
        if lo >= lower - _TOL and hi <= upper + _TOL:
            return
        if expr.is_constant or lo > upper + _TOL or hi < lower - _TOL:
            if lo > upper + 1e-7 or hi < lower - 1e-7:
                self.contradiction = self.contradiction or why
            if expr.is_constant:
                return
        items = sorted(expr.terms.items())
        self._row_index.append(np.fromiter((i for i, _ in items), dtype=np.int64, count=len(items)))
        self._row_value.append(np.fromiter((c for _, c in items), dtype=np.float64, count=len(items)))
        self._row_lower.append(lower - expr.const)
        self._row_upper.append(upper - expr.const)

    def at_most(self, expr: Expr, rhs: float = 0.0, why: str = "row") -> None:
        self.add_row(expr, upper=rhs, why=why)

    def at_least(self, expr: Expr, rhs: float = 0.0, why: str = "row") -> None:
        self.add_row(expr, lower=rhs, why=why)

    def equal(self, expr: Expr, rhs: float = 0.0, why: str = "row") -> None:
        self.add_row(expr, rhs, rhs, why=why)

    def decided(self, expr: Expr, rhs: float = 0.0) -> bool | None:
        """Whether ``expr <= rhs`` holds for every (True) or no (False) value the bounds allow.

        ``None`` when it depends on the solution.  A condition that can hold only with equality
        at the edge of the bounds counts as impossible: the encoder never needs that edge.
        """
        lo, hi = self.bounds(expr)
        if hi <= rhs + _TOL:
            return True
        if lo >= rhs - _TOL:
            return False
        return None

    def implies(self, active: Expr | float, expr: Expr, rhs: float = 0.0, why: str = "row") -> None:
        """``active = 1`` forces ``expr <= rhs``, with the smallest big-M the bounds allow.

        ``active`` must take integer values at most 1.  A row that always holds is dropped; one
        that can never hold becomes ``active <= 0``.
        """
        active = active if isinstance(active, Expr) else Expr(const=active)
        a_lo, a_hi = self.bounds(active)
        if a_hi <= _TOL:
            return
        lo, hi = self.bounds(expr)
        if hi <= rhs + _TOL:
            return
        if lo > rhs + _TOL:
            self.at_most(active, 0.0, why=why)
            return
        if a_lo >= 1 - _TOL:
            self.at_most(expr, rhs, why=why)
            return
        big_m = hi - rhs
        self.at_most(expr + active * big_m, rhs + big_m, why=why)

    def implies_at_least(self, active: Expr | float, expr: Expr, rhs: float = 0.0, why: str = "row") -> None:
        """``active = 1`` forces ``expr >= rhs``."""
        self.implies(active, -expr, -rhs, why=why)

    def forbid(self, active: Expr | float, why: str = "row") -> None:
        """``active`` must be 0 (its guarded constraint cannot hold)."""
        active = active if isinstance(active, Expr) else Expr(const=active)
        self.at_most(active, 0.0, why=why)

    def choice(self, active: Expr | float, n: int, why: str = "choice") -> list[Expr]:
        """``n`` branch activations, one of which is 1 whenever ``active`` is (n - 1 binaries).

        With ``active`` 0/1 the branches are 0/1 and sum to ``active``.  Zero branches means the
        guarded disjunction is empty, so ``active`` is forced to 0.
        """
        active = active if isinstance(active, Expr) else Expr(const=active)
        if n == 0:
            self.forbid(active, why=why)
            return []
        if n == 1:
            return [active]
        if self.bounds(active)[1] <= _TOL:
            return [Expr() for _ in range(n)]
        picks = [self.binary() for _ in range(n - 1)]
        chosen = total(picks)
        self.at_most(chosen - active, 0.0, why=why)
        return [*picks, active - chosen]

    # -- objective ------------------------------------------------------------------------------
    def minimise(self, expr: Expr, weight: float = 1.0) -> None:
        """Add ``weight * expr`` to the objective."""
        for index, coef in expr.terms.items():
            self._cost[index] = self._cost.get(index, 0.0) + weight * coef
        self._offset += weight * expr.const

    # -- build ----------------------------------------------------------------------------------
    def build(self) -> Model:
        """The model as CSR arrays, built in one pass."""
        counts = np.fromiter((r.size for r in self._row_index), dtype=np.int64, count=len(self._row_index))
        start = np.zeros(counts.size + 1, dtype=np.int64)
        np.cumsum(counts, out=start[1:])
        index = np.concatenate(self._row_index) if self._row_index else np.zeros(0, dtype=np.int64)
        value = np.concatenate(self._row_value) if self._row_value else np.zeros(0)
        cost = np.zeros(self.num_cols)
        for i, c in self._cost.items():
            cost[i] = c
        return Model(
            col_lower=np.array(self._lower, dtype=float),
            col_upper=np.array(self._upper, dtype=float),
            integer=np.array(self._integer, dtype=bool),
            cost=cost,
            offset=self._offset,
            row_lower=np.array(self._row_lower, dtype=float),
            row_upper=np.array(self._row_upper, dtype=float),
            start=start,
            index=index,
            value=value,
            contradiction=self.contradiction,
        )
