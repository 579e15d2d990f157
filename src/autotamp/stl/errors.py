"""Diagnostics of STL text: what is wrong, where, and what to write instead.

Every reader of formula text (:func:`~autotamp.stl.parser.parse`,
:func:`~autotamp.stl.prefix.parse_prefix`, :func:`~autotamp.stl.check.check`) reports problems
as :class:`Diagnostic` values; the parsers raise them together in one :class:`STLSyntaxError`,
the checker returns them.  Hints are written for an LLM (or a person) to act on: they say what
to write instead.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

__all__ = ["Diagnostic", "STLSyntaxError", "Reporter"]


@dataclass(frozen=True)
class Diagnostic:
    """One problem in a formula text.

    ``position`` is a 0-based character offset into the text, or the index of the token in a
    prefix token list; the message says which ("at 14" or "at token 3").
    """

    message: str
    position: int | None = None
    hint: str | None = None

    def to_dict(self) -> dict[str, object]:
        """``{"message", "position", "hint"}``, as the CLI's JSON prints it."""
        return {"message": self.message, "position": self.position, "hint": self.hint}


class STLSyntaxError(ValueError):
    """Formula text that cannot be read; ``str()`` is the first problem, ``diagnostics`` all of them."""

    def __init__(self, diagnostics: Iterable[Diagnostic]) -> None:
        self.diagnostics: tuple[Diagnostic, ...] = tuple(diagnostics)
        if not self.diagnostics:
            raise ValueError("an STLSyntaxError needs at least one diagnostic")
        super().__init__(self.diagnostics[0].message)

    @property
    def position(self) -> int | None:
        """Position of the first problem."""
        return self.diagnostics[0].position

    @property
    def hint(self) -> str | None:
        """Hint of the first problem."""
        return self.diagnostics[0].hint

    def __reduce__(self) -> tuple[type[STLSyntaxError], tuple[tuple[Diagnostic, ...]]]:
        return type(self), (self.diagnostics,)


class Reporter:
    """Collects the diagnostics of one reading of a formula.

    Messages and hints are ``str.format`` templates: ``{at}`` becomes the position phrase
    ("at 14", or "at token 3" when this reporter stands for one token of a prefix list) and
    the remaining fields are filled from keyword arguments, so user text is never re-parsed
    as a template.
    """

    def __init__(self, token: int | None = None, sink: list[Diagnostic] | None = None) -> None:
        self._token = token
        self._sink: list[Diagnostic] = [] if sink is None else sink

    def for_token(self, index: int) -> Reporter:
        """A reporter into the same collection that places everything at prefix token ``index``."""
        return Reporter(index, self._sink)

    def place(self, offset: int) -> tuple[int, str]:
        """The position recorded for a character ``offset``, and how a message names it."""
        if self._token is not None:
            return self._token, f"at token {self._token}"
        return offset, f"at {offset}"

    def make(self, offset: int, message: str, hint: str | None = None, **fields: object) -> Diagnostic:
        """A diagnostic at ``offset`` without recording it."""
        position, at = self.place(offset)
        return Diagnostic(
            message.format(at=at, **fields),
            position,
            None if hint is None else hint.format(at=at, **fields),
        )

    def error(self, offset: int, message: str, hint: str | None = None, **fields: object) -> Diagnostic:
        """Record a problem at character ``offset`` (see the class doc for the templates)."""
        diagnostic = self.make(offset, message, hint, **fields)
        self.add(diagnostic)
        return diagnostic

    def add(self, diagnostic: Diagnostic) -> None:
        self._sink.append(diagnostic)

    @property
    def diagnostics(self) -> tuple[Diagnostic, ...]:
        """Every distinct problem so far, ordered by position (then by discovery)."""
        distinct = dict.fromkeys(self._sink)
        return tuple(sorted(distinct, key=lambda d: (d.position is None, d.position or 0)))

    def __len__(self) -> int:
        """How many problems were recorded (repeats included)."""
        return len(self._sink)
