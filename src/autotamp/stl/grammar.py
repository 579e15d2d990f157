"""The STL text syntax as data for constrained decoders: GBNF, a regex pattern and a JSON schema.

A server that decodes under a grammar (llama.cpp, vLLM, llama-cpp-python in process) cannot
write a formula that fails to parse, nor a region that the scenario lacks.  The grammar is not
written by hand: :func:`stl_grammar` builds it from the parser's own tables
(:data:`~autotamp.stl.parser.BINARY_OPERATORS`, :data:`~autotamp.stl.parser.PREFIX_OPERATORS`,
:data:`~autotamp.stl.parser.TIMED_OPERATORS`, :data:`~autotamp.stl.parser.ATOMS`, ...) and the
lexer's canonical spellings (:class:`~autotamp.stl.lexer.Kind`), for one :class:`GrammarScope`:

- the scenario's region names (and agent names, with ``any``/``all``, for teams) are the only
  names it can write; atoms follow the checker's placement rules (agents named outside any/all,
  never inside; quantifiers do not nest);
- every window is ``[lo,hi]`` with ``0 <= lo <= hi <= horizon`` (whole numbers, or up to two
  decimals; two decimal bounds within one whole second, ``[2.25,2.5]``, are left out) or
  ``[lo,inf]``; the order of the bounds is part of the grammar, so every string it accepts parses
  without an error;
- spacing is the canonical printing's (one space around binary operators and after a temporal
  operator's window), so :func:`~autotamp.stl.printer.to_text` of any formula over the scope,
  with its windows inside the horizon, is accepted;
- the answer ends after one formula, and its length is bounded at each level of parentheses
  (:data:`MAX_OPERANDS` operands of binary operators, :data:`MAX_PREFIXES` prefix operators each).

Three notations come out of one :class:`Grammar`: :meth:`Grammar.gbnf` (llama.cpp, and the EBNF
that vLLM's ``structured_outputs.grammar`` documents), :meth:`Grammar.regex` (recursion unrolled
to a fixed depth of parentheses, for servers that take a pattern) and :func:`stl_json_schema`
(``{"stl": "<formula>"}`` whose string carries that pattern).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from autotamp.stl.lexer import Kind, is_name
from autotamp.stl.parser import (
    ATOMS,
    BINARY_OPERATORS,
    CONSTANTS,
    PREFIX_OPERATORS,
    QUANTIFIERS,
    TIMED_OPERATORS,
)

__all__ = [
    "Expr",
    "Literal",
    "Chars",
    "Ref",
    "Seq",
    "Choice",
    "Repeat",
    "Grammar",
    "GrammarScope",
    "REGEX_DEPTH",
    "PATTERN_BUDGET",
    "FRACTION_DIGITS",
    "MAX_OPERANDS",
    "MAX_PREFIXES",
    "schema_text",
    "stl_grammar",
    "stl_json_schema",
    "stl_pattern",
    "integers_up_to",
]

FRACTION_DIGITS = 2
"""Decimals a window bound may have (``2.25``)."""
MAX_OPERANDS = 32
"""Operands one level of binary operators may join (``a & b & ...``): with :data:`MAX_PREFIXES` the
grammar itself ends an answer, where a small model that loops (``F[0,15] enter(key1) & F[0,15]
enter(key2) & ...``) would otherwise run to its token limit and be cut off mid-formula."""
MAX_PREFIXES = 10
"""Prefix operators one operand may carry (``!F[0,5] G[0,2] ...``)."""
REGEX_DEPTH = 3
"""Parentheses (and any/all) a regex pattern nests at most: a regex cannot count, so the recursion
is unrolled, and each level doubles the pattern."""
PATTERN_BUDGET = 16_000
"""Characters a JSON schema's pattern may take; a scope whose pattern at :data:`REGEX_DEPTH` is
longer gets the deepest unrolling that fits (teams nest one level less)."""


# -- the grammar as data ---------------------------------------------------------------------


@dataclass(frozen=True)
class Literal:
    """Exactly this text."""

    text: str


@dataclass(frozen=True)
class Chars:
    """One character out of these inclusive ranges (``(("0", "9"),)`` is a digit)."""

    ranges: tuple[tuple[str, str], ...]


@dataclass(frozen=True)
class Ref:
    """The rule of this name."""

    name: str


@dataclass(frozen=True)
class Seq:
    """These, one after the other."""

    items: tuple[Expr, ...]


@dataclass(frozen=True)
class Choice:
    """One of these."""

    options: tuple[Expr, ...]


@dataclass(frozen=True)
class Repeat:
    """``item`` repeated from 0 to ``most`` times (None: any number of times; 1: optional)."""

    item: Expr
    most: int | None = None

    def __post_init__(self) -> None:
        if self.most is not None and self.most < 1:
            raise ValueError(f"a repetition takes at least one item, not {self.most}")

    @property
    def suffix(self) -> str:
        """The postfix GBNF and regular expressions share: ``*``, ``?`` or ``{0,N}``."""
        return "*" if self.most is None else "?" if self.most == 1 else f"{{0,{self.most}}}"


Expr = Literal | Chars | Ref | Seq | Choice | Repeat


def _seq(*items: Expr) -> Expr:
    flat: list[Expr] = []
    for item in items:
        flat.extend(item.items if isinstance(item, Seq) else (item,))
    return flat[0] if len(flat) == 1 else Seq(tuple(flat))


def _choice(options: Iterable[Expr]) -> Expr:
    unique = tuple(dict.fromkeys(options))
    return unique[0] if len(unique) == 1 else Choice(unique)


def _words(words: Iterable[str]) -> Expr:
    return _choice(Literal(word) for word in words)


def _optional(item: Expr) -> Repeat:
    return Repeat(item, most=1)


@dataclass(frozen=True)
class Grammar:
    """Named rules; the first is the start rule.  Names are letters and digits (every notation's).

    ``nesting`` names the rules whose recursion :meth:`regex` counts (default: the start rule).
    """

    rules: tuple[tuple[str, Expr], ...]
    nesting: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        names = [name for name, _ in self.rules]
        if len(set(names)) != len(names):
            raise ValueError("a grammar names each rule once")
        for name in names:
            if not (name.isascii() and name.isalnum() and name[:1].isalpha()):
                raise ValueError(f"rule name {name!r} is not letters and digits")
        known = set(names)
        for name, expr in self.rules:
            for ref in _refs(expr):
                if ref not in known:
                    raise ValueError(f"rule {name!r} refers to the missing rule {ref!r}")
        if not set(self.nesting) <= known:
            raise ValueError(f"nesting names rules the grammar lacks: {sorted(set(self.nesting) - known)}")

    @property
    def start(self) -> str:
        return self.rules[0][0]

    @property
    def by_name(self) -> Mapping[str, Expr]:
        return dict(self.rules)

    def gbnf(self) -> str:
        """The grammar in GBNF (llama.cpp); the start rule is written ``root``.

        vLLM's ``structured_outputs.grammar`` takes the same EBNF (xgrammar reads GBNF).
        """
        rename = {self.start: "root"} if self.start != "root" else {}
        lines = [f"{rename.get(name, name)} ::= {_gbnf(expr, rename, top=True)}" for name, expr in self.rules]
        return "\n".join(lines) + "\n"

    def regex(self, depth: int = REGEX_DEPTH) -> str:
        """A regular expression of the strings of the grammar in which the :attr:`nesting` rules
        nest at most ``depth`` times inside the start rule (for STL: parentheses and any/all
        ``depth`` deep); anchored with ``^...$``.

        Written in the syntax every decoder's regex engine shares (plain groups, no look-around,
        no classes beyond ``[...]``, no escapes but of the special characters).
        """
        nesting = frozenset(self.nesting or (self.start,))
        body = _unrolled(Ref(self.start), _Unrolling(self.by_name, nesting, depth), {})
        if body is None:
            raise ValueError(f"the grammar has no string within depth {depth}")
        return f"^{_group(body)}$"


def _refs(expr: Expr) -> Iterable[str]:
    match expr:
        case Ref(name=name):
            yield name
        case Seq(items=items) | Choice(options=items):
            for item in items:
                yield from _refs(item)
        case Repeat(item=item):
            yield from _refs(item)


# -- GBNF ------------------------------------------------------------------------------------

_GBNF_ESCAPES = {'"': '\\"', "\\": "\\\\", "\n": "\\n", "\r": "\\r", "\t": "\\t"}
_CLASS_SPECIAL = "]\\-^["


def _gbnf_literal(text: str) -> str:
    return '"' + "".join(_GBNF_ESCAPES.get(char, char) for char in text) + '"'


def _class_char(char: str, special: str) -> str:
    return "\\" + char if char in special else char


def _class_body(ranges: tuple[tuple[str, str], ...], special: str) -> str:
    return "".join(
        _class_char(lo, special) if lo == hi else f"{_class_char(lo, special)}-{_class_char(hi, special)}"
        for lo, hi in ranges
    )


def _gbnf(expr: Expr, rename: Mapping[str, str], top: bool = False) -> str:
    match expr:
        case Literal(text=text):
            return _gbnf_literal(text)
        case Chars(ranges=ranges):
            return f"[{_class_body(ranges, _CLASS_SPECIAL)}]"
        case Ref(name=name):
            return rename.get(name, name)
        case Seq(items=items):
            text = " ".join(_gbnf(item, rename) for item in items)
            return text if top else f"({text})"
        case Choice(options=options):
            text = " | ".join(_gbnf(option, rename, top=isinstance(option, Seq)) for option in options)
            return text if top else f"({text})"
        case Repeat(item=item):
            return _gbnf(item, rename) + expr.suffix
    raise TypeError(f"not a grammar expression: {expr!r}")


# -- regex -----------------------------------------------------------------------------------

_REGEX_SPECIAL = set("\\.^$|?*+()[]{}/")
_REGEX_CLASS_SPECIAL = "]\\-^["


def _regex_literal(text: str) -> str:
    return "".join("\\" + char if char in _REGEX_SPECIAL else char for char in text)


def _group(text: str) -> str:
    # A plain group: llama.cpp's schema converter (and so Ollama's) reads no "(?:".
    return f"({text})"


@dataclass(frozen=True)
class _Unrolling:
    rules: Mapping[str, Expr]
    nesting: frozenset[str]
    depth: int


def _unrolled(expr: Expr, how: _Unrolling, active: dict[str, int]) -> str | None:
    """The regex of ``expr``; None when it cannot be written within the depth (no string left)."""
    match expr:
        case Literal(text=text):
            return _regex_literal(text)
        case Chars(ranges=ranges):
            if len(ranges) == 1 and ranges[0][0] == ranges[0][1]:
                return _regex_literal(ranges[0][0])
            return f"[{_class_body(ranges, _REGEX_CLASS_SPECIAL)}]"
        case Ref(name=name):
            if name in how.nesting and sum(active.values()) > how.depth:
                return None
            counted = name in how.nesting
            active[name] = active.get(name, 0) + counted
            try:
                return _unrolled(how.rules[name], how, active)
            finally:
                active[name] -= counted
        case Seq(items=items):
            parts = []
            for item in items:
                part = _unrolled(item, how, active)
                if part is None:
                    return None
                parts.append(part)
            return "".join(parts)
        case Choice(options=options):
            kept = list(dict.fromkeys(
                text for option in options if (text := _unrolled(option, how, active)) is not None
            ))
            if not kept:
                return None
            return kept[0] if len(kept) == 1 else _group("|".join(kept))
        case Repeat(item=item):
            inner = _unrolled(item, how, active)
            if inner is None:
                return ""
            atomic = isinstance(item, Chars) or (isinstance(item, Literal) and len(item.text) == 1)
            return (inner if atomic else _group(inner)) + expr.suffix
    raise TypeError(f"not a grammar expression: {expr!r}")


# -- numbers ---------------------------------------------------------------------------------

_DIGIT = Chars((("0", "9"),))


def _digit_range(lo: str, hi: str) -> Expr:
    return Literal(lo) if lo == hi else Chars(((lo, hi),))


def _same_length(lo: str, hi: str) -> list[Expr]:
    """Patterns of the numerals from ``lo`` to ``hi``, both of one length (``lo <= hi``)."""
    if not lo:
        return [Seq(())]
    rest = len(lo) - 1
    if lo[0] == hi[0]:
        return [_seq(Literal(lo[0]), tail) for tail in _same_length(lo[1:], hi[1:])]
    low_full, high_full = lo[1:] == "0" * rest, hi[1:] == "9" * rest
    first = lo[0] if low_full else chr(ord(lo[0]) + 1)
    last = hi[0] if high_full else chr(ord(hi[0]) - 1)
    patterns: list[Expr] = []
    if not low_full:
        patterns += [_seq(Literal(lo[0]), tail) for tail in _same_length(lo[1:], "9" * rest)]
    if first <= last:
        patterns.append(_seq(_digit_range(first, last), *([_DIGIT] * rest)))
    if not high_full:
        patterns += [_seq(Literal(hi[0]), tail) for tail in _same_length("0" * rest, hi[1:])]
    return patterns


def integers_up_to(limit: int) -> Expr | None:
    """The numerals ``0``, ``1``, ... ``limit`` (no leading zeros); None when ``limit < 0``."""
    if limit < 0:
        return None
    patterns: list[Expr] = []
    for length in range(1, len(str(limit)) + 1):
        low = 0 if length == 1 else 10 ** (length - 1)
        high = min(limit, 10**length - 1)
        patterns += _same_length(str(low).zfill(length), str(high))
    return _choice(patterns)


# -- the STL grammar -------------------------------------------------------------------------


@dataclass(frozen=True)
class GrammarScope:
    """What a formula may name: the scenario's regions and agents, and its horizon (seconds)."""

    regions: tuple[str, ...]
    agents: tuple[str, ...] = ()
    horizon: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "regions", tuple(self.regions))
        object.__setattr__(self, "agents", tuple(self.agents))
        if not self.regions:
            raise ValueError("a grammar scope needs at least one region name")
        for name in (*self.regions, *self.agents):
            if not is_name(name):
                raise ValueError(f"name {name!r} is not a single word (letters, digits, '_'), so no formula can name it")
        if not (math.isfinite(self.horizon) and self.horizon >= 0):
            raise ValueError(f"the horizon must be a finite number of seconds >= 0, not {self.horizon}")

    @property
    def is_team(self) -> bool:
        """Whether atoms name their agent (and any/all exist): more than one agent, as the checker says."""
        return len(self.agents) > 1


