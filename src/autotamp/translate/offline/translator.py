"""The offline translator: English instruction + scenario -> STL, deterministically, with no model.

The pipeline: :mod:`~.text` (normalise, tokenise, correct spelling) -> :mod:`~.clauses` (cut into
simple clauses and read each, grounding region phrases with :mod:`~.phrases`) ->
:mod:`~.assemble` (connectives to chains, guards and avoidances) -> :mod:`~.compose` (STL).
"""

from __future__ import annotations

from autotamp.stl.ast import TRUE, conjunction
from autotamp.stl.printer import to_text
from autotamp.translate.offline.assemble import AssemblyError, assemble
from autotamp.translate.offline.clauses import ClauseError, read_clause, split
from autotamp.translate.offline.compose import compose
from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.phrases import GroundingError, Memory, NounPhrases
from autotamp.translate.offline.result import Translation, TranslationError
from autotamp.translate.offline.scene import scene_of
from autotamp.translate.offline.text import Token, tokenise
from autotamp.world.model import Scenario

__all__ = ["translate"]

_GLUE = {Kind.DET, Kind.PREP, Kind.FILLER, Kind.AND}


def _unknown_phrases(tokens: list[Token]) -> list[str]:
    """Runs of words the lexicon does not know, joined across the small words between them."""
    runs: list[list[str]] = []
    gap: list[str] = []
    for token in tokens:
        if token.kind is Kind.UNKNOWN:
            if runs and gap is not None and len(gap) <= 2 and runs[-1][-1] is not None:
                runs[-1].extend(gap)
                runs[-1].append(token.text)
            else:
                runs.append([token.text])
            gap = []
        elif token.kind in _GLUE and runs:
            gap.append(token.text)
        else:
            gap = [None] * 3  # type: ignore[list-item]
    return [" ".join(run) for run in runs]


def translate(instruction: str, scenario: Scenario) -> Translation:
    """The STL ``instruction`` means in ``scenario``.

    Raises :class:`TranslationError` naming the words it could not understand or ground, rather
    than guess.  Deterministic; reads only the scenario's regions, agents and horizon.
    """
    if not instruction.strip():
        raise TranslationError("the instruction is empty; say what the robot should do")
    scene = scene_of(scenario)
    tokens = tokenise(instruction, scene.lexicon)
    unknown = _unknown_phrases(tokens)
    if unknown:
        words = ", ".join(f"'{phrase}'" for phrase in unknown)
        raise TranslationError(f"could not understand {words} in '{instruction.strip()}'")
    phrases = NounPhrases(scene, Memory())
    try:
        clauses = [read_clause(piece, phrases, scene) for piece in split(tokens)]
        items = assemble(clauses, scene)
        conjuncts, provenance = compose(items, scene)
    except (ClauseError, GroundingError, AssemblyError) as error:
        raise TranslationError(f"{error} (in '{instruction.strip()}')") from None
    if not conjuncts and not provenance:
        raise TranslationError(f"found nothing for the robot to do in '{instruction.strip()}'")
    formula = conjunction(*conjuncts) if conjuncts else TRUE  # only obstacles to avoid: always done
    return Translation(formula, to_text(formula), provenance)
