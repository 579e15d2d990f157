"""The syntax checker: one row per error class, every error at once, and never an exception."""

from __future__ import annotations

import json
from dataclasses import dataclass

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import REGIONS, formulas, team_formulas

from autotamp.stl.ast import Always, And, Enter, Eventually, Formula, Interval, NotEnter
from autotamp.stl.check import CheckResult, check, closest_first, is_prefix_form
from autotamp.stl.errors import STLSyntaxError
from autotamp.stl.parser import parse
from autotamp.stl.prefix import parse_prefix, to_prefix
from autotamp.stl.printer import to_text

HOUSE = ("kitchen", "restroom2", "master_bedroom", "bedroom", "living_room", "exercise_room", "restroom",
         "dining_room")
TEAM = ("a1", "a2", "a3")


@dataclass(frozen=True)
class Row:
    """One error class: a text that has exactly that error, and what the diagnostic must say."""

    name: str
    text: str
    message: str
    position: int
    hint: str
    regions: tuple[str, ...] = HOUSE
    agents: tuple[str, ...] = ()


ROWS = [
    Row("missing ')'", "F[0,10] (enter(kitchen) & G !enter(bedroom)",
        "missing ')' for '(' opened at 8", 8, "add ')'"),
    Row("missing ')' of an atom", "enter(kitchen & enter(bedroom)",
        "missing ')' for '(' opened at 5", 5, "add ')'"),
    Row("unexpected ')'", "F enter(kitchen))", "unexpected ')' at 16 with no matching '('", 16, "remove it"),
    Row("missing ']'", "F[0,10 enter(kitchen)", "missing ']' for '[' opened at 1", 1, "[a,b]"),
    Row("mismatched bracket", "F[0,10) enter(kitchen)", "')' at 6 does not match the '[' opened at 1", 6,
        "close '[' with ']'"),
    Row("unknown character", "enter(kitchen) & #F enter(bedroom)", "unknown character '#' at 17", 17, "remove it"),
    Row("look-alike operator", "enter(kitchen) && enter(bedroom)",
        "'&&' at 15 is not an operator of this syntax", 15, "write '&'"),
    Row("unknown word as a formula", "F[0,10] visit(kitchen)", "unknown token 'visit' at 8", 8, "enter(visit)"),
    Row("misspelt keyword", "eventualy enter(kitchen)", "unknown token 'eventualy' at 0", 0,
        "did you mean 'eventually'?"),
    Row("lower-case temporal operator", "f[0,10] enter(kitchen)",
        "'f' at 0 is not an operator: F, G and U are upper-case", 0, "write 'F'"),
    Row("lower-case globally", "g !enter(kitchen)",
        "'g' at 0 is not an operator: F, G and U are upper-case", 0, "write 'G'"),
    Row("missing operator", "enter(kitchen) enter(bedroom)", "missing operator before 'enter' at 15", 15,
        "join formulas with an operator"),
    Row("missing operand", "enter(kitchen) &", "unexpected end of formula at 16: expected a formula", 16,
        "a formula starts with"),
    Row("empty formula", "   ", "the formula is empty", 3, "F[0,10] enter(kitchen)"),
    Row("unknown region", "F[0,10] enter(bathroom)",
        "unknown region 'bathroom' at 14; known: restroom, restroom2", 14, "the closest is 'restroom'",
        regions=("restroom2", "restroom")),
    Row("unknown region among many", "F enter(bedrom)",
        "unknown region 'bedrom' at 8; known: bedroom, master_bedroom, restroom, restroom2, "
        "dining_room, exercise_room, living_room, kitchen", 8, "the closest is 'bedroom'"),
    Row("region name with a space", "F enter(living room)",
        "name 'living room' at 8 contains a space", 8, "write living_room"),
    Row("unknown agent", "F enter(kitchen, a4)", "unknown agent 'a4' at 17; known: a1, a2, a3", 17,
        "the closest is 'a1'", agents=TEAM),
    Row("agent in a single-agent scenario", "F enter(kitchen, robot)",
        "unknown agent 'robot' at 17; this scenario has a single unnamed agent", 17, "write the atom as enter(REGION)"),
    Row("lower bound above upper bound", "F[5,2] enter(kitchen)",
        "interval [5,2] at 1 has lower bound above upper bound", 1, "write the smaller bound first: [2,5]"),
    Row("negative bound", "G[-1,5] enter(kitchen)",
        "interval [-1,5] at 1 has a negative bound", 1, "write [0,5]"),
    Row("infinite lower bound", "G[inf,5] enter(kitchen)",
        "interval [inf,5] at 1 has no finite lower bound", 1, "[0,5]"),
    Row("number with a unit", "F[0,10s] enter(kitchen)", "'10s' at 4 is not a number", 4, "e.g. 10"),
    Row("bad interval shape", "F[0 10] enter(kitchen)",
        "expected ',' between the two bounds at 4, found '10'", 4, "write an interval as [a,b]"),
    Row("atom without agent", "F enter(kitchen) & F enter(bedroom, a2)",
        "atom enter(kitchen) at 2 has no agent in a multi-agent scenario (agents: a1, a2, a3)", 2,
        "name the agent, e.g. enter(kitchen, a1), or put the task inside any(...) or all(...)", agents=TEAM),
    Row("agent inside any", "any(F enter(kitchen, a1))",
        "atom enter(kitchen, a1) at 6 names an agent inside any(...)", 6, "write enter(kitchen)", agents=TEAM),
    Row("nested quantifiers", "all(any(F enter(kitchen)))",
        "any(...) at 4 is nested inside all(...)", 4, "do not nest", agents=TEAM),
    Row("deep nesting", "!" * 200 + "enter(kitchen)",
        "formula nested too deeply at 0: more than 100 levels", 0, "fewer nested operators"),
    Row("prefix: missing operand", "['and', 'enter(room1)']",
        "the token list ends too early: 1 more operand needed, the next one for 'and' at token 0", 0,
        "add the missing operand"),
    Row("prefix: several formulas", "['enter(room1)', 'enter(room2)']",
        "the token list holds 2 formulas, not one: they start at tokens 0, 1", 1, "put 1 'and' at the front"),
    Row("prefix: unknown region", "['finally', 'enter(bathroom)']",
        "unknown region 'bathroom' at token 1; known: restroom, restroom2", 1, "the closest is 'restroom'",
        regions=("restroom2", "restroom")),
    Row("prefix: room out of range", "['finally', 'enter(room9)']",
        "'room9' at token 1 is not in the scene: it lists 8 regions, room1 to room8", 1, "room1 to room8"),
    Row("prefix: unquoted token", "[finally, 'enter(room1)']", "token 0 is not quoted (character 1)", 0,
        "every token in quotes"),
]


