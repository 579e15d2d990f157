"""The paper's prefix token-list form, read into (and written from) the same syntax tree.

A formula is a list of tokens in pre-order::

    ['and', 'finally', 'enter(room1)', 'globally [0, 5]', 'not_enter(room3)']

given as a Python list or as the text of one (``"['and', 'finally', ...]"``, items quoted with
``'`` or ``"``).  Operators: ``and``, ``or``, ``imply``, ``equal``, ``negation`` (the text
syntax's words and symbols are accepted too), and the timed ``finally``, ``globally``, ``until``,
each optionally followed by an interval in the same token (``'globally [0, 5]'``, ``'finally
[10, infinite]'``); a bare timed operator means ``[0, horizon]``.  ``and``/``or`` are binary;
chains of them are read flat (``['and', 'and', a, b, c]`` is one three-way ``And``).  As an
extension, ``any`` and ``all`` are unary operators, so that every formula has a prefix form.
An operand token is any formula of the text syntax; in practice an atom or ``true``/``false``.

``roomN`` (or ``room_N``) names the N-th region of the scene listing given to the LLM,
counting from 1: the paper does not say, and its published prompts list the scene as ``room1``,
``room2``, ... for the first, second, ... region.  A real region name is accepted too.

Positions in diagnostics are token indices ("at token 3").  Reading is iterative, so a long
list never exhausts Python's stack; trees deeper than :data:`~autotamp.stl.parser.MAX_DEPTH`
are refused as in the text syntax.  (The reference code looped forever on ``equal``.)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

from autotamp.stl.ast import (
    TRUE,
    All,
    Always,
    And,
    Any,
    Atom,
    Constant,
    Eventually,
    Formula,
    Iff,
    Implies,
    Interval,
    Not,
    Or,
    Until,
    conjunction,
    disjunction,
)
from autotamp.stl.errors import Reporter, STLSyntaxError
from autotamp.stl.lexer import Kind, Token, source_text, tokenize
from autotamp.stl.parser import AS_WRITTEN, AtomSite, Scope, read_interval, read_tokens, within_depth
from autotamp.stl.printer import format_number, to_text

__all__ = ["parse_prefix", "read_prefix", "to_prefix", "split_token_list", "RoomNames"]


@dataclass(frozen=True)
class _Operator:
    word: str
    """The paper's spelling, which :func:`to_prefix` writes."""
    arity: int
    timed: bool
    build: Callable[[Interval, list[Formula]], Formula]


_OPERATORS = {
    Kind.AND: _Operator("and", 2, False, lambda _, args: conjunction(*args)),
    Kind.OR: _Operator("or", 2, False, lambda _, args: disjunction(*args)),
    Kind.IMPLIES: _Operator("imply", 2, False, lambda _, args: Implies(*args)),
    Kind.IFF: _Operator("equal", 2, False, lambda _, args: Iff(*args)),
    Kind.NOT: _Operator("negation", 1, False, lambda _, args: Not(args[0])),
    Kind.EVENTUALLY: _Operator("finally", 1, True, lambda interval, args: Eventually(interval, args[0])),
    Kind.ALWAYS: _Operator("globally", 1, True, lambda interval, args: Always(interval, args[0])),
    Kind.UNTIL: _Operator("until", 2, True, lambda interval, args: Until(args[0], interval, args[1])),
    Kind.ANY: _Operator("any", 1, False, lambda _, args: Any(args[0])),
    Kind.ALL: _Operator("all", 1, False, lambda _, args: All(args[0])),
}

_PREFIX_WORDS = {"imply": Kind.IMPLIES, "negation": Kind.NOT}
"""Operator words of the prefix form that the text syntax does not have."""

_QUANTIFIERS = (Kind.ANY, Kind.ALL)