_SPACE = Literal(" ")


def _spelling(kind: Kind) -> Literal:
    return Literal(kind.value)


def _window_rules(horizon: float, ordered: bool) -> list[tuple[str, Expr]]:
    """``window`` and the numbers in it: ``[lo,hi]`` with ``lo, hi <= horizon``, or ``[lo,inf]``.

    ``ordered`` windows also have ``lo <= hi`` (the parser's rule): a bound pair is then one of
    ``horizon + 2`` alternatives (by the upper bound), where the lower bound's whole part is
    below the upper bound's, or the lower bound is the upper bound's whole number.  Left out:
    pairs whose bounds share their whole part and both have decimals (``[2.25,2.5]``).
    """
    top = int(math.floor(horizon))
    fraction = _seq(Literal("."), _DIGIT, *([_optional(_DIGIT)] * (FRACTION_DIGITS - 1)))
    below_top = integers_up_to(top - 1)
    number = _choice([_seq(below_top, _optional(Ref("frac"))), Literal(str(top))] if below_top else [Literal("0")])
    infinite = _spelling(Kind.INF)
    if not ordered:
        bounds = _seq(Ref("num"), Literal(","), _choice([Ref("num"), infinite]))
    else:
        pairs: list[Expr] = [_seq(Ref("num"), Literal(","), infinite)]
        for high in range(top + 1):
            written = Literal(str(high))
            smaller = integers_up_to(high - 1)
            low = _choice([_seq(smaller, _optional(Ref("frac"))), written]) if smaller is not None else written
            upper = _seq(written, _optional(Ref("frac"))) if high < top else written
            pairs.append(_seq(low, Literal(","), upper))
        bounds = _choice(pairs)
    return [
        ("window", _seq(Literal("["), Ref("bounds"), Literal("]"))),
        ("bounds", bounds),
        ("num", number),
        ("frac", fraction),
    ]


