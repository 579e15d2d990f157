"""The piecewise-linear signal algebra: hand-computed cases and dense brute force."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autotamp.stl.signal import Signal, lower_envelope, maximum, minimum, until, upper_envelope

INF = math.inf


def assert_signal(signal: Signal, points: list[tuple[float, float]]) -> None:
    """The signal has exactly these breakpoints."""
    np.testing.assert_allclose(signal.times, [t for t, _ in points], atol=1e-12)
    np.testing.assert_allclose(signal.values, [v for _, v in points], atol=1e-12)


# -- construction and reading ---------------------------------------------------------------------


def test_drops_collinear_and_trailing_constant_breakpoints():
    signal = Signal([0, 1, 2, 3, 4], [0, 1, 2, 2, 2])
    assert_signal(signal, [(0, 0), (2, 2)])


def test_holds_last_value_and_interpolates():
    signal = Signal([1, 3], [0, 4])
    assert signal.at(2) == 2
    assert signal.at(10) == 4
    np.testing.assert_allclose(signal.at([1, 1.5, 3]), [0, 1, 4])


@pytest.mark.parametrize(
    ("times", "values", "message"),
    [
        ([0, 0], [1, 2], "strictly increase"),
        ([], [], "at least one"),
        ([0, 1], [1, float("nan")], "NaN"),
        ([0, 1], [1, INF], "constant signal"),
        ([0, INF], [1, 1], "finite"),
    ],
)
def test_rejects_malformed_breakpoints(times, values, message):
    with pytest.raises(ValueError, match=message):
        Signal(times, values)


def test_infinite_constant_signal():
    top = Signal.constant(INF)
    assert top.is_constant and top.at(5) == INF
    assert_signal(minimum(top, Signal([0, 1], [3, 1])), [(0, 3), (1, 1)])
    assert maximum(top, Signal([0, 1], [3, 1])).at(0.5) == INF


def test_sup_and_inf_on_an_interval_see_inner_breakpoints():
    signal = Signal([0, 1, 2], [0, 5, 0])
    assert signal.sup_on(0.5, 1.5) == 5
    assert signal.inf_on(0.5, 1.5) == 2.5


def test_intervals_above_has_exact_crossings():
    signal = Signal([0, 2, 4, 6], [-1, 1, -1, 3])
    assert signal.intervals_above(0) == [(1.0, 3.0), (4.5, INF)]
    assert Signal.constant(1).intervals_above(0) == [(0.0, INF)]
    assert Signal.constant(-1).intervals_above(0) == []


# -- operations, by hand --------------------------------------------------------------------------


def test_minimum_adds_the_crossing_point():
    f = Signal([0, 2], [0, 2])
    g = Signal([0, 2], [2, 0])
    assert_signal(minimum(f, g), [(0, 0), (1, 1), (2, 0)])
    assert_signal(maximum(f, g), [(0, 2), (1, 1), (2, 2)])


def test_negation_and_shift():
    f = Signal([0, 1, 3], [0, 2, -2])
    assert_signal(-f, [(0, 0), (1, -2), (3, 2)])
    assert_signal(f.shifted(0.5), [(0, 1), (0.5, 2), (2.5, -2)])
    assert_signal(f.shifted(10), [(0, -2)])
    with pytest.raises(ValueError, match="delay"):
        f.shifted(-1)


def test_sup_window_between_two_falling_and_rising_lines():
    # f rises to 2 at t=1, falls to -1 at t=2, rises to 1 at t=3.  sup over [t, t+1]:
    # for t in [1, 2] it is max(f(t), f(t+1)), which cross at t = 1.6 (value 0.2).
    f = Signal([0, 1, 2, 3], [0, 2, -1, 1])
    assert_signal(f.sup_window(0, 1), [(0, 2), (1, 2), (1.6, 0.2), (2, 1)])


def test_inf_window_with_an_offset_and_past_the_end():
    f = Signal([0, 1, 2, 3], [0, 2, -1, 1])
    g = f.inf_window(0.5, 1.5)
    assert_signal(g, [(0, 0.5), (0.5, -1), (1.5, -1), (2.5, 1)])
    assert f.inf_window(0, INF).at(0) == -1  # the horizon reaches every later breakpoint
    assert f.inf_window(5, 7).at(0) == 1  # beyond the last breakpoint the signal holds


def test_until_of_crossing_lines():
    # phi falls 1 -> -1 over [0, 4]; psi rises -1 -> 2 over [0, 3]; min(psi, phi) peaks at t'=4/3.
    phi = Signal([0, 4], [1, -1])
    psi = Signal([0, 3], [-1, 2])
    assert_signal(until(phi, psi, 0, 5), [(0, 1 / 3), (4 / 3, 1 / 3), (4, -1)])
    # With the window [2, 5], phi must hold on [0, 2] (robustness phi(2) = 0).
    assert until(phi, psi, 2, 5).at(0) == pytest.approx(0.0, abs=1e-12)


def test_until_needs_phi_on_the_whole_prefix():
    phi = Signal([0, 1, 2, 6], [2, -0.5, 2, 2])
    psi = Signal([0, 3, 6], [-1, -1, 3])
    u = until(phi, psi, 0, 10)
    assert u.at(0) == pytest.approx(-0.5)  # any witness t' >= 1 passes phi's dip at t=1
    assert u.at(1.5) == pytest.approx(0.75)  # from 1.5 on phi >= 0.75, psi reaches 0.75 at 4.3125


def test_until_with_constant_operands():
    rising, f = Signal([0, 2], [-1, 1]), Signal([0, 2], [1, -1])
    assert_signal(until(Signal.constant(INF), rising, 0, 1), [(0, 0), (1, 1)])  # = F[0,1] rising
    assert_signal(until(f, Signal.constant(INF), 0, 0), [(0, 1), (2, -1)])  # = f (closed window)
    assert until(f, Signal.constant(INF), 1, 3).at(0) == 0  # = G[0,1] f
    assert until(f, Signal.constant(-INF), 0, 3).at(0) == -INF


def test_envelopes_of_sampled_lines():
    lines = [[0, 2], [2, 0]]
    assert_signal(lower_envelope([0, 2], lines), [(0, 0), (1, 1), (2, 0)])
    assert_signal(upper_envelope([0, 2], lines), [(0, 2), (1, 1), (2, 2)])
    assert_signal(lower_envelope([3], [[1], [-1]]), [(3, -1)])
    with pytest.raises(ValueError, match="one finite value per time"):
        lower_envelope([0, 1], [[0, 1, 2]])


# -- against dense brute force --------------------------------------------------------------------


@st.composite
def signals(draw: st.DrawFn, span: float = 6.0) -> Signal:
    """Random PWL signals from t=0 with breakpoints on a 1/8 grid (exact in binary) and off it."""
    n = draw(st.integers(1, 7))
    grid = draw(st.lists(st.integers(1, int(span * 8)), min_size=n - 1, max_size=n - 1, unique=True))
    jitter = draw(st.floats(0, 0.1))
    times = np.concatenate([[0.0], np.sort(np.array(grid) / 8 + jitter)])
    values = draw(st.lists(st.floats(-3, 3, allow_nan=False), min_size=n, max_size=n))
    return Signal(times, values)


windows = st.tuples(st.integers(0, 24), st.integers(0, 24)).map(lambda p: (min(p) / 4, max(p) / 4))
probe_times = np.linspace(0, 9, 181)


def slope_bound(*fs: Signal) -> float:
    return max(
        (float(np.max(np.abs(np.diff(f.values) / np.diff(f.times)))) for f in fs if not f.is_constant), default=0.0
    )


@settings(max_examples=150, deadline=None)
@given(signals(), signals())
def test_min_max_match_pointwise(f, g):
    ts = np.concatenate([probe_times, f.times, g.times])
    np.testing.assert_allclose(minimum(f, g).at(ts), np.minimum(f.at(ts), g.at(ts)), atol=1e-9)
    np.testing.assert_allclose(maximum(f, g).at(ts), np.maximum(f.at(ts), g.at(ts)), atol=1e-9)
    np.testing.assert_allclose((-f).at(ts), -f.at(ts), atol=0)


@settings(max_examples=150, deadline=None)
@given(signals(), st.floats(0, 8))
def test_shift_matches_pointwise(f, delay):
    np.testing.assert_allclose(f.shifted(delay).at(probe_times), f.at(probe_times + delay), atol=1e-9)


@settings(max_examples=200, deadline=None)
@given(signals(), windows)
def test_sliding_windows_match_exact_extrema_and_bound_samples(f, window):
    lo, hi = window
    sup, inf = f.sup_window(lo, hi), f.inf_window(lo, hi)
    for t in probe_times[::4]:
        assert sup.at(t) == pytest.approx(f.sup_on(t + lo, t + hi), abs=1e-9)
        assert inf.at(t) == pytest.approx(f.inf_on(t + lo, t + hi), abs=1e-9)
        samples = f.at(np.linspace(t + lo, t + hi, 41))
        assert samples.max() <= sup.at(t) + 1e-9  # sampled brute force never exceeds the exact sup
        assert samples.min() >= inf.at(t) - 1e-9


@settings(max_examples=150, deadline=None)
@given(signals(), signals(), windows)
def test_until_against_brute_force_over_witness_times(phi, psi, window):
    lo, hi = window
    u = until(phi, psi, lo, hi)
    step = 1 / 64
    lipschitz = max(slope_bound(phi, psi), 1e-9)
    for t in probe_times[::6]:
        witnesses = np.arange(t + lo, t + hi + step / 2, step)
        # inf of phi over [t, w]: a running min through phi's breakpoints (exact for PWL phi).
        points = np.concatenate([[t], witnesses, phi.times[(phi.times > t) & (phi.times < witnesses[-1])]])
        order = np.argsort(points, kind="stable")
        running = np.empty(points.size)
        running[order] = np.minimum.accumulate(phi.at(points[order]))
        brute = float(np.max(np.minimum(psi.at(witnesses), running[1 : witnesses.size + 1])))
        # Each witness value is a true lower bound; the witness grid is within step/2 of the best.
        assert brute <= u.at(t) + 1e-9
        assert brute >= u.at(t) - lipschitz * step / 2 - 1e-9


@settings(max_examples=100, deadline=None)
@given(signals(), windows)
def test_results_have_no_collinear_breakpoints(f, window):
    g = f.sup_window(*window)
    if g.times.size > 2:
        slopes = np.diff(g.values) / np.diff(g.times)
        assert np.all(np.abs(np.diff(slopes)) > 1e-12)
