"""The STL grammar for constrained decoders, read back from its GBNF text by an independent reader.

Both directions: every string the grammar produces parses (and passes the scenario's checker),
and the canonical printing of thousands of random formulas over the scope is accepted.
"""

from __future__ import annotations

import json
import math
import random
import re

import pytest
from hypothesis import HealthCheck, assume, given, settings
from llm.gbnf_reader import Gbnf, read_gbnf
from strategies import REGIONS, formulas, team_formulas

from autotamp.stl import parse, to_text
from autotamp.stl.ast import Formula, Interval
from autotamp.stl.check import check
from autotamp.stl.grammar import (
    MAX_OPERANDS,
    MAX_PREFIXES,
    PATTERN_BUDGET,
    REGEX_DEPTH,
    Choice,
    Grammar,
    GrammarScope,
    Literal,
    Ref,
    integers_up_to,
    schema_text,
    stl_grammar,
    stl_json_schema,
    stl_pattern,
)
from autotamp.stl.lexer import Kind
from autotamp.stl.parser import ATOMS, BINARY_OPERATORS, CONSTANTS, PREFIX_OPERATORS, QUANTIFIERS
from autotamp.world.files import load_scenario

SOLO = GrammarScope(REGIONS, (), 10.0)
AGENTS = ("a1", "a2", "a3")
TEAM = GrammarScope(REGIONS, AGENTS, 10.0)
GRAMMARS = {scope: Gbnf(stl_grammar(scope).gbnf()) for scope in (SOLO, TEAM)}
SCENARIOS = ("houseworld", "chip-env1", "overcooked", "wall")


def scenario_scope(name: str) -> GrammarScope:
    world = load_scenario(name)
    return GrammarScope(world.region_names, world.agent_names, world.horizon)


def windows(formula: Formula) -> list[Interval]:
    found, stack = [], [formula]
    while stack:
        node = stack.pop()
        if getattr(node, "interval", None) is not None:
            found.append(node.interval)
        stack.extend(node.children)
    return found


def writable(window: Interval, horizon: float) -> bool:
    """Inside the grammar's windows: within the horizon, and not two decimal bounds of one whole second."""
    if math.isinf(window.hi):
        return window.lo <= horizon
    same_second = math.floor(window.lo) == math.floor(window.hi)
    decimals = window.lo != int(window.lo) and window.hi != int(window.hi)
    return window.hi <= horizon and not (same_second and decimals)


def nesting(text: str) -> int:
    """How deep formulas nest in parentheses and any/all (the parentheses of atoms do not count)."""
    depth = deepest = 0
    atom = re.compile(r"(?:not_)?enter\($")
    for index, char in enumerate(text):
        if char == "(" and not atom.search(text[: index + 1]):
            depth += 1
            deepest = max(deepest, depth)
        elif char == ")" and depth and not re.search(r"(?:not_)?enter\([^()]*$", text[:index]):
            depth -= 1
    return deepest


# -- the tables ------------------------------------------------------------------------------


def test_the_grammar_spells_every_operator_and_keyword_of_the_parser_tables():
    text = stl_grammar(TEAM).gbnf()
    for kind in (*BINARY_OPERATORS, *PREFIX_OPERATORS, *ATOMS, *CONSTANTS, *QUANTIFIERS, Kind.INF):
        assert json.dumps(kind.value) in text, kind


def test_rule_names_are_letters_and_digits_so_llamacpp_and_xgrammar_both_read_them():
    for scope in (SOLO, TEAM, scenario_scope("houseworld")):
        rules = read_gbnf(stl_grammar(scope).gbnf())
        assert all(name.isalnum() for name in rules)
        assert "root" in rules


def test_a_grammar_with_a_dangling_rule_or_a_bad_name_is_refused():
    with pytest.raises(ValueError, match="missing rule"):
        Grammar((("a", Ref("b")),))
    with pytest.raises(ValueError, match="letters and digits"):
        Grammar((("a_b", Literal("x")),))


# -- produced strings parse ------------------------------------------------------------------


@pytest.mark.parametrize("scope", [SOLO, TEAM, *map(scenario_scope, SCENARIOS)], ids=lambda s: f"{len(s.agents)}agents-h{s.horizon:g}-{s.regions[0]}")
def test_every_string_the_grammar_produces_parses_and_passes_the_checker(scope):
    grammar = GRAMMARS.get(scope) or Gbnf(stl_grammar(scope).gbnf())
    rng = random.Random(20240513)
    for _ in range(40):
        text = grammar.sample(rng, max_depth=rng.randint(4, 8))
        assert grammar.accepts(text)
        parse(text)  # raises on any problem
        result = check(text, scope.regions, scope.agents)
        assert result.valid, (text, [e.message for e in result.errors])