def _formula_rules(prefix: str, atom: Expr, quantified: bool, bounded: bool) -> list[tuple[str, Expr]]:
    """``formula``, ``unary`` and ``primary`` (named with ``prefix``), over ``atom``.

    Any mix of binary operators parses (precedence decides the tree, not whether it reads), so
    the binary level is one flat list, as canonical printing writes it.
    """
    formula, unary, primary = (f"{prefix}{name}" for name in ("formula", "unary", "primary"))
    binary = _choice(
        _seq(_spelling(kind), _optional(Ref("window"))) if kind in TIMED_OPERATORS else _spelling(kind)
        for kind in BINARY_OPERATORS
    )
    prefixes = _choice(
        _seq(_spelling(kind), _optional(Ref("window")), _SPACE) if kind in TIMED_OPERATORS else _spelling(kind)
        for kind in PREFIX_OPERATORS
    )
    primaries: list[Expr] = [atom, _words(kind.value for kind in CONSTANTS),
                             _seq(Literal("("), Ref(formula), Literal(")"))]
    if quantified:
        primaries.append(_seq(_words(kind.value for kind in QUANTIFIERS), Literal("("), Ref("qformula"), Literal(")")))
    return [
        (formula, _seq(Ref(unary), Repeat(_seq(_SPACE, binary, _SPACE, Ref(unary)),
                                          MAX_OPERANDS - 1 if bounded else None))),
        (unary, _seq(Repeat(prefixes, MAX_PREFIXES if bounded else None), Ref(primary))),
        (primary, _choice(primaries)),
    ]


