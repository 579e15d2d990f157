"""Recursive-descent parser of the STL text syntax (``shared/design/stl-syntax.md``).

Binding, loosest first: ``<->`` (left-associative), ``->`` (right), ``|``, ``&`` (both n-ary:
``a & b & c`` is one :class:`~autotamp.stl.ast.And`), ``U`` (right), then the prefix operators
``!``, ``F`` and ``G`` and the atoms.  The binary levels are read by precedence climbing: one
function, :meth:`_Parser._expression`, per nesting level rather than one per grammar rule.

Reading collects problems instead of stopping at the first: unknown names, bad intervals,
look-alike operators, unknown words and misplaced atoms are reported and reading goes on;
the first problem that leaves the structure unclear (a missing operand, a stray token) ends it.
:func:`parse` raises every problem found in one :class:`~autotamp.stl.errors.STLSyntaxError`;
:func:`autotamp.stl.check.check` returns them.  Which names exist, and where agents may be
named, is the business of a :class:`Scope`: plain parsing accepts every name as written.
"""

from __future__ import annotations

import difflib
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol, TypeVar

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
from autotamp.stl.errors import Diagnostic, Reporter, STLSyntaxError
from autotamp.stl.lexer import OPERAND_STARTS, WORDS, Kind, Token, check_brackets, source_text, tokenize
from autotamp.stl.printer import format_interval

__all__ = [
    "MAX_DEPTH",
    "BINARY_OPERATORS",
    "PREFIX_OPERATORS",
    "TIMED_OPERATORS",
    "ATOMS",
    "CONSTANTS",
    "QUANTIFIERS",
    "BOUNDS",
    "AtomSite",
    "Scope",
    "NamesAsWritten",
    "AS_WRITTEN",
    "parse",
    "read",
    "read_tokens",
    "read_interval",
    "within_depth",
]

MAX_DEPTH = 100
"""Deepest formula tree accepted: far beyond any task, well inside Python's recursion limit."""

# The grammar's token and production tables: the parser reads by them, and
# :mod:`autotamp.stl.grammar` writes the decoders' grammars from them.
BINARY_OPERATORS: tuple[Kind, ...] = (Kind.IFF, Kind.IMPLIES, Kind.OR, Kind.AND, Kind.UNTIL)
"""The binary operators, loosest first: an operator's index is its binding level."""
PREFIX_OPERATORS: tuple[Kind, ...] = (Kind.NOT, Kind.EVENTUALLY, Kind.ALWAYS)
"""The operators written before the formula they apply to."""
TIMED_OPERATORS: frozenset[Kind] = frozenset({Kind.EVENTUALLY, Kind.ALWAYS, Kind.UNTIL})
"""The operators an interval may follow (without one they mean ``[0, horizon]``)."""
ATOMS: tuple[Kind, ...] = (Kind.ENTER, Kind.NOT_ENTER)
"""The atoms' keywords: ``KEYWORD(REGION)`` or ``KEYWORD(REGION, AGENT)``."""
CONSTANTS: tuple[Kind, ...] = (Kind.TRUE, Kind.FALSE)
QUANTIFIERS: tuple[Kind, ...] = (Kind.ANY, Kind.ALL)
"""The team forms ``KEYWORD(formula)``."""
BOUNDS: tuple[Kind, ...] = (Kind.NUMBER, Kind.INF)
"""What an interval's bound may be."""

_IFF, _IMPLIES, _OR, _AND, _UNTIL = range(len(BINARY_OPERATORS))
_LEVELS = {kind: level for level, kind in enumerate(BINARY_OPERATORS)}
_CLOSER = {Kind.LPAREN: Kind.RPAREN, Kind.LBRACKET: Kind.RBRACKET}

_LOWER_CASE = {
    "f": (Kind.EVENTUALLY, "eventually", "F[0,10] enter(kitchen)"),
    "g": (Kind.ALWAYS, "always", "G[0,10] not_enter(kitchen)"),
    "u": (Kind.UNTIL, "until", "not_enter(door) U[0,10] enter(key)"),
}
"""Lower-case spellings of the single-letter operators: read as them, after an error."""

_OPERAND_HINT = (
    "to refer to a region write enter(REGION) or not_enter(REGION); a formula starts with one of "
    "those, true, false, any(...), all(...), !, F, G or '('"
)
_OPERATOR_HINT = "join formulas with an operator: & (and), | (or), -> (implies), <-> (iff) or U (until)"
_ATOM_HINT = (
    "enter(...) and not_enter(...) take one region and optionally an agent: enter(REGION) or enter(REGION, AGENT)"
)