_KINDS: dict[type[Formula], Kind] = {
    And: Kind.AND, Or: Kind.OR, Implies: Kind.IMPLIES, Iff: Kind.IFF, Not: Kind.NOT,
    Eventually: Kind.EVENTUALLY, Always: Kind.ALWAYS, Until: Kind.UNTIL, Any: Kind.ANY, All: Kind.ALL,
}
"""The operator that writes each kind of node."""


class RoomNames:
    """A scope that reads ``roomN``/``room_N`` as the N-th listed region (from 1), then defers to ``inner``.

    Listed names are matched case-insensitively and given the listing's spelling.  With no
    listing every name goes to ``inner`` unchanged.
    """

    def __init__(self, regions: Sequence[str], inner: Scope = AS_WRITTEN) -> None:
        self._regions = tuple(regions)
        self._listed = {name.casefold(): name for name in reversed(self._regions)}
        self._inner = inner

    def region(self, name: Token, report: Reporter) -> str:
        listed = self._listed.get(name.text.casefold())
        number = _room_number(name.text)
        if not self._regions or (listed is None and number is None):
            return self._inner.region(name, report)
        if listed is None:
            assert number is not None
            if not 1 <= number <= len(self._regions):
                report.error(
                    name.pos, "'{text}' {at} is not in the scene: it lists {n} regions, room1 to room{n}",
                    "use room1 to room{n} (counted from 1 in the scene listing), or a region's name",
                    text=name.text, n=len(self._regions),
                )
                return name.text
            listed = self._regions[number - 1]
        return self._inner.region(replace(name, text=listed), report)

    def agent(self, name: Token, report: Reporter) -> str:
        return self._inner.agent(name, report)

    def atom(self, site: AtomSite, report: Reporter) -> None:
        self._inner.atom(site, report)

    def quantifier(self, keyword: Token, inside: str | None, report: Reporter) -> None:
        self._inner.quantifier(keyword, inside, report)


def _room_number(name: str) -> int | None:
    """N for ``roomN`` or ``room_N`` (any case), else None."""
    folded = name.casefold()
    digits = folded.removeprefix("room").removeprefix("_")
    if not folded.startswith("room") or not digits.isascii() or not digits.isdigit():
        return None
    return int(digits)


# -- the string form ---------------------------------------------------------------------------

_QUOTES = "'\""
_LIST_HINT = "write the list as ['and', 'finally', 'enter(room1)', ...], every token in quotes"


def split_token_list(text: str, report: Reporter) -> list[str] | None:
    """The items of the text of a token list; None (after reporting) when it is malformed.

    Items are quoted with ``'`` or ``"`` (no escapes: tokens never hold quotes), separated by
    commas; a trailing comma is allowed.  Positions are token indices, and messages also
    give the character offset.
    """
    items: list[str] = []

    def fail(message: str, token: int, char: int) -> None:
        report.for_token(token).error(0, message, _LIST_HINT, token=token, char=char)

    index = _skip_space(text, 0)
    if text[index : index + 1] != "[":
        fail("a token list starts with '[' (character {char})", 0, index)
        return None
    index = _skip_space(text, index + 1)
    while text[index : index + 1] != "]":
        if index == len(text):
            fail("the token list has no closing ']' (character {char})", len(items), index)
            return None
        quote = text[index]
        if quote not in _QUOTES:
            fail("token {token} is not quoted (character {char})", len(items), index)
            return None
        end = text.find(quote, index + 1)
        if end < 0:
            fail("token {token} has no closing quote (it opens at character {char})", len(items), index)
            return None
        items.append(text[index + 1 : end])
        index = _skip_space(text, end + 1)
        if text[index : index + 1] == ",":
            index = _skip_space(text, index + 1)
        elif text[index : index + 1] not in ("]", ""):
            fail("expected ',' or ']' after token {token} (character {char})", len(items) - 1, index)
            return None
    rest = _skip_space(text, index + 1)
    if rest < len(text):
        fail("text after the closing ']' of the token list (character {char})", len(items), rest)
        return None
    return items


def _skip_space(text: str, index: int) -> int:
    while index < len(text) and text[index].isspace():
        index += 1
    return index


