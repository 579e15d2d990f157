"""Rejoining: a clause the splitter cut too short is read again together with its neighbour.

The splitter cuts at separators, connectives and second verbs, and long sentences get cut where a
person would not: "Proceed | to gather every key", "the blue living room must remain | strictly off
limits", "be careful that at no time | do you set foot in the living room".  Alone, such a piece
names no place (or cannot be read), and the whole instruction used to be refused for it.

When the piece at index *k* fails that way, :func:`rejoinings` offers the cut undone: *k* joined to the
piece after it (a lead-in such as "proceed to"), then to the piece before it (a tail such as "strictly
off limits"), within one sentence; a participle after a comma ("head for the restroom, | arriving within
20 s") tries the piece before it first.  A verb with no place after a piece that ends in two places with
nothing between them ("until you have reached it the living room | is off limits") is first offered the
cut moved instead: the last place becomes its subject (:func:`_recut`). The reader tries them in that
order, at most :data:`MAX_REJOINS` times for one instruction, and keeps the first that reads; when none
does, the first refusal stands.  A join only ever puts back words the splitter separated, in their
order, and never joins an avoidance cut at a comma to the clause after it when that one goes somewhere
("off limits at all times, | navigate to the kitchen" would have made the kitchen the place avoided;
"forbidden to | go in the living room" is one clause), nor a piece that starts with a negation to a
visit before it ("to the dining room, | not important in which order" would have made the dining room a
place avoided).
"""

from __future__ import annotations

from collections.abc import Iterator

from autotamp.translate.offline.lexicon import PLACE_KINDS, Kind, Verb
from autotamp.translate.offline.splitting import Piece

__all__ = ["MAX_REJOINS", "rejoinings"]

_NOUN_PHRASE = frozenset({Kind.DET, Kind.COLOUR, Kind.COLOURWORD, Kind.COMPARE, Kind.NOUN, Kind.NAME, Kind.GENERIC,
                          Kind.FILLER})

MAX_REJOINS = 3
"""How many cuts one instruction may have undone: each failure tries at most three readings (a moved cut,
two joins)."""


def rejoinings(pieces: list[Piece], k: int) -> Iterator[list[Piece]]:
    """The pieces with piece ``k`` joined to its next neighbour, then to its previous one (same sentence);
    a participle after a comma ('head for the restroom, | arriving within 20 s') joins its previous one first.
    A verb with no place after a piece that ends with a second place is first given that place (:func:`_recut`)."""
    if (recut := _recut(pieces, k)) is not None:
        yield recut
    for left in ((k - 1, k) if k > 0 and _trails(pieces[k - 1], pieces[k]) else (k, k - 1)):
        right = left + 1
        if 0 <= left and right < len(pieces) and pieces[left].sentence == pieces[right].sentence \
                and not (left == k and _avoids_before_a_visit(pieces[left], pieces[right])) \
                and not (left == k - 1 and _negates_a_visit(pieces[left], pieces[right])):
            yield [*pieces[:left], pieces[left].followed_by(pieces[right]), *pieces[right + 1:]]


def _recut(pieces: list[Piece], k: int) -> list[Piece] | None:
    """'until you have reached it the living room | is strictly off limits' -> 'until you have reached it |
    the living room is strictly off limits': a piece with a verb and no place, after a piece of its sentence
    that ends in a noun phrase right after another place (nothing between them), takes that noun phrase as its
    subject; None where the pieces are not of that shape."""
    if k == 0 or pieces[k - 1].sentence != pieces[k].sentence:
        return None
    before, piece = pieces[k - 1], pieces[k]
    if not piece.has_verb or any(t.kind in PLACE_KINDS for t in piece.tokens):
        return None
    start = next((j for j in range(len(before.tokens) - 1, 0, -1) if before.tokens[j].kind is Kind.DET), None)
    if start is None or before.tokens[start - 1].kind not in PLACE_KINDS \
            or not all(t.kind in _NOUN_PHRASE for t in before.tokens[start:]):
        return None
    moved = before.tokens[start:]
    head = Piece(before.tokens[:start], before.sentence, before.link, set(before.tails), shown=list(before.shown))
    subject = Piece(moved, piece.sentence, None, shown=[t.text for t in moved])
    return [*pieces[:k - 1], head, subject.followed_by(piece), *pieces[k + 1:]]


def _trails(before: Piece, piece: Piece) -> bool:
    """Whether ``piece`` starts with a participle ('arriving', 'getting there') after a comma: it says
    more of the clause before it."""
    return before.comma_after and bool(piece.tokens) and piece.tokens[0].kind is Kind.VERB \
        and piece.tokens[0].text.endswith("ing")


def _actions(piece: Piece) -> set[str]:
    return {t.value.action for t in piece.tokens if isinstance(t.value, Verb)}


def _avoids_before_a_visit(left: Piece, right: Piece) -> bool:
    """Whether a piece that avoids ends at a comma and the next goes somewhere: two clauses, not one
    cut too short."""
    return left.comma_after and not left.runs_on and "avoid" in _actions(left) and bool(_actions(right) - {"avoid", "stay"})


def _negates_a_visit(left: Piece, right: Piece) -> bool:
    """Whether the next piece is a negation with no verb ('not important in which order') and this one
    neither negates, avoids nor stays: the negation is about something else, not this piece's places
    (a negation with its verb, 'in the living room | never enter', is theirs)."""
    return bool(right.tokens) and right.tokens[0].kind is Kind.NEG and not right.has_verb \
        and not any(t.kind is Kind.NEG for t in left.tokens) and not _actions(left) & {"avoid", "stay"}

