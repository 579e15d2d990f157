"""Remarks: phrases whose whole meaning is the default reading, or a plain marker said at length.

Each rule of :data:`REMARKS` finds one kind of phrase in the tokens and replaces it (by a marker, or
by nothing), tested on its own; the words a rule removes are listed with the skipped words:

- a waived constraint: a negation and a noun for a constraint ('no particular deadline applies',
  'without interruption', 'with no restriction on ordering', 'no ordering among them is
  imposed').  What it waives is what the translator reads anyway (no deadline, an unbroken stay,
  visits in any order), so the phrase adds nothing; it runs to the next separator, place, verb or
  number, so 'no deadline for the kitchen' keeps the kitchen;
- a word for the time itself next to a time ('a continuous period of 5 seconds', 'a 2-second
  window', 'five seconds long', 'within a time window of 10 s'), or for its being unbroken ('for an
  uninterrupted three seconds', 'a 5-second unbroken stay'; word list continuity.txt): the time says it all;
- a strict order ('in strict sequence', 'in precisely that order', 'in a fixed order', 'in the
  listed order'): the marker 'in this order';
- a free choice: a phrase between separators about the order or about who goes where, that leaves
  it to the robot and names no place, time or task ('in whichever order suits you', 'though you are
  free to arrange them however you wish', 'the sequence is left to your discretion', 'order
  notwithstanding', 'unordered', 'do not care which', 'which robot: does not matter').  It asks for
  what the translator reads anyway, visits in any order and any robot.

- a heading: a sentence's words before its colon that name no place, time, robot or task and hold an
  unknown word ('Two conditions apply:', 'Your task consists of two parts:', 'Quick one:').

Before this, such phrases were refused: their unknown words sit after a negation, next to a time or
next to the word 'order', where a guard of :mod:`~.tolerant` keeps a word from being skipped.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from autotamp.translate.offline.lexicon import PLACE_KINDS, VISIT_NOUNS, Kind, words
from autotamp.translate.offline.text import Token

__all__ = ["REMARKS", "Remark", "Span", "drop_remarks"]

WAIVED = frozenset(words("waived"))
DURATIONS = frozenset(words("durations"))
CONTINUITY = frozenset(words("continuity"))
INTENSIFIERS = frozenset(words("intensifiers"))
_ORDER_NOUNS = frozenset({"order", "sequence", "succession"})
CHOICE_TOPICS = frozenset(words("choice_topics"))
FREE = frozenset(words("free"))
IMPOSED = frozenset(words("imposed"))
_NOT_A_CHOICE = frozenset({Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.NUM, Kind.ORD, Kind.UNIT,
                           Kind.TIME, Kind.VERB, Kind.PRONOUN, Kind.SEP})
"""What a free-choice remark may not hold: a place, a time, a number, a task verb, a pronoun for a place."""
_POLITE = frozenset({"please", "pleases"})
_WHO_PLEASES = frozenset({"you", "they", "it", "one", "as"})
"""'please' leaves the choice free only after who pleases ('as you please'); alone it is polite ('order please')."""
_CHOICE_PRONOUNS = frozenset({"them", "they", "these", "those", "one", "it"})
"""Words of those kinds a free-choice remark may hold: 'arrange them', 'which one first'."""

_WAIVER_GLUE = frozenset({Kind.UNKNOWN, Kind.DET, Kind.FILLER, Kind.PREP, Kind.AGENT, Kind.QUANT, Kind.TIME})
"""What a waiving phrase may run over after its negation: 'no [particular] deadline [on that final leg]',
'no particular [time] limit' (and 'further', 'additional': 'without any further deadline')."""


@dataclass(frozen=True)
class Span:
    """Tokens ``start`` to ``stop`` (exclusive) and what replaces them: nothing, a marker token for what
    they say, or one of them (the others are skipped)."""

    start: int
    stop: int
    replacement: Token | None = None


@dataclass(frozen=True)
class Remark:
    """One kind of phrase: ``find`` returns the span of such a phrase starting at index ``i``, or None."""

    name: str
    find: Callable[[Sequence[Token], int], Span | None]


def _waived_constraint(tokens: Sequence[Token], i: int) -> Span | None:
    if tokens[i].is_(Kind.PREP) and tokens[i].text == "with" and i + 1 < len(tokens) and tokens[i + 1].negates:
        waiver = _waived_constraint(tokens, i + 1)  # 'with no particular deadline': the 'with' goes too
        return Span(i, waiver.stop) if waiver is not None else None
    if not tokens[i].negates:
        return None
    j, waives = i + 1, False
    while j < len(tokens) and (tokens[j].kind in _WAIVER_GLUE or tokens[j].text in WAIVED or _kind_in_general(tokens[j])
                               or tokens[j].is_(Kind.MARK, "also")) \
            and (tokens[j].kind not in PLACE_KINDS or _kind_in_general(tokens[j])):
        waives |= tokens[j].text in WAIVED
        j += 1
    if j < len(tokens) and tokens[j].kind is Kind.VERB and tokens[j - 1].kind is Kind.DET:
        j += 1  # 'on the order of the visits': a verb's noun
    if not waives or (j < len(tokens) and tokens[j].kind in PLACE_KINDS):
        return None  # 'never pause in the kitchen', 'no deadline for the kitchen': about a place
    while tokens[j - 1].kind in {Kind.PREP, Kind.DET}:
        j -= 1  # 'without interruption | for five seconds': the time keeps its preposition
    k = j
    while k < len(tokens) and tokens[k].kind is Kind.FILLER:
        k += 1
    if k < len(tokens) and tokens[k].text in IMPOSED:
        j = k + 1  # 'no particular order | is imposed': the constraint's own verb
    return Span(i, j)


def _kind_in_general(token: Token) -> bool:
    """'goals' in 'no particular assignment of robots to goals': a kind of place in the plural, not one place."""
    return token.kind in {Kind.NOUN, Kind.GENERIC} and token.plural


def _time_at(tokens: Sequence[Token], i: int) -> bool:
    return i + 1 < len(tokens) and tokens[i].kind is Kind.NUM and tokens[i + 1].kind is Kind.UNIT


def _word_for_time(tokens: Sequence[Token], i: int) -> Span | None:
    """'5 s | window' and '5 s | long' (after the time), '[uninterrupted|time] period of | 5 s' (before it);
    a word of continuity next to the time ('an uninterrupted | 3 s', '5 s | unbroken | stay')."""
    after_time = i >= 2 and tokens[i - 1].kind is Kind.UNIT and tokens[i - 2].kind is Kind.NUM
    if tokens[i].text in DURATIONS and after_time:
        return Span(i, i + 1)
    if tokens[i].text in CONTINUITY and (after_time or _time_at(tokens, i + 1)):
        return Span(i, i + 1)
    j = i
    while j < len(tokens) and tokens[j].kind in {Kind.UNKNOWN, Kind.TIME} and tokens[j].text not in DURATIONS:
        j += 1  # 'an uninterrupted span of', 'a time window of'
    if j + 1 < len(tokens) and tokens[j].text in DURATIONS and tokens[j + 1].text == "of" and _time_at(tokens, j + 2):
        return Span(i, j + 2)
    return None


def _strict_order(tokens: Sequence[Token], i: int) -> Span | None:
    """'in | [a|the|that] strict|precisely|fixed... | order|sequence', or without 'in' as a phrase of its
    own between separators ('kitchen -> gym -> bedroom. strict order.')."""
    said_in = tokens[i].kind is Kind.PREP and tokens[i].text == "in"
    if not said_in and not (i == 0 or tokens[i - 1].kind is Kind.SEP):
        return None
    j, strict = i + said_in, False
    while j < len(tokens) and (tokens[j].kind is Kind.DET or tokens[j].text in INTENSIFIERS):
        strict |= tokens[j].text in INTENSIFIERS
        j += 1
    k = j + 1
    while k < len(tokens) and tokens[k].kind is Kind.FILLER:
        k += 1
    ends = k >= len(tokens) or tokens[k].kind is Kind.SEP
    if strict and j < len(tokens) and tokens[j].text in _ORDER_NOUNS and (said_in or ends):
        shown = " ".join(t.text for t in tokens[i:j + 1])
        return Span(i, j + 1, Token(Kind.MARK, shown, "in_order"))
    return None


def _free_choice(tokens: Sequence[Token], i: int) -> Span | None:
    """A phrase from a separator to the next (over one colon: 'which robot: does not matter') with a
    word of :data:`CHOICE_TOPICS` and one of :data:`FREE`, and nothing of :data:`_NOT_A_CHOICE`."""
    if i > 0 and tokens[i - 1].kind is not Kind.SEP:
        return None
    j, topic, free, negated, colons = i, False, False, False, 0
    while j < len(tokens):
        token = tokens[j]
        if token.kind is Kind.SEP:
            if token.text == ":" and topic and not free and colons == 0:
                colons, j = 1, j + 1
                continue
            break
        if token.is_(Kind.MARK, "in_order"):
            return None  # 'in order please': the order is fixed, 'please' is only polite
        said = frozenset(token.text.split())  # a phrase token: 'in whichever order', 'no matter'
        if token.kind in _NOT_A_CHOICE and not said & (FREE | CHOICE_TOPICS | _CHOICE_PRONOUNS) \
                and not _chosen(tokens, j, i) and not _counts_those(tokens, j, i) \
                and not _visits_of_topic(tokens, j, i):
            return None
        topic |= bool(said & CHOICE_TOPICS)
        polite = token.text in _POLITE and not (j > i and tokens[j - 1].text in _WHO_PLEASES)
        free |= (bool(said & FREE) and not polite) or (negated and token.text in IMPOSED)
        negated |= token.negates or bool(said & _NEGATING)
        j += 1
    return Span(i, j) if topic and free and j > i else None


_CHOSEN_AFTER: dict[Kind, frozenset[Kind]] = {
    Kind.VERB: frozenset({Kind.AGENT, Kind.FILLER, Kind.DET, Kind.REL}),
    Kind.NOUN: frozenset({Kind.DET, Kind.UNKNOWN}),
    Kind.GENERIC: frozenset({Kind.DET, Kind.UNKNOWN}),
}
"""A verb or a place word is what is chosen when, over words of these kinds only, it follows a word
of choice: 'which robot | visits', 'who | ends up', 'in which you | visit them', 'which | goal'; a place
word may also follow a chosen verb ('whichever robot takes | a given goal')."""
_NEGATING = frozenset({"no", "not", "never", "without"})


def _is_topic(token: Token) -> bool:
    return bool(frozenset(token.text.split()) & CHOICE_TOPICS)


def _chosen(tokens: Sequence[Token], j: int, start: int) -> bool:
    """Whether token ``j`` of a free-choice remark starting at ``start`` is what the choice is about
    (:data:`_CHOSEN_AFTER`), not a task: 'which robot visits which goal', 'who ends up where'."""
    glue = _CHOSEN_AFTER.get(tokens[j].kind)
    if glue is None:
        return False
    k = j - 1
    while k >= start and tokens[k].kind in glue and not _is_topic(tokens[k]):
        k -= 1
    if k >= start and tokens[k].kind is Kind.VERB and tokens[j].kind is not Kind.VERB:
        return _chosen(tokens, k, start)  # 'whichever robot takes | a given goal': the chosen verb's object
    return k >= start and _is_topic(tokens[k])


def _visits_of_topic(tokens: Sequence[Token], j: int, start: int) -> bool:
    """Whether token ``j`` of a free-choice remark starting at ``start`` is the noun of visits the topic
    is of ('the sequence of [the] visits'), not a task."""
    k = j - 1 - (j - 1 > start and tokens[j - 1].is_(Kind.DET))
    return tokens[j].text in VISIT_NOUNS and k > start and tokens[k].text == "of" and _is_topic(tokens[k - 1])


def _counts_those(tokens: Sequence[Token], j: int, start: int) -> bool:
    """Whether token ``j`` of a free-choice remark starting at ``start`` counts what was said before it:
    a number after 'these', 'those' or 'the', not a time ('the order of the | two'), or the noun right
    after it ('any ordering of these three | visits')."""
    if tokens[j].kind in {Kind.VERB, Kind.GENERIC} and j - 1 > start and tokens[j - 1].kind is Kind.NUM:
        j -= 1
    return tokens[j].kind is Kind.NUM and j > start and tokens[j - 1].text in {"these", "those", "the"} \
        and not _time_at(tokens, j)


_HEADING = frozenset({Kind.UNKNOWN, Kind.DET, Kind.FILLER, Kind.NUM, Kind.PREP, Kind.AND})
"""What a heading may hold: 'your task consists of two parts:', 'three requirements apply:', 'quick one:'."""
_HEADING_VERBS = frozenset({"holds", "hold"})
"""Verbs of the lexicon a heading may end with: 'a single prohibition holds [throughout]:' (not a stay)."""


def _opens_sentence(tokens: Sequence[Token], i: int) -> bool:
    """Whether token ``i`` opens a sentence, or follows only a sentence's opening markers and a comma
    ('Throughout, | a single prohibition holds:')."""
    if i == 0 or tokens[i - 1].ends_sentence:
        return True
    if not tokens[i - 1].is_(Kind.SEP, ","):
        return False
    k = i - 2
    while k >= 0 and tokens[k].kind is Kind.MARK:
        k -= 1
    return k < i - 2 and (k < 0 or tokens[k].ends_sentence)


def _before_colon(tokens: Sequence[Token], j: int) -> bool:
    """Whether only markers for the whole run stand between index ``j`` and a colon ('holds | throughout:')."""
    while j < len(tokens) and tokens[j].is_(Kind.MARK) and tokens[j].value == "always":
        j += 1
    return j < len(tokens) and tokens[j].is_(Kind.SEP, ":")


def _heading(tokens: Sequence[Token], i: int) -> Span | None:
    """A sentence's words before its colon that name no place, time, robot or task and hold a word the
    translator does not know or a count ('Two conditions apply:', 'Lots of stuff here:', 'The mission has
    three parts:'): a heading of what follows.  A counted plural may be what it counts ('two parts');
    'the rooms:' is a topic, and stays.  A marker for the whole run in it ('One firm restriction applies
    from start to finish:') is kept: it is said of what follows."""
    if not _opens_sentence(tokens, i):
        return None
    j, unknown, kept = i, False, None
    while j < len(tokens) and not tokens[j].is_(Kind.SEP, ":"):
        token = tokens[j]
        counted = token.kind is Kind.GENERIC and token.plural and j > i and tokens[j - 1].kind is Kind.NUM
        throughout = token.is_(Kind.MARK) and token.value == "always" and kept is None
        ends = token.kind is Kind.VERB and token.text in _HEADING_VERBS and _before_colon(tokens, j + 1)
        if (token.kind not in _HEADING and not counted and not throughout and not ends) or _time_at(tokens, j):
            return None
        unknown |= token.kind is Kind.UNKNOWN
        kept = token if throughout else kept
        j += 1
    counts = any(tokens[k].kind is Kind.GENERIC and tokens[k].plural and tokens[k - 1].kind is Kind.NUM for k in range(i + 1, j))
    return Span(i, j + 1, kept) if (unknown or counts) and i < j < len(tokens) else None


REMARKS: tuple[Remark, ...] = (
    Remark("a waived constraint", _waived_constraint),
    Remark("a word for the time itself", _word_for_time),
    Remark("a strict order", _strict_order),
    Remark("a free choice", _free_choice),
    Remark("a heading", _heading),
)
"""The phrases :func:`drop_remarks` replaces, tried in this order at each token ('in strict succession:'
is a strict order before it is a heading)."""


def drop_remarks(tokens: Sequence[Token]) -> tuple[list[Token], list[str]]:
    """The tokens with every remark replaced, and the words removed (for the skipped words)."""
    out: list[Token] = []
    removed: list[str] = []
    i = 0
    while i < len(tokens):
        span = next((s for remark in REMARKS if (s := remark.find(tokens, i)) is not None), None)
        if span is None:
            out.append(tokens[i])
            i += 1
            continue
        if span.replacement is not None:
            out.append(span.replacement)
        dropped = [t.text for t in tokens[span.start:span.stop] if t is not span.replacement]
        if span.replacement is None or len(dropped) < span.stop - span.start:
            removed.append(" ".join(dropped))  # all of it, or all but the token it keeps
        i = span.stop
    return out, removed
