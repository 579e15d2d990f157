"""What the offline translator returns, and the error it raises."""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.stl.ast import Formula

__all__ = ["Translation", "TranslationError"]


class TranslationError(ValueError):
    """Part of an instruction could not be understood; the message names the words."""


@dataclass(frozen=True)
class Translation:
    """The STL an instruction means, its canonical text, which phrase produced which part, and the words skipped."""

    formula: Formula
    text: str
    provenance: tuple[tuple[str, str], ...]
    """``(phrase, sub-formula text)`` for each top-level part, in the instruction's order."""
    skipped: tuple[str, ...] = ()
    """The words read past as carrying no part of the task ('kindly', 'as usual'), as written."""
