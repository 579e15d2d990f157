"""What the offline translator returns, and the error it raises."""

from __future__ import annotations

from dataclasses import dataclass

from autotamp.stl.ast import Formula

__all__ = ["Translation", "TranslationError"]


class TranslationError(ValueError):
    """Part of an instruction could not be understood; the message names the words."""


@dataclass(frozen=True)
class Translation:
    """The STL an instruction means, its canonical text, and which phrase produced which part."""

    formula: Formula
    text: str
    provenance: tuple[tuple[str, str], ...]
    """``(phrase, sub-formula text)`` for each top-level part, in the instruction's order."""