def _atom(with_agent: bool) -> Expr:
    agent: tuple[Expr, ...] = (Literal(","), _optional(_SPACE), Ref("agent")) if with_agent else ()
    return _seq(_words(kind.value for kind in ATOMS), Literal("("), Ref("region"), *agent, Literal(")"))


def stl_grammar(scope: GrammarScope, *, compact: bool = False) -> Grammar:
    """The grammar of the formulas over ``scope`` (see the module doc); start rule ``formula``.

    ``compact`` is the form a regex can afford: a window's bounds may come in either order (the
    syntax check then reports ``[5,3]``) and repetitions are not counted (a regex engine, or a
    server turning the pattern into a grammar, would spell a count out copy by copy).
    """
    rules: list[tuple[str, Expr]] = []
    if scope.is_team:
        rules += _formula_rules("", _atom(with_agent=True), quantified=True, bounded=not compact)
        rules += _formula_rules("q", _atom(with_agent=False), quantified=False, bounded=not compact)
        rules.append(("agent", _words(scope.agents)))
    else:
        rules += _formula_rules("", _atom(with_agent=False), quantified=False, bounded=not compact)
    rules.append(("region", _words(scope.regions)))
    rules += _window_rules(scope.horizon, ordered=not compact)
    return Grammar(tuple(rules), nesting=("formula", "qformula") if scope.is_team else ("formula",))


