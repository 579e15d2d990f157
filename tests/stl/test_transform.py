"""Negation normal form, simplification, horizons and measures.

The rewrites claim to preserve robustness exactly.  They are checked against a small
discrete-time oracle: every atom is a random signal sampled every 0.25 s and held after its
last sample, and the robust semantics is evaluated on that grid.  All interval bounds the
strategies draw lie on the grid, so the oracle is exact for these signals, and the rewrites
only reorder min, max and negation, so equality is exact too.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from functools import cache

import pytest
from hypothesis import given
from hypothesis import strategies as st
from strategies import REGIONS, formulas, intervals, team_formulas

from autotamp.stl.ast import (
    FALSE,
    TRUE,
    UNBOUNDED,
    All,
    Always,
    And,
    Any,
    Atom,
    Constant,
    Enter,
    Eventually,
    Formula,
    Iff,
    Implies,
    Interval,
    Not,
    NotEnter,
    Or,
    Until,
)
from autotamp.stl.transform import (
    depth,
    drop_implied,
    entails,
    horizon,
    map_bottom_up,
    nnf,
    rebuild,
    resolve_horizon,
    simplify,
    size,
    strongest,
)

a, b, c = Enter("a"), Enter("b"), Enter("c")
AGENTS = ("a1", "a2")
STEP = 0.25
SAMPLES = 41
"""Signals cover [0, 10] s; the strategies' horizon ``inf`` resolves to 10 s."""
HORIZON_S = 10.0


def random_signals(seed: int) -> dict[tuple[type, str, str | None], tuple[float, ...]]:
    """A signal for every atom the strategies can draw, with values that often tie."""
    rng = random.Random(seed)
    return {
        (kind, region, agent): tuple(float(rng.randint(-3, 3)) for _ in range(SAMPLES))
        for kind in (Enter, NotEnter) for region in REGIONS for agent in (None, *AGENTS)
    }


def robustness(formula: Formula, signals: dict, agents: Sequence[str] = AGENTS) -> float:
    """Discrete-time robustness at t = 0 (see the module doc)."""

    def window(interval: Interval) -> range:
        lo, hi = interval.resolve(HORIZON_S)
        return range(round(lo / STEP), round(hi / STEP) + 1)

    @cache
    def rho(node: Formula, k: int, agent: str | None) -> float:
        k = min(k, SAMPLES - 1)  # every signal, hence every formula, is constant from here on
        match node:
            case Constant(value=value):
                return math.inf if value else -math.inf
            case Atom(region=region, agent=named):
                return signals[(type(node), region, named or agent)][k]
            case Not(child=child):
                return -rho(child, k, agent)
            case And(args=args):
                return min(rho(arg, k, agent) for arg in args)
            case Or(args=args):
                return max(rho(arg, k, agent) for arg in args)
            case Implies(left=left, right=right):
                return max(-rho(left, k, agent), rho(right, k, agent))
            case Iff(left=left, right=right):
                x, y = rho(left, k, agent), rho(right, k, agent)
                return min(max(-x, y), max(x, -y))
            case Eventually(interval=interval, child=child):
                return max(rho(child, k + j, agent) for j in window(interval))
            case Always(interval=interval, child=child):
                return min(rho(child, k + j, agent) for j in window(interval))
            case Until(left=left, interval=interval, right=right):
                steps = window(interval)
                best, held = -math.inf, math.inf
                for j in range(steps.stop):
                    held = min(held, rho(left, k + j, agent))
                    if j >= steps.start:
                        best = max(best, min(rho(right, k + j, agent), held))
                return best
            case Any(child=child):
                return max(rho(child, k, name) for name in agents)
            case All(child=child):
                return min(rho(child, k, name) for name in agents)
        raise TypeError(node)

    return rho(formula, 0, None)


any_formulas = formulas(agents=AGENTS) | formulas() | team_formulas()
seeds = st.integers(0, 2**32 - 1)


def test_the_oracle_is_not_trivial() -> None:
    signals = random_signals(1)
    assert robustness(a, {**signals, (Enter, "a", None): (2.0,) * SAMPLES}) == 2.0
    assert robustness(Until(Enter("kitchen"), Interval(0, 0), TRUE), signals) == signals[(Enter, "kitchen", None)][0]


# -- negation normal form ---------------------------------------------------------------------


def is_nnf(formula: Formula) -> bool:
    return all(
        not isinstance(node, (Implies, Iff)) and (not isinstance(node, Not) or isinstance(node.child, (Atom, Until)))
        for node in formula.walk()
    )


@given(any_formulas, seeds)
def test_nnf_preserves_robustness(formula: Formula, seed: int) -> None:
    signals = random_signals(seed)
    assert robustness(nnf(formula), signals) == robustness(formula, signals)


@given(any_formulas)
def test_nnf_pushes_negation_to_atoms_and_untils(formula: Formula) -> None:
    normal = nnf(formula)
    assert is_nnf(normal)
    assert nnf(normal) == normal


