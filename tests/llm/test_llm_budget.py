"""The STL grammar that decoders get (:mod:`autotamp.llm.budget`): every answer it accepts parses,
names only the scene, and ends within the tokens the local back end lets an answer have.

The case that needed it: ``houseworld-02-q02/d1`` (HouseWorld1) with SmolLM2-135M under the STL
grammar as it was (32 operands per level of parentheses, any depth).  All six answers looped
(``F[0,17] (not_enter(master_bedroom) & F[0,17] not_enter(master_bedroom) & ...``), stopped at the
local back end's 768 tokens (1,365-1,623 characters) mid-formula, and none parsed.
"""

from __future__ import annotations

import math
import random
import re
import sys
import types

import pytest
from hypothesis import HealthCheck, assume, given, settings
from llm.gbnf_reader import Gbnf
from strategies import REGIONS, formulas, team_formulas

from autotamp.llm import ChatRequest, conversation, make_backend
from autotamp.llm import local_backend
from autotamp.evaluate.dataset import load_cases
from autotamp.llm.budget import DEPTH, PREFIXES, UNITS, budget_constraint, budget_grammar, family_of, longest
from autotamp.llm.constrain import stl_constraint
from autotamp.stl import parse, to_text
from autotamp.stl.check import check
from autotamp.stl.grammar import Grammar, GrammarScope, Literal, stl_grammar
from autotamp.world.files import load_scenario

SCENARIOS = ("houseworld", "chip-env1", "overcooked", "wall", "rover")
SOLO = GrammarScope(REGIONS, (), 10.0)
TEAM = GrammarScope(REGIONS, ("a1", "a2", "a3"), 10.0)
LOOP = "F[0,17] not_enter(master_bedroom)"
"""The operand the model repeated in the case's answers."""


def scenario_scope(name: str) -> GrammarScope:
    world = load_scenario(name)
    return GrammarScope(world.region_names, world.agent_names, world.horizon)


SCOPES = {name: scenario_scope(name) for name in SCENARIOS}
SENT = {name: stl_constraint(scope, "grammar") for name, scope in SCOPES.items()}
READ = {name: Gbnf(constraint.text) for name, constraint in SENT.items()}
SMALL = {scope: Gbnf(budget_grammar(scope).gbnf()) for scope in (SOLO, TEAM)}


def looping_answer(operands: int) -> str:
    """The case's answer, closed: a group of ``operands - 1`` copies of :data:`LOOP` (the group counts too)."""
    return "F[0,17] (" + " & ".join([LOOP] * (operands - 1)) + ")"


def budget_of(text: str) -> tuple[int, int, int]:
    """Operands (atoms, constants, groups), deepest group and most prefix operators on one operand of ``text``."""
    flat = re.sub(r"(?:not_)?enter\([^()]*\)|\btrue\b|\bfalse\b", "A", text)
    depth = deepest = 0
    for char in flat:
        depth += (char == "(") - (char == ")")
        deepest = max(deepest, depth)
    runs = re.findall(r"(?:(?:!|[FG](?:\[[^\]]*\])? ))+(?=[A(]|any|all)", flat)
    prefixes = max((len(re.findall(r"!|[FG]", run)) for run in runs), default=0)
    return flat.count("A") + flat.count("("), deepest, prefixes


def within_budget(text: str) -> bool:
    operands, depth, prefixes = budget_of(text)
    return operands <= UNITS and depth <= DEPTH and prefixes <= PREFIXES


# -- the cause: answers longer than the token limit ------------------------------------------------


def test_the_grammar_as_it_was_has_no_longest_answer_which_is_why_answers_were_cut_off():
    house = SCOPES["houseworld"]
    assert Gbnf(stl_grammar(house).gbnf()).longest() == math.inf
    assert Gbnf(stl_grammar(house).gbnf()).accepts(looping_answer(32) + " & " + " & ".join([LOOP] * 31))


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_answer_the_sent_grammar_accepts_fits_the_constraint_s_token_limit(name):
    constraint = SENT[name]
    measured = READ[name].longest()  # read back from the text a server gets
    assert measured < math.inf and constraint.max_tokens == measured
    assert constraint.max_tokens == longest(budget_grammar(SCOPES[name]))
    assert constraint.max_tokens < local_backend.CONTEXT_TOKENS - 2_700  # room for the loop's first prompt


def test_the_looping_answer_of_the_case_now_ends_within_the_budget():
    house = READ["houseworld"]
    assert budget_of(looping_answer(UNITS)) == (UNITS, 1, 1)
    assert house.accepts(looping_answer(UNITS))
    assert not house.accepts(looping_answer(UNITS + 1))
    assert not house.accepts(looping_answer(UNITS) + " & " + LOOP)  # nothing after the last operand
    assert house.accepts("(" * DEPTH + "enter(kitchen)" + ")" * DEPTH)
    assert not house.accepts("(" * (DEPTH + 1) + "enter(kitchen)" + ")" * (DEPTH + 1))
    assert house.accepts("!" * PREFIXES + "enter(kitchen)")
    assert not house.accepts("!" * (PREFIXES + 1) + "enter(kitchen)")


