"""Tolerant reading: the words the translator skips, and where a word may not be skipped.

Most words the lexicon does not know carry none of what the translator writes into STL (places,
order, negation, durations, deadlines, counts, quantifiers, robots): "kindly", "as usual", "the
entire run", "(order is flexible)".  They are skipped and listed in the result.  A word is *not*
skipped where the meaning depends on it; each such position is one row of :data:`GUARDS`, tested
on its own:

- a word holding a digit ("x3s", "i=1"): a time, a count or a place's number would be lost;
- right after a negation ("not master", "never xyz"): what is negated would change;
- between a number and its unit ("5 whole s"), or after a number ("the four quadrants", "by one member
  of the team"): the time would change, or the number be read as one;
- as the verb of a clause that has no verb the translator knows ("eschew the kitchen", "and
  sing the kitchen"), when the word can be a verb (lemminflect's lemma table, or a word it does not
  know) and the words between the separators around it name a place, a pronoun, a time, a robot or a
  negation: skipping it would make a visit of what may be an avoidance, or drop a task ("picture
  the route in two parts" names none of them, and is skipped);
- next to the word "order" or "sequence" ("order is flexible"), or holding a word about the order
  ("a subsequent visit"; ``words/order_words.txt``): whether the visits are ordered would change;
- next to a time ("with a deadline of 5 s"): whether it is a deadline or a duration would change;
- a word of contrast ("rather than", "instead of"): what is visited and what is not would change;
- a pronoun that quantifies over places ("everything", "nowhere"; ``words/quantifier_pronouns.txt``):
  which places are meant would be lost;
- a verb that orders two events ("follows", "precedes"; ``words/sequence_verbs.txt``): the order
  would be lost;
- a word that may negate ("unvisitable", "nonessential", "pointless", "keep the kitchen off your
  route", "the bedrooms may be skipped", "the avoidance of the kitchen", "a total ban"): a visit could
  become an avoidance;
- where a verb's place should be ("fly to the moon"), or a noun after a determiner in a clause
  that names no place ("each of the ingrediants has to be picked up"): the place would be lost;
- a marker the normaliser wrote for a phrase it could not finish reading ("likewise_for").

Consecutive unknown words are one phrase ("sally forth"): a guard looks at the phrase as a whole.  A
count right before a noun for parts of a task ("two objectives", "three legs"; ``words/task_nouns.txt``)
is part of its phrase: it counts parts of the instruction, not places.

One unknown phrase is read rather than skipped or refused: a verb the lexicon does not know, in a
clause with no verb it knows, right before a preposition of motion and a place ("sashay into the
kitchen", "gallivant to the pink bedroom", "traipse through the gym") moves the robot into that
place: it is read as a visit and listed with the skipped words as ``sashay (read as go to)``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from os.path import commonprefix

from lemminflect import getAllLemmas

from autotamp.translate.offline.lexicon import (
    CONTRAST_WORDS, EXCLUDING_PARTICLES, EXCLUDING_VERBS, NEGATIVE_PREFIXES, ORDER_WORDS, PLACE_KINDS,
    QUANTIFIER_PRONOUNS, SEQUENCE_VERBS, TASK_NOUNS, Kind, Verb,
)
from autotamp.translate.offline.remarks import drop_remarks
from autotamp.translate.offline.restated import listed_places
from autotamp.translate.offline.text import Token

__all__ = ["GUARDS", "MOTION_PREPOSITIONS", "READ_AS_VISIT", "Guard", "Phrase", "Reading", "Refusal", "may_be_verb", "skim"]

_ARTICLES = frozenset({Kind.DET})
_GLUE = frozenset({Kind.DET, Kind.PREP})
_SUBJECT = frozenset({Kind.AGENT, Kind.AGENT_NAME, Kind.PRONOUN, Kind.FILLER, Kind.MARK, Kind.NEG, Kind.DET,
                      Kind.QUANT, Kind.NUM})
"""What may stand before a clause's verb: its subject ('robot 2', 'each of you'), 'please', 'then', 'not'."""
_CONTENT = frozenset({*PLACE_KINDS, Kind.PRONOUN, Kind.NUM, Kind.UNIT, Kind.TIME, Kind.AGENT, Kind.AGENT_NAME,
                      Kind.NEG})
"""What a clause's unknown verb may say something about: a place, a pronoun for one, a time, a robot, a negation."""
_NOUN_PHRASE = frozenset({Kind.DET, Kind.QUANT, Kind.NUM})
"""Right before an unknown word, these make it part of a noun phrase ('the entire run'), not a verb."""