@pytest.mark.parametrize("row", ROWS, ids=[row.name for row in ROWS])
def test_each_error_class_is_caught_with_message_position_and_hint(row: Row) -> None:
    result = check(row.text, row.regions, row.agents)
    assert not result.valid and result.formula is None and result.text is None
    assert [error.message for error in result.errors] == [row.message]
    (error,) = result.errors
    assert error.position == row.position
    assert row.hint in (error.hint or "")


def test_every_error_is_reported_in_one_check() -> None:
    text = "F[5,2] enter(bathroom) & G[-1,3] !enter(kitchen, a1) && any(enter(bedroom, a2))"
    result = check(text, HOUSE, ("a1", "a2"))
    assert [(e.position, e.message.split(" at ")[0]) for e in result.errors] == [
        (1, "interval [5,2]"),
        (7, "atom enter(bathroom)"),
        (13, "unknown region 'bathroom'"),
        (26, "interval [-1,3]"),
        (53, "'&&'"),
        (60, "atom enter(bedroom, a2)"),
    ]


def test_names_are_matched_case_insensitively_and_canonicalised() -> None:
    result = check("F enter(KITCHEN, A1) & G not_enter(Living_Room, a2)", HOUSE, ("a1", "A2"))
    assert result.valid
    assert result.formula == And((
        Eventually(Interval(0, float("inf")), Enter("kitchen", "a1")),
        Always(Interval(0, float("inf")), NotEnter("living_room", "A2")),
    ))


def test_a_single_named_agent_may_be_named_or_not() -> None:
    assert check("F enter(kitchen, Robot) & F enter(bedroom)", HOUSE, ("robot",)).text == (
        "F[0,inf] enter(kitchen, robot) & F[0,inf] enter(bedroom)"
    )


def test_team_formulas_are_valid_in_a_multi_agent_scenario() -> None:
    assert check("any(F enter(kitchen)) & all(G !enter(bedroom)) & F enter(restroom, a3)", HOUSE, TEAM).valid


def test_the_prefix_form_is_accepted_and_resolved_through_the_listing() -> None:
    result = check("['and', 'finally', 'enter(room1)', 'globally [0, 5]', 'not_enter(room3)']", HOUSE)
    assert result.text == "F[0,inf] enter(kitchen) & G[0,5] not_enter(master_bedroom)"


def test_agent_rules_apply_to_the_prefix_form() -> None:
    result = check("['any', 'and', 'enter(room1, a1)', 'all', 'enter(room2)']", HOUSE, TEAM)
    assert [(e.position, e.message) for e in result.errors] == [
        (2, "atom enter(kitchen, a1) at token 2 names an agent inside any(...)"),
        (3, "all(...) at token 3 is nested inside any(...)"),
    ]


