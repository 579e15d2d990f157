"""The canonical printer: minimal parentheses, intervals always written, shortest exact numbers."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from strategies import formulas, team_formulas

from autotamp.stl.ast import (
    FALSE,
    TRUE,
    UNBOUNDED,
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
from autotamp.stl.parser import parse
from autotamp.stl.printer import format_interval, format_number, to_text

a, b, c = Enter("a"), Enter("b"), Enter("c")


@pytest.mark.parametrize(
    ("tree", "text"),
    [
        (TRUE, "true"),
        (FALSE, "false"),
        (Enter("kitchen"), "enter(kitchen)"),
        (NotEnter("kitchen", "a1"), "not_enter(kitchen, a1)"),
        (Not(a), "!enter(a)"),
        (Not(Not(a)), "!!enter(a)"),
        (Not(And((a, b))), "!(enter(a) & enter(b))"),
        (Eventually(UNBOUNDED, a), "F[0,inf] enter(a)"),
        (Always(Interval(2, 5.5), Not(a)), "G[2,5.5] !enter(a)"),
        (Eventually(Interval(0, 1), Always(Interval(0, 2), a)), "F[0,1] G[0,2] enter(a)"),
        (Eventually(Interval(0, 1), Or((a, b))), "F[0,1] (enter(a) | enter(b))"),
        (And((a, b, c)), "enter(a) & enter(b) & enter(c)"),
        (And((And((a, b)), c)), "(enter(a) & enter(b)) & enter(c)"),
        (And((a, Or((b, c)))), "enter(a) & (enter(b) | enter(c))"),
        (Or((a, And((b, c)))), "enter(a) | enter(b) & enter(c)"),
        (Or((Or((a, b)), c)), "(enter(a) | enter(b)) | enter(c)"),
        (Implies(a, Implies(b, c)), "enter(a) -> enter(b) -> enter(c)"),
        (Implies(Implies(a, b), c), "(enter(a) -> enter(b)) -> enter(c)"),
        (Implies(Or((a, b)), c), "enter(a) | enter(b) -> enter(c)"),
        (Iff(Iff(a, b), c), "enter(a) <-> enter(b) <-> enter(c)"),
        (Iff(a, Iff(b, c)), "enter(a) <-> (enter(b) <-> enter(c))"),
        (Iff(a, Implies(b, c)), "enter(a) <-> enter(b) -> enter(c)"),
        (Implies(Iff(a, b), c), "(enter(a) <-> enter(b)) -> enter(c)"),
        (Until(a, Interval(0, 5), Until(b, UNBOUNDED, c)), "enter(a) U[0,5] enter(b) U[0,inf] enter(c)"),
        (Until(Until(a, UNBOUNDED, b), UNBOUNDED, c), "(enter(a) U[0,inf] enter(b)) U[0,inf] enter(c)"),
        (And((Until(a, UNBOUNDED, b), c)), "enter(a) U[0,inf] enter(b) & enter(c)"),
        (Until(Not(a), UNBOUNDED, Eventually(UNBOUNDED, b)), "!enter(a) U[0,inf] F[0,inf] enter(b)"),
        (Until(And((a, b)), UNBOUNDED, c), "(enter(a) & enter(b)) U[0,inf] enter(c)"),
        (Not(Until(a, UNBOUNDED, b)), "!(enter(a) U[0,inf] enter(b))"),
        (Any(And((a, b))), "any(enter(a) & enter(b))"),
        (And((All(Eventually(UNBOUNDED, a)), b)), "all(F[0,inf] enter(a)) & enter(b)"),
    ],
)
def test_canonical_text(tree: Formula, text: str) -> None:
    assert to_text(tree) == text
    assert str(tree) == text
    assert parse(text) == tree


@pytest.mark.parametrize(
    ("value", "text"),
    [(0.0, "0"), (-0.0, "0"), (5.0, "5"), (2.5, "2.5"), (0.1, "0.1"), (1e-05, "1e-05"), (1e16, "1e+16"),
     (math.inf, "inf")],
)
def test_numbers_are_written_in_their_shortest_exact_form(value: float, text: str) -> None:
    assert format_number(value) == text
    assert math.isinf(value) or float(text) == value


def test_intervals_are_written_without_spaces() -> None:
    assert format_interval(Interval(0, 10)) == "[0,10]"
    assert format_interval(Interval(1.5, math.inf)) == "[1.5,inf]"


@given(formulas(agents=("a1", "a2")) | team_formulas())
def test_printing_is_a_fixed_point_of_parsing(formula: Formula) -> None:
    text = to_text(formula)
    assert to_text(parse(text)) == text
    assert "  " not in text and text == text.strip()


def test_printing_rejects_what_is_not_a_formula() -> None:
    with pytest.raises(TypeError):
        to_text(object())  # type: ignore[arg-type]
