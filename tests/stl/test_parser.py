"""The text-syntax parser: round trips, the grammar's precedence and aliases, and its errors."""

from __future__ import annotations

import math
import pickle

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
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
from autotamp.stl.errors import STLSyntaxError
from autotamp.stl.parser import MAX_DEPTH, parse
from autotamp.stl.printer import to_text
from autotamp.stl.transform import depth

a, b, c, d = (Enter(name) for name in "abcd")


def error_of(text: str | bytes) -> STLSyntaxError:
    with pytest.raises(STLSyntaxError) as caught:
        parse(text)
    return caught.value


# -- round trips ---------------------------------------------------------------------------------


@given(formulas())
def test_parse_inverts_the_printer(formula: Formula) -> None:
    assert parse(to_text(formula)) == formula


@given(team_formulas())
def test_parse_inverts_the_printer_for_team_formulas(formula: Formula) -> None:
    assert parse(to_text(formula)) == formula


@given(formulas(agents=("a1", "robot_2")))
def test_parse_inverts_the_printer_with_agents(formula: Formula) -> None:
    assert parse(to_text(formula)) == formula


@given(formulas(max_bound=1e6, allow_horizon=False))
def test_parse_inverts_the_printer_with_large_bounds(formula: Formula) -> None:
    assert parse(to_text(formula)) == formula


def test_exotic_numbers_survive_the_round_trip() -> None:
    for lo, hi in [(1e-05, 0.1), (0.1, 1e16), (2.5e-07, math.inf), (123456789.125, 1e300)]:
        formula = Eventually(Interval(lo, hi), a)
        assert parse(to_text(formula)) == formula


def test_quantifiers_nested_and_with_agents_still_parse() -> None:
    # The grammar allows them; only the checker rejects them against a scenario.
    formula = Any(And((All(Enter("a")), Enter("b", "a1"))))
    assert parse(to_text(formula)) == formula


# -- grammar ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "tree"),
    [
        ("enter(a) & enter(b) & enter(c)", And((a, b, c))),
        ("(enter(a) & enter(b)) & enter(c)", And((And((a, b)), c))),
        ("enter(a) | enter(b) & enter(c)", Or((a, And((b, c))))),
        ("enter(a) & enter(b) | enter(c)", Or((And((a, b)), c))),
        ("enter(a) -> enter(b) -> enter(c)", Implies(a, Implies(b, c))),
        ("(enter(a) -> enter(b)) -> enter(c)", Implies(Implies(a, b), c)),
        ("enter(a) <-> enter(b) <-> enter(c)", Iff(Iff(a, b), c)),
        ("enter(a) <-> (enter(b) <-> enter(c))", Iff(a, Iff(b, c))),
        ("enter(a) -> enter(b) <-> enter(c)", Iff(Implies(a, b), c)),
        ("enter(a) <-> enter(b) -> enter(c)", Iff(a, Implies(b, c))),
        ("enter(a) | enter(b) -> enter(c) & enter(d)", Implies(Or((a, b)), And((c, d)))),
        ("enter(a) U enter(b) U enter(c)", Until(a, UNBOUNDED, Until(b, UNBOUNDED, c))),
        ("enter(a) U enter(b) & enter(c)", And((Until(a, UNBOUNDED, b), c))),
        ("!enter(a) U enter(b)", Until(Not(a), UNBOUNDED, b)),
        ("!(enter(a) U enter(b))", Not(Until(a, UNBOUNDED, b))),
        ("F enter(a) U enter(b)", Until(Eventually(UNBOUNDED, a), UNBOUNDED, b)),
        ("F (enter(a) U enter(b))", Eventually(UNBOUNDED, Until(a, UNBOUNDED, b))),
        ("!!enter(a)", Not(Not(a))),
        ("G F[1,2] !enter(a)", Always(UNBOUNDED, Eventually(Interval(1, 2), Not(a)))),
        ("any(enter(a) & enter(b))", Any(And((a, b)))),
        ("all(F enter(a)) | true", Or((All(Eventually(UNBOUNDED, a)), TRUE))),
        ("false", FALSE),
        ("not_enter(a, a1)", NotEnter("a", "a1")),
        ("((enter(a)))", a),
    ],
)
def test_precedence_and_associativity(text: str, tree: Formula) -> None:
    assert parse(text) == tree