# -- reading -----------------------------------------------------------------------------------


@dataclass(frozen=True)
class _OperatorToken:
    kind: Kind
    keyword: Token
    interval: Interval
    index: int

    @property
    def operator(self) -> _Operator:
        return _OPERATORS[self.kind]


@dataclass
class _Pending:
    """An operator still waiting for operands (mutable working state of one reading)."""

    token: _OperatorToken
    inside: str | None
    """The quantifier in effect for the operands: this one, or the one around it."""
    operands: list[Formula] = field(default_factory=list)

    @property
    def missing(self) -> int:
        return self.token.operator.arity - len(self.operands)


def _operator_kind(tokens: tuple[Token, ...]) -> Kind | None:
    """The operator of a list item that is one (alone, or followed by an interval); else None."""
    if len(tokens) < 2:
        return None
    head, after = tokens[0], tokens[1]
    kind = _PREFIX_WORDS.get(head.text.lower(), head.kind) if head.kind is Kind.NAME else head.kind
    if kind not in _OPERATORS or after.kind not in (Kind.END, Kind.LBRACKET):
        return None
    return kind


def _read_token(
    text: str, index: int, report: Reporter, scope: Scope, inside: str | None
) -> _OperatorToken | Formula | None:
    """List item ``index``: an operator with its interval, or an operand formula; None after a problem."""
    report = report.for_token(index)
    tokens = tokenize(text, report)
    kind = _operator_kind(tokens)
    if kind is None:
        return read_tokens(tokens, report, scope, inside)
    operator = _OPERATORS[kind]
    interval = read_interval(tokens[1:], report)
    if interval is None:
        return None
    if tokens[1].kind is Kind.LBRACKET and not operator.timed:
        report.error(0, "'{word}' {at} takes no interval", "only finally, globally and until take one: write '{word}'",
                     word=tokens[0].text)
    if kind in _QUANTIFIERS:
        scope.quantifier(tokens[0], inside, report)
    return _OperatorToken(kind, tokens[0], interval, index)


def _items(tokens: str | bytes | Sequence[str], report: Reporter) -> list[str] | None:
    if isinstance(tokens, (str, bytes, bytearray)):
        return split_token_list(source_text(tokens), report)
    items = list(tokens)
    strings = True
    for index, item in enumerate(items):
        if not isinstance(item, str):
            report.for_token(index).error(0, "token {at} is {kind}, not a string", _LIST_HINT,
                                          kind=type(item).__name__)
            strings = False
    return items if strings else None


def read_prefix(
    tokens: str | bytes | Sequence[str], report: Reporter, regions: Sequence[str] = (), scope: Scope = AS_WRITTEN
) -> Formula | None:
    """The formula of a token list, every problem reported; None when it could not be built.

    ``roomN`` resolves through ``regions``; other names go to ``scope``.
    """
    items = _items(tokens, report)
    if items is None:
        return None
    if not items:
        report.for_token(0).error(0, "the token list is empty", "write a formula such as ['finally', 'enter(room1)']")
        return None
    scope = RoomNames(regions, scope)
    pending: list[_Pending] = []
    finished: list[tuple[int, Formula]] = []
    complete = True
    start = 0
    for index, text in enumerate(items):
        if not pending:
            start = index
        inside = pending[-1].inside if pending else None
        read = _read_token(text, index, report, scope, inside)
        if isinstance(read, _OperatorToken):
            pending.append(_Pending(read, read.kind.value if read.kind in _QUANTIFIERS else inside))
            continue
        complete &= read is not None
        node = _attach(pending, TRUE if read is None else read)
        if node is not None:
            finished.append((start, node))
    _report_shape(pending, finished, report)
    if not complete or pending or len(finished) != 1:
        return None
    formula = finished[0][1]
    return formula if within_depth(formula, report.for_token(0)) else None


