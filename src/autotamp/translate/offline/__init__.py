"""The offline translator: plain English to STL with no model, no key and no network.

``translate(instruction, scenario)`` returns a :class:`Translation` (formula, canonical text and
which phrase produced which part) or raises :class:`TranslationError` naming the words it could
not understand.  See ``docs/offline-translator.md``.
"""

from autotamp.translate.offline.result import Translation, TranslationError
from autotamp.translate.offline.translator import translate

__all__ = ["Translation", "TranslationError", "translate"]