@pytest.mark.parametrize(
    ("text", "interval"),
    [
        ("F[0,10] enter(a)", Interval(0, 10)),
        ("F [ 0 , 10 ] enter(a)", Interval(0, 10)),
        ("F[0.5,2.25] enter(a)", Interval(0.5, 2.25)),
        ("F[.5,1e1] enter(a)", Interval(0.5, 10)),
        ("F[5.,7.E0] enter(a)", Interval(5, 7)),
        ("F[1,inf] enter(a)", Interval(1, math.inf)),
        ("F[1,infinite] enter(a)", Interval(1, math.inf)),
        ("F[1,INF] enter(a)", Interval(1, math.inf)),
        ("F[3,3] enter(a)", Interval(3, 3)),
        ("F enter(a)", UNBOUNDED),
    ],
)
def test_intervals_and_numbers(text: str, interval: Interval) -> None:
    assert parse(text) == Eventually(interval, a)


@pytest.mark.parametrize(
    ("alias", "canonical"),
    [
        ("not enter(a)", "!enter(a)"),
        ("NOT enter(a)", "!enter(a)"),
        ("enter(a) and enter(b)", "enter(a) & enter(b)"),
        ("enter(a) AND enter(b) And enter(c)", "enter(a) & enter(b) & enter(c)"),
        ("enter(a) or enter(b)", "enter(a) | enter(b)"),
        ("enter(a) implies enter(b)", "enter(a) -> enter(b)"),
        ("enter(a) iff enter(b)", "enter(a) <-> enter(b)"),
        ("enter(a) equal enter(b)", "enter(a) <-> enter(b)"),
        ("eventually enter(a)", "F[0,inf] enter(a)"),
        ("Finally[0,5] enter(a)", "F[0,5] enter(a)"),
        ("always enter(a)", "G[0,inf] enter(a)"),
        ("GLOBALLY [2, 3] enter(a)", "G[2,3] enter(a)"),
        ("enter(a) until[0,4] enter(b)", "enter(a) U[0,4] enter(b)"),
        ("F[1,infinite] enter(a)", "F[1,inf] enter(a)"),
        ("ENTER(a) & Not_Enter(b) & TRUE", "enter(a) & not_enter(b) & true"),
        ("Any(enter(a)) | ALL(enter(b))", "any(enter(a)) | all(enter(b))"),
    ],
)
def test_word_aliases_read_as_the_symbols(alias: str, canonical: str) -> None:
    assert to_text(parse(alias)) == canonical


def test_names_are_kept_as_written() -> None:
    assert parse("enter(Living_Room, Robot1)") == Enter("Living_Room", "Robot1")


def test_names_may_be_spelled_like_keywords_where_a_name_is_expected() -> None:
    assert parse("enter(F) & enter(inf, and)") == And((Enter("F"), Enter("inf", "and")))


def test_the_issue_example() -> None:
    text = "F[0,10] enter(kitchen) & G !enter(living_room)"
    assert to_text(parse(text)) == "F[0,10] enter(kitchen) & G[0,inf] !enter(living_room)"


def test_bytes_are_read_as_utf8() -> None:
    assert parse(b"F[0,1] enter(a)") == Eventually(Interval(0, 1), a)
    assert error_of(b"enter(\xff)").position == 6


def test_parse_rejects_what_is_not_text() -> None:
    with pytest.raises(TypeError, match="not int"):
        parse(7)  # type: ignore[arg-type]


# -- errors ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "message", "position"),
    [
        ("", "the formula is empty", 0),
        ("F[0,10]", "unexpected end of formula at 7: expected a formula", 7),
        ("enter(a) enter(b)", "missing operator before 'enter' at 9", 9),
        ("enter(a) & & enter(b)", "expected a formula at 11, found '&'", 11),
        ("enter a", "expected '(' after 'enter' at 6, found 'a'", 6),
        ("enter()", "expected a region name at 6, found ')'", 6),
        ("enter(a", "missing ')' for '(' opened at 5", 5),
        ("enter(a))", "unexpected ')' at 8 with no matching '('", 8),
        ("F[0 5] enter(a)", "expected ',' between the two bounds at 4, found '5'", 4),
        ("F[0,10 enter(a)]", "expected ']' at 7, found 'enter'; the '[' opened at 1 is not closed", 7),
        ("F[5,2] enter(a)", "interval [5,2] at 1 has lower bound above upper bound", 1),
        ("F[-1,2] enter(a)", "interval [-1,2] at 1 has a negative bound", 1),
        ("F[inf,2] enter(a)", "interval [inf,2] at 1 has no finite lower bound", 1),
        ("F[0,5s] enter(a)", "'5s' at 4 is not a number", 4),
        ("enter(a) $ enter(b)", "unknown character '$' at 9", 9),
        ("enter(a) && enter(b)", "'&&' at 9 is not an operator of this syntax", 9),
        ("enter(living room)", "name 'living room' at 6 contains a space", 6),
        ("visit(a)", "unknown token 'visit' at 0", 0),
        ("enter(a) then enter(b)",
         "unknown token 'then' at 9: expected an operator (& | -> <-> U) or the end of the formula", 9),
    ],
)
def test_errors_name_the_problem_and_its_position(text: str, message: str, position: int) -> None:
    error = error_of(text)
    assert str(error) == message
    assert error.position == position
    assert error.hint


