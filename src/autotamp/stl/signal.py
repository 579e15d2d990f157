"""An exact algebra of continuous piecewise-linear signals of time.

A :class:`Signal` is given by breakpoints ``(t_k, v_k)``: it is linear between consecutive
breakpoints and constant after the last one.  It is defined from its first breakpoint on.  Every
operation here returns the exact result as another such signal (up to floating-point rounding):

- pointwise ``minimum``/``maximum`` (breakpoints merged, crossing points added);
- negation and time shift;
- sliding-window ``sup``/``inf`` over ``[t+lo, t+hi]``;
- ``until`` with the robust semantics
  ``sup_{t' in [t+lo, t+hi]} min(psi(t'), inf_{[t, t']} phi)``.

All of them rest on one fact: on an interval where a handful of functions are linear (or constant),
any min/max combination of them is linear except where two of them cross, so evaluating the
combination at the interval's ends and at the pairwise crossings gives it exactly
(:func:`_envelope`).  Robustness ``+inf``/``-inf`` (``true``/``false``) appears only as a constant
signal.  See ``docs/monitor.md``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["Signal", "minimum", "maximum", "until", "lower_envelope", "upper_envelope"]

Array = NDArray[np.float64]

_REL_TOL = 1e-12
"""Relative tolerance below which a breakpoint counts as collinear with its neighbours."""


@dataclass(frozen=True, eq=False)
class Signal:
    """A continuous piecewise-linear function of time on ``[times[0], inf)``.

    ``times`` strictly increase; the signal is linear between breakpoints and holds its last
    value afterwards.  Values are finite, except that a constant signal (one breakpoint) may be
    ``+inf`` or ``-inf``.  Collinear breakpoints are dropped on construction.
    """

    times: Array
    values: Array

    def __post_init__(self) -> None:
        times = np.array(self.times, dtype=float).reshape(-1)
        values = np.array(self.values, dtype=float).reshape(-1)
        if times.size == 0 or times.size != values.size:
            raise ValueError(
                f"a signal needs equally many times and values (at least one), got {times.size} and {values.size}"
            )
        if not np.all(np.isfinite(times)):
            raise ValueError("signal times must be finite")
        if np.any(np.diff(times) <= 0):
            raise ValueError("signal times must strictly increase")
        if np.any(np.isnan(values)):
            raise ValueError("signal values must not be NaN")
        if not np.all(np.isfinite(values)) and np.any(values != values[0]):
            raise ValueError("an infinite value is only allowed in a constant signal")
        self._settle(times, values)

    def _settle(self, times: Array, values: Array) -> None:
        times, values = _canonical(times, values)
        times.setflags(write=False)
        values.setflags(write=False)
        object.__setattr__(self, "times", times)
        object.__setattr__(self, "values", values)

    @classmethod
    def _trusted(cls, times: Array, values: Array) -> Signal:
        """A signal from breakpoints this module built (ordered, finite times): no re-validation."""
        signal = object.__new__(cls)
        signal._settle(times, values)
        return signal

    @classmethod
    def constant(cls, value: float, start: float = 0.0) -> Signal:
        """The signal equal to ``value`` (which may be infinite) from ``start`` on."""
        return cls(np.array([start]), np.array([value]))

    # -- reading --------------------------------------------------------------------------------
    @property
    def start(self) -> float:
        """The first time at which the signal is defined."""
        return float(self.times[0])

    @property
    def end(self) -> float:
        """The last breakpoint: the signal is constant from here on."""
        return float(self.times[-1])

    @property
    def is_constant(self) -> bool:
        return self.times.size == 1

    def at(self, time: ArrayLike) -> Array | float:
        """Value at each time (held after the last breakpoint, and before the first)."""
        result = np.interp(np.asarray(time, dtype=float), self.times, self.values)
        return float(result) if np.ndim(result) == 0 else result

    def sup_on(self, lo: float, hi: float) -> float:
        """``max`` of the signal over the closed interval ``[lo, hi]``."""
        return float(np.max(self._values_on(lo, hi)))

    def inf_on(self, lo: float, hi: float) -> float:
        """``min`` of the signal over the closed interval ``[lo, hi]``."""
        return float(np.min(self._values_on(lo, hi)))

    def _values_on(self, lo: float, hi: float) -> Array:
        if hi < lo:
            raise ValueError(f"interval [{lo:g}, {hi:g}] is empty")
        inside = self.values[(self.times > lo) & (self.times < hi)]
        return np.concatenate([np.asarray(self.at([lo, hi])), inside])

    def intervals_above(self, level: float) -> list[tuple[float, float]]:
        """Maximal intervals ``(a, b)`` on which the signal exceeds ``level``, with exact crossings.

        The last interval ends at ``inf`` when the signal stays above ``level`` for ever.
        """
        above = self.values > level
        if self.is_constant:
            return [(self.start, math.inf)] if above[0] else []
        intervals: list[tuple[float, float]] = []
        opened: float | None = self.start if above[0] else None
        for k in range(self.times.size - 1):
            if above[k] == above[k + 1]:
                continue
            t0, t1, v0, v1 = self.times[k], self.times[k + 1], self.values[k], self.values[k + 1]
            crossing = float(t0 + (level - v0) / (v1 - v0) * (t1 - t0))
            if above[k + 1]:
                opened = crossing
            else:
                assert opened is not None
                intervals.append((opened, crossing))
                opened = None
        if opened is not None:
            intervals.append((opened, math.inf))
        return intervals

    def __repr__(self) -> str:
        points = ", ".join(f"({t:g}, {v:g})" for t, v in zip(self.times, self.values))
        return f"Signal[{points}]"

    # -- algebra --------------------------------------------------------------------------------
    def __neg__(self) -> Signal:
        return Signal._trusted(self.times, -self.values)

    def shifted(self, delay: float) -> Signal:
        """``t -> f(t + delay)`` on the same domain ``[start, inf)``; ``delay >= 0``."""
        if delay < 0:
            raise ValueError(f"a shift looks forward in time: delay must be >= 0, got {delay:g}")
        if delay == 0 or self.is_constant:
            return self
        moved = self.times - delay
        keep = moved > self.start
        return Signal._trusted(
            np.concatenate([[self.start], moved[keep]]),
            np.concatenate([[self.at(self.start + delay)], self.values[keep]]),
        )

    def sup_window(self, lo: float, hi: float) -> Signal:
        """``t -> sup of f over [t + lo, t + hi]`` (``hi`` may be ``inf``): eventually."""
        return self._window(lo, hi, negate=False)

    def inf_window(self, lo: float, hi: float) -> Signal:
        """``t -> inf of f over [t + lo, t + hi]`` (``hi`` may be ``inf``): always."""
        return self._window(lo, hi, negate=True)

    def _window(self, lo: float, hi: float, negate: bool) -> Signal:
        _check_window(lo, hi)
        if self.is_constant:
            return self
        # A window longer than the span of breakpoints sees the final value anyway.
        width = min(hi - lo, self.end - self.start)
        if width <= 0:
            return self.shifted(lo)
        source = -self if negate else self
        swept = _forward_sup(source, width)
        return (-swept if negate else swept).shifted(lo)


def minimum(*signals: Signal) -> Signal:
    """Pointwise minimum (robust conjunction) on the common domain."""
    return _pointwise(signals, lambda lines: lines.min(axis=0))


def maximum(*signals: Signal) -> Signal:
    """Pointwise maximum (robust disjunction) on the common domain."""
    return _pointwise(signals, lambda lines: lines.max(axis=0))


def lower_envelope(times: ArrayLike, lines: ArrayLike) -> Signal:
    """Pointwise min of PWL functions given by their values (rows of ``lines``) at shared ``times``."""
    grid, samples = _grid_and_lines(times, lines)
    return _on_grid(grid, samples, lambda stack: stack.min(axis=0))


def upper_envelope(times: ArrayLike, lines: ArrayLike) -> Signal:
    """Pointwise max of PWL functions given by their values (rows of ``lines``) at shared ``times``."""
    grid, samples = _grid_and_lines(times, lines)
    return _on_grid(grid, samples, lambda stack: stack.max(axis=0))


def _grid_and_lines(times: ArrayLike, lines: ArrayLike) -> tuple[Array, Array]:
    grid = np.asarray(times, dtype=float).reshape(-1)
    samples = np.atleast_2d(np.asarray(lines, dtype=float))
    finite = np.all(np.isfinite(grid)) and np.all(np.isfinite(samples))
    if grid.size == 0 or samples.shape[1] != grid.size or np.any(np.diff(grid) <= 0) or not finite:
        raise ValueError("envelope lines need one finite value per time, at strictly increasing finite times")
    return grid, samples


def until(left: Signal, right: Signal, lo: float, hi: float) -> Signal:
    """``t -> sup_{t' in [t+lo, t+hi]} min(right(t'), inf_{[t, t']} left)``.

    Reduced to the unbounded case by two identities proved in ``docs/monitor.md``::

        phi U[lo,hi] psi = G[0,lo] phi  &  (phi U[0,hi-lo] psi)(. + lo)
        phi U[0,c]   psi = F[0,c] psi   &  (phi U psi)
    """
    _check_window(lo, hi)
    if left.is_constant:
        return minimum(left, right.sup_window(lo, hi))
    if right.is_constant:
        # inf over [t, t'] only shrinks as t' grows: the best witness is t' = t + lo.
        return minimum(right, left.inf_window(0.0, lo))
    from_lo = minimum(right.sup_window(0.0, hi - lo), _unbounded_until(left, right))
    if lo == 0:
        return from_lo
    return minimum(left.inf_window(0.0, lo), from_lo.shifted(lo))


# -- the engine ---------------------------------------------------------------------------------


def _check_window(lo: float, hi: float) -> None:
    if not (math.isfinite(lo) and lo >= 0 and hi >= lo):
        raise ValueError(f"window [{lo:g}, {hi:g}] needs 0 <= lo <= hi (lo finite)")


def _envelope(t_left: Array, t_right: Array, left: Array, right: Array, combine: Callable[[Array], Array]) -> Signal:
    """Exact signal of ``combine`` applied to lines that are linear on each elementary interval.

    ``left``/``right`` (shape ``lines x intervals``) are each line's values at the interval ends;
    ``combine`` maps an array ``lines x ...`` to ``...`` through min/max only, so on each interval
    its result is linear except where two lines cross.  The value after the last interval is
    ``combine`` of the lines' right ends there.
    """
    first, second = np.triu_indices(left.shape[0], 1)
    with np.errstate(invalid="ignore", divide="ignore"):
        d0, d1 = left[first] - left[second], right[first] - right[second]  # pairs x intervals
        crossing = d0 / (d0 - d1)
        crossing[~((d0 * d1 < 0) & (crossing > 0) & (crossing < 1))] = np.nan
        ends = np.broadcast_to(np.array([[0.0], [1.0]]), (2, t_left.size))
        s = np.concatenate([ends, crossing])  # params x intervals
        at_s = np.where(
            left[:, None, :] == right[:, None, :], left[:, None, :], left[:, None, :] + s * (right - left)[:, None, :]
        )
        values = combine(at_s)  # params x intervals
    times = t_left + s * (t_right - t_left)
    keep = ~np.isnan(s)
    return _assemble(times[keep], values[keep])


def _on_grid(grid: Array, lines: Array, combine: Callable[[Array], Array]) -> Signal:
    """:func:`_envelope` for lines that are continuous and linear between ``grid`` points."""
    if grid.size == 1:
        return Signal._trusted(grid, combine(lines[:, None, :])[0])
    return _envelope(grid[:-1], grid[1:], lines[:, :-1], lines[:, 1:], combine)


def _pointwise(signals: Iterable[Signal], combine: Callable[[Array], Array]) -> Signal:
    signals = tuple(signals)
    if not signals:
        raise ValueError("a pointwise min/max needs at least one signal")
    if len(signals) == 1:
        return signals[0]
    grid = _common_grid(signals)
    return _on_grid(grid, np.stack([np.interp(grid, s.times, s.values) for s in signals]), combine)


def _common_grid(signals: Iterable[Signal]) -> Array:
    signals = tuple(signals)
    start = max(s.start for s in signals)
    grid = np.unique(np.concatenate([[start], *(s.times for s in signals)]))
    return grid[grid >= start]


def _forward_sup(f: Signal, width: float) -> Signal:
    """``t -> sup of f over [t, t + width]`` for ``0 < width``.

    Between consecutive candidates ``{tau_k} | {tau_k - width}`` both ``f(t)`` and ``f(t + width)``
    are linear and the breakpoints strictly inside the window are fixed, so the result there is
    ``max(f(t), f(t + width), max of those breakpoints)``.
    """
    tau, v = f.times, f.values
    cuts = np.unique(np.concatenate([tau, tau - width]))
    cuts = cuts[cuts >= f.start]
    a, b = cuts[:-1], cuts[1:]
    mid = (a + b) / 2
    inner = _range_max(v, np.searchsorted(tau, mid, "right"), np.searchsorted(tau, mid + width, "left"))
    left = np.stack([np.interp(a, tau, v), np.interp(a + width, tau, v), inner])
    right = np.stack([np.interp(b, tau, v), np.interp(b + width, tau, v), inner])
    return _envelope(a, b, left, right, lambda lines: lines.max(axis=0))


def _range_max(values: Array, lo: NDArray[np.intp], hi: NDArray[np.intp]) -> Array:
    """``max(values[lo_i:hi_i])`` for each query (``-inf`` when empty), via a sparse table."""
    n = values.size
    levels = [values]
    while 2 ** len(levels) <= n:
        half = 2 ** (len(levels) - 1)
        prev = levels[-1]
        levels.append(np.maximum(prev[:-half], prev[half:]))
    table = np.full((len(levels), n), -np.inf)
    for k, level in enumerate(levels):
        table[k, : level.size] = level
    length = hi - lo
    out = np.full(lo.size, -np.inf)
    some = length > 0
    k = np.floor(np.log2(length[some])).astype(int)
    out[some] = np.maximum(table[k, lo[some]], table[k, hi[some] - 2**k])
    return out


def _unbounded_until(phi: Signal, psi: Signal) -> Signal:
    """``phi U psi`` with the window ``[t, inf)``, by a backward sweep.

    On a piece ``[t_k, t_k+1]`` where ``phi`` and ``m = min(phi, psi)`` are linear,
    ``V(t) = max(m(t), min(phi(t), V(t_k+1)))``, and after the last breakpoint ``V = m``.
    """
    m = minimum(phi, psi)
    grid = _common_grid((phi, m))
    phi_g, m_g = np.interp(grid, phi.times, phi.values), np.interp(grid, m.times, m.values)
    ends = np.empty(grid.size)
    later = float(m_g[-1])
    for k in range(grid.size - 1, -1, -1):
        ends[k] = later = max(float(m_g[k]), min(float(phi_g[k]), later))
    if grid.size == 1:
        return Signal._trusted(grid, ends)
    carried = ends[1:]
    left = np.stack([m_g[:-1], phi_g[:-1], carried])
    right = np.stack([m_g[1:], phi_g[1:], carried])
    return _envelope(
        grid[:-1], grid[1:], left, right, lambda lines: np.maximum(lines[0], np.minimum(lines[1], lines[2]))
    )


def _assemble(times: Array, values: Array) -> Signal:
    """A signal through unordered points that may repeat a time (first occurrence wins)."""
    order = np.argsort(times, kind="stable")
    times, values = times[order], values[order]
    first = np.concatenate([[True], np.diff(times) > 0])
    return Signal._trusted(times[first], values[first])


def _canonical(times: Array, values: Array) -> tuple[Array, Array]:
    """Drop collinear interior breakpoints and trailing breakpoints of the final constant.

    A breakpoint within ``_REL_TOL`` of the chord between its neighbours is dropped, which moves
    the signal by at most that much there.  Two neighbours are never dropped in one pass (each was
    tested against the other), so passes repeat; each halves every run of collinear points.
    """
    if not np.all(np.isfinite(values)):
        return times[:1], values[:1]
    while times.size > 2:
        t0, t1, t2 = times[:-2], times[1:-1], times[2:]
        v0, v1, v2 = values[:-2], values[1:-1], values[2:]
        chord = v0 + (v2 - v0) * ((t1 - t0) / (t2 - t0))
        collinear = np.abs(v1 - chord) <= _REL_TOL * (1.0 + np.abs(v1))
        if not collinear.any():
            break
        starts = collinear.copy()
        starts[1:] &= ~collinear[:-1]
        index = np.arange(collinear.size)
        run_start = np.maximum.accumulate(np.where(starts, index, 0))
        keep = np.ones(times.size, dtype=bool)
        keep[1:-1] = ~(collinear & ((index - run_start) % 2 == 0))
        times, values = times[keep], values[keep]
    differs = np.nonzero(np.abs(values - values[-1]) > _REL_TOL * (1.0 + np.abs(values)))[0]
    last = differs[-1] + 2 if differs.size else 1
    return times[:last], values[:last]
