"""Tokens of the STL text syntax, and the bracket-balance check that runs over them.

The lexer never fails: text it cannot read is reported and skipped, and look-alike operators
(``&&``, ``=>``, ``∧`` ...) are reported and read as the operator they resemble, so that one
pass finds every lexical problem.  Whether a word is a keyword or a name is decided here;
where a name is expected the parser accepts any word (see :attr:`Token.is_word`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from autotamp.stl.errors import Diagnostic, Reporter, STLSyntaxError

__all__ = ["Kind", "Token", "WORDS", "OPERAND_STARTS", "tokenize", "source_text", "is_name", "check_brackets"]


class Kind(Enum):
    """Token kinds; the value is the canonical spelling (or a description)."""

    LPAREN = "("
    RPAREN = ")"
    LBRACKET = "["
    RBRACKET = "]"
    COMMA = ","
    NOT = "!"
    AND = "&"
    OR = "|"
    IMPLIES = "->"
    IFF = "<->"
    EVENTUALLY = "F"
    ALWAYS = "G"
    UNTIL = "U"
    ENTER = "enter"
    NOT_ENTER = "not_enter"
    TRUE = "true"
    FALSE = "false"
    ANY = "any"
    ALL = "all"
    INF = "inf"
    NUMBER = "a number"
    NAME = "a name"
    END = "the end of the formula"


WORDS: dict[str, Kind] = {
    "not": Kind.NOT,
    "and": Kind.AND,
    "or": Kind.OR,
    "implies": Kind.IMPLIES,
    "iff": Kind.IFF,
    "equal": Kind.IFF,
    "eventually": Kind.EVENTUALLY,
    "finally": Kind.EVENTUALLY,
    "always": Kind.ALWAYS,
    "globally": Kind.ALWAYS,
    "until": Kind.UNTIL,
    "enter": Kind.ENTER,
    "not_enter": Kind.NOT_ENTER,
    "true": Kind.TRUE,
    "false": Kind.FALSE,
    "any": Kind.ANY,
    "all": Kind.ALL,
    "inf": Kind.INF,
    "infinite": Kind.INF,
}
"""Keywords and their word aliases, matched case-insensitively."""

_UPPER_CASE_OPERATORS = {"F": Kind.EVENTUALLY, "G": Kind.ALWAYS, "U": Kind.UNTIL}
"""Single-letter operators, matched exactly (``f`` is a name, and an error where an operator goes)."""

_SYMBOLS = {kind.value: kind for kind in (
    Kind.LPAREN, Kind.RPAREN, Kind.LBRACKET, Kind.RBRACKET, Kind.COMMA,
    Kind.NOT, Kind.AND, Kind.OR, Kind.IMPLIES, Kind.IFF,
)}

_LOOK_ALIKES = {
    "&&": Kind.AND, "||": Kind.OR, "=>": Kind.IMPLIES, "<=>": Kind.IFF, "~": Kind.NOT,
    "\u2227": Kind.AND, "\u2228": Kind.OR, "\u00ac": Kind.NOT,
    "\u2192": Kind.IMPLIES, "\u21d2": Kind.IMPLIES, "\u2194": Kind.IFF, "\u21d4": Kind.IFF,
}
"""Operators of other notations, read as ours after an error that names the right spelling."""

_LONGEST_SYMBOL = max(len(s) for s in (*_SYMBOLS, *_LOOK_ALIKES))

_OPENERS = {Kind.LPAREN: Kind.RPAREN, Kind.LBRACKET: Kind.RBRACKET}
_CLOSERS = {closer: opener for opener, closer in _OPENERS.items()}

OPERAND_STARTS = frozenset({
    Kind.NOT, Kind.EVENTUALLY, Kind.ALWAYS, Kind.ENTER, Kind.NOT_ENTER, Kind.TRUE, Kind.FALSE,
    Kind.ANY, Kind.ALL, Kind.LPAREN, Kind.NAME,
})
"""Kinds that can begin a formula."""


@dataclass(frozen=True)
class Token:
    """A lexeme: its kind, its text as written, its character offset, and a number's value."""

    kind: Kind
    text: str
    pos: int
    value: float = 0.0

    @property
    def is_word(self) -> bool:
        """Whether the token is spelled as a word, and so can serve as a region or agent name."""
        return _is_word_start(self.text[:1])

    @property
    def shown(self) -> str:
        """The token as a message quotes it."""
        return "the end of the formula" if self.kind is Kind.END else f"'{self.text}'"