@dataclass(frozen=True)
class AtomSite:
    """An atom as read, for a :class:`Scope` to judge: where it is and what it names."""

    keyword: Token
    region: str
    agent: str | None
    inside: str | None
    """``"any"`` or ``"all"`` when the atom lies inside that quantifier."""


class Scope(Protocol):
    """What the names of a formula may be, and where agents may be named.

    Each method reports what it rejects and still returns a value, so that reading goes on.
    """

    def region(self, name: Token, report: Reporter) -> str:
        """The region's name as the formula will hold it."""
        ...

    def agent(self, name: Token, report: Reporter) -> str:
        """The agent's name as the formula will hold it."""
        ...

    def atom(self, site: AtomSite, report: Reporter) -> None:
        """Judge an atom's agent against its place (inside any/all or not)."""
        ...

    def quantifier(self, keyword: Token, inside: str | None, report: Reporter) -> None:
        """Judge an ``any``/``all`` against its place (``inside`` another one or not)."""
        ...


class NamesAsWritten:
    """The scope of plain parsing: every name is kept as written, every placement allowed."""

    def region(self, name: Token, report: Reporter) -> str:
        return name.text

    def agent(self, name: Token, report: Reporter) -> str:
        return name.text

    def atom(self, site: AtomSite, report: Reporter) -> None:
        return None

    def quantifier(self, keyword: Token, inside: str | None, report: Reporter) -> None:
        return None


AS_WRITTEN = NamesAsWritten()


class _Abort(Exception):
    """A problem after which the structure is unclear; carries its diagnostic.

    ``about_brackets`` marks a problem found at a bracket, at the end of the text, or where a
    closing bracket was due: when the bracket check has reported unbalanced brackets, such a
    problem is their consequence, and only the bracket check's clearer message is kept.
    """

    def __init__(self, diagnostic: Diagnostic, about_brackets: bool) -> None:
        super().__init__(diagnostic.message)
        self.diagnostic = diagnostic
        self.about_brackets = about_brackets


def _suggestion(word: str, fallback: str) -> str:
    """``fallback``, after a "did you mean" for the keyword that ``word`` probably misspells (if any)."""
    close = difflib.get_close_matches(word.lower(), WORDS, n=1, cutoff=0.75)
    return f"did you mean '{close[0]}'? {fallback[:1].upper()}{fallback[1:]}" if close else fallback


def _combine(level: int, operands: list[Formula], intervals: list[Interval]) -> Formula:
    """One node for ``operands`` joined by the operator of ``level``, with its associativity."""
    if level == _AND:
        return And(tuple(operands))
    if level == _OR:
        return Or(tuple(operands))
    if level == _IFF:
        return functools.reduce(Iff, operands)
    result = operands[-1]
    for index in range(len(operands) - 2, -1, -1):
        left = operands[index]
        result = Implies(left, result) if level == _IMPLIES else Until(left, intervals[index], result)
    return result