# -- canonical printing is accepted ----------------------------------------------------------


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas(REGIONS, max_bound=10.0))
def test_the_canonical_printing_of_random_formulas_is_accepted(formula):
    assume(all(writable(window, SOLO.horizon) for window in windows(formula)))
    assert GRAMMARS[SOLO].accepts(to_text(formula)), to_text(formula)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas(REGIONS, AGENTS, max_bound=10.0) | team_formulas(REGIONS, max_bound=10.0))
def test_the_canonical_printing_of_random_team_formulas_is_accepted(formula):
    assume(all(writable(window, TEAM.horizon) for window in windows(formula)))
    text = to_text(formula)
    assert GRAMMARS[TEAM].accepts(text), text
    assert check(text, TEAM.regions, TEAM.agents).valid


def test_the_dataset_s_gold_formulas_are_accepted_in_their_scenarios():
    from autotamp.evaluate.dataset import load_cases

    seen: set[tuple[str, str]] = set()
    grammars: dict[str, Gbnf] = {}
    for case in load_cases():
        if (case.scenario, case.gold) in seen:
            continue
        seen.add((case.scenario, case.gold))
        if case.scenario not in grammars:
            grammars[case.scenario] = Gbnf(stl_grammar(scenario_scope(case.scenario)).gbnf())
        assert grammars[case.scenario].accepts(to_text(parse(case.gold))), (case.scenario, case.gold)
    assert len(grammars) >= 10


# -- names -----------------------------------------------------------------------------------


def test_the_scenario_s_names_are_in_the_grammar_and_no_others():
    house = scenario_scope("houseworld")
    text = stl_grammar(house).gbnf()
    for region in house.regions:
        assert f'"{region}"' in text
    grammar = Gbnf(text)
    assert grammar.accepts("F[0,50] enter(kitchen)")
    for wrong in ("F[0,50] enter(attic)", "F[0,50] enter(Kitchen)", "F[0,50] enter(kitchen2)", "F[0,50] enter(kitche)"):
        assert not grammar.accepts(wrong), wrong


def test_agents_and_any_all_only_for_teams():
    solo = GRAMMARS[SOLO]
    assert not solo.accepts("any(F[0,5] enter(kitchen))")
    assert not solo.accepts("F[0,5] enter(kitchen, a1)")
    assert '"any"' not in stl_grammar(SOLO).gbnf()
    team = GRAMMARS[TEAM]
    assert team.accepts("all(F[0,5] enter(kitchen)) & F[0,5] enter(bedroom, a2)")
    assert not team.accepts("F[0,5] enter(kitchen)")  # an atom outside any/all names its agent
    assert not team.accepts("any(F[0,5] enter(kitchen, a1))")  # and none inside
    assert not team.accepts("any(all(enter(kitchen)))")  # quantifiers do not nest
    assert not team.accepts("F[0,5] enter(kitchen, a9)")


# -- windows ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, accepted",
    [
        ("F[0,10] enter(kitchen)", True),
        ("F[10,10] enter(kitchen)", True),
        ("F[2,2.5] enter(kitchen)", True),
        ("F[1.75,2.25] enter(kitchen)", True),
        ("F[9.99,10] enter(kitchen)", True),
        ("F[10,inf] enter(kitchen)", True),
        ("F[0.5,inf] enter(kitchen)", True),
        ("F enter(kitchen)", True),
        ("enter(kitchen) U[0,3] enter(bedroom)", True),
        ("enter(kitchen) U enter(bedroom)", True),
        ("F[5,3] enter(kitchen)", False),
        ("F[0,11] enter(kitchen)", False),
        ("F[0,10.5] enter(kitchen)", False),
        ("F[10.5,inf] enter(kitchen)", False),
        ("F[inf,inf] enter(kitchen)", False),
        ("F[0,1.125] enter(kitchen)", False),
        ("F[-1,2] enter(kitchen)", False),
        ("F[01,2] enter(kitchen)", False),
        ("F[0, 5] enter(kitchen)", False),
    ],
)
def test_windows_are_ordered_and_within_the_horizon(text, accepted):
    assert GRAMMARS[SOLO].accepts(text) is accepted


@pytest.mark.parametrize("limit", [0, 1, 9, 10, 11, 19, 20, 49, 50, 99, 100, 101, 120, 999, 1000])
def test_integers_up_to_writes_exactly_the_numerals_up_to_the_limit(limit):
    expr = integers_up_to(limit)
    pattern = re.compile(Grammar((("n", expr),)).regex())
    for value in range(0, 1100):
        assert bool(pattern.fullmatch(str(value))) is (value <= limit), value
    assert not pattern.fullmatch("00") and not pattern.fullmatch("01")
    assert integers_up_to(-1) is None


def test_a_horizon_below_one_second_leaves_only_zero_and_inf():
    tiny = Gbnf(stl_grammar(GrammarScope(REGIONS, (), 0.5)).gbnf())
    assert tiny.accepts("F[0,0] enter(kitchen)") and tiny.accepts("F[0,inf] enter(kitchen)")
    assert not tiny.accepts("F[0,1] enter(kitchen)")