def source_text(spec: str | bytes) -> str:
    """The formula text of ``spec``; bytes must be UTF-8 (the error names the first bad byte)."""
    if isinstance(spec, str):
        return spec
    if isinstance(spec, (bytes, bytearray)):
        try:
            return bytes(spec).decode("utf-8")
        except UnicodeDecodeError as error:
            raise STLSyntaxError([Diagnostic(
                f"the formula is not UTF-8 text: byte {error.start} cannot be decoded",
                error.start,
                "pass the formula as text (str) or as UTF-8 bytes",
            )]) from None
    raise TypeError(f"a formula is text (str), not {type(spec).__name__}")


def is_name(text: str) -> bool:
    """Whether ``text`` is a single word, and so can be written as a region or agent name."""
    return _is_word_start(text[:1]) and all(_is_word_char(char) for char in text)


def _is_word_start(char: str) -> bool:
    return char.isascii() and (char.isalpha() or char == "_")


def _is_word_char(char: str) -> bool:
    return char.isascii() and (char.isalnum() or char == "_")


def _is_digit(char: str) -> bool:
    return "0" <= char <= "9"


class _Scanner:
    """Walks the text once, appending tokens; every problem goes to the reporter."""

    def __init__(self, text: str, report: Reporter) -> None:
        self.text = text
        self.report = report
        self.tokens: list[Token] = []
        self.pos = 0

    def char(self, ahead: int = 0) -> str:
        index = self.pos + ahead
        return self.text[index] if index < len(self.text) else ""

    def run(self) -> tuple[Token, ...]:
        while self.pos < len(self.text):
            if self.char().isspace():
                self.pos += 1
            elif _is_word_start(self.char()):
                self.word()
            elif self.starts_number():
                self.number()
            elif not self.symbol():
                self.unknown()
        self.tokens.append(Token(Kind.END, "", len(self.text)))
        return tuple(self.tokens)

    def take(self, end: int) -> tuple[str, int]:
        start, self.pos = self.pos, end
        return self.text[start:end], start

    def word(self) -> None:
        end = self.pos
        while end < len(self.text) and _is_word_char(self.text[end]):
            end += 1
        text, start = self.take(end)
        kind = _UPPER_CASE_OPERATORS.get(text) or WORDS.get(text.lower(), Kind.NAME)
        self.tokens.append(Token(kind, text, start))

    def starts_number(self) -> bool:
        offset = 1 if self.char() == "-" else 0
        first, second = self.char(offset), self.char(offset + 1)
        return _is_digit(first) or (first == "." and _is_digit(second))

    def digits(self, end: int) -> int:
        while end < len(self.text) and _is_digit(self.text[end]):
            end += 1
        return end

    def number(self) -> None:
        end = self.digits(self.pos + (self.char() == "-"))
        if end < len(self.text) and self.text[end] == ".":
            end = self.digits(end + 1)
        if end < len(self.text) and self.text[end] in "eE":
            sign = 1 if self.text[end + 1 : end + 2] in ("+", "-") else 0
            if _is_digit(self.text[end + 1 + sign : end + 2 + sign]):
                end = self.digits(end + 1 + sign)
        numeral, start = self.take(end)
        value = float(numeral)
        if _is_word_char(self.char()):
            # "5s", "10sec": a unit glued to the number.
            while _is_word_char(self.char()):
                self.pos += 1
            self.report.error(
                start, "'{written}' {at} is not a number", "write times as plain numbers of seconds, e.g. {numeral}",
                written=self.text[start : self.pos], numeral=numeral,
            )
        elif not math.isfinite(value):
            self.report.error(start, "number '{numeral}' {at} is too large", "write a time up to the horizon, or inf",
                              numeral=numeral)
            value = math.inf
        self.tokens.append(Token(Kind.NUMBER, numeral, start, value))

    def symbol(self) -> bool:
        for length in range(_LONGEST_SYMBOL, 0, -1):
            text = self.text[self.pos : self.pos + length]
            if text in _SYMBOLS:
                self.tokens.append(Token(_SYMBOLS[text], *self.take(self.pos + length)))
                return True
            if text in _LOOK_ALIKES:
                kind = _LOOK_ALIKES[text]
                self.report.error(self.pos, "'{text}' {at} is not an operator of this syntax", "write '{right}'",
                                  text=text, right=kind.value)
                self.tokens.append(Token(kind, *self.take(self.pos + length)))
                return True
        return False

    def unknown(self) -> None:
        end = self.pos + 1
        while end < len(self.text) and not self._readable(end):
            end += 1
        text, start = self.take(end)
        self.report.error(
            start, "unknown character{s} '{text}' {at}",
            "remove it: formulas use names, numbers, ( ) [ ] , and the operators ! & | -> <-> F G U",
            text=text, s="s" if len(text) > 1 else "",
        )

    def _readable(self, index: int) -> bool:
        """Whether a token (or a space) can start at ``index``."""
        rest = self.text[index : index + _LONGEST_SYMBOL]
        char = rest[:1]
        return (
            char.isspace() or _is_word_start(char) or _is_digit(char)
            or any(rest.startswith(s) for s in (*_SYMBOLS, *_LOOK_ALIKES))
        )