@pytest.mark.parametrize(
    ("text", "upper"), [("f[0,5] enter(a)", "F"), ("g enter(a)", "G"), ("enter(a) u enter(b)", "U")]
)
def test_lower_case_temporal_operators_get_a_hint_to_write_upper_case(text: str, upper: str) -> None:
    error = error_of(text)
    assert "upper-case" in str(error)
    assert f"write '{upper}'" in (error.hint or "")


def test_a_misspelt_keyword_gets_a_suggestion() -> None:
    assert (error_of("eventualy enter(a)").hint or "").startswith("did you mean 'eventually'?")


def test_every_recoverable_problem_is_reported_at_once() -> None:
    error = error_of("F[5,2] enter(a) && g[-1,3] enter(living room)")
    assert [d.position for d in error.diagnostics] == [1, 16, 19, 20, 33]
    assert str(error) == error.diagnostics[0].message


def test_the_error_pickles_with_its_diagnostics() -> None:
    error = error_of("enter(a")
    copy = pickle.loads(pickle.dumps(error))
    assert copy.diagnostics == error.diagnostics and str(copy) == str(error)


# -- depth -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text",
    [
        "(" * 5000 + "true" + ")" * 5000,
        "!" * 5000 + "true",
        "F " * 5000 + "true",
        " -> ".join(["true"] * 5000),
        " <-> ".join(["true"] * 5000),
        " U ".join(["true"] * 5000),
        "any(" * 3000 + "true" + ")" * 3000,
        "(true & " * 3000 + "true" + ")" * 3000,
    ],
)
def test_deep_nesting_is_a_syntax_error_not_a_recursion_error(text: str) -> None:
    assert "nested too deeply" in str(error_of(text))


def nested(levels: int) -> Formula:
    """A tree ``levels`` deep that needs parentheses at every other level."""
    formula: Formula = a
    for level in range(levels - 1):
        formula = Not(formula) if level % 2 else Or((formula, b))
    assert depth(formula) == levels
    return formula


def test_formulas_up_to_the_depth_limit_parse() -> None:
    formula = nested(MAX_DEPTH)
    assert parse(to_text(formula)) == formula


def test_formulas_past_the_depth_limit_are_refused() -> None:
    assert "nested too deeply" in str(error_of(to_text(nested(MAX_DEPTH + 1))))


def test_flat_formulas_are_not_deep() -> None:
    assert parse(" & ".join(["enter(a)"] * 5000)) == And((a,) * 5000)


# -- robustness against any input --------------------------------------------------------------


def assert_formula_or_explained_error(text: str | bytes) -> None:
    """Reading ``text`` gives a formula that prints back, or a syntax error placed inside the text."""
    try:
        formula = parse(text)
    except STLSyntaxError as error:
        assert all(d.position is not None and 0 <= d.position <= len(text) and d.hint for d in error.diagnostics)
    else:
        assert parse(to_text(formula)) == formula


@settings(max_examples=300)
@given(st.text())
def test_random_text_gives_a_formula_or_a_syntax_error(text: str) -> None:
    assert_formula_or_explained_error(text)


@given(st.text(alphabet="()[],!&|-<>FGUfgu01.5 e\tnter_akinf", max_size=60))
def test_random_syntax_soup_gives_a_formula_or_a_syntax_error(text: str) -> None:
    assert_formula_or_explained_error(text)


@given(st.binary())
def test_random_bytes_give_a_formula_or_a_syntax_error(data: bytes) -> None:
    assert_formula_or_explained_error(data)