def stl_pattern(scope: GrammarScope, depth: int | None = None) -> str:
    """The regex of the formulas over ``scope`` nested at most ``depth`` parentheses deep.

    Unrolling doubles the pattern at each level, so it unrolls the ``compact`` grammar (the order
    of a window's bounds is left to the syntax check, the number of operands is not bounded);
    ``any(...)``/``all(...)`` count as a level.  Without ``depth``: the deepest (up to :data:`REGEX_DEPTH`) within :data:`PATTERN_BUDGET`.
    """
    grammar = stl_grammar(scope, compact=True)
    if depth is not None:
        return grammar.regex(depth)
    pattern = grammar.regex(1)
    for deeper in range(2, REGEX_DEPTH + 1):
        candidate = grammar.regex(deeper)
        if len(candidate) > PATTERN_BUDGET:
            break
        pattern = candidate
    return pattern


def stl_json_schema(scope: GrammarScope, depth: int | None = None) -> dict[str, Any]:
    """A JSON schema of ``{"stl": FORMULA}`` whose string follows :func:`stl_pattern`."""
    return {
        "type": "object",
        "properties": {"stl": {"type": "string", "pattern": stl_pattern(scope, depth)}},
        "required": ["stl"],
        "additionalProperties": False,
    }


def schema_text(scope: GrammarScope, depth: int | None = None) -> str:
    """:func:`stl_json_schema` as canonical JSON text."""
    return json.dumps(stl_json_schema(scope, depth), sort_keys=True, separators=(",", ":"))