class _Parser:
    """One pass over a token sequence ending in :attr:`Kind.END`."""

    def __init__(self, tokens: tuple[Token, ...], report: Reporter, scope: Scope, inside: str | None) -> None:
        self._tokens = tokens
        self._index = 0
        self._report = report
        self._scope = scope
        self._inside = inside
        self._active = 0

    # -- entry points --------------------------------------------------------------------------

    def whole_formula(self) -> Formula:
        formula = self._expression(_IFF)
        self._expect_end()
        return formula

    def whole_interval(self) -> Interval:
        interval = self._optional_interval()
        self._expect_end()
        return interval

    # -- tokens --------------------------------------------------------------------------------

    @property
    def _token(self) -> Token:
        return self._tokens[self._index]

    def _next(self) -> Token:
        return self._tokens[min(self._index + 1, len(self._tokens) - 1)]

    def _advance(self) -> Token:
        token = self._token
        if token.kind is not Kind.END:
            self._index += 1
        return token

    # -- grammar -------------------------------------------------------------------------------

    def _expression(self, level: int) -> Formula:
        """A formula whose binary operators all bind at ``level`` or tighter."""
        if self._active >= 2 * MAX_DEPTH:
            raise self._too_deep()
        self._active += 1
        try:
            left = self._unary()
            while (found := self._binary_level()) is not None and found >= level:
                left = self._chain(found, left)
            return left
        finally:
            self._active -= 1

    def _binary_level(self) -> int | None:
        token = self._token
        if token.kind is Kind.NAME and token.text == "u":
            return _UNTIL
        return _LEVELS.get(token.kind)

    def _chain(self, level: int, first: Formula) -> Formula:
        """``first`` and every further operand joined by operators of ``level``."""
        operands, intervals = [first], []
        while self._binary_level() == level:
            operator = self._advance()
            if operator.kind is Kind.NAME:
                self._lower_case(operator)
            if level == _UNTIL:
                intervals.append(self._optional_interval())
            operands.append(self._expression(level + 1))
        return _combine(level, operands, intervals)

    def _unary(self) -> Formula:
        # Prefix operators are collected in a loop, so that long chains cost no recursion.
        wrappers: list[Callable[[Formula], Formula]] = []
        while (wrapper := self._prefix_operator()) is not None:
            wrappers.append(wrapper)
        node = self._primary()
        for wrap in reversed(wrappers):
            node = wrap(node)
        return node

    def _prefix_operator(self) -> Callable[[Formula], Formula] | None:
        token = self._token
        if token.kind is Kind.NOT:
            self._advance()
            return Not
        if token.kind in TIMED_OPERATORS and token.kind in PREFIX_OPERATORS:
            self._advance()
            return self._temporal(token.kind, self._optional_interval())
        if token.kind is Kind.NAME and self._reads_as_operator(token):
            self._advance()
            if token.text in _LOWER_CASE:
                return self._temporal(self._lower_case(token), self._optional_interval())
            self._report.error(token.pos, "unknown token '{text}' {at}", _suggestion(
                token.text, "an operator before a formula is ! (not), F[a,b] (eventually) or G[a,b] (always)"
            ), text=token.text)
            self._optional_interval()
            return lambda node: node
        return None

    def _reads_as_operator(self, word: Token) -> bool:
        """Whether an unknown word stands where an operator would (before an interval or a formula)."""
        following = self._next().kind
        if word.text in ("f", "g"):
            return following is Kind.LBRACKET or following in OPERAND_STARTS
        return following is Kind.LBRACKET or (following in OPERAND_STARTS and following is not Kind.LPAREN)

    @staticmethod
    def _temporal(kind: Kind, interval: Interval) -> Callable[[Formula], Formula]:
        operator = Eventually if kind is Kind.EVENTUALLY else Always
        return functools.partial(operator, interval)

    def _lower_case(self, token: Token) -> Kind:
        kind, word, example = _LOWER_CASE[token.text]
        self._report.error(
            token.pos, "'{text}' {at} is not an operator: F, G and U are upper-case",
            "write '{upper}' ({word}), e.g. {example}", text=token.text, upper=kind.value, word=word, example=example,
        )
        return kind

    def _primary(self) -> Formula:
        token = self._token
        match token.kind:
            case Kind.LPAREN:
                self._advance()
                node = self._expression(_IFF)
                self._expect_closer(token, "close the parenthesis after the formula it encloses")
                return node
            case kind if kind in ATOMS:
                return self._atom()
            case kind if kind in CONSTANTS:
                self._advance()
                return TRUE if token.kind is Kind.TRUE else FALSE
            case kind if kind in QUANTIFIERS:
                return self._quantified()
            case Kind.NAME:
                return self._unknown_operand()
        raise self._fail("a formula", _OPERAND_HINT)

    def _atom(self) -> Formula:
        keyword = self._advance()
        opener = self._expect_opener(keyword, "REGION")
        region = self._scope.region(self._name("a region name"), self._report)
        agent = None
        if self._token.kind is Kind.COMMA:
            self._advance()
            agent = self._scope.agent(self._name("an agent name"), self._report)
        self._expect_closer(opener, _ATOM_HINT)
        self._scope.atom(AtomSite(keyword, region, agent, self._inside), self._report)
        return (Enter if keyword.kind is Kind.ENTER else NotEnter)(region, agent)

    def _quantified(self) -> Formula:
        keyword = self._advance()
        opener = self._expect_opener(keyword, "formula")
        self._scope.quantifier(keyword, self._inside, self._report)
        outer, self._inside = self._inside, keyword.kind.value
        try:
            child = self._expression(_IFF)
        finally:
            self._inside = outer
        self._expect_closer(opener, "close any(...) and all(...) after the formula they enclose")
        return (Any if keyword.kind is Kind.ANY else All)(child)

    def _unknown_operand(self) -> Formula:
        """Report an unknown word used as a formula; read on as if it were ``true``."""
        word = self._advance()
        hint = _suggestion(word.text, "to refer to a region write enter({text}) or not_enter({text})")
        self._report.error(word.pos, "unknown token '{text}' {at}", hint, text=word.text)
        if self._token.kind is Kind.LPAREN:
            self._skip_group()
        return TRUE

    def _skip_group(self) -> None:
        """Skip a parenthesised group (the bracket check reports it if it is not closed)."""
        depth = 0
        while self._token.kind is not Kind.END:
            kind = self._advance().kind
            depth += (kind is Kind.LPAREN) - (kind is Kind.RPAREN)
            if depth == 0:
                return

    def _name(self, what: str) -> Token:
        """A region or agent name; words separated by spaces are joined with '_' after an error."""
        first = self._token
        if not first.is_word:
            raise self._fail(what, _ATOM_HINT)
        words = [self._advance()]
        while self._token.kind is Kind.NAME:
            words.append(self._advance())
        if len(words) == 1:
            return first
        joined = "_".join(word.text for word in words)
        self._report.error(
            first.pos, "name '{written}' {at} contains a space",
            "names are single words: write {joined}, or separate an agent with a comma",
            written=" ".join(word.text for word in words), joined=joined,
        )
        return Token(Kind.NAME, joined, first.pos)

    def _optional_interval(self) -> Interval:
        if self._token.kind is not Kind.LBRACKET:
            return UNBOUNDED
        opener = self._advance()
        lo = self._bound()
        if self._token.kind is not Kind.COMMA:
            raise self._fail("',' between the two bounds", "write an interval as [a,b]")
        self._advance()
        hi = self._bound()
        self._expect_closer(opener, "write an interval as [a,b]")
        return self._interval(opener, lo, hi)

    def _bound(self) -> Token:
        if self._token.kind not in BOUNDS:
            raise self._fail("a time bound (a number, or inf)", "write an interval as [a,b], e.g. [0,10] or [5,inf]")
        return self._advance()

    def _interval(self, opener: Token, lo: Token, hi: Token) -> Interval:
        """The interval ``[lo, hi]``; a bad one is reported and read as the nearest good one."""
        written = f"[{lo.text},{hi.text}]"
        low = math.inf if lo.kind is Kind.INF else lo.value
        high = math.inf if hi.kind is Kind.INF else hi.value
        if math.isinf(low):
            self._report.error(opener.pos, "interval {written} {at} has no finite lower bound",
                               "the lower bound is a time from now: write e.g. [0,{hi}]", written=written, hi=hi.text)
            low = 0.0
        fixed = Interval(*sorted((max(low, 0.0), max(high, 0.0))))
        if low < 0 or high < 0:
            self._report.error(opener.pos, "interval {written} {at} has a negative bound",
                               "bounds are times from now and cannot be negative: write {fixed}",
                               written=written, fixed=format_interval(fixed))
        if low > high:
            self._report.error(opener.pos, "interval {written} {at} has lower bound above upper bound",
                               "write the smaller bound first: {fixed}",
                               written=written, fixed=format_interval(fixed))
        return fixed

    # -- expectations --------------------------------------------------------------------------

    def _expect_opener(self, keyword: Token, inner: str) -> Token:
        found = self._token
        if found.kind is not Kind.LPAREN:
            # "enter kitchen": the word is the region, not an unknown token.
            inner = found.text if found.kind is Kind.NAME else inner
            raise self._fail(f"'(' after '{keyword.text}'", f"write {keyword.kind.value}({inner})", unknown_words=False)
        return self._advance()

    def _expect_closer(self, opener: Token, hint: str) -> None:
        """The bracket that closes ``opener``.  When it is missing and the bracket check found
        unbalanced brackets, that check has already said so: the problem is dropped then."""
        closer = _CLOSER[opener.kind]
        if self._token.kind is closer:
            self._advance()
            return
        if opener.kind is Kind.LPAREN and self._token.kind in OPERAND_STARTS and self._token.kind is not Kind.NAME:
            raise self._missing_operator(about_brackets=True)
        at = self._report.place(opener.pos)[1]
        raise self._fail(f"'{closer.value}'", hint, note=f"the '{opener.text}' opened {at} is not closed",
                         about_brackets=True)

    def _expect_end(self) -> None:
        kind = self._token.kind
        if kind is Kind.END:
            return
        if kind in OPERAND_STARTS and kind is not Kind.NAME:
            raise self._missing_operator()
        raise self._fail("an operator (& | -> <-> U) or the end of the formula", _OPERATOR_HINT)

    def _fail(
        self, expected: str, hint: str, note: str = "", about_brackets: bool = False, unknown_words: bool = True
    ) -> _Abort:
        """The problem of finding the current token where ``expected`` should be."""
        token = self._token
        if token.kind is Kind.END:
            message = "unexpected end of formula {at}: expected {expected}"
        elif token.kind is Kind.NAME and unknown_words:
            message = "unknown token {shown} {at}: expected {expected}"
            hint = _suggestion(token.text, hint)
        else:
            message = "expected {expected} {at}, found {shown}"
        diagnostic = self._report.make(token.pos, message + ("; {note}" if note else ""), hint,
                                       expected=expected, shown=token.shown, note=note)
        about_brackets = about_brackets or token.kind in (Kind.END, Kind.RPAREN, Kind.RBRACKET)
        return _Abort(diagnostic, about_brackets)

    def _missing_operator(self, about_brackets: bool = False) -> _Abort:
        token = self._token
        diagnostic = self._report.make(token.pos, "missing operator before {shown} {at}", _OPERATOR_HINT,
                                       shown=token.shown)
        return _Abort(diagnostic, about_brackets)

    def _too_deep(self) -> _Abort:
        return _Abort(_too_deep(self._report, self._token.pos), about_brackets=False)