# -- every accepted answer parses and names the scene ------------------------------------------


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_string_the_sent_grammar_produces_parses_names_the_scene_and_fits(name):
    scope, grammar, constraint = SCOPES[name], READ[name], SENT[name]
    rng = random.Random(15)
    for _ in range(60):
        text = grammar.sample(rng, max_depth=rng.randint(8, 80))
        assert grammar.accepts(text) and within_budget(text), text
        result = check(text, scope.regions, scope.agents)
        assert result.valid, (text, [e.message for e in result.errors])
        assert len(text) <= constraint.max_tokens


def test_unknown_names_cannot_be_written():
    house = READ["houseworld"]
    assert house.accepts("F[0,5] enter(kitchen)")
    assert not house.accepts("F[0,5] enter(kitchn)") and not house.accepts("F[0,5] enter(garage)")
    assert not READ["rover"].accepts("any(F[0,5] enter(nowhere))")


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas(REGIONS, max_bound=10.0))
def test_the_canonical_printing_of_random_formulas_within_the_budget_is_accepted(formula):
    text = to_text(formula)
    assume(Gbnf(stl_grammar(SOLO).gbnf()).accepts(text) and within_budget(text))
    assert SMALL[SOLO].accepts(text), text


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(formulas(REGIONS, ("a1", "a2", "a3"), max_bound=10.0) | team_formulas(REGIONS, max_bound=10.0))
def test_the_canonical_printing_of_random_team_formulas_within_the_budget_is_accepted(formula):
    text = to_text(formula)
    assume(Gbnf(stl_grammar(TEAM).gbnf()).accepts(text) and within_budget(text))
    assert SMALL[TEAM].accepts(text), text


def test_every_gold_formula_of_dataset_v1_is_accepted_in_its_scenario():
    grammars: dict[str, Gbnf] = {}
    for scenario, gold in sorted({(case.scenario, case.gold) for case in load_cases()}):
        if scenario not in grammars:
            grammars[scenario] = Gbnf(stl_constraint(scenario_scope(scenario), "grammar").text)
        assert grammars[scenario].accepts(to_text(parse(gold))), (scenario, gold)
    assert len(grammars) >= 10


def test_a_budget_needs_an_operand():
    with pytest.raises(ValueError, match="at least one operand"):
        budget_grammar(SOLO, units=0)
    assert Gbnf(budget_grammar(SOLO, units=1, depth=0).gbnf()).accepts("F[0,5] enter(kitchen)")
    assert not Gbnf(budget_grammar(SOLO, units=1, depth=0).gbnf()).accepts("enter(kitchen) & enter(bedroom)")


# -- the local back end lets an answer run to the grammar's longest ----------------------------


class _Grammar:
    @classmethod
    def from_string(cls, text: str, verbose: bool = True) -> str:
        return text


class _Llama:
    calls: list[dict] = []

    def __init__(self, **options) -> None:
        pass

    def create_chat_completion(self, **arguments):
        _Llama.calls.append(arguments)
        return {"choices": [{"message": {"content": "enter(kitchen)"}, "finish_reason": "stop"}], "usage": {}}


def test_the_local_back_end_gives_a_constrained_answer_the_constraint_s_token_limit(monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "llama_cpp", types.SimpleNamespace(Llama=_Llama, LlamaGrammar=_Grammar))
    local_backend._load.cache_clear()
    _Llama.calls = []
    gguf = tmp_path / "tiny.gguf"
    gguf.write_bytes(b"GGUF")
    scope = SCOPES["houseworld"]
    question = conversation(("user", "Go to the kitchen."))
    try:
        for spec in (f"local:{gguf}", f"local:{gguf}#constrain=none"):
            backend = make_backend(spec, cache=False)
            backend.complete(ChatRequest(backend.model, question, stl_scope=scope))
            backend.complete(ChatRequest(backend.model, question, stl_scope=scope, max_tokens=20))
    finally:
        local_backend._load.cache_clear()
    limits = [call["max_tokens"] for call in _Llama.calls]
    assert limits == [budget_constraint(scope).max_tokens, 20, local_backend.DEFAULT_MAX_TOKENS, 20]
    assert limits[0] >= Gbnf(_Llama.calls[0]["grammar"]).longest() > local_backend.DEFAULT_MAX_TOKENS


def test_a_grammar_of_another_shape_is_refused_rather_than_misread():
    with pytest.raises(ValueError, match="cannot read it"):
        family_of(Grammar((("formula", Literal("x")),)), "formula")