READ_AS_VISIT = "(read as go to)"
"""Follows an unknown verb of motion in the skipped words: it was read, not skipped."""

MOTION_PREPOSITIONS = frozenset({"to", "into", "onto", "unto", "toward", "towards", "through", "inside"})
"""After an unknown verb, these say it moves the robot into the place that follows."""
_BEFORE_MOTION = frozenset({Kind.FILLER, Kind.PREP})
"""May stand between such a verb and its preposition ('yourself', 'your way', 'over')."""

_BOUNDARY_MARKS = frozenset({"then", "finally", "before", "after", "until", "while", "also", "beforehand", "first"})
_BOUNDARIES = frozenset({Kind.SEP, Kind.AND, Kind.OR, Kind.BUT, Kind.REL})


@dataclass(frozen=True)
class Phrase:
    """A run of unknown tokens: ``start`` and ``stop`` index the token list."""

    start: int
    stop: int

    def words(self, tokens: Sequence[Token]) -> str:
        return " ".join(t.text for t in tokens[self.start:self.stop])


@dataclass(frozen=True)
class Guard:
    """A position where an unknown phrase changes the meaning: its test and the question to ask."""

    name: str
    applies: Callable[[Sequence[Token], Phrase], bool]
    question: str
    """Formatted with ``phrase`` (the unknown words) and ``before`` (the word before them)."""


@dataclass(frozen=True)
class Reading:
    """The tokens the translator reads (skipped ones removed) and the skipped words, in order."""

    tokens: tuple[Token, ...]
    skipped: tuple[str, ...]


class Refusal(ValueError):
    """An unknown phrase sits where the meaning depends on it; the message asks about it."""


def _is_boundary(token: Token) -> bool:
    return token.kind in _BOUNDARIES or (token.kind is Kind.MARK and token.value in _BOUNDARY_MARKS)


def _stretch(tokens: Sequence[Token], phrase: Phrase, ends: Callable[[Token], bool]) -> range:
    """The indices around ``phrase`` up to the nearest tokens on either side that ``ends`` holds for."""
    start = phrase.start
    while start > 0 and not ends(tokens[start - 1]):
        start -= 1
    stop = phrase.stop
    while stop < len(tokens) and not ends(tokens[stop]):
        stop += 1
    return range(start, stop)


def _clause(tokens: Sequence[Token], phrase: Phrase) -> range:
    """The indices of the clause around ``phrase``: up to the nearest boundaries on either side."""
    return _stretch(tokens, phrase, _is_boundary)


def _between_separators(tokens: Sequence[Token], phrase: Phrase) -> range:
    """The indices from the separator before ``phrase`` to the one after it ('the places one sleeps or
    washes': one stretch, though 'or' ends a clause)."""
    return _stretch(tokens, phrase, lambda token: token.kind is Kind.SEP)


def _previous(tokens: Sequence[Token], i: int, over: frozenset[Kind]) -> Token | None:
    """The token before index ``i``, passing over tokens of the kinds ``over``."""
    i -= 1
    while i >= 0 and tokens[i].kind in over:
        i -= 1
    return tokens[i] if i >= 0 else None


def _next(tokens: Sequence[Token], i: int, over: frozenset[Kind]) -> int:
    """The index of the first token from ``i`` not of the kinds ``over``."""
    while i < len(tokens) and tokens[i].kind in over:
        i += 1
    return i


def _is_unit(token: Token) -> bool:
    """A time unit, also where the lexer took 'seconds' for the ordinal (after a word, not a number)."""
    return token.kind is Kind.UNIT or (token.kind is Kind.ORD and token.text.startswith("second"))


def _unread(tokens: Sequence[Token], phrase: Phrase) -> bool:
    return any("_" in t.text for t in tokens[phrase.start:phrase.stop])


def _holds_a_number(tokens: Sequence[Token], phrase: Phrase) -> bool:
    return any(ch.isdigit() for t in tokens[phrase.start:phrase.stop] for ch in t.text)


def _after_negation(tokens: Sequence[Token], phrase: Phrase) -> bool:
    before = _previous(tokens, phrase.start, _ARTICLES)
    return before is not None and before.negates


def _inside_duration(tokens: Sequence[Token], phrase: Phrase) -> bool:
    return (phrase.start > 0 and tokens[phrase.start - 1].kind is Kind.NUM
            and phrase.stop < len(tokens) and _is_unit(tokens[phrase.stop]))