# -- one formula and nothing else ------------------------------------------------------------


def test_the_grammar_ends_an_answer_that_loops():
    operand = "F[0,5] enter(kitchen)"
    assert GRAMMARS[SOLO].accepts(" & ".join([operand] * MAX_OPERANDS))
    assert not GRAMMARS[SOLO].accepts(" & ".join([operand] * (MAX_OPERANDS + 1)))
    assert GRAMMARS[SOLO].accepts("!" * MAX_PREFIXES + "enter(kitchen)")
    assert not GRAMMARS[SOLO].accepts("!" * (MAX_PREFIXES + 1) + "enter(kitchen)")
    # Parentheses start a new level, as in a formula written by hand.
    assert GRAMMARS[SOLO].accepts(" & ".join([operand] * 20 + [f"({' | '.join([operand] * 20)})"]))
    compact = Gbnf(stl_grammar(SOLO, compact=True).gbnf())
    assert compact.accepts(" & ".join([operand] * (MAX_OPERANDS + 1)))



@pytest.mark.parametrize(
    "text",
    [
        "F[0,5] enter(kitchen).",
        "F[0,5] enter(kitchen) and then the bedroom",
        "F[0,5] enter(kitchen)\n",
        "F[0,5] enter(kitchen) F[0,5] enter(bedroom)",
        "The answer: F[0,5] enter(kitchen)",
        "```F[0,5] enter(kitchen)```",
        "",
        "F[0,5] enter(kitchen) &",
        "(F[0,5] enter(kitchen)",
        "Fenter(kitchen)",
        "F[0,5] enter(kitchen)&enter(bedroom)",
    ],
)
def test_the_answer_is_one_formula_and_nothing_more(text):
    assert not GRAMMARS[SOLO].accepts(text)


# -- the regex pattern and the JSON schema ---------------------------------------------------


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas(REGIONS, max_bound=10.0, max_leaves=6))
def test_the_pattern_accepts_canonical_printing_up_to_its_depth(formula):
    text = to_text(formula)
    assume(nesting(text) <= REGEX_DEPTH and all(writable(w, SOLO.horizon) for w in windows(formula)))
    assert re.fullmatch(PATTERNS[SOLO], text), text


PATTERNS = {SOLO: stl_pattern(SOLO), TEAM: stl_pattern(TEAM)}


@pytest.mark.parametrize("scope", [SOLO, TEAM], ids=["solo", "team"])
def test_strings_of_the_pattern_parse_except_for_the_order_of_window_bounds(scope):
    unordered = Gbnf(stl_grammar(scope, compact=True).gbnf())
    pattern = re.compile(PATTERNS[scope])
    rng = random.Random(7)
    matched = 0
    for _ in range(90):
        text = unordered.sample(rng, max_depth=rng.randint(4, 9))
        if nesting(text) > 2:
            continue
        assert pattern.fullmatch(text), text
        matched += 1
        errors = check(text, scope.regions, scope.agents).errors
        assert all("lower bound above upper bound" in e.message for e in errors), (text, errors)
    assert matched > 30
    assert not pattern.fullmatch("F[0,5] enter(attic)")
    assert not pattern.fullmatch("F[0,5] enter(kitchen) and more")


def test_the_pattern_fits_its_budget_and_is_json_ready():
    for name in SCENARIOS:
        scope = scenario_scope(name)
        pattern = stl_pattern(scope)
        assert len(pattern) <= PATTERN_BUDGET and pattern.startswith("^") and pattern.endswith("$")
        re.compile(pattern)
        schema = stl_json_schema(scope)
        assert schema["required"] == ["stl"] and schema["additionalProperties"] is False
        assert json.loads(schema_text(scope)) == schema
        assert re.fullmatch(schema["properties"]["stl"]["pattern"], to_text(parse(load_scenario(name).reference_spec or f"F enter({scope.regions[0]}{', ' + scope.agents[0] if scope.is_team else ''})")))


# -- the scope -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "regions, agents, horizon, message",
    [
        ((), (), 10.0, "at least one region"),
        (("living room",), (), 10.0, "single word"),
        (("kitchen",), ("robot-1",), 10.0, "single word"),
        (("kitchen",), (), -1.0, "horizon"),
        (("kitchen",), (), math.inf, "horizon"),
    ],
)
def test_a_scope_that_no_formula_could_name_is_refused(regions, agents, horizon, message):
    with pytest.raises(ValueError, match=message):
        GrammarScope(regions, agents, horizon)


def test_a_single_named_agent_is_no_team():
    scope = GrammarScope(("kitchen",), ("robot",), 5.0)
    assert not scope.is_team
    assert isinstance(stl_grammar(scope).by_name["primary"], Choice)
    assert Gbnf(stl_grammar(scope).gbnf()).accepts("F[0,5] enter(kitchen)")