def _too_deep(report: Reporter, offset: int) -> Diagnostic:
    return report.make(offset, "formula nested too deeply {at}: more than {limit} levels",
                       "write the task with fewer nested operators and parentheses", limit=MAX_DEPTH)


def within_depth(formula: Formula, report: Reporter, offset: int = 0) -> bool:
    """Whether the tree is at most :data:`MAX_DEPTH` deep; reports it when not (no recursion)."""
    stack = [(formula, 1)]
    while stack:
        node, depth = stack.pop()
        if depth > MAX_DEPTH:
            report.add(_too_deep(report, offset))
            return False
        stack.extend((child, depth + 1) for child in node.children)
    return True


_T = TypeVar("_T")


def _attempt(tokens: tuple[Token, ...], report: Reporter, run: Callable[[], _T]) -> _T | None:
    """``run()`` after the bracket check; None when it stopped (its problem is reported)."""
    unbalanced = check_brackets(tokens, report)
    try:
        return run()
    except _Abort as abort:
        if not (abort.about_brackets and unbalanced):
            report.add(abort.diagnostic)
        return None


def read_tokens(
    tokens: tuple[Token, ...], report: Reporter, scope: Scope = AS_WRITTEN, inside: str | None = None
) -> Formula | None:
    """The formula of ``tokens``, every problem reported; None when it could not be built.

    ``inside`` names the quantifier (``"any"``/``"all"``) that encloses the text, if any.
    A formula is returned even after recoverable problems: look at ``report`` to know.
    """
    if tokens[0].kind is Kind.END:
        report.error(tokens[0].pos, "the formula is empty", "write a formula such as F[0,10] enter(kitchen)")
        return None
    formula = _attempt(tokens, report, _Parser(tokens, report, scope, inside).whole_formula)
    return formula if formula is not None and within_depth(formula, report) else None


def read(text: str, report: Reporter, scope: Scope = AS_WRITTEN) -> Formula | None:
    """:func:`read_tokens` of the tokens of ``text``."""
    return read_tokens(tokenize(text, report), report, scope)


def read_interval(tokens: tuple[Token, ...], report: Reporter) -> Interval | None:
    """An optional interval and nothing after it (:data:`UNBOUNDED` when there is none)."""
    return _attempt(tokens, report, _Parser(tokens, report, AS_WRITTEN, None).whole_interval)


def parse(text: str | bytes) -> Formula:
    """The formula written in the text syntax; :class:`STLSyntaxError` listing every problem otherwise.

    Names are kept as written (use :func:`autotamp.stl.check.check` to match them against a
    scenario).  ``parse(to_text(f)) == f`` for every formula whose names are words.
    """
    report = Reporter()
    formula = read(source_text(text), report)
    if formula is None or len(report):
        raise STLSyntaxError(report.diagnostics)
    return formula