def _after_a_number(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """'in the four quadrants': a plural noun counted after 'the' and a number, before no place word;
    without it, the number would be read as something else (a time)."""
    counted = phrase.start > 1 and tokens[phrase.start - 1].kind is Kind.NUM and tokens[phrase.start - 2].kind is Kind.DET
    word = tokens[phrase.start].text
    before_place = phrase.stop < len(tokens) and tokens[phrase.stop].kind in PLACE_KINDS
    return counted and phrase.stop - phrase.start == 1 and word.endswith("s") and not before_place


def _after_by_a_number(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """'reached by one member of the team': 'by' and a number right before the phrase; skipping it would
    leave the number to be read as a deadline ('by 1')."""
    return phrase.start > 1 and tokens[phrase.start - 1].kind is Kind.NUM and tokens[phrase.start - 2].text == "by" \
        and not (phrase.stop < len(tokens) and _is_unit(tokens[phrase.stop]))


def _next_to_time(tokens: Sequence[Token], phrase: Phrase) -> bool:
    after = _next(tokens, phrase.stop, _GLUE)
    before = _previous(tokens, phrase.start, _GLUE)
    return (after + 1 < len(tokens) and tokens[after].kind is Kind.NUM and _is_unit(tokens[after + 1])) \
        or (before is not None and before.kind is Kind.UNIT)


def _contrast(tokens: Sequence[Token], phrase: Phrase) -> bool:
    return any(t.text in CONTRAST_WORDS for t in tokens[phrase.start:phrase.stop])


def _quantifies(tokens: Sequence[Token], phrase: Phrase) -> bool:
    return any(t.text in QUANTIFIER_PRONOUNS for t in tokens[phrase.start:phrase.stop])


def _orders_events(tokens: Sequence[Token], phrase: Phrase) -> bool:
    return any(SEQUENCE_VERBS & set(getAllLemmas(t.text).get("VERB", ())) for t in tokens[phrase.start:phrase.stop])


def _derived_from_excluding(word: str) -> bool:
    """'avoidance', 'exclusion', 'prohibition': a word of six or more letters that shares with a verb of
    exception or avoidance its first five letters or more, all of the verb but its last two."""
    return len(word) >= 6 and any(len(commonprefix((word, verb))) >= max(5, len(verb) - 2) for verb in EXCLUDING_VERBS)


def _negative_word(tokens: Sequence[Token], phrase: Phrase) -> bool:
    moving = phrase.stop < len(tokens) and tokens[phrase.stop].kind is Kind.PREP \
        and tokens[phrase.stop].text in MOTION_PREPOSITIONS
    return any(t.text.startswith(NEGATIVE_PREFIXES) or t.text.endswith("less")
               or (t.text in EXCLUDING_PARTICLES and not moving) or _derived_from_excluding(t.text)
               or EXCLUDING_VERBS & set(getAllLemmas(t.text).get("VERB", ())) for t in tokens[phrase.start:phrase.stop])


def _about_order(tokens: Sequence[Token], phrase: Phrase) -> bool:
    near = range(max(0, phrase.start - 2), min(len(tokens), phrase.stop + 2))
    return any(tokens[i].text in ORDER_WORDS for i in near)


def may_be_verb(word: str) -> bool:
    """Whether ``word`` can be an English verb: lemminflect's lemma table says so, or does not know it."""
    senses = getAllLemmas(word.casefold())
    return not senses or "VERB" in senses


def _verb_position(tokens: Sequence[Token], phrase: Phrase) -> bool:
    alone = phrase.stop >= len(tokens) or tokens[phrase.stop].kind in {Kind.FILLER, Kind.MARK, Kind.SEP}
    if phrase.start > 0 and tokens[phrase.start - 1].kind is Kind.REL and alone \
            and tokens[phrase.start - 1].text.startswith(("whoever", "whichever")) and may_be_verb(tokens[phrase.start].text):
        return True  # 'whoever peeks must reach ...': the verb of the event the rest follows
    clause = _clause(tokens, phrase)
    if any(tokens[i].kind is Kind.VERB for i in clause):
        return False
    if not any(tokens[i].kind in _CONTENT for i in _between_separators(tokens, phrase)):
        return False  # 'picture the route in two parts', 'these are listed for convenience': no task to lose
    if phrase.start > clause.start and tokens[phrase.start - 1].kind in _NOUN_PHRASE:
        return False
    return all(tokens[i].kind in _SUBJECT for i in range(clause.start, phrase.start)) and \
        may_be_verb(tokens[phrase.start].text)


def _place_position(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """'go to the zorb', and 'ingredient 1, then cook;' (a word alone after 'then', where the next stop is said)."""
    clause = _clause(tokens, phrase)
    before = _previous(tokens, phrase.start, _GLUE)
    if phrase.start > 0 and tokens[phrase.start - 1].is_(Kind.MARK, "then") \
            and (phrase.stop >= len(tokens) or tokens[phrase.stop].kind is Kind.SEP):
        return True
    return before is not None and before.kind is Kind.VERB and phrase.start > clause.start and \
        not any(tokens[i].kind in PLACE_KINDS for i in clause)


def _modifies_a_place(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """'the zorblax room', 'the excersize room': one word that is not English (lemminflect does not know
    it) between a determiner and a general word for a place names which place it is; without it, 'the
    room' would be some other room."""
    return phrase.stop - phrase.start == 1 and phrase.start > 0 and tokens[phrase.start - 1].kind is Kind.DET \
        and phrase.stop < len(tokens) and tokens[phrase.stop].kind is Kind.GENERIC and not tokens[phrase.stop].plural \
        and not getAllLemmas(tokens[phrase.start].text)  # 'a given station', 'the sunny room' only describe it


def _determined_place_position(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """'each of the ingrediants has to be picked up', 'each ing collected', 'and then to the bdx': one
    unknown word after a determiner, as the subject of a verb (or of a modal: 'has to be') or after 'to
    the', in a clause that names no place: where the place should be."""
    clause = _clause(tokens, phrase)
    if phrase.stop - phrase.start != 1 or " " in tokens[phrase.start].text or phrase.start == clause.start \
            or tokens[phrase.start - 1].kind not in {Kind.DET, Kind.PAIR, Kind.QUANT} \
            or any(tokens[i].kind in PLACE_KINDS for i in clause):
        return False
    after = tokens[phrase.stop] if phrase.stop < len(tokens) else None
    unknown_word = not getAllLemmas(tokens[phrase.start].text)  # 'each ing collected', not 'each such visit'
    subject = after is not None and (after.kind is Kind.FILLER or (after.kind is Kind.VERB and unknown_word)) \
        and any(tokens[i].kind is Kind.VERB for i in clause if i >= phrase.stop) \
        and not any(tokens[i].kind is Kind.VERB for i in clause if i < phrase.start)  # 'the X | has to be picked up', 'each X collected'
    moved_to = phrase.start >= 2 and tokens[phrase.start - 2].kind is Kind.PREP \
        and tokens[phrase.start - 2].text in MOTION_PREPOSITIONS \
        and (after is None or after.kind in {Kind.VERB, Kind.SEP, Kind.FILLER, Kind.AND, Kind.OR, Kind.MARK})  # 'to the bdx.'
    return subject or moved_to


def _restricts_a_quantified_kind(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """'all of the common areas', 'every upstairs room', 'the upstairs rooms': a word between a
    quantifier (and its determiner) and a general word for places, or right before a plural one, says
    which of them; without it, every room."""
    before = _previous(tokens, phrase.start, _ARTICLES)
    head = phrase.stop
    if not (head < len(tokens) and tokens[head].kind is Kind.GENERIC):
        return False
    quantified = before is not None and (before.is_(Kind.QUANT, "all") or before.is_(Kind.MARK, "every"))
    if not (quantified or tokens[head].plural):
        return False
    start = _next(tokens, head + 2, frozenset({Kind.UNKNOWN}))  # 'the two eating-related rooms, namely A or B'
    announces = head + 1 < len(tokens) and tokens[head + 1].kind is Kind.SEP and listed_places(tokens, start) >= 2
    return not announces  # 'all of the common areas: A, B and C' names them (:mod:`~.restated`)


GUARDS: tuple[Guard, ...] = (
    Guard("left unread by normalisation", _unread,
          "could not understand '{phrase}'; say it in full"),
    Guard("holding a number", _holds_a_number,
          "could not understand '{phrase}', which holds a number; write a time as 'for N s' or 'within N s' "
          "and a place by its name"),
    Guard("after a negation", _after_negation,
          "could not understand '{phrase}' after '{before}'; say what is ruled out with words for places"),
    Guard("inside a duration", _inside_duration,
          "could not understand '{phrase}' between '{before}' and its time unit; write the time as a number of seconds"),
    Guard("after a number", _after_a_number,
          "could not understand '{phrase}' after '{before}'; say what the number counts with words for places or times"),
    Guard("after 'by' and a number", _after_by_a_number,
          "could not understand '{phrase}' after '{before}'; say who does it ('by some robot') or the time ('by 5 s')"),
    Guard("next to a time", _next_to_time,
          "could not understand '{phrase}' next to a time; say 'within N s' for a deadline or 'for N s' for a stay"),
    Guard("a contrast", _contrast,
          "could not understand '{phrase}'; say which places to visit and which to avoid"),
    Guard("a pronoun of places", _quantifies,
          "could not understand '{phrase}'; name the places, or say 'every room' or 'every room except ...'"),
    Guard("a verb of order", _orders_events,
          "could not tell what '{phrase}' puts in order; say 'X, then Y' or 'Y after X'"),
    Guard("a negative word", _negative_word,
          "could not understand '{phrase}', which may negate what it is about; say 'avoid' or 'never enter' with the place"),
    Guard("about the order", _about_order,
          "could not tell what '{phrase}' says about the order; say 'in this order' or 'in any order'"),
    Guard("as the verb of a clause", _verb_position,
          "could not understand '{phrase}': what should the robot do (visit, stay in or avoid a place)?"),
    Guard("where the place should be", _place_position,
          "could not understand '{phrase}' after '{before}': which place is it? (use the scene's rooms and regions)"),
    Guard("a noun where the place should be", _determined_place_position,
          "could not understand '{phrase}' after '{before}': which place is it? (use the scene's rooms and regions)"),
    Guard("restricting a quantified kind", _restricts_a_quantified_kind,
          "could not understand '{phrase}', which says which of them: name the places, or say 'every room'"),
    Guard("naming a place", _modifies_a_place,
          "could not understand '{phrase}', which says which place: which one is it? (use the scene's rooms and regions)"),
)
"""Where an unknown phrase may not be skipped, in the order they are tried."""


def _phrases(tokens: Sequence[Token]) -> list[Phrase]:
    runs: list[Phrase] = []
    for i, token in enumerate(tokens):
        if token.kind is not Kind.UNKNOWN:
            continue
        if runs and runs[-1].stop == i:
            runs[-1] = Phrase(runs[-1].start, i + 1)
        else:
            runs.append(Phrase(i, i + 1))
    return runs


def _moves_to_a_place(tokens: Sequence[Token], phrase: Phrase) -> bool:
    """Whether ``phrase`` is a clause's verb followed by a preposition of motion and a place."""
    if not _verb_position(tokens, phrase):
        return False
    i = phrase.stop
    while i < len(tokens) and tokens[i].kind in _BEFORE_MOTION and tokens[i].text not in MOTION_PREPOSITIONS:
        i += 1
    if i >= len(tokens) or not (tokens[i].kind is Kind.PREP and tokens[i].text in MOTION_PREPOSITIONS):
        return False
    place = _next(tokens, i + 1, _GLUE)
    return place < len(tokens) and tokens[place].kind in PLACE_KINDS


def _read_as_motion(tokens: Sequence[Token], phrases: list[Phrase]) -> tuple[list[Token], list[Phrase], list[str]]:
    """The tokens with each unknown verb of motion made a visit, the phrases left, and what was read."""
    moving = {phrase.start: phrase for phrase in phrases if _moves_to_a_place(tokens, phrase)}
    if not moving:
        return list(tokens), phrases, []
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        if (phrase := moving.get(i)) is not None:
            out.append(Token(Kind.VERB, phrase.words(tokens), Verb("visit")))
            i = phrase.stop
        else:
            out.append(tokens[i])
            i += 1
    return out, _phrases(out), [f"{phrase.words(tokens)} {READ_AS_VISIT}" for phrase in moving.values()]


def _with_counts(tokens: Sequence[Token], phrases: list[Phrase]) -> list[Phrase]:
    """The phrases, each that starts with a noun for parts of a task taking the count (and its
    determiner) right before it: 'the two sequences', 'three legs'."""
    out = []
    for phrase in phrases:
        start = phrase.start
        if tokens[start].text in TASK_NOUNS and start > 0 and tokens[start - 1].kind is Kind.NUM:
            start -= 1 + (start > 1 and tokens[start - 2].kind is Kind.DET)
        out.append(Phrase(start, phrase.stop))
    return out


def skim(tokens: Sequence[Token]) -> Reading:
    """The tokens without their remarks (:mod:`~.remarks`) and unknown phrases, or a :class:`Refusal`
    for the first guarded one."""
    tokens, remarks = drop_remarks(tokens)
    tokens, phrases, read = _read_as_motion(tokens, _phrases(tokens))
    phrases = _with_counts(tokens, phrases)
    for phrase in phrases:
        for guard in GUARDS:
            if guard.applies(tokens, phrase):
                before = tokens[phrase.start - 1].text if phrase.start > 0 else ""
                raise Refusal(guard.question.format(phrase=phrase.words(tokens), before=before))
    dropped = {i for phrase in phrases for i in range(phrase.start, phrase.stop)}
    kept = tuple(t for i, t in enumerate(tokens) if i not in dropped)
    return Reading(kept, (*remarks, *read, *(p.words(tokens) for p in phrases)))