def _attach(pending: list[_Pending], node: Formula) -> Formula | None:
    """Give ``node`` to the innermost pending operator, building every operator it completes.

    Returns the formula when it completes the outermost one (or stands alone), else None.
    """
    while pending:
        frame = pending[-1]
        frame.operands.append(node)
        if frame.missing:
            return None
        pending.pop()
        node = frame.token.operator.build(frame.token.interval, frame.operands)
    return node


def _report_shape(pending: list[_Pending], finished: list[tuple[int, Formula]], report: Reporter) -> None:
    """Report operators left without operands, and a list that holds several formulas."""
    if pending:
        # Each completed inner operator fills one operand of the one before it.
        missing = sum(frame.missing for frame in pending) - (len(pending) - 1)
        last = pending[-1].token
        report.for_token(last.index).error(
            0, "the token list ends too early: {missing} more operand{s} needed, the next one for '{word}' {at}",
            "in prefix form an operator is followed by its operands: add the missing operand{s} "
            "(e.g. 'enter(room1)'), or remove the operator",
            missing=missing, s="s" if missing > 1 else "", word=last.keyword.text,
        )
    if len(finished) > 1:
        starts = [start for start, _ in finished]
        report.for_token(starts[1]).error(
            0, "the token list holds {n} formulas, not one: they start at tokens {starts}",
            "join them into one: put {extra} 'and' at the front of the list, or remove the extra tokens",
            n=len(finished), starts=", ".join(map(str, starts)),
            extra=len(finished) - 1,
        )


def parse_prefix(tokens: str | bytes | Sequence[str], regions: Sequence[str] = ()) -> Formula:
    """The formula of a prefix token list; :class:`STLSyntaxError` listing every problem otherwise.

    ``roomN`` resolves through ``regions`` (the scene listing order, from 1); other names are
    kept as written, listed ones in the listing's spelling.  Chains of binary ``and``/``or``
    are read flat, so ``parse_prefix(to_prefix(f))`` is ``f`` with every ``And`` directly inside
    an ``And`` (and ``Or`` inside ``Or``) spliced into it.
    """
    report = Reporter()
    formula = read_prefix(tokens, report, regions)
    if formula is None or len(report):
        raise STLSyntaxError(report.diagnostics)
    return formula


# -- writing -----------------------------------------------------------------------------------


def _interval_suffix(interval: Interval) -> str:
    """`` [a, b]`` in the paper's style (``infinite`` for the horizon); empty for ``[0, inf]``."""
    if interval.lo == 0 and not interval.is_bounded:
        return ""
    hi = format_number(interval.hi) if interval.is_bounded else "infinite"
    return f" [{format_number(interval.lo)}, {hi}]"


def to_prefix(formula: Formula, regions: Sequence[str] = ()) -> list[str]:
    """The prefix token list of ``formula``; n-ary ``and``/``or`` become left-nested binary ones.

    Regions listed in ``regions`` are written ``roomN`` (N from 1), others by name.
    """
    rooms = {name.casefold(): f"room{number}" for number, name in reversed(list(enumerate(regions, 1)))}
    tokens: list[str] = []
    stack = [formula]
    while stack:
        node = stack.pop()
        match node:
            case Constant():
                tokens.append(to_text(node))
            case Atom(region=region):
                tokens.append(to_text(replace(node, region=rooms.get(region.casefold(), region))))
            case _:
                tokens.extend(_operator_tokens(node))
        stack.extend(reversed(node.children))
    return tokens


def _operator_tokens(node: Formula) -> list[str]:
    """The operator word(s) in front of ``node``'s operands: n - 1 of them for an n-ary and/or."""
    kind = _KINDS.get(type(node))
    if kind is None:
        raise TypeError(f"not an STL formula node: {node!r}")
    operator = _OPERATORS[kind]
    interval = getattr(node, "interval", None)
    word = operator.word if interval is None else operator.word + _interval_suffix(interval)
    return [word] * (len(node.children) - operator.arity + 1)