@pytest.mark.parametrize(
    ("formula", "normal"),
    [
        (Not(And((a, Not(b)))), Or((Not(a), b))),
        (Not(Eventually(Interval(1, 2), a)), Always(Interval(1, 2), Not(a))),
        (Not(Always(UNBOUNDED, Or((a, b)))), Eventually(UNBOUNDED, And((Not(a), Not(b))))),
        (Implies(a, b), Or((Not(a), b))),
        (Not(Implies(a, b)), And((a, Not(b)))),
        (Iff(a, b), And((Or((Not(a), b)), Or((Not(b), a))))),
        (Not(Until(Not(a), UNBOUNDED, b)), Not(Until(Not(a), UNBOUNDED, b))),
        (Not(Any(a)), All(Not(a))),
        (Not(All(Not(a))), Any(a)),
        (Not(TRUE), FALSE),
        (Not(NotEnter("a")), Not(NotEnter("a"))),
    ],
)
def test_nnf_cases(formula: Formula, normal: Formula) -> None:
    assert nnf(formula) == normal


# -- simplification ---------------------------------------------------------------------------


@given(any_formulas, seeds)
def test_simplify_preserves_robustness(formula: Formula, seed: int) -> None:
    signals = random_signals(seed)
    assert robustness(simplify(formula), signals) == robustness(formula, signals)


@given(any_formulas)
def test_simplify_leaves_a_constant_or_no_constant_and_flat_chains(formula: Formula) -> None:
    simple = simplify(formula)
    constants = [node for node in simple.walk() if isinstance(node, Constant)]
    assert constants == [] or simple in (TRUE, FALSE)
    for node in simple.walk():
        if isinstance(node, (And, Or)):
            assert not any(isinstance(arg, type(node)) for arg in node.args)
            assert len(set(node.args)) == len(node.args)
    assert simplify(simple) == simple


@pytest.mark.parametrize(
    ("formula", "simple"),
    [
        (And((a, TRUE, And((b, a)))), And((a, b))),
        (And((a, And((b, FALSE)))), FALSE),
        (Or((FALSE, a, Or((a, b)))), Or((a, b))),
        (Or((a, TRUE)), TRUE),
        (And((TRUE, TRUE)), TRUE),
        (Not(Not(a)), a),
        (Not(FALSE), TRUE),
        (Implies(FALSE, a), TRUE),
        (Implies(a, TRUE), TRUE),
        (Implies(TRUE, a), a),
        (Implies(Not(a), FALSE), a),
        (Iff(TRUE, a), a),
        (Iff(a, FALSE), Not(a)),
        (Eventually(Interval(1, 2), TRUE), TRUE),
        (Always(UNBOUNDED, FALSE), FALSE),
        (Any(TRUE), TRUE),
        (Until(a, Interval(0, 5), TRUE), a),
        (Until(a, Interval(2, 5), TRUE), Always(Interval(0, 2), a)),
        (Until(a, Interval(2, 5), FALSE), FALSE),
        (Until(TRUE, Interval(2, 5), b), Eventually(Interval(2, 5), b)),
        (Until(FALSE, Interval(0, 5), b), FALSE),
        (Until(TRUE, Interval(1, 5), TRUE), TRUE),
    ],
)
def test_simplify_cases(formula: Formula, simple: Formula) -> None:
    assert simplify(formula) == simple


def test_until_true_needs_its_left_side_now() -> None:
    # Regression: a U[0,b] true was simplified to true, but the window [t, t'] is closed, so
    # the best witness t' = t still needs a at t: a U[0,b] true is a.
    signals = random_signals(7)
    formula = Until(Enter("kitchen"), Interval(0, 5), TRUE)
    assert robustness(formula, signals) == signals[(Enter, "kitchen", None)][0]
    assert simplify(formula) == Enter("kitchen")


# -- implied operands -------------------------------------------------------------------------


