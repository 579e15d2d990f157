"""The offline translator: English instruction + scenario -> STL, deterministically, with no model.

The pipeline: :mod:`~.text` (normalise, tokenise, correct spelling) -> :mod:`~.tolerant` (skip words that carry
nothing) -> :mod:`~.restated` (counts that restate the places) -> :mod:`~.enumeration` ('and so on' said in
full) -> :mod:`~.any_robot` ('by a1 or a2' naming every robot) -> :mod:`~.distribution` (a follow-up
said once for each robot) -> :mod:`~.clauses` (cut into
simple clauses and read each, grounding region phrases with :mod:`~.phrases`) ->
:mod:`~.assemble` (connectives to chains, guards and avoidances) -> :mod:`~.compose` (STL) ->
:mod:`~.passages` (a door is passed, not visited) -> :mod:`~.accounting` (the formula shows what the tokens name).
"""

from __future__ import annotations

from autotamp.stl.ast import TRUE, Formula, conjunction
from autotamp.stl.printer import to_text
from autotamp.stl.transform import drop_implied
from autotamp.translate.conflicts import conflict_reason
from autotamp.translate.offline.accounting import account
from autotamp.translate.offline.any_robot import any_robot
from autotamp.translate.offline.assemble import AssemblyError, PlacelessClause, assemble
from autotamp.translate.offline.clauses import Clause, ClauseError, read_clause, split
from autotamp.translate.offline.compose import Provenance, compose
from autotamp.translate.offline.distribution import distribute
from autotamp.translate.offline.enumeration import EnumerationError, expand
from autotamp.translate.offline.passages import as_passages
from autotamp.translate.offline.phrases import GroundingError, Memory, NounPhrases
from autotamp.translate.offline.positions import mark_positions
from autotamp.translate.offline.result import Translation, TranslationError
from autotamp.translate.offline.rejoin import MAX_REJOINS, rejoinings
from autotamp.translate.offline.restated import drop_restated
from autotamp.translate.offline.scene import Scene, scene_of
from autotamp.translate.offline.splitting import Piece
from autotamp.translate.offline.text import tokenise
from autotamp.translate.offline.tolerant import READ_AS_VISIT, Refusal, skim
from autotamp.translate.trivial import trivial_reason
from autotamp.world.model import Scenario

__all__ = ["MAX_INSTRUCTION_CHARS", "read", "translate"]

MAX_INSTRUCTION_CHARS = 5_000
"""Longest instruction read, in characters (20 times the longest of the paraphrase set); a longer
one is refused at once, before any reading, so its time and its error message stay small."""


def translate(instruction: str, scenario: Scenario) -> Translation:
    """The STL ``instruction`` means in ``scenario``, refused with a question where it gives the
    planner nothing to do (:func:`~autotamp.translate.trivial.trivial_reason`) or two of its parts
    clash (:func:`~autotamp.translate.conflicts.conflict_reason`): :func:`read` and those checks."""
    translation = read(instruction, scenario)
    reason = trivial_reason(translation.formula, scenario) or conflict_reason(translation.formula, scenario)
    if reason is not None:
        raise TranslationError(f"{reason} (understood '{instruction.strip()}' as {translation.text})")
    return translation


def read(instruction: str, scenario: Scenario) -> Translation:
    """What ``instruction`` says in ``scenario``, as STL, whether or not it asks for anything.

    Words that carry none of the task are skipped and listed in ``Translation.skipped``; raises
    :class:`TranslationError` naming the words where the meaning depends on one it does not know,
    or a place it cannot ground, rather than guess.  Deterministic; reads only the scenario's
    regions, agents and horizon.
    """
    if len(instruction) > MAX_INSTRUCTION_CHARS:
        raise TranslationError(
            f"the instruction has {len(instruction):,} characters, more than {MAX_INSTRUCTION_CHARS:,}; "
            "shorten it to the task itself"
        )
    if not instruction.strip():
        raise TranslationError("the instruction is empty; say what the robot should do")
    scene = scene_of(scenario)
    try:
        reading = skim(mark_positions(tokenise(instruction, scene.lexicon)))
    except Refusal as error:
        raise TranslationError(f"{error} (in '{instruction.strip()}')") from None
    try:
        tokens = distribute(any_robot(expand(drop_restated(reading.tokens, scene), scene), scene), scene)
        conjuncts, provenance = _compose_pieces(split(tokens), scene, MAX_REJOINS)
    except (EnumerationError, ClauseError, GroundingError, AssemblyError) as error:
        raise TranslationError(f"{error}{_skipped(reading.skipped)} (in '{instruction.strip()}')") from None
    # only obstacles to avoid: nothing to do; a part another part implies ('visit a spot' after
    # 'visit spot 2') adds nothing and is dropped, exactly
    conjuncts, passed = as_passages(conjuncts, scene)
    formula = drop_implied(conjunction(*conjuncts)) if conjuncts else TRUE
    question = account(tokens, formula, scene)
    if question is not None:
        raise TranslationError(f"{question}{_skipped(reading.skipped)} (understood '{instruction.strip()}' as "
                               f"{to_text(formula)})")
    return Translation(formula, to_text(formula), provenance, (*reading.skipped, *passed))


def _compose_pieces(pieces: list[Piece], scene: Scene, rejoins: int) -> tuple[list[Formula], Provenance]:
    """The STL the pieces say; a piece that names no place or cannot be read alone is read again
    joined to a neighbour (:mod:`~.rejoin`), up to ``rejoins`` times; the first refusal stands."""
    phrases = NounPhrases(scene, Memory())
    clauses: list[Clause] = []
    try:
        for piece in pieces:
            clauses.append(read_clause(piece, phrases, scene))
        return compose(assemble(clauses, scene), scene)
    except (ClauseError, PlacelessClause) as error:
        failed = _failed_piece(clauses, error.clause) if isinstance(error, PlacelessClause) else len(clauses)
        for joined in rejoinings(pieces, failed) if rejoins and failed is not None else ():
            try:
                return _compose_pieces(joined, scene, rejoins - 1)
            except (ClauseError, GroundingError, AssemblyError):
                continue
        raise


def _failed_piece(clauses: list[Clause], failed: Clause) -> int | None:
    """The index of the piece the failed clause was read from (the assembler may have merged it into
    another clause: then the clause with its words, or None)."""
    same = [k for k, clause in enumerate(clauses) if clause is failed or clause.words == failed.words]
    return same[0] if same else None


def _skipped(words: tuple[str, ...]) -> str:
    return "".join(f"; could not understand '{phrase}'" for phrase in words if not phrase.endswith(READ_AS_VISIT))
