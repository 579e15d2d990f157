"""The STL grammar on a budget: every answer it accepts ends within a known number of tokens.

:func:`autotamp.stl.grammar.stl_grammar` bounds each level of parentheses (32 operands, 10 prefix
operators each) but not how deep they nest, so its answers have no longest one: a small model that
loops inside it (``F[0,17] (not_enter(master_bedroom) & F[0,17] not_enter(master_bedroom) & ...``)
runs into the decoder's token limit and is cut off mid-formula, an answer that cannot parse.

:func:`budget_grammar` rewrites that grammar's formula rules (its pieces, and so the parser's tables,
are taken from it unchanged) into one that counts over the whole answer:

- at most :data:`UNITS` operands in all: atoms, constants, and each ``( ... )`` or ``any( ... )``
  group (the gold formulas of dataset v1 take at most 28);
- groups nested at most :data:`DEPTH` deep (dataset v1: 3);
- at most :data:`PREFIXES` prefix operators per operand (dataset v1: 2).

The rules follow the formula from left to right, carrying the open groups and the operands used
(``e...`` where an operand starts, ``a...`` after one), so each prefix of an answer has one reading
and the decoder keeps one parse.  Its longest string (:func:`longest`) is finite, and as a token
writes at least one character, it is also the most tokens an answer takes:
:func:`budget_constraint` carries it as the constraint's ``max_tokens``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from autotamp.stl.grammar import Chars, Choice, Expr, Grammar, GrammarScope, Literal, Ref, Repeat, Seq, stl_grammar

from .chat import Constraint

__all__ = ["DEPTH", "PREFIXES", "UNITS", "budget_constraint", "budget_grammar", "longest"]

UNITS = 32
"""Operands an answer may have in all (atoms, constants and groups)."""
DEPTH = 3
"""Groups (parentheses, any/all) an answer may nest."""
PREFIXES = 3
"""Prefix operators (``!``, ``F[a,b]``, ``G[a,b]``) one operand may carry."""


@dataclass(frozen=True)
class Opening:
    """A group: ``open`` (``(``, ``any(``), a formula of the rule ``family``, then ``close``."""

    open: Expr
    family: str
    close: Expr


@dataclass(frozen=True)
class Family:
    """The pieces of one formula rule of the STL grammar (``formula``; ``qformula`` inside any/all)."""

    rules: tuple[str, ...]
    """The rules it is written with (formula, unary, primary), which the budget grammar replaces."""
    join: tuple[Expr, Expr, Expr]
    """Between two operands: space, binary operator, space."""
    prefix: Expr
    prefixes: int
    leaves: tuple[Expr, ...]
    openings: tuple[Opening, ...]


def _shape_error(name: str) -> ValueError:
    return ValueError(f"the STL grammar's rule {name!r} is not formula := unary (op unary)*, "
                      "unary := prefix* primary; the budget grammar cannot read it")


def _opening(option: Expr, families: frozenset[str]) -> Opening | None:
    """``option`` of a primary rule as a group (None: a leaf, which names no formula rule)."""
    items = option.items if isinstance(option, Seq) else (option,)
    inside = [i for i, item in enumerate(items) if isinstance(item, Ref) and item.name in families]
    if not inside:
        return None
    at = inside[0]
    return Opening(_sequence(items[:at]), items[at].name, _sequence(items[at + 1:]))


def _sequence(items: tuple[Expr, ...]) -> Expr:
    return items[0] if len(items) == 1 else Seq(items)


def family_of(grammar: Grammar, name: str) -> Family:
    """The pieces of the formula rule ``name`` of ``grammar`` (an STL grammar)."""
    rules = grammar.by_name
    match rules[name]:
        case Seq(items=(Ref(name=unary), Repeat(item=Seq(items=(before, binary, after, Ref()))))):
            pass
        case _:
            raise _shape_error(name)
    match rules[unary]:
        case Seq(items=(Repeat(item=prefix, most=most), Ref(name=primary))):
            pass
        case _:
            raise _shape_error(unary)
    options = rules[primary].options if isinstance(rules[primary], Choice) else (rules[primary],)
    families = frozenset(grammar.nesting or (grammar.start,))
    groups = [(option, _opening(option, families)) for option in options]
    return Family(
        rules=(name, unary, primary),
        join=(before, binary, after),
        prefix=prefix,
        prefixes=min(PREFIXES, most if most is not None else PREFIXES),
        leaves=tuple(option for option, opening in groups if opening is None),
        openings=tuple(opening for _, opening in groups if opening is not None),
    )


@dataclass(frozen=True)
class _State:
    """Where a left-to-right reading is: the groups open (each as the family it opened in and the
    index of its opening there) and the operands used."""

    open: tuple[tuple[str, int], ...]
    used: int

    def closed(self) -> _State:
        """The state after the innermost group closes."""
        return _State(self.open[:-1], self.used)


class _Builder:
    """The rules of the budget grammar, written state by state from the start."""

    def __init__(self, families: Mapping[str, Family], root: str, units: int, depth: int) -> None:
        self.families, self.root, self.units, self.depth = families, root, units, depth
        self.letters = {name: chr(ord("a") + i) for i, name in enumerate(families)}
        self.reached: dict[str, tuple[str, _State]] = {}
        """Each rule's place (``e`` or ``a``) and state, in the order first reached."""
        self.todo: list[str] = []

    def name(self, where: str, state: _State) -> str:
        """``where`` (``e``: an operand starts; ``a``: after one), the open groups, ``n`` and the operands used."""
        return where + "".join(f"{self.letters[family]}{index}" for family, index in state.open) + f"n{state.used}"

    def opening(self, family: str, index: int) -> Opening:
        return self.families[family].openings[index]

    def family(self, state: _State) -> Family:
        """The formula rule that the operands of ``state`` belong to."""
        return self.families[self.opening(*state.open[-1]).family if state.open else self.root]

    def ref(self, where: str, state: _State) -> Ref | None:
        """The rule for ``where`` in ``state`` (queued to be written); None: nothing may follow."""
        if where == "a" and not state.open and state.used >= self.units:
            return None
        name = self.name(where, state)
        if name not in self.reached:
            self.reached[name] = (where, state)
            self.todo.append(name)
        return Ref(name)

    def operand(self, state: _State) -> Expr:
        """Prefix operators, then a leaf or a group's opening."""
        family = self.family(state)
        own = family.rules[0]
        after = self.ref("a", _State(state.open, state.used + 1))
        options: list[Expr] = [_then(Ref(f"{own}leaf"), after)]
        if len(state.open) < self.depth and state.used + 2 <= self.units:
            for index, opening in enumerate(family.openings):
                inner = _State((*state.open, (own, index)), state.used + 1)
                options.append(_then(opening.open, self.ref("e", inner)))
        return Seq((Repeat(Ref(f"{own}prefix"), family.prefixes), _one_of(options)))

    def after(self, state: _State) -> Expr:
        """A binary operator and the next operand, or the innermost group's close; at the top, or the end."""
        family = self.family(state)
        options: list[Expr] = []
        if state.used < self.units:
            before, _, space = family.join
            options.append(Seq((before, Ref(f"{family.rules[0]}op"), space, self.ref("e", state))))
        if state.open:
            options.append(_then(self.opening(*state.open[-1]).close, self.ref("a", state.closed())))
        return _one_of(options) if state.open else Repeat(_one_of(options), most=1)

    def build(self) -> dict[str, Expr]:
        """Every rule reached from the start (the start first)."""
        self.ref("e", _State((), 0))
        written: dict[str, Expr] = {}
        while self.todo:
            name = self.todo.pop()
            where, state = self.reached[name]
            written[name] = self.operand(state) if where == "e" else self.after(state)
        return {name: written[name] for name in self.reached}


def _then(first: Expr, rest: Expr | None) -> Expr:
    return first if rest is None else Seq((first, rest))


def _one_of(options: list[Expr]) -> Expr:
    return options[0] if len(options) == 1 else Choice(tuple(options))


def _family_rules(family: Family) -> list[tuple[str, Expr]]:
    name = family.rules[0]
    return [(f"{name}leaf", _one_of(list(family.leaves))), (f"{name}prefix", family.prefix), (f"{name}op", family.join[1])]


def budget_grammar(scope: GrammarScope, *, units: int = UNITS, depth: int = DEPTH) -> Grammar:
    """The STL grammar of ``scope`` with at most ``units`` operands nested ``depth`` deep (see the module doc)."""
    if units < 1 or depth < 0:
        raise ValueError(f"a budget takes at least one operand and a depth >= 0, not {units} and {depth}")
    grammar = stl_grammar(scope)
    names = grammar.nesting or (grammar.start,)
    families = {name: family_of(grammar, name) for name in names}
    builder = _Builder(families, grammar.start, units, depth)
    states = builder.build()
    start = builder.name("e", _State((), 0))
    replaced = {rule for family in families.values() for rule in family.rules}
    rules = [(start, states.pop(start)), *states.items()]
    rules += [rule for family in families.values() for rule in _family_rules(family)]
    rules += [(name, expr) for name, expr in grammar.rules if name not in replaced]
    return Grammar(tuple(rules), nesting=())


def longest(grammar: Grammar) -> float:
    """The length in characters of the longest string of ``grammar`` (``math.inf``: no longest)."""
    rules = grammar.by_name
    known: dict[str, float] = {}

    def of(expr: Expr) -> float:
        match expr:
            case Literal(text=text):
                return len(text)
            case Chars():
                return 1
            case Seq(items=items):
                return sum(of(item) for item in items)
            case Choice(options=options):
                return max(of(option) for option in options)
            case Repeat(item=item, most=most):
                return math.inf if most is None else most * of(item)
            case Ref(name=name):
                if name not in known:
                    known[name] = math.inf  # a rule that reaches itself has no longest string
                    known[name] = of(rules[name])
                return known[name]
        raise TypeError(f"not a grammar expression: {expr!r}")

    return of(Ref(grammar.start))


def budget_constraint(scope: GrammarScope) -> Constraint:
    """The ``grammar`` constraint of an STL answer over ``scope``, with the most tokens an answer takes."""
    grammar = budget_grammar(scope)
    return Constraint("grammar", grammar.gbnf(), max_tokens=int(longest(grammar)))
