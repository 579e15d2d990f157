"""The offline translator: plain English to STL with no model, no key and no network.

``translate(instruction, scenario)`` returns a :class:`Translation` (formula, canonical text and
which phrase produced which part, the words skipped) or raises :class:`TranslationError` naming
what it could not understand, or asking a question where the translation gives the planner
nothing to do; ``read`` is the reading without that last check.  See ``docs/offline-translator.md``.
"""

from autotamp.translate.offline.result import Translation, TranslationError
from autotamp.translate.offline.translator import MAX_INSTRUCTION_CHARS, read, translate

__all__ = ["MAX_INSTRUCTION_CHARS", "Translation", "TranslationError", "read", "translate"]
