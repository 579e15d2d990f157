"""Hypothesis strategies shared by the tests: random formulas over given names."""

from __future__ import annotations

from collections.abc import Sequence

from hypothesis import strategies as st

from autotamp.stl.ast import (
    FALSE,
    TRUE,
    All,
    Always,
    And,
    Any,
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

REGIONS = ("kitchen", "bedroom", "living_room", "restroom2")


def intervals(max_bound: float = 10.0, allow_horizon: bool = True) -> st.SearchStrategy[Interval]:
    """Intervals with bounds on a 0.25 grid (exact in binary) and sometimes ``inf``."""
    grid = st.integers(0, int(max_bound * 4)).map(lambda k: k / 4)

    def build(pair: tuple[float, float], horizon: bool) -> Interval:
        lo, hi = sorted(pair)
        return Interval(lo, float("inf") if horizon else hi)

    return st.builds(build, st.tuples(grid, grid), st.booleans() if allow_horizon else st.just(False))


def formulas(
    regions: Sequence[str] = REGIONS,
    agents: Sequence[str] = (),
    *,
    max_leaves: int = 8,
    max_bound: float = 10.0,
    allow_horizon: bool = True,
    constants: bool = True,
) -> st.SearchStrategy[Formula]:
    """Random formulas; with ``agents``, every atom names one of them (no any/all)."""
    agent = st.sampled_from(tuple(agents)) if agents else st.none()
    atom_kinds = st.sampled_from((Enter, NotEnter))
    atoms: st.SearchStrategy[Formula] = st.builds(lambda k, r, a: k(r, a), atom_kinds, st.sampled_from(tuple(regions)), agent)
    if constants:
        atoms = atoms | st.sampled_from((TRUE, FALSE))
    window = intervals(max_bound, allow_horizon)

    def extend(children: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        many = st.lists(children, min_size=2, max_size=3).map(tuple)
        return st.one_of(
            children.map(Not),
            many.map(And),
            many.map(Or),
            st.builds(Implies, children, children),
            st.builds(Iff, children, children),
            st.builds(Eventually, window, children),
            st.builds(Always, window, children),
            st.builds(Until, children, window, children),
        )

    return st.recursive(atoms, extend, max_leaves=max_leaves)


def team_formulas(regions: Sequence[str] = REGIONS, **kwargs: object) -> st.SearchStrategy[Formula]:
    """Formulas wrapped in any/all, whose atoms carry no agent."""
    inner = formulas(regions, **kwargs)  # type: ignore[arg-type]
    return st.builds(lambda q, f: q(f), st.sampled_from((Any, All)), inner)
