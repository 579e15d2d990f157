"""The paper's prefix token-list form: reading, writing, and agreement with the text syntax."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import REGIONS, formulas, team_formulas

from autotamp.stl.ast import (
    FALSE,
    TRUE,
    UNBOUNDED,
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
    conjunction,
    disjunction,
)
from autotamp.stl.errors import STLSyntaxError
from autotamp.stl.parser import parse
from autotamp.stl.prefix import parse_prefix, to_prefix
from autotamp.stl.printer import to_text
from autotamp.stl.transform import map_bottom_up

HOUSE = ("kitchen", "restroom2", "master_bedroom", "bedroom", "living_room")


def flat(formula: Formula) -> Formula:
    """``formula`` with every And directly inside an And (Or inside Or) spliced into it."""

    def splice(node: Formula) -> Formula:
        if isinstance(node, And):
            return conjunction(*node.args)
        if isinstance(node, Or):
            return disjunction(*node.args)
        return node

    return map_bottom_up(formula, splice)


def error_of(tokens: object, regions: tuple[str, ...] = HOUSE) -> STLSyntaxError:
    with pytest.raises(STLSyntaxError) as caught:
        parse_prefix(tokens, regions)  # type: ignore[arg-type]
    return caught.value


# -- reading -----------------------------------------------------------------------------------


def test_the_syntax_notes_example() -> None:
    tokens = ["and", "finally", "enter(room1)", "globally [0, 5]", "not_enter(room3)"]
    assert parse_prefix(tokens, HOUSE) == And((
        Eventually(UNBOUNDED, Enter("kitchen")),
        Always(Interval(0, 5), NotEnter("master_bedroom")),
    ))


def test_the_string_form_reads_like_the_list() -> None:
    text = """ ['and', "finally [10, infinite]", 'enter(room_2)', 'negation', 'enter(Bedroom)', ] """
    assert parse_prefix(text, HOUSE) == And((
        Eventually(Interval(10, math.inf), Enter("restroom2")),
        Not(Enter("bedroom")),
    ))


@pytest.mark.parametrize(
    ("tokens", "tree"),
    [
        (["equal", "enter(room1)", "enter(room2)"], Iff(Enter("kitchen"), Enter("restroom2"))),
        (["imply", "enter(room1)", "enter(room2)"], Implies(Enter("kitchen"), Enter("restroom2"))),
        (["or", "enter(room1)", "false"], Or((Enter("kitchen"), FALSE))),
        (["until [0,20]", "negation", "enter(room3)", "enter(room4)"],
         Until(Not(Enter("master_bedroom")), Interval(0, 20), Enter("bedroom"))),
        (["globally", "until", "enter(room1)", "enter(room2)"],
         Always(UNBOUNDED, Until(Enter("kitchen"), UNBOUNDED, Enter("restroom2")))),
        (["and", "and", "enter(room1)", "enter(room2)", "enter(room3)"],
         And((Enter("kitchen"), Enter("restroom2"), Enter("master_bedroom")))),
        (["or", "enter(room1)", "or", "enter(room2)", "enter(room3)"],
         Or((Enter("kitchen"), Enter("restroom2"), Enter("master_bedroom")))),
        (["any", "finally", "enter(room5)"], Any(Eventually(UNBOUNDED, Enter("living_room")))),
        (["AND", "Finally[0,5]", "enter(KITCHEN, a1)", "not", "enter(bedroom)"],
         And((Eventually(Interval(0, 5), Enter("kitchen", "a1")), Not(Enter("bedroom"))))),
        (["&", "F[1,2]", "enter(room1)", "G enter(room2) | true"],
         And((Eventually(Interval(1, 2), Enter("kitchen")), Or((Always(UNBOUNDED, Enter("restroom2")), TRUE))))),
    ],
)
def test_operators_aliases_and_rooms(tokens: list[str], tree: Formula) -> None:
    assert parse_prefix(tokens, HOUSE) == tree


def test_room_numbers_count_from_one_in_the_listing_order() -> None:
    for number, region in enumerate(HOUSE, 1):
        assert parse_prefix([f"enter(room{number})"], HOUSE) == Enter(region)


def test_a_listed_name_wins_over_its_room_number() -> None:
    assert parse_prefix(["enter(room2)"], ("room2", "kitchen")) == Enter("room2")


def test_without_a_listing_names_are_kept_as_written() -> None:
    assert parse_prefix(["enter(room1)"]) == Enter("room1")


def test_equal_terminates() -> None:
    # The reference code looped forever on it.
    tokens = ["equal", "equal", "true", "false", "equal", "false", "true"]
    assert parse_prefix(tokens) == Iff(Iff(TRUE, FALSE), Iff(FALSE, TRUE))


# -- errors ------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("tokens", "message", "position"),
    [
        (["and", "enter(room1)"],
         "the token list ends too early: 1 more operand needed, the next one for 'and' at token 0", 0),
        (["and", "and", "enter(room1)"],
         "the token list ends too early: 2 more operands needed, the next one for 'and' at token 1", 1),
        (["enter(room1)", "enter(room2)", "enter(room3)"],
         "the token list holds 3 formulas, not one: they start at tokens 0, 1, 2", 1),
        (["enter(room6)"], "'room6' at token 0 is not in the scene: it lists 5 regions, room1 to room5", 0),
        (["enter(room0)"], "'room0' at token 0 is not in the scene: it lists 5 regions, room1 to room5", 0),
        (["finally", "globally [5, 2]", "true"], "interval [5,2] at token 1 has lower bound above upper bound", 1),
        (["and [0, 5]", "true", "true"], "'and' at token 0 takes no interval", 0),
        (["finally", "enter(room1"], "missing ')' for '(' opened at token 1", 1),
        (["finally", "eventualy enter(room1)"], "unknown token 'eventualy' at token 1", 1),
        ([], "the token list is empty", 0),
        (["finally", ""], "the formula is empty", 1),
        (["finally", 3], "token at token 1 is int, not a string", 1),
        ("['and', 'true'", "the token list has no closing ']' (character 14)", 2),
        ("[and, 'true']", "token 0 is not quoted (character 1)", 0),
        ("['and', 'true]", "token 1 has no closing quote (it opens at character 8)", 1),
        ("['true' 'true']", "expected ',' or ']' after token 0 (character 8)", 0),
        ("['true'] and", "text after the closing ']' of the token list (character 9)", 1),
        ("finally", "a token list starts with '[' (character 0)", 0),
    ],
)
def test_errors_give_token_indices(tokens: object, message: str, position: int) -> None:
    error = error_of(tokens)
    assert str(error) == message
    assert error.position == position
    assert error.hint


def test_every_item_is_checked_even_when_the_shape_is_wrong() -> None:
    error = error_of(["and", "enter(room9)", "globally [3,1]", "enter(room1)", "true"])
    assert [d.position for d in error.diagnostics] == [1, 2, 4]


def test_a_long_list_is_a_syntax_error_not_a_recursion_error() -> None:
    assert "nested too deeply" in str(error_of(["negation"] * 20000 + ["true"]))


# -- writing and agreement ---------------------------------------------------------------------


def test_to_prefix_writes_the_papers_form() -> None:
    formula = parse("F (enter(kitchen) & F[0,5] enter(bedroom) & true) & G[2,inf] not_enter(living_room, a1) -> "
                    "!(enter(restroom2) U[1,2.5] enter(kitchen))")
    assert to_prefix(formula, HOUSE) == [
        "imply", "and", "finally", "and", "and", "enter(room1)", "finally [0, 5]", "enter(room4)", "true",
        "globally [2, infinite]", "not_enter(room5, a1)",
        "negation", "until [1, 2.5]", "enter(room2)", "enter(room1)",
    ]


def test_to_prefix_keeps_unlisted_names() -> None:
    assert to_prefix(Enter("garage"), HOUSE) == ["enter(garage)"]


def test_to_prefix_rejects_what_is_not_a_formula() -> None:
    with pytest.raises(TypeError):
        to_prefix(And((TRUE, object())))  # type: ignore[arg-type]


@given(formulas())
def test_prefix_and_text_forms_agree(formula: Formula) -> None:
    # Reading the prefix form gives the tree that reading the text form gives, except that
    # the prefix form has only binary and/or, read flat: an And directly inside an And (an Or
    # inside an Or) is spliced into it.  That flattening is all that differs.
    assert parse_prefix(to_prefix(formula)) == flat(parse(to_text(formula))) == flat(formula)


@given(team_formulas() | formulas(agents=("a1", "a2")))
def test_prefix_and_text_forms_agree_for_teams(formula: Formula) -> None:
    assert parse_prefix(to_prefix(formula)) == flat(formula)


@given(formulas(REGIONS))
def test_room_numbers_round_trip_through_the_listing(formula: Formula) -> None:
    tokens = to_prefix(formula, REGIONS)
    assert not any(f"({name}" in token for token in tokens for name in REGIONS)
    assert parse_prefix(tokens, REGIONS) == flat(formula)


@given(formulas())
def test_the_string_form_of_a_list_reads_like_the_list(formula: Formula) -> None:
    tokens = to_prefix(formula)
    assert parse_prefix(str(tokens)) == parse_prefix(tokens)


_VOCABULARY = ["and", "or", "imply", "equal", "negation", "finally", "globally [0, 5]", "until [1, 2]",
               "any", "enter(room1)", "not_enter(room2)", "true", "[5,2]", "enter(", ")", ""]


@settings(max_examples=300)
@given(st.lists(st.sampled_from(_VOCABULARY) | st.text(max_size=8), max_size=12))
def test_random_token_lists_give_a_formula_or_a_syntax_error(tokens: list[str]) -> None:
    try:
        assert isinstance(parse_prefix(tokens, HOUSE), Formula)
    except STLSyntaxError as error:
        assert all(d.position is not None and 0 <= d.position <= len(tokens) for d in error.diagnostics)


@given(st.text(alphabet="[]'\", andfilyr()oom123", max_size=40) | st.text())
def test_random_strings_give_a_formula_or_a_syntax_error(text: str) -> None:
    try:
        assert isinstance(parse_prefix(text, HOUSE), Formula)
    except STLSyntaxError as error:
        assert all(d.position is not None and d.hint for d in error.diagnostics)