def tokenize(text: str, report: Reporter) -> tuple[Token, ...]:
    """The tokens of ``text``, ending with one :attr:`Kind.END` token at ``len(text)``."""
    return _Scanner(text, report).run()


def check_brackets(tokens: tuple[Token, ...], report: Reporter) -> int:
    """Report every unbalanced or mismatched bracket; the number of problems found.

    A closing bracket closes the nearest open bracket of its shape; brackets opened after that
    one and still open are reported as missing their closers.  A closing bracket with no open
    bracket of its shape is read as a typo for the closer of the innermost open bracket
    (``[0,10)``), or reported as unexpected when no bracket is open.
    """
    problems = 0
    still_open: list[Token] = []
    open_of_kind = dict.fromkeys(_OPENERS, 0)
    for token in tokens:
        if token.kind in _OPENERS:
            still_open.append(token)
            open_of_kind[token.kind] += 1
        elif token.kind in _CLOSERS:
            opener = _CLOSERS[token.kind]
            if not open_of_kind[opener]:
                problems += 1
                if not still_open:
                    report.error(token.pos, "unexpected '{closer}' {at} with no matching '{opener}'",
                                 "remove it, or add the '{opener}' it closes", closer=token.text, opener=opener.value)
                    continue
                innermost = still_open.pop()
                open_of_kind[innermost.kind] -= 1
                report.error(
                    token.pos, "'{closer}' {at} does not match the '{opener}' opened {opened}",
                    "close '{opener}' with '{right}'", closer=token.text, opener=innermost.text,
                    opened=report.place(innermost.pos)[1], right=_OPENERS[innermost.kind].value,
                )
                continue
            # Every bracket above the match is closed here too: the scan costs what it pops.
            while (unclosed := still_open.pop()).kind is not opener:
                open_of_kind[unclosed.kind] -= 1
                _missing_closer(unclosed, report)
                problems += 1
            open_of_kind[opener] -= 1
    for unclosed in still_open:
        _missing_closer(unclosed, report)
        problems += 1
    return problems


def _missing_closer(opener: Token, report: Reporter) -> None:
    closer = _OPENERS[opener.kind].value
    hint = (
        "close the interval: write [a,b]" if opener.kind is Kind.LBRACKET
        else "add ')' where the part that '(' opens ends, e.g. enter(kitchen) or (a & b)"
    )
    report.error(opener.pos, "missing '{closer}' for '{opener}' opened {at}", hint, closer=closer, opener=opener.text)