def _windows(child: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
    """One temporal operator over one child with several windows (or untils over one pair)."""
    kind = st.sampled_from((Eventually, Always))
    windows = st.lists(intervals(), min_size=2, max_size=4)
    temporal = st.builds(lambda k, ws, p: [k(w, p) for w in ws], kind, windows, child)
    untils = st.builds(lambda ws, p, q: [Until(p, w, q) for w in ws], windows, child, child)
    return st.builds(lambda chain, parts: chain(tuple(parts)), st.sampled_from((And, Or)), temporal | untils)


implied_formulas = _windows(formulas(agents=AGENTS, max_leaves=3))


@given(implied_formulas | any_formulas, seeds)
def test_drop_implied_preserves_robustness(formula: Formula, seed: int) -> None:
    signals = random_signals(seed)
    assert robustness(drop_implied(formula), signals) == robustness(formula, signals)


@given(implied_formulas | any_formulas, any_formulas, seeds)
def test_entails_means_robustness_at_most(first: Formula, second: Formula, seed: int) -> None:
    signals = random_signals(seed)
    for p, q in ((first, second), *((x, y) for x in first.children for y in first.children)):
        if entails(p, q):
            assert robustness(p, signals) <= robustness(q, signals)


def F(lo: float, hi: float, child: Formula = a) -> Formula:
    return Eventually(Interval(lo, hi), child)


def G(lo: float, hi: float, child: Formula = a) -> Formula:
    return Always(Interval(lo, hi), child)


@pytest.mark.parametrize(
    ("formula", "kept"),
    [
        (And((F(0, 1), F(0, 2))), F(0, 1)),
        (And((F(0, 2), F(0, 1), F(0, 1))), F(0, 1)),
        (And((G(0, 1), G(0, 2))), G(0, 2)),
        (And((F(1, 2), F(0, 3), G(0, 5, b))), And((F(1, 2), G(0, 5, b)))),
        (And((F(0, 1), F(1, 2))), And((F(0, 1), F(1, 2)))),  # neither window holds the other
        (And((F(0, 5), Eventually(UNBOUNDED, a))), And((F(0, 5), Eventually(UNBOUNDED, a)))),  # inf: the horizon decides
        (Or((F(0, 1), F(0, 2))), F(0, 2)),
        (Or((G(0, 1), G(0, 2))), G(0, 1)),
        (And((Until(b, Interval(0, 2), a), Until(b, Interval(0, 4), a))), Until(b, Interval(0, 2), a)),
        (And((Not(F(0, 2)), Not(F(0, 1)))), Not(F(0, 2))),
        (And((F(0, 1, And((a, b))), F(0, 2))), F(0, 1, And((a, b)))),
        (G(0, 9, And((F(0, 3), F(0, 4)))), G(0, 9, F(0, 3))),
    ],
)
def test_drop_implied_cases(formula: Formula, kept: Formula) -> None:
    assert drop_implied(formula) == kept


def test_strongest_keeps_the_first_of_equivalent_ones_in_order() -> None:
    assert strongest([F(0, 3), G(0, 1, b), F(0, 2), F(0, 2), G(0, 2, b)]) == (2, 4)
    assert strongest([a]) == (0,)


def test_the_199_deadlines_keep_the_first() -> None:
    parts = [F(0, k, Enter("kitchen")) for k in range(1, 200)]
    assert strongest(parts) == (0,)
    assert drop_implied(And(tuple(parts))) == parts[0]


# -- horizons and measures --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("formula", "span"),
    [
        (a, 0.0),
        (Eventually(Interval(0, 5), a), 5.0),
        (Eventually(Interval(1, 2), Always(Interval(0, 3), a)), 5.0),
        (Until(a, Interval(0, 4), Eventually(Interval(0, 1), b)), 5.0),
        (And((Eventually(Interval(0, 2), a), Always(Interval(3, 7), b))), 7.0),
        (Any(Eventually(Interval(0, 2), a)), 2.0),
        (Eventually(UNBOUNDED, a), math.inf),
    ],
)
def test_horizon(formula: Formula, span: float) -> None:
    assert horizon(formula) == span


def test_horizon_counts_inf_as_the_given_horizon() -> None:
    assert horizon(Eventually(Interval(0, math.inf), Always(Interval(0, 5), a)), 50.0) == 55.0
    assert horizon(Eventually(Interval(60, math.inf), a), 50.0) == 60.0


def test_resolve_horizon_replaces_every_inf() -> None:
    formula = And((Eventually(UNBOUNDED, a), Until(a, Interval(2, math.inf), Always(Interval(70, math.inf), b))))
    assert resolve_horizon(formula, 50.0) == And((
        Eventually(Interval(0, 50), a),
        Until(a, Interval(2, 50), Always(Interval(70, 70), b)),
    ))


@given(any_formulas)
def test_resolved_formulas_have_the_same_finite_horizon(formula: Formula) -> None:
    resolved = resolve_horizon(formula, HORIZON_S)
    assert all(node.interval.is_bounded for node in resolved.walk() if hasattr(node, "interval"))
    assert horizon(resolved) == horizon(formula, HORIZON_S) < math.inf


def test_size_and_depth() -> None:
    formula = And((Eventually(UNBOUNDED, Not(a)), b))
    assert size(formula) == 5
    assert depth(formula) == 4
    assert (size(a), depth(a)) == (1, 1)


@given(any_formulas)
def test_size_counts_every_node_and_depth_bounds_it(formula: Formula) -> None:
    assert depth(formula) <= size(formula) == 1 + sum(size(child) for child in formula.children)


def test_rebuild_keeps_the_kind_and_interval() -> None:
    window = Interval(1, 2)
    assert rebuild(Until(a, window, b), (c, a)) == Until(c, window, a)
    assert rebuild(All(a), (b,)) == All(b)
    assert rebuild(a, ()) is a
    with pytest.raises(TypeError):
        rebuild(a, (b,))


def test_map_bottom_up_rewrites_children_first() -> None:
    seen: list[str] = []

    def rename(node: Formula) -> Formula:
        seen.append(type(node).__name__)
        return Enter(node.region.upper()) if isinstance(node, Enter) else node

    assert map_bottom_up(Or((a, Not(b))), rename) == Or((Enter("A"), Not(Enter("B"))))
    assert seen == ["Enter", "Enter", "Not", "Or"]