def test_the_issue_example() -> None:
    result = check("F[0,10] enter(kitchen) & G !enter(living_room)", ("kitchen", "living_room"))
    assert result.to_dict() == {
        "valid": True, "formula": "F[0,10] enter(kitchen) & G[0,inf] !enter(living_room)", "errors": [],
    }


def test_to_dict_is_the_json_shape() -> None:
    result = check("F[0,10] enter(bathroom)", HOUSE)
    data = json.loads(json.dumps(result.to_dict()))
    assert data["valid"] is False and data["formula"] is None
    assert [set(error) for error in data["errors"]] == [{"message", "position", "hint"}]
    assert data["errors"][0]["position"] == 14


def test_bad_utf8_is_a_result_not_an_exception() -> None:
    result = check(b"enter(\xff)", HOUSE)
    assert not result.valid and result.errors[0].position == 6


def test_no_known_regions_is_said_plainly() -> None:
    assert check("F enter(kitchen)", ()).errors[0].message == (
        "unknown region 'kitchen' at 8; the scenario has no regions"
    )


def test_long_listings_are_cut_to_the_closest() -> None:
    regions = tuple(f"room_{i}" for i in range(20)) + ("kitchen",)
    message = check("F enter(kitchn)", regions).errors[0].message
    assert message.startswith("unknown region 'kitchn' at 8; known: kitchen, ")
    assert message.endswith(" and 13 more")


def test_closest_first_keeps_the_listing_order_on_ties() -> None:
    assert closest_first("zzz", ["b", "a", "c"]) == ["b", "a", "c"]
    assert closest_first("Bedrom", ["kitchen", "bedroom"]) == ["bedroom", "kitchen"]


def test_a_result_is_valid_only_with_a_formula_and_no_errors() -> None:
    assert not CheckResult(None).valid
    assert CheckResult(Enter("a")).valid


# -- properties ------------------------------------------------------------------------------


@given(formulas(REGIONS))
def test_printed_formulas_over_known_regions_are_valid(formula: Formula) -> None:
    result = check(to_text(formula), REGIONS)
    assert result.valid and result.formula == formula


@given(formulas(REGIONS, agents=TEAM) | team_formulas(REGIONS))
def test_printed_team_formulas_are_valid_for_the_team(formula: Formula) -> None:
    assert check(to_text(formula), REGIONS, TEAM).formula == formula


@given(formulas(REGIONS))
def test_prefix_forms_over_the_listing_are_valid(formula: Formula) -> None:
    tokens = to_prefix(formula, REGIONS)
    assert check(str(tokens), REGIONS).formula == parse_prefix(tokens, REGIONS)


def mutations(alphabet: str = "()[],!&|-<>FGUfg01.5 xenter_'") -> st.SearchStrategy[tuple]:
    """Up to four edits of a text: delete, insert or swap characters (placed by fractions of its length)."""
    place = st.floats(0, 1)
    edit = st.tuples(st.sampled_from(("delete", "insert", "swap")), place, st.sampled_from(alphabet))
    return st.lists(edit, min_size=1, max_size=4).map(tuple)


def mutate(text: str, edits: tuple) -> str:
    for kind, place, char in edits:
        i = min(int(place * len(text)), max(len(text) - 2, 0))
        if kind == "delete":
            text = text[:i] + text[i + 1 :]
        elif kind == "insert":
            text = text[:i] + char + text[i:]
        elif len(text) >= 2:
            text = text[:i] + text[i + 1] + text[i] + text[i + 2 :]
    return text


@settings(max_examples=400)
@given(formulas(REGIONS, agents=TEAM) | team_formulas(REGIONS), mutations())
def test_mutated_formulas_never_raise_and_check_is_stricter_than_parse(formula: Formula, edits: tuple) -> None:
    text = mutate(to_text(formula), edits)
    result = check(text, REGIONS, TEAM)
    assert result.valid == (not result.errors)
    assert all(e.position is not None and 0 <= e.position <= len(text) for e in result.errors)
    try:
        parsed = parse(text)
    except STLSyntaxError:
        assert not result.valid
        return
    if result.valid:
        assert result.formula == parsed


@settings(max_examples=200)
@given(formulas(REGIONS), mutations())
def test_mutated_prefix_lists_never_raise_and_check_is_stricter_than_parse_prefix(
    formula: Formula, edits: tuple
) -> None:
    text = mutate(str(to_prefix(formula, REGIONS)), edits)
    result = check(text, REGIONS)
    if not is_prefix_form(text):
        return
    try:
        parsed = parse_prefix(text, REGIONS)
    except STLSyntaxError:
        assert not result.valid
        return
    if result.valid:
        assert result.formula == parsed


@settings(max_examples=300)
@given(st.text() | st.binary())
def test_random_input_never_raises(spec: str | bytes) -> None:
    result = check(spec, HOUSE, TEAM)
    assert result.valid == (not result.errors)
