"""Splitting: an instruction's tokens cut into clause-sized pieces (:func:`split`).

:func:`split` first rewrites a few sentence shapes into plain ones (:data:`TOKEN_REWRITES`: fronted and
closing exceptions, "but no X and no Y", "the observing rover", "go to A or go to B", ...; then per
sentence possessives and topics), then reads the tokens left to
right: at each token the first rule of :data:`SPLIT_RULES` that reads its kind and whose ``when``
holds applies, and a token no rule reads joins the piece being read.  A rule sees the
:class:`SplitState` (the pieces cut so far and the piece being read) and the tokens; it may cut the
piece, set its link ('then', 'after', ...) or tails, drop the token, or read the tokens after it
with it (``skip``).

To read a new phrasing, add a rule: the kinds of token it ``reads``, a ``when`` whose one-line
docstring gives its example phrase, an ``apply`` (often a shared one: :func:`_keep`, :func:`_drop`,
:func:`_cut`), a row of :data:`SPLIT_RULES` where it must be tried (its docstring says where order
matters), and a row of ``tests/translate/test_offline_splitting.py``.

:mod:`~.clauses` reads each piece; it shares this module's token helpers (``_is``, ``_mark``, ...).
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from autotamp.translate.offline.lexicon import PLACE_KINDS, Kind, Verb
from autotamp.translate.offline.phrases import starts_noun_phrase
from autotamp.translate.offline.text import LIST_COMMA, POSSESSIVE, THEN, Token, is_base_form

__all__ = ["LINKS", "SPLIT_RULES", "TOKEN_REWRITES", "ClauseError", "Piece", "SplitRule", "SplitState", "split"]

LINKS = {"then", "finally", "first", "before", "after", "until", "while", "without", "beforehand"}
"""Markers that link a clause to its neighbours.  Relative clauses ('each robot that gathers an
ingredient', 'whoever gathers one') get the link ``given``: an event the next clause follows."""

_TRAILING = {"then", "finally", "first", "beforehand"}
_TIME_AFTER_MARK = {Kind.NUM, Kind.TIME}
_STARTS_CLAUSE = {Kind.VERB, Kind.NEG, Kind.AGENT, Kind.AGENT_NAME, Kind.REL}
_PLACE_WORDS = PLACE_KINDS | {Kind.PAIR}
"""Words that name (or stand for) a place: what 'X requires Y' needs before it."""


class ClauseError(ValueError):
    """A clause the translator cannot read; the message names its words."""


@dataclass
class Piece:
    """A clause-sized run of tokens, as :func:`split` cuts it."""

    tokens: list[Token]
    sentence: int
    link: str | None
    tails: set[str] = field(default_factory=set)
    comma_after: bool = False
    """Whether a comma (not 'and') ends it: 'Before going to the bedroom, go ...'."""
    shown: list[str] = field(default_factory=list)
    """Its words as written, connectives included (for the provenance)."""
    runs_on: bool = False
    """Whether the next clause starts right after it at its own verb ('before going there you must ...')."""

    @property
    def has_verb(self) -> bool:
        return any(t.kind is Kind.VERB for t in self.tokens)

    def followed_by(self, other: Piece, shown_glue: Sequence[str] = ()) -> Piece:
        """One piece of this one then ``other`` (``shown_glue`` between their words): its connective is
        this one's, else ``other``'s; what ends it (a comma, a run-on) is ``other``'s."""
        return Piece(
            tokens=[*self.tokens, *other.tokens],
            sentence=self.sentence,
            link=self.link or other.link,
            tails=self.tails | other.tails,
            comma_after=other.comma_after,
            shown=[*self.shown, *shown_glue, *other.shown],
            runs_on=other.runs_on,
        )


# -- the splitter: its state, its rules and their table -----------------------------------------


@dataclass
class SplitState:
    """What :func:`split` has read so far: the pieces cut, and the piece being read.

    The piece being read is ``current`` (its tokens), ``shown``, ``tails`` and ``link``: what
    :meth:`flush` makes a :class:`Piece` of.
    """

    pieces: list[Piece] = field(default_factory=list)
    current: list[Token] = field(default_factory=list)
    shown: list[str] = field(default_factory=list)
    tails: set[str] = field(default_factory=set)
    link: str | None = None
    sentence: int = 0
    """How many sentences ('.' or ';') have ended before the current piece."""
    skip: int = 0
    """How many of the next tokens a rule has already read with its own."""

    def flush(self, comma: bool = False, runs_on: bool = False) -> None:
        """End the piece being read (if it has tokens) and start an empty one."""
        if self.current:
            self.pieces.append(Piece(self.current, self.sentence, self.link, self.tails, comma, self.shown, runs_on))
            self.current, self.shown, self.tails, self.link = [], [], set(), None

    @property
    def in_sentence(self) -> bool:
        """Whether a piece of the current sentence has been cut already."""
        return bool(self.pieces) and self.pieces[-1].sentence == self.sentence


When = Callable[[SplitState, list[Token], int], bool]
"""Whether a rule reads token ``i`` of the tokens, given what has been read before it."""
Apply = Callable[[SplitState, list[Token], int], None]
"""What a rule does with token ``i``: changes the state (and may raise :class:`ClauseError`)."""


@dataclass(frozen=True, slots=True)
class SplitRule:
    """One case of :func:`split`: at a token of a kind it ``reads`` where ``when`` holds, ``apply`` reads it."""

    name: str
    reads: frozenset[Kind]
    """The kinds of token it reads: it is tried only at those."""
    when: When
    apply: Apply

    @property
    def doc(self) -> str:
        """What the rule reads, with its example phrase: the docstring of ``when``."""
        return inspect.getdoc(self.when) or ""


def _keep(state: SplitState, tokens: list[Token], i: int) -> None:
    """The token joins the piece, unshown (a comma inside a phrase)."""
    state.current.append(tokens[i])


def _keep_shown(state: SplitState, tokens: list[Token], i: int) -> None:
    """The token joins the piece, and is shown."""
    state.current.append(tokens[i])
    state.shown.append(tokens[i].text)


def _drop(state: SplitState, tokens: list[Token], i: int) -> None:
    """The token is read as nothing."""


def _show(state: SplitState, tokens: list[Token], i: int) -> None:
    """The token is shown with the piece but adds no token to it."""
    state.shown.append(tokens[i].text)


def _read_word(state: SplitState, tokens: list[Token], i: int) -> None:
    """A token no rule reads joins the piece (shown, unless it is a separator or opens the piece with 'and')."""
    token = tokens[i]
    state.current.append(token)
    if token.kind is not Kind.SEP and (state.shown or token.kind not in {Kind.AND, Kind.OR, Kind.BUT}):
        state.shown.append(token.text)


def _open_only_after(state: SplitState) -> None:
    """Cut, and start a piece that holds only after the next: 'X, but not before Y' is 'X only after Y'."""
    state.flush()
    state.link = "after"
    state.current.append(Token(Kind.MARK, "only", "only"))


def _consumed(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'then Y (not before!)': a token a rule before has read with its own (the 'before')."""
    return state.skip > 0


def _skip(state: SplitState, tokens: list[Token], i: int) -> None:
    """A token an earlier rule has read with its own: nothing more to do."""
    state.skip -= 1


def _closing_not_before(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'then the living room (not before!)': a bare 'not before' after a clause."""
    return _not_before_tail(tokens, i) and bool(state.current or state.pieces)


def _mark_not_before(state: SplitState, tokens: list[Token], i: int) -> None:
    """The clause it closes (the piece being read, or else the last one) holds only after the one before."""
    tails, shown = (state.tails, state.shown) if state.current else (state.pieces[-1].tails, state.pieces[-1].shown)
    tails.add("not_before")
    shown.append("not before")
    state.skip = 1


def _comma_before_exclusion(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'the room closest to red, other than red': the comma stays inside the phrase."""
    return tokens[i].value == "," and _exclusion_follows(state.current, tokens, i)


def _comma_after_negation(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'Never, at any point, enter ...': the negation goes with what follows."""
    current = state.current
    return tokens[i].value == "," and bool(current) and any(t.kind is Kind.NEG for t in current) and all(
        t.kind in {Kind.NEG, Kind.FILLER} or _mark(t) in {"always", "for_good", "also"} for t in current)


def _comma_after_deadline(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'..., and after observing, within 2 s, that rover ...': the deadline goes with what follows."""
    current = state.current
    return tokens[i].value == "," and bool(current) and any(_mark(t) == "within" for t in current) and all(
        t.kind in {Kind.FILLER, Kind.NUM, Kind.UNIT, Kind.AND} or _mark(t) == "within" for t in current) \
        and bool(state.pieces) and not _ends_clause(tokens, i + 1)


def _comma_after_at_end(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'When everything is done, be in the kitchen', 'ensure that, at the end, ...': it goes with what follows."""
    current = state.current
    return tokens[i].value == "," and bool(current) and any(_mark(t) == "at_end" for t in current) and all(
        t.kind is Kind.FILLER or _mark(t) == "at_end" for t in current) and not _ends_clause(tokens, i + 1)


def _closing_step_here(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'first A, then B, and finish up in C' / '..., at the end to C': C is the last stop."""
    token = tokens[i]
    return (_closing_at_end(tokens, i) or (token.kind is Kind.VERB and token.value.action == "end"
                                           and _closing_step(tokens, i))) \
        and _in_sequence(state.pieces, state.sentence) and all(t.kind in {Kind.AND, Kind.FILLER} for t in state.current)


def _start_last_stop(state: SplitState, tokens: list[Token], i: int) -> None:
    state.current = []
    state.link = "finally"
    state.shown.append(tokens[i].text)


def _at_end_after_stop(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'first A, after that B, and C at the end': C is the last stop."""
    return _mark(tokens[i]) == "at_end" and _ends_clause(tokens, i + 1) and _in_sequence(state.pieces, state.sentence) \
        and _only_noun_phrase([t for t in state.current if t.kind not in {Kind.AND, Kind.FILLER}])


def _link_finally(state: SplitState, tokens: list[Token], i: int) -> None:
    state.link = "finally"
    state.shown.append(tokens[i].text)


def _having(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'having observed, ...': once it has observed."""
    return tokens[i].text == "having" and not state.current and _is(tokens, i + 1, Kind.VERB)


def _link_after(state: SplitState, tokens: list[Token], i: int) -> None:
    state.link = state.link or "after"
    state.shown.append(tokens[i].text)


def _aside_in_list(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'the kitchen or, if you prefer, the dining room': the list goes on, without the aside."""
    current = state.current
    return tokens[i].value == "," and bool(current) and next(
        (t for t in reversed(current) if t.kind is not Kind.FILLER), current[-1]).kind in {Kind.OR, Kind.AND} \
        and _aside_then_noun(tokens, i + 1)


def _skip_aside(state: SplitState, tokens: list[Token], i: int) -> None:
    """Skip the aside's fillers and the comma after them."""
    while _is(tokens, i + 1 + state.skip, Kind.FILLER) or (
            state.skip and tokens[i + state.skip].kind is Kind.FILLER
            and _is(tokens, i + 1 + state.skip, Kind.SEP) and tokens[i + 1 + state.skip].value == ","):
        state.skip += 1


_APPOSITION = frozenset({Kind.DET, Kind.COLOUR, Kind.COMPARE, Kind.NOUN, Kind.GENERIC, Kind.PREP, Kind.FILLER, Kind.COLOURWORD})
"""What an apposition may hold: 'key 2, the yellow square in the lower-left quadrant,'."""


def _apposition_after_name(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'collect key 2, the yellow square in the lower-left quadrant, before ...': it describes key 2."""
    # a 'the ...' phrase between commas right after a place named by name or number stays in its piece,
    # for the noun-phrase reader to check that it is the same place
    current, end = state.current, _next_sep(tokens, i + 1)
    named = bool(current) and (current[-1].kind is Kind.NAME or (
        current[-1].kind is Kind.NUM and len(current) > 1 and current[-2].kind is Kind.NOUN))
    return tokens[i].value == "," and named and i + 1 < len(tokens) and tokens[i + 1].is_(Kind.DET) \
        and tokens[i + 1].text == "the" and end < len(tokens) and tokens[end].value == "," \
        and all(t.kind in _APPOSITION for t in tokens[i + 1:end]) \
        and any(t.kind in {Kind.NOUN, Kind.GENERIC} for t in tokens[i + 1:end])


def _comma_in_name_list(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'o1, o2, o3 and o4 must each be observed': one list, not three clauses."""
    return tokens[i].value == "," and bool(state.current) and _list_item_ends(state.current) \
        and _list_continues(tokens, i + 1)


def _colon_after_heading(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'Charging: every rover at least every 4 s': the verb of the verbless clause after it."""
    return tokens[i].value == ":" and bool(state.current) \
        and [t.kind for t in state.current if t.kind is not Kind.FILLER] == [Kind.VERB] \
        and not any(t.kind is Kind.VERB for t in tokens[i + 1:_next_sep(tokens, i + 1)])


def _separator(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'Go to the kitchen, then the bedroom. Avoid the gym': a separator ends the piece."""
    return True


def _cut_at_separator(state: SplitState, tokens: list[Token], i: int) -> None:
    """Cut (after a comma unless 'and' / 'or' / 'but' follows); '.' and ';' also end the sentence."""
    token = tokens[i]
    state.flush(comma=token.value == "," and not _is(tokens, i + 1, Kind.AND, Kind.OR, Kind.BUT))
    state.sentence += token.value in {".", ";"}


def _until_then(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'stay out of the kitchen until then': until the visit said before."""
    return _mark(tokens[i]) == "until" and _is(tokens, i + 1, Kind.MARK) and tokens[i + 1].text == "then" \
        and bool(state.current) and _ends_clause(tokens, i + 2) \
        and not all(t.kind in {Kind.AND, Kind.BUT} for t in state.current)


def _leading_until_then(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'go to the gym; until then the living room is off limits': until the visit said before."""
    return _mark(tokens[i]) == "until" and _is(tokens, i + 1, Kind.MARK) and tokens[i + 1].text == "then" \
        and bool(state.pieces) and all(t.kind in {Kind.AND, Kind.BUT, Kind.FILLER} for t in state.current) \
        and not _is(tokens, i + 2, Kind.SEP) and _is(tokens, i + 2, Kind.DET, Kind.NOUN, Kind.NAME, Kind.NEG, Kind.VERB)


def _mark_until_then(state: SplitState, tokens: list[Token], i: int) -> None:
    state.tails.add("until_then")
    state.shown.append(f"{tokens[i].text} then")
    state.skip = 1


def _leading_ordinal_step(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'..., second the bedroom': the next stop."""
    token = tokens[i]
    return (_leading_ordinal(tokens, i) or (_is(tokens, i, Kind.ORD) and int(str(token.value)) > 1 and _is(
        tokens, i + 1, Kind.NOUN, Kind.GENERIC) and _first_place_before(state.pieces, state.sentence))) \
        and all(t.kind in {Kind.AND, Kind.BUT, Kind.FILLER} for t in state.current) and state.in_sentence


def _start_next_step(state: SplitState, tokens: list[Token], i: int) -> None:
    token = tokens[i]
    state.current = []
    state.link = "then"
    state.tails.update({"then", f"ord:{token.value}"})
    state.shown.append(token.text)


def _trailing_ordinal(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'the exercise room first, the living room second': an ordinal after a place ends its clause."""
    return _ordinal_tail(state.current, tokens, i)


def _end_step(state: SplitState, tokens: list[Token], i: int) -> None:
    token = tokens[i]
    state.tails.update({"then", f"ord:{token.value}"})
    state.shown.append(token.text)
    state.flush()


def _negation_after_verbless(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'then bedroom dont go living room': a verbless clause ends before its neighbour's negation."""
    current = state.current
    return bool(current) and current[-1].kind in {Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.NUM} \
        and _is(tokens, i + 1, Kind.VERB) and is_base_form(tokens[i + 1].text.split()[0]) \
        and not any(t.kind is Kind.VERB for t in current[1:]) and not any(t.kind is Kind.NEG for t in current)


def _cut_before(state: SplitState, tokens: list[Token], i: int) -> None:
    """Cut, and start the next piece with the token."""
    state.flush()
    state.current.append(tokens[i])
    state.shown.append(tokens[i].text)


def _requires(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'each door requires its key (first)': the door only after its key (a place must come before it)."""
    return _mark(tokens[i]) == "requires" and any(t.kind in _PLACE_WORDS for t in state.current)


def _only_after_shown(state: SplitState, tokens: list[Token], i: int) -> None:
    _open_only_after(state)
    state.shown.append(tokens[i].text)


def _opening_not_before(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'go to X, but not before you have visited Y': X only after Y."""
    return _not_before_clause(tokens, i) and bool(state.current or state.pieces)


def _only_after_skip(state: SplitState, tokens: list[Token], i: int) -> None:
    _open_only_after(state)
    state.skip = 1


def _robot_arrow(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'r1 -> ingredient 1': the robot goes to it."""
    current = state.current
    return _mark(tokens[i]) == "then" and tokens[i].text == "then" and bool(current) and all(
        t.kind in {Kind.AGENT, Kind.AGENT_NAME, Kind.NUM, Kind.DET, Kind.QUANT, Kind.ORD} for t in current) \
        and any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} for t in current)


def _they_then(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'..., they then return': the subject stays with its verb."""
    current = state.current
    return _mark(tokens[i]) == "then" and bool(current) and any(t.is_(Kind.PRONOUN, "they") for t in current) and all(
        t.kind in {Kind.AND, Kind.BUT, Kind.QUANT, Kind.FILLER} or t.is_(Kind.PRONOUN, "they") for t in current)


def _link_then(state: SplitState, tokens: list[Token], i: int) -> None:
    state.link = state.link or "then"
    state.shown.append(tokens[i].text)


def _after_as_afterwards(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'..., after go to the bedroom': afterwards."""
    only = tokens[i].text == "after"  # 'and only after go to ...' (not 'but only once you have been')
    return _mark(tokens[i]) == "after" and all(t.kind in _SUBJECT_ONLY or (only and _mark(t) == "only") for t in state.current) \
        and state.in_sentence and _afterwards(tokens, i)


_SUBJECT_ONLY = frozenset({Kind.AND, Kind.BUT, Kind.DET, Kind.AGENT, Kind.AGENT_NAME, Kind.QUANT})
"""Before a non-native 'after' meaning 'afterwards': nothing, or the subject ('and this robot after must go')."""


def _start_then(state: SplitState, tokens: list[Token], i: int) -> None:
    state.current = []
    state.link = "then"
    state.shown.append(tokens[i].text)


def _without_exclusion(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'the room closest to red without being red': 'without' stays inside the phrase."""
    return _mark(tokens[i]) == "without" and _exclusion_follows(state.current, tokens, i)


def _links(tokens: list[Token], i: int) -> bool:
    """A marker in :data:`LINKS` that links clauses: not a time ('before 20 s') nor a place's ordinal ('first
    the kitchen')."""
    mark = _mark(tokens[i])
    return mark in LINKS and not (mark in {"before", "after"} and _is_time_link(tokens, i)) and not (
        mark in {"first", "finally"} and tokens[i].text in _ORDINAL_MARKS
        and _is(tokens, i + 1, Kind.NOUN, Kind.GENERIC, Kind.AGENT, Kind.COLOUR, Kind.NUM))


_ORDINAL_MARKS = frozenset({"first", "last"})
"""Marks that may be a place's ordinal ('first room', 'last key'); 'lastly', 'finally' never are."""


def _first_after_verb(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'go first to the kitchen', 'take you first to ...': this clause comes first."""
    current = state.current
    return _links(tokens, i) and _mark(tokens[i]) in {"first", "finally"} and bool(current) \
        and current[-1].kind is Kind.VERB \
        and _is(tokens, i + 1, Kind.PREP, Kind.DET, Kind.NOUN, Kind.NAME, Kind.COLOUR, Kind.QUANT)


def _mark_tail(state: SplitState, tokens: list[Token], i: int) -> None:
    state.tails.add(str(_mark(tokens[i])))
    state.shown.append(tokens[i].text)


_ON_THE_WAY_MARKS = frozenset({"on the way", "along the way", "en route", "on your way", "on its way"})
"""'no living room on the way': at the end of an avoidance, its own words (not a 'while' for the clause
after it); the assembler reads them when the place is visited later (``assemble._ON_THE_WAY_WORDS``)."""


def _on_the_way(state: SplitState, tokens: list[Token], i: int) -> bool:
    return tokens[i].text in _ON_THE_WAY_MARKS and any(t.kind is Kind.NEG or _avoids(t) for t in state.current)


def _avoids(token: Token) -> bool:
    return isinstance(token.value, Verb) and token.value.action == "avoid"


def _trailing_link(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'the bedroom after', 'the kitchen first', 'no gym on the way': a link that ends its clause."""
    # 'and then,' opens the next one: 'go to the kitchen and then, whenever you like, to the bedroom'
    # 'after' there is 'afterwards'; 'on the way' after an avoidance stays with it (no 'while' for the next)
    mark = _mark(tokens[i])
    return _links(tokens, i) and (mark in _TRAILING or mark in {"after", "before"} or _on_the_way(state, tokens, i)) \
        and not (tokens[i].text.startswith("and ") and _is(tokens, i + 1, Kind.SEP) and tokens[i + 1].value == ",") \
        and _ends_clause(tokens, i + 1) \
        and bool(state.current) and not all(t.kind in {Kind.AND, Kind.BUT, Kind.FILLER} or _mark(t) == "only"
                                            for t in state.current)  # 'and only after that, travel to B'


def _mark_trailing(state: SplitState, tokens: list[Token], i: int) -> None:
    mark = str(_mark(tokens[i]))
    if not _on_the_way(state, tokens, i):
        state.tails.add({"after": "then", "before": "beforehand"}.get(mark, mark))
    if mark in {"first", "finally"}:
        state.tails.add("ord:1" if mark == "first" else "ord:99")
    state.shown.append(tokens[i].text)


def _first_before_then(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'(the kitchen or the gym) first, then the bedroom': a 'first' cut off before a 'then' ends the clause before it."""
    j = i + 1
    while _is(tokens, j, Kind.SEP) and tokens[j].text == ",":
        j += 1
    return _mark(tokens[i]) == "first" and not state.current and bool(state.pieces) \
        and j < len(tokens) and _mark(tokens[j]) == "then"


def _mark_previous_first(state: SplitState, tokens: list[Token], i: int) -> None:
    state.pieces[-1].tails |= {"first", "ord:1"}
    state.pieces[-1].shown.append(tokens[i].text)


def _lone_permanence(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'every goal occupied, any robot, permanently': a 'for good' alone between cuts is the clause's before it."""
    return _mark(tokens[i]) == "for_good" and not state.current and bool(state.pieces) \
        and (i + 1 >= len(tokens) or tokens[i + 1].kind is Kind.SEP)


def _give_to_previous(state: SplitState, tokens: list[Token], i: int) -> None:
    piece = next((p for p in reversed(state.pieces) if any(t.kind is Kind.VERB for t in p.tokens)), state.pieces[-1])
    piece.tokens.append(tokens[i])
    piece.shown.append(tokens[i].text)


def _link_in_link_clause(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'only after you have first visited ...': still the 'after' clause."""
    return _links(tokens, i) and state.link in {"after", "before", "until"} \
        and _mark(tokens[i]) in {"first", "then"} and all(
            t.kind in {Kind.FILLER, Kind.AND, Kind.BUT} or _mark(t) == "only" for t in state.current)


def _link_after_its_words(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'but only after ...': the words before it go with it."""
    return _links(tokens, i) and _mark(tokens[i]) in {"after", "before", "until"} and bool(state.current) and all(
        t.kind in {Kind.FILLER, Kind.AND, Kind.BUT} or _mark(t) == "only" for t in state.current)


_SUBJECT_WORDS = frozenset({Kind.AGENT, Kind.AGENT_NAME, Kind.DET, Kind.QUANT, Kind.FILLER, Kind.AND, Kind.BUT})


def _link_after_its_subject(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'it should first visit the kitchen', 'the robot must then go': the subject goes with its verb."""
    current = state.current
    subject = any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} or (t.kind is Kind.PRONOUN and t.text in {"it", "they"})
                  for t in current)
    j = i + 1
    while _is(tokens, j, Kind.FILLER):
        j += 1
    return _links(tokens, i) and _mark(tokens[i]) in {"first", "then", "finally"} and state.link is None \
        and subject and all(t.kind in _SUBJECT_WORDS or t.kind is Kind.PRONOUN for t in current) and _is(tokens, j, Kind.VERB)


def _link_after_a_passive_subject(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'the living room should then be entered': a place and a modal before 'then', and its passive verb."""
    current = state.current
    j = i + 1
    while _is(tokens, j, Kind.FILLER):
        j += 1
    return _links(tokens, i) and _mark(tokens[i]) in {"then", "finally"} and state.link is None and len(current) >= 2 \
        and current[-1].kind is Kind.FILLER and any(t.kind in PLACE_KINDS for t in current) \
        and all(t.kind in _SUBJECT_WORDS or t.kind in _ONE_NP for t in current) \
        and _is(tokens, j, Kind.VERB) and j > i + 1 and _passive_verb(" ".join(t.text for t in tokens[i + 1:j + 1]))


def _set_link(state: SplitState, tokens: list[Token], i: int) -> None:
    state.link = _mark(tokens[i])
    state.shown.append(tokens[i].text)


def _link(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'A, then B', 'A and only then B', 'at most 2 s later, reach B': a link starts the next clause."""
    return _links(tokens, i)


def _cut_at_link(state: SplitState, tokens: list[Token], i: int) -> None:
    """Cut; the next piece has the link ('only then': not before the piece cut); times before 'later' go with it."""
    token, mark, current = tokens[i], str(_mark(tokens[i])), state.current
    if mark == "then" and token.text in _LATER and current and current[-1].kind is Kind.UNIT:
        _refuse_exact_delay(current, token)
        state.tails.add("then")  # 'at most 2 s later, reach ...': the times go with what follows
    only = mark == "then" and (token.text == "only then" or (bool(current) and _mark(current[-1]) == "only"))
    if only and current and _mark(current[-1]) == "only":
        current.pop()
    state.flush()
    state.link = mark if state.link is None or mark in {"until", "before", "after", "without"} else state.link
    if only and state.pieces:
        state.tails.add("not_before")  # 'A, and only then B': not B before A
    state.shown.append(token.text)


def _refuse_exact_delay(current: list[Token], later: Token) -> None:
    """'2 s later' without 'within' or 'at most': a :class:`ClauseError` (STL cannot say an exact delay)."""
    if not any(_mark(t) in {"within", "max"} for t in current):
        delay = " ".join(t.text for t in current[-2:])
        raise ClauseError(f"'{delay} {later.text}': say 'within {delay}' (a delay of exactly "
                          "that long cannot be said)")


def _conjunction(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'go to A and avoid B', 'A first and B after that': an 'and' / 'or' / 'but' that starts a clause."""
    token, current = tokens[i], state.current
    return bool(current) and not _in_closest(current) and (
        _starts_clause(tokens, i + 1) or current[-1].kind in {Kind.UNIT, Kind.MARK}
        or (bool(state.tails & _TRAILING) and _mark(tokens[i - 1]) in _TRAILING)  # 'A first and B after that'
        or _ordered_pair_follows(tokens, i + 1)  # 'all goals and each key before its door'
        or _leading_ordinal(tokens, i + 1)  # 'first the kitchen and second the bedroom'
        or (not state.in_sentence and _later_place(tokens, i + 1))
        or (any(t.kind in {Kind.VERB, Kind.AGENT, Kind.AGENT_NAME} for t in current)
            and _new_subject(tokens, i + 1))
        or (token.kind is Kind.BUT and not starts_noun_phrase(tokens, i + 1))
        or (state.link in {"before", "until"} and _pair_follows(tokens, i + 1)))


def _cut(state: SplitState, tokens: list[Token], i: int) -> None:
    """Cut at the token, which is read as nothing (the 'and' between two clauses); an 'or' between two
    tasks is refused: read as nothing, it would ask for both."""
    if tokens[i].kind is Kind.OR:
        words = " ".join(t.text for t in [*state.current, *tokens[i:i + 4]])
        raise ClauseError(f"'{words} ...': 'or' between two tasks cannot be read; name the places in one "
                          "list ('go to X or Y') or say both tasks")
    state.flush()


def _relative(state: SplitState, tokens: list[Token], i: int) -> bool:
    """A relative word ('which', 'who', 'whoever'), or 'that' right after a robot."""
    token = tokens[i]
    return token.kind is Kind.REL or (token.kind is Kind.DET and token.text == "that" and bool(state.current)
                                      and state.current[-1].kind is Kind.AGENT)


def _relative_after_robot(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'some robot, which then ...', 'by a robot that reaches ...': its own clause (no main verb after)."""
    return _relative(state, tokens, i) and bool(state.current) and state.current[-1].kind is Kind.AGENT


def _cut_relative(state: SplitState, tokens: list[Token], i: int) -> None:
    state.flush()
    state.link = "then" if _continues(tokens, i + 1) or _verbs_ahead(tokens, i) == 1 else "given"
    state.shown.append(tokens[i].text)


def _relative_opening(state: SplitState, tokens: list[Token], i: int) -> bool:
    """', and whichever robot ...', 'the kitchen, which you must reach within 10 s': it opens the piece."""
    return _relative(state, tokens, i) and all(t.kind in {Kind.AND, Kind.BUT} for t in state.current)


def _open_relative(state: SplitState, tokens: list[Token], i: int) -> None:
    """'whoever' / 'whichever' is an event the next clause follows; 'which' is about the place before."""
    token = tokens[i]
    state.current = []
    whoever = token.text.startswith(("whoever", "whichever"))
    if not whoever and state.pieces and _ends_with_noun(state.pieces[-1].tokens):
        state.tails.add("relative")  # 'the kitchen, which you must reach within 10 s': about the kitchen
    state.link = "given" if whoever else state.link or "then"
    state.shown.append(token.text)
    if whoever:
        state.current.append(token)


def _relative_inside(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'every room which is not a bedroom': a relative word inside a piece stays in it."""
    return _relative(state, tokens, i)


def _second_verb(state: SplitState, tokens: list[Token], i: int) -> bool:
    """'before going to the bedroom you must ...', 'after observing it has to ...': the next clause's verb begins."""
    token, current = tokens[i], state.current
    return any(t.kind is Kind.VERB for t in current) and not _particle(token, current) \
        and not _gerund_subject(token, current) and not _linked_avoidance(token, current)


def _cut_before_second_verb(state: SplitState, tokens: list[Token], i: int) -> None:
    """Cut before the verb; its modals, negation and subject move with it (:func:`_cut_before_verb`),
    and so does the place a passive verb is about (:func:`_passive_subject`)."""
    cut = _cut_before_verb(state.current)
    if _passive_verb(tokens[i].text) or any(t.text in _PASSIVE for t in state.current[cut:]):
        cut = _passive_subject(state.current, cut)
    carried = state.current[cut:]
    state.current = state.current[:cut]
    state.shown = state.shown[:len(state.shown) - len(carried)]
    state.flush(comma=True, runs_on=True)
    state.current, state.shown = carried + [tokens[i]], [t.text for t in carried] + [tokens[i].text]


_ANY = frozenset(Kind)
_SEPARATORS = frozenset({Kind.SEP})
_MARKERS = frozenset({Kind.MARK})
_NEGATIONS = frozenset({Kind.NEG, Kind.EXCEPT})
_ORDINALS = frozenset({Kind.ORD})
_CONJUNCTIONS = frozenset({Kind.AND, Kind.OR, Kind.BUT})
_RELATIVES = frozenset({Kind.REL, Kind.DET})
_VERBS = frozenset({Kind.VERB})
"""What rules read (:attr:`SplitRule.reads`)."""


SPLIT_RULES: tuple[SplitRule, ...] = (
    SplitRule("consumed", _ANY, _consumed, _skip),
    SplitRule("not before, closing", _NEGATIONS, _closing_not_before, _mark_not_before),
    SplitRule("comma before an exclusion", _SEPARATORS, _comma_before_exclusion, _keep),
    SplitRule("comma after a leading negation", _SEPARATORS, _comma_after_negation, _drop),
    SplitRule("comma after a leading deadline", _SEPARATORS, _comma_after_deadline, _drop),
    SplitRule("comma after a leading 'at the end'", _SEPARATORS, _comma_after_at_end, _drop),
    SplitRule("closing step", frozenset({Kind.MARK, Kind.VERB}), _closing_step_here, _start_last_stop),
    SplitRule("'at the end' after a stop", _MARKERS, _at_end_after_stop, _link_finally),
    SplitRule("having", frozenset({Kind.FILLER}), _having, _link_after),
    SplitRule("aside in a list", _SEPARATORS, _aside_in_list, _skip_aside),
    SplitRule("comma in a list of names", _SEPARATORS, _comma_in_name_list, _keep),
    SplitRule("apposition after a name", _SEPARATORS, _apposition_after_name, _keep),
    SplitRule("colon after a heading verb", _SEPARATORS, _colon_after_heading, _drop),
    SplitRule("separator", _SEPARATORS, _separator, _cut_at_separator),
    SplitRule("until then", _MARKERS, _until_then, _mark_until_then),
    SplitRule("until then, leading", _MARKERS, _leading_until_then, _mark_until_then),
    SplitRule("leading ordinal", _ORDINALS, _leading_ordinal_step, _start_next_step),
    SplitRule("trailing ordinal", _ORDINALS, _trailing_ordinal, _end_step),
    SplitRule("negation after a verbless clause", frozenset({Kind.NEG}), _negation_after_verbless, _cut_before),
    SplitRule("requires", _MARKERS, _requires, _only_after_shown),
    SplitRule("not before, opening", _NEGATIONS, _opening_not_before, _only_after_skip),
    SplitRule("robot arrow", _MARKERS, _robot_arrow, _drop),
    SplitRule("they then", _MARKERS, _they_then, _link_then),
    SplitRule("after as afterwards", _MARKERS, _after_as_afterwards, _start_then),
    SplitRule("without an exclusion", _MARKERS, _without_exclusion, _keep_shown),
    SplitRule("first after its verb", _MARKERS, _first_after_verb, _mark_tail),
    SplitRule("first between cuts, before then", _MARKERS, _first_before_then, _mark_previous_first),
    SplitRule("permanence between cuts", _MARKERS, _lone_permanence, _give_to_previous),
    SplitRule("trailing link", _MARKERS, _trailing_link, _mark_trailing),
    SplitRule("link inside a link clause", _MARKERS, _link_in_link_clause, _show),
    SplitRule("link after its words", _MARKERS, _link_after_its_words, _set_link),
    SplitRule("link after its subject", _MARKERS, _link_after_its_subject, _set_link),
    SplitRule("link after a passive subject", _MARKERS, _link_after_a_passive_subject, _set_link),
    SplitRule("link", _MARKERS, _link, _cut_at_link),
    SplitRule("conjunction", _CONJUNCTIONS, _conjunction, _cut),
    SplitRule("relative after a robot", _RELATIVES, _relative_after_robot, _cut_relative),
    SplitRule("relative opening a piece", _RELATIVES, _relative_opening, _open_relative),
    SplitRule("relative inside a piece", _RELATIVES, _relative_inside, _keep_shown),
    SplitRule("second verb", _VERBS, _second_verb, _cut_before_second_verb),
)
"""The splitter's rules, in the order they are tried: at each token the first rule that ``reads`` its
kind and whose ``when`` holds applies; a token no rule takes joins the piece (:func:`_read_word`).

Rules that read different kinds of token never compete.  Order matters where two rules can hold at
one token, and there the first one reads it:

- ``consumed`` (any token) comes first: a token a rule has read with its own is not read again.
- The comma and colon rules come before ``separator``, which cuts at every separator they leave.
- ``until then``, ``robot arrow``, ``they then``, ``after as afterwards`` and ``without an exclusion``
  come before the link rules, which would cut at their 'until', 'then', 'after' or 'without'.
- The link rules go from the narrowest to ``link``, which takes every link the others leave; the
  relative rules likewise end with ``relative inside a piece``.
"""


def split(tokens: list[Token], rules: Sequence[SplitRule] = SPLIT_RULES) -> list[Piece]:
    """Cut the instruction into clause-sized pieces at separators, connectives and second verbs.

    After the rewrites, each token is read by the first of ``rules`` (:data:`SPLIT_RULES`) that reads its
    kind and whose ``when`` holds there; else it joins the piece being read.
    """
    for rewrite in TOKEN_REWRITES:
        tokens = rewrite(tokens)
    tokens = [token for sentence in _sentences(tokens) for token in _gapped_ordinals(_topic(_possessives(sentence)))]
    state = SplitState()
    for i, token in enumerate(tokens):
        for rule in rules:
            if token.kind in rule.reads and rule.when(state, tokens, i):
                rule.apply(state, tokens, i)
                break
        else:
            _read_word(state, tokens, i)
    state.flush()
    return _gapped_events(_merge_noun_phrases(state.pieces))


# -- rewrites before splitting, and what the rules look at ------------------------------------


def _is(tokens: list[Token], i: int, *kinds: Kind) -> bool:
    return 0 <= i < len(tokens) and tokens[i].kind in kinds


def _mark(token: Token) -> str | None:
    return str(token.value) if token.kind is Kind.MARK else None


def _ends_clause(tokens: list[Token], i: int) -> bool:
    """Whether the clause ends at ``i``: the end, a separator, a conjunction or a link; or fillers before the end
    or a separator ('the dining room after that no rush' as 'the dining room after that, no rush')."""
    if i >= len(tokens) or tokens[i].kind in {Kind.SEP, Kind.AND, Kind.OR, Kind.BUT} or (
            _mark(tokens[i]) in LINKS and not _is(tokens, i + 1, *_TIME_AFTER_MARK)):
        return True
    j = i
    while j < len(tokens) and tokens[j].is_(Kind.FILLER) and tokens[j].value is None:
        j += 1
    return j > i and (j == len(tokens) or tokens[j].kind is Kind.SEP)


def _starts_clause(tokens: list[Token], i: int) -> bool:
    if i >= len(tokens):
        return False
    token = tokens[i]
    if token.kind in _STARTS_CLAUSE or _mark(token) in LINKS | {"always", "for_good", "also", "only", "may", "at_end", "within"}:
        return True
    if token.kind is Kind.QUANT and _is(tokens, i + 1, Kind.AGENT, Kind.VERB, Kind.MARK, Kind.FILLER):
        return True
    if token.kind is Kind.FILLER:
        return _starts_clause(tokens, i + 1)
    j = i + 1
    while token.kind is Kind.DET and j < len(tokens) and _ordinal(tokens[j]) is not None:
        j += 1
    return token.kind is Kind.DET and _is(tokens, j, Kind.AGENT)


_SUBJECT_GAP = {Kind.FILLER, Kind.NEG}


def _new_subject(tokens: list[Token], i: int) -> bool:
    """'..., and each key is to be entered before ...', '... and ingredient 4 by robot 2', '... and door 2
    stay unentered': after 'and', a place phrase followed by its own (passive) verb, a verb that keeps it
    shut, or 'by <robot>' starts a clause of its own ('and that every key is taken ...': after the fillers)."""
    while _is(tokens, i, Kind.FILLER):
        i += 1
    if not starts_noun_phrase(tokens, i) or tokens[i].kind is Kind.PRONOUN:
        return False
    j = i
    while _is(tokens, j, *_ONE_NP) or (
            j < len(tokens) and _mark(tokens[j]) == "every"):  # '... and every key is picked up ...'
        j += 1
    if j == i:
        return False
    if _is(tokens, j, Kind.PREP) and tokens[j].text in {"by", "for"}:
        k = j + 1
        while _is(tokens, k, Kind.DET, Kind.QUANT, Kind.ORD):
            k += 1
        return _is(tokens, k, Kind.AGENT, Kind.AGENT_NAME)
    gap = j
    while _is(tokens, j, *_SUBJECT_GAP) or (j < len(tokens) and _mark(tokens[j]) in {"also", "only", "always", "for_good"}):
        j += 1
    return _is(tokens, j, Kind.VERB) and (
        (j > gap and _passive_verb(" ".join(t.text for t in tokens[gap:j + 1]))) or _place_stays_shut(tokens[j]))


def _place_stays_shut(token: Token) -> bool:
    """'door 2 must stay unentered', 'door 2 must stay closed': a verb whose subject is the place kept shut."""
    return isinstance(token.value, Verb) and token.value.action in {"avoid", "lock"} \
        and token.text.split()[0] in {"stay", "stays", "remain", "remains"}


_EITHER = frozenset({"either", "else", "instead"})


def _by_doing(tokens: list[Token]) -> list[Token]:
    """'the data transmitted by reaching either transmitter', 'kept topped up by visiting a charger': a
    visit said as the way to do what the verb before says is that verb's visit ('transmitted | either
    transmitter'): the verb before keeps its sense, the 'by' and the gerund go."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        out.append(tokens[k])
        if tokens[k].kind is Kind.VERB and _is(tokens, k + 1, Kind.PREP) and tokens[k + 1].text == "by" \
                and _is(tokens, k + 2, Kind.VERB) and tokens[k + 2].text.endswith("ing") \
                and isinstance(tokens[k + 2].value, Verb) and tokens[k + 2].value.action == "visit":
            k += 3
            continue
        k += 1
    return out


def _robot_by_its_deed(tokens: list[Token]) -> list[Token]:
    """'the rover observing a given spot transmits ...', 'the observing rover': the robot named by what
    it did before is that robot ('that rover transmits ...'), not a new visit of the place."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        token = tokens[k]
        if token.is_(Kind.DET) and token.text == "the" and _is(tokens, k + 1, Kind.VERB) and tokens[k + 1].text.endswith("ing") \
                and _is(tokens, k + 2, Kind.AGENT):
            out.extend([Token(Kind.DET, "that"), tokens[k + 2]])  # 'the observing rover'
            k += 3
            continue
        if token.is_(Kind.DET) and token.text == "the" and _is(tokens, k + 1, Kind.AGENT) and _is(tokens, k + 2, Kind.VERB) \
                and tokens[k + 2].text.endswith("ing"):
            j = k + 3
            while _is(tokens, j, Kind.DET, Kind.QUANT, Kind.FILLER, Kind.UNKNOWN):
                j += 1
            after = j + 1 + (j + 1 < len(tokens) and _mark(tokens[j + 1]) == "then")
            if _is(tokens, j, Kind.NOUN, Kind.GENERIC, Kind.PRONOUN) and _is(tokens, after, Kind.VERB, Kind.FILLER):
                out.extend([Token(Kind.DET, "that"), tokens[k + 1]])  # 'the rover observing a given spot | (then) transmits'
                k = j + 1
                continue
        out.append(token)
        k += 1
    return out


_EVENT_AGAIN = frozenset({"after", "following"})


def _event_said_again(tokens: list[Token]) -> list[Token]:
    """'..., and after visiting, that rover transmits', 'following each such visit, the visiting robot
    ...', 'for each observation, that rover then ...': the event just said, said again with no place
    before a clause about the robot that did it, is 'then'."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        end = _bare_event_end(tokens, k) if out and not _is(out, len(out) - 1, Kind.PREP, Kind.VERB) else None
        if end is None:
            out.append(tokens[k])
            k += 1
        else:
            out.append(THEN)
            k = end
    return out


def _bare_event_end(tokens: list[Token], k: int) -> int | None:
    """The index after 'after visiting ,' / 'following each such visit ,' / 'for each observation ,' at
    ``k`` when a clause about that robot follows, else None."""
    by_for = tokens[k].is_(Kind.PREP) and tokens[k].text == "for"
    if _mark(tokens[k]) not in _EVENT_AGAIN and not by_for:
        return None
    j = k + 1
    while _is(tokens, j, Kind.QUANT, Kind.FILLER):
        j += 1
    quantified = j > k + 1
    if _is(tokens, j, Kind.VERB):
        j += 1
    elif quantified or by_for:
        return None
    if (by_for and not quantified) or not (_is(tokens, j, Kind.SEP) and tokens[j].value == ","):
        return None
    return j + 1 if _that_robot(tokens, j + 1) else None


def _each_then(tokens: list[Token]) -> list[Token]:
    """'observe o1-o4, each then a transmitter within 2 s' ('each then' is 'they then' by now): 'each',
    'they' with no verb after 'then' is each visit just said, which the clause after goes on from."""
    out: list[Token] = []
    for k, token in enumerate(tokens):
        each = (token.is_(Kind.QUANT) and token.text in {"each", "each one"}) or token.is_(Kind.PRONOUN, "they")
        if each and out and out[-1].kind is Kind.SEP and k + 2 < len(tokens) and _mark(tokens[k + 1]) == "then" \
                and tokens[k + 2].kind not in {Kind.VERB, Kind.FILLER, Kind.NEG}:
            continue
        out.append(token)
    return out


def _that_robot(tokens: list[Token], i: int) -> bool:
    """Whether a clause about the robot just named starts at ``i``: 'that rover', 'the visiting robot'."""
    return (_is(tokens, i, Kind.DET) and tokens[i].text in {"that", "this"} and _is(tokens, i + 1, Kind.AGENT)) or (
        _is(tokens, i, Kind.DET) and tokens[i].text == "the" and _is(tokens, i + 1, Kind.VERB)
        and tokens[i + 1].text.endswith("ing") and _is(tokens, i + 2, Kind.AGENT))


def _or_same_verb(tokens: list[Token]) -> list[Token]:
    """'go to the kitchen or go to the dining room', 'go to the kitchen or either to the dining room':
    one task with a choice of place ('go to the kitchen or the dining room'), where the verb after
    'or' does what the verb before it does and only a place comes between them."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        out.append(tokens[k])
        if tokens[k].kind is not Kind.OR:
            k += 1
            continue
        j = k + 1
        while j < len(tokens) and tokens[j].text in _EITHER:
            j += 1
        verb = next((t for t in reversed(out[:-1]) if t.kind is Kind.VERB or t.kind is Kind.SEP), None)
        said_again = _is(tokens, j, Kind.VERB) and verb is not None and verb.kind is Kind.VERB \
            and isinstance(verb.value, Verb) and tokens[j].value == verb.value
        k = j + 1 if said_again else (j if _is(tokens, j, Kind.PREP) else k + 1)
    return out


def _but_no(tokens: list[Token]) -> list[Token]:
    """'every room, but no bedrooms and no restrooms' is 'every room except bedrooms and restrooms';
    so is 'all the rooms but not the bedrooms and not the restrooms'."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        j = k + tokens[k].is_(Kind.SEP, ",")
        said = _is(tokens, j, Kind.BUT) and _is(tokens, j + 1, Kind.NEG) and tokens[j + 1].text in {"no", "not"} \
            and starts_noun_phrase(tokens, j + 2)
        excepting = tokens[k].kind is Kind.EXCEPT and tokens[k].text.startswith("but")  # 'but not the' read whole
        if (said or excepting) and out and _quantified_head_end(out) == len(out):
            out.append(Token(Kind.EXCEPT, "but not") if said else tokens[k])
            k = j + 2 if said else k + 1
            while k < len(tokens) and not tokens[k].kind is Kind.SEP:
                if tokens[k].kind is Kind.AND and _is(tokens, k + 1, Kind.NEG) and tokens[k + 1].text in {"no", "not"}:
                    out.append(tokens[k])
                    k += 2
                    continue
                out.append(tokens[k])
                k += 1
            continue
        out.append(tokens[k])
        k += 1
    return out


def _afterwards(tokens: list[Token], i: int) -> bool:
    """'..., after go to the bedroom', '..., after both return', '..., after the robot must reach ...':
    'after' then a bare verb (with its subject) and nothing else to do is 'afterwards' in non-native English."""
    if _is(tokens, i + 1, Kind.PREP) and tokens[i + 1].text in {"to", "in", "into", "at"} and starts_noun_phrase(tokens, i + 2):
        return True  # '..., after to the big blue room', '..., after in living room'
    if _is(tokens, i + 1, Kind.NOUN, Kind.NAME) and _ends_clause(tokens, i + 2 + _is(tokens, i + 2, Kind.NUM)) \
            and any(t.kind is Kind.VERB for t in tokens[:i]) and not (i > 0 and _mark(tokens[i - 1]) == "only") and not any(
                t.kind is Kind.ORD or _mark(t) in {"finally", "first"} for t in tokens[:i]):
        return True  # 'go kitchen or dining room, after bedroom': no article, no verb: afterwards
    if _is(tokens, i - 1, Kind.SEP) and _first_earlier(tokens, i) and starts_noun_phrase(tokens, i + 1) \
            and _ends_clause(tokens, _past_noun_phrase(tokens, i + 1)):
        return True  # 'first go to A, after the bigger blue room, and at last C': the step after the first
    j = i + 1
    while _is(tokens, j, Kind.DET, Kind.QUANT, Kind.AGENT, Kind.AGENT_NAME, Kind.NUM, Kind.FILLER) or (
            _is(tokens, j, Kind.PRONOUN) and tokens[j].value == "they") or (
            j == i + 1 and _is(tokens, j, Kind.PRONOUN) and tokens[j].text in {"it", "this"}
            and _is(tokens, j + 1, Kind.FILLER, Kind.VERB)):
        j += 1  # 'after it should go to bedroom', 'after it go to X': 'it' is the robot, or what was just done
    return _is(tokens, j, Kind.VERB) and is_base_form(tokens[j].text.split()[0]) and _verbs_ahead(tokens, i) == 1 \
        and (j == i + 1 or any(t.kind in {Kind.AGENT, Kind.AGENT_NAME, Kind.PRONOUN} or t.is_(Kind.QUANT)
                               or t.text in _BARE_SUBJECTS for t in tokens[i + 1:j])) \
        and not any(t.text in {"have", "has", "had"} for t in tokens[i + 1:j])  # 'once you have done that': a perfect


def _first_earlier(tokens: list[Token], i: int) -> bool:
    """Whether the sentence says 'first' before token ``i``."""
    for token in reversed(tokens[:i]):
        if token.ends_sentence:
            return False
        if _mark(token) == "first":
            return True
    return False


def _past_noun_phrase(tokens: list[Token], i: int) -> int:
    """The index after the noun phrase that starts at ``i``."""
    while _is(tokens, i, *_ONE_NP):
        i += 1
    return i


_BARE_SUBJECTS = frozenset({"you", "must", "should", "has to", "have to", "needs to", "need to", "will", "shall"})
"""Fillers that, between 'after' and a bare verb, make it 'afterwards': 'and after you go to the dining
room' (nothing follows to do after it), 'this robot after must go to' (no clause starts with a modal)."""


def _leading_ordinal(tokens: list[Token], i: int) -> bool:
    """'second the bedroom', 'third, the kitchen': an ordinal (after the first) before a place is a step."""
    return _is(tokens, i, Kind.ORD) and int(str(tokens[i].value)) > 1 and _is(
        tokens, i + 1, Kind.DET, Kind.PREP, Kind.COLOUR, Kind.NAME) and not (
        _is(tokens, i + 1, Kind.SEP) or (_is(tokens, i + 1, Kind.DET) and _is(tokens, i + 2, Kind.AGENT)))


def _first_place_before(pieces: list[Piece], sentence: int) -> bool:
    """Whether the sentence began with 'first <place>' ('First kitchen, second bedroom'), not 'first robot'."""
    mine = [p for p in pieces if p.sentence == sentence]
    if not mine:
        return False
    tokens = mine[0].tokens
    k = next((k for k, t in enumerate(tokens) if _mark(t) == "first"), None)
    return k is not None and not any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} for t in tokens) and _is(
        tokens, k + 1, Kind.DET, Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.COLOUR, Kind.COMPARE)


def _later_place(tokens: list[Token], i: int) -> bool:
    """'A must be reached by t=20 and the kitchen afterwards': after 'and', a place and a trailing
    'afterwards' (in the sentence's first clause) is the next stop, not one more place of the list."""
    if not starts_noun_phrase(tokens, i):
        return False
    j = i
    while _is(tokens, j, *_ONE_NP):
        j += 1
    return j > i and j < len(tokens) and _mark(tokens[j]) == "then" and tokens[j].text in _LATER \
        and _ends_clause(tokens, j + 1)


def _ordered_pair_follows(tokens: list[Token], j: int) -> bool:
    """After 'and': 'each key before its door' (a quantified place, then before/after/until) is a
    clause of its own, not one more place of the list before it."""
    if not (_is(tokens, j, Kind.QUANT) or (j < len(tokens) and _mark(tokens[j]) == "every")):
        return False
    j += 1
    if not _is(tokens, j, Kind.NOUN, Kind.GENERIC):
        return False
    j += 1
    return j < len(tokens) and _mark(tokens[j]) in {"before", "after", "until", "requires"}


def _list_item_ends(current: list[Token]) -> bool:
    return current[-1].kind is Kind.NAME


def _list_continues(tokens: list[Token], j: int) -> bool:
    """After a comma: more region names, the last after 'and'/'or' ('o2, o3 and o4') or before a word
    for each of them ('g2, g3, g4 each occupied by a robot')."""
    kind = tokens[j].kind if j < len(tokens) else None
    if kind is not Kind.NAME:
        return False
    while _is(tokens, j, kind):
        j += 1
        if _is(tokens, j, Kind.SEP) and tokens[j].value == ",":
            j += 1
        elif _is(tokens, j, Kind.AND, Kind.OR):
            return _is(tokens, j + 1, kind)
        else:
            return _is(tokens, j, Kind.QUANT) and tokens[j].value == "all"
    return False


def _next_sep(tokens: list[Token], j: int) -> int:
    while j < len(tokens) and tokens[j].kind is not Kind.SEP:
        j += 1
    return j


def _aside_then_noun(tokens: list[Token], j: int) -> bool:
    """'or, if you prefer, the dining room': after the fillers (and a comma), the list's next place."""
    while _is(tokens, j, Kind.FILLER) or (_is(tokens, j, Kind.SEP) and tokens[j].value == ","):
        j += 1
    return starts_noun_phrase(tokens, j)


def _in_sequence(pieces: list[Piece], sentence: int) -> bool:
    """Whether the sentence so far is a sequence ('first A, then B, ...')."""
    return any(p.link in {"then", "first"} or p.tails & {"then", "first"} for p in pieces if p.sentence == sentence)


def _closing_at_end(tokens: list[Token], i: int) -> bool:
    """'..., at the end to C' / 'and at the end the green room': 'at the end' before a verbless stop."""
    if _mark(tokens[i]) != "at_end":
        return False
    if _is(tokens, i + 1, Kind.PREP, Kind.VERB) and tokens[i + 1].text in {"to", "go to", "head to", "move to"}:
        return True
    return starts_noun_phrase(tokens, i + 1) and not any(t.kind is Kind.VERB for t in tokens[i + 1:_next_sep(tokens, i + 1)])


_TRIP = frozenset({"trip", "route", "tour", "journey", "run", "path", "task", "mission"})


def _closing_step(tokens: list[Token], i: int) -> bool:
    """'finish (up) in C', 'wrap up at C', 'end your trip at C': words that close a sequence at its
    last stop (not 'end in C', which keeps the robot there)."""
    j = i + 1
    trip = False
    while _is(tokens, j, Kind.FILLER, Kind.DET) and (tokens[j].text in _TRIP or tokens[j].text in {"your", "the", "its"}):
        trip |= tokens[j].text in _TRIP
        j += 1
    closing = tokens[i].text.startswith(("finish", "wrap"))
    if closing and tokens[i].text.endswith((" in", " at")):
        return True  # 'finish in' / 'wrap up at' read as one phrase
    return _is(tokens, j, Kind.PREP) and (closing or trip)


def _verbs_ahead(tokens: list[Token], i: int) -> int:
    """How many verbs follow ``i`` before the next separator: 'after go bedroom' has one (it is the main
    clause), 'after observe the robot must go ...' two (it leads the clause after it)."""
    j = i + 1
    while j < len(tokens) and tokens[j].kind not in {Kind.SEP, Kind.AND, Kind.BUT}:
        j += 1
    return sum(t.kind is Kind.VERB for t in tokens[i + 1:j])


def _binders(tokens: list[Token]) -> list[Token]:
    """'for each door enter its key first', 'for each door you have to get its key first': the 'for each
    door' before a verb (and its subject 'you' and modal) is a phrase of its own."""
    out: list[Token] = []
    for k, token in enumerate(tokens):
        out.append(token)
        verb = k + 1
        while verb < len(tokens) and (tokens[verb].kind is Kind.FILLER or tokens[verb].text in _YOU):
            verb += 1
        if token.kind is Kind.NOUN and k >= 2 and _is(tokens, verb, Kind.VERB) and (
                tokens[k - 1].kind is Kind.QUANT or _mark(tokens[k - 1]) == "every") \
                and tokens[k - 2].is_(Kind.PREP) and tokens[k - 2].text == "for":
            out.append(Token(Kind.SEP, ",", ","))
    return out


_YOU = frozenset({"you", "we"})


def _within_of(tokens: list[Token]) -> list[Token]:
    """'Within two seconds of (after) observing, reach ...' is 'after observing, within two seconds reach ...'."""
    for k, token in enumerate(tokens):
        leads = all(t.kind in {Kind.SEP, Kind.AND, Kind.BUT, Kind.FILLER} for t in tokens[max(0, k - 2):k])
        if _mark(token) != "within" or not leads or not (_is(tokens, k + 1, Kind.NUM) and _is(tokens, k + 2, Kind.UNIT)
                                             and (tokens[k + 3].is_(Kind.PREP) and tokens[k + 3].text == "of"
                                                  or _mark(tokens[k + 3]) == "after") if k + 3 < len(tokens) else False
                                             and _is(tokens, k + 4, Kind.VERB)):
            continue
        comma = next((j for j in range(k + 4, len(tokens)) if tokens[j].is_(Kind.SEP, ",")), None)
        if comma is None:
            return tokens
        event = [Token(Kind.MARK, "after", "after"), *tokens[k + 4:comma], tokens[comma]]
        return tokens[:k] + event + tokens[k:k + 3] + _within_of(tokens[comma + 1:])
    return tokens


def _is_time_link(tokens: list[Token], i: int) -> bool:
    """'before 20 seconds', 'after 10 s': a time, not a clause link."""
    j = i + 1
    while _is(tokens, j, Kind.DET, Kind.TIME):
        j += 1
    return _is(tokens, j, Kind.NUM)


_HEAD = {Kind.COLOUR, Kind.COMPARE, Kind.NOUN, Kind.GENERIC, Kind.NAME}


def _front_exceptions(tokens: list[Token]) -> list[Token]:
    """'With the exception of X, every room ...' -> 'every room with the exception of X ...'.

    A sentence that opens with an exception and a comma excepts from the first quantified place
    ('every room', 'each room') of what follows; elsewhere the tokens are left as they are.
    """
    return [token for sentence in _sentences(tokens) for token in _front_exception(sentence)]


def _sentences(tokens: list[Token]) -> list[list[Token]]:
    """The tokens cut after each '.' and ';'."""
    out: list[list[Token]] = [[]]
    for token in tokens:
        out[-1].append(token)
        if token.ends_sentence:
            out.append([])
    return [sentence for sentence in out if sentence]


_TOPIC_PRONOUNS = frozenset({"them", "it", "those", "these"})


def _topic(sentence: list[Token]) -> list[Token]:
    """'doors: only after their keys' -> 'doors only after their keys'; 'goals: all of them' -> 'all of goals'.

    A sentence that opens with a place phrase and a colon says what to do with that place: the
    phrase stands for the first pronoun (or a bare 'each': 'goals 1-4: some robot reaches each')
    after the colon, or else heads the rest.  So does a place phrase and a comma before a clause
    that says what to do with 'it' ('The living room, not enter it at any time': :func:`_dislocated`).
    """
    colon = next((k for k, t in enumerate(sentence) if t.is_(Kind.SEP, ":")), None)
    if colon is None and _dislocated(sentence):
        colon = next(k for k, t in enumerate(sentence) if t.is_(Kind.SEP, ","))
    if not colon or not _only_noun_phrase(sentence[:colon]) or not starts_noun_phrase(sentence, 0):
        return sentence
    head, rest = sentence[:colon], sentence[colon + 1:]
    one = next((k for k, t in enumerate(rest) if t.is_(Kind.NUM) and t.text == "one" and _is(rest, k - 1, Kind.QUANT)), None)
    if one is not None:  # 'ingredients: each one grabbed by ...': each ingredient
        nouns = [t for t in head if t.kind in _HEAD]
        return rest[:one] + nouns + rest[one + 1:]
    pronoun = next((k for k, t in enumerate(rest) if t.kind is Kind.PRONOUN and t.text in _TOPIC_PRONOUNS
                    and not _subject_pronoun(rest, k)  # 'doors: it has to grab key 1 before ...': 'it' is the robot
                    or t.is_(Kind.QUANT, "all") and t.text == "each" and not _is(rest, k + 1, *_HEAD, Kind.NUM, Kind.QUANT)), None)
    if pronoun is None:
        first = next((k for k, t in enumerate(rest) if t.kind is not Kind.FILLER), None)
        if first is not None and (_subject_pronoun(rest, first) or rest[first].kind in {Kind.AGENT, Kind.AGENT_NAME}):
            return rest  # 'the doors: it has to grab key 1 before door 1': a heading over a clause with its own subject
        return head + rest
    return rest[:pronoun] + head + rest[pronoun + 1:]


def _dislocated(sentence: list[Token]) -> bool:
    """'The living room, not enter it at any time': a place phrase, a comma, then a clause (its verb,
    or 'not' and its verb, first) whose object is a pronoun for that place."""
    comma = next((k for k, t in enumerate(sentence) if t.is_(Kind.SEP, ",")), None)
    if not comma or not _only_noun_phrase(sentence[:comma]):
        return False
    rest = sentence[comma + 1:]
    k = 0
    while _is(rest, k, Kind.NEG, Kind.FILLER):
        k += 1
    return _is(rest, k, Kind.VERB) and _is(rest, k + 1, Kind.PRONOUN) and rest[k + 1].text in _TOPIC_PRONOUNS


def _fronted_object(tokens: list[Token]) -> list[Token]:
    """'..., the dining room never go', 'door 2 you do not enter before this': a place said before
    'not' and a verb with no object of its own is that verb's object ('never go to the dining room')."""
    out = list(tokens)
    k = 0
    while k < len(out):
        if k and not out[k - 1].kind in {Kind.SEP, Kind.AND}:
            k += 1
            continue
        end = k
        while _is(out, end, *_ONE_NP):
            end += 1
        neg = end
        while _is(out, neg, Kind.FILLER):
            neg += 1
        verb = neg + 1
        closed = verb + 1 >= len(out) or out[verb + 1].kind in {Kind.SEP, Kind.MARK}
        if end > k and starts_noun_phrase(out, k) and any(t.kind in _HEAD for t in out[k:end]) \
                and _is(out, neg, Kind.NEG) and _is(out, verb, Kind.VERB) and closed:
            out[k:verb + 1] = [*out[end:verb + 1], *out[k:end]]
        k += 1
    return out


_ALSO_EXCEPT = frozenset({"apart from", "besides", "aside from", "other than"})
"""Exception words that also mean 'in addition to' when nothing quantified follows."""


def _quantified_head_end(tokens: list[Token]) -> int | None:
    """The index after the first quantified place phrase ('every room', 'each room', 'all the rooms'), if any."""
    for k, token in enumerate(tokens):
        head = k + 1 + _is(tokens, k + 1, Kind.DET)  # 'all the rooms'
        if (token.kind is Kind.QUANT and token.value == "all" or _mark(token) == "every") and _is(tokens, head, *_HEAD):
            end = head
            while _is(tokens, end, *_HEAD):
                end += 1
            return end
    return None


def _front_exception(sentence: list[Token]) -> list[Token]:
    first = next((k for k, t in enumerate(sentence) if t.kind is not Kind.FILLER), len(sentence))
    comma = next((k for k, t in enumerate(sentence) if t.is_(Kind.SEP, ",")), None)
    if comma is None or not _is(sentence, first, Kind.EXCEPT) or not _only_noun_phrase(sentence[first:comma]):
        return _back_exception(sentence)
    rest = sentence[comma + 1:]
    rest = [t for t in rest if not (t.kind is Kind.FILLER and t.text in {"other", "remaining"})]  # 'every other room'
    end = _quantified_head_end(rest)
    if end is not None:
        return sentence[:first] + rest[:end] + sentence[first:comma] + rest[end:]
    if sentence[first].text not in _ALSO_EXCEPT:
        words = " ".join(t.text for t in sentence[first:comma])
        raise ClauseError(f"'{words}' excepts from nothing that follows; say 'every room except ...'")
    return sentence  # 'besides the kitchen, visit the gym': both


def _back_exception(sentence: list[Token]) -> list[Token]:
    """'Each room must be visited, except for the bedrooms.': a closing exception after a comma
    excepts from the quantified place before it."""
    last = len(sentence) - (bool(sentence) and sentence[-1].kind is Kind.SEP)
    while last > 1 and sentence[last - 1].kind is Kind.FILLER and sentence[last - 2].kind in {Kind.FILLER, Kind.SEP}:
        last -= 1 + sentence[last - 2].is_(Kind.SEP, ",")  # '..., except X, those are not needed'
    comma = next((k for k in range(last - 1, -1, -1) if sentence[k].is_(Kind.SEP, ",")), None)
    if comma is None:
        return sentence
    start = comma + 1 + _is(sentence, comma + 1, Kind.BUT)
    if not _is(sentence, start, Kind.EXCEPT) or not _only_noun_phrase(sentence[start:last]):
        return sentence
    end = _quantified_head_end(sentence[:comma])
    if end is None or end == comma:
        return sentence
    return sentence[:end] + sentence[start:last] + sentence[end:comma] + sentence[last:]


def _announced_lists(tokens: list[Token]) -> list[Token]:
    """'one of the two: A or B', 'all of the following: A, B', 'all four of these: A, B, C, D' -> 'one of A or
    B', 'all of A, B', 'all A, B, C, D'."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        out.append(tokens[k])
        if tokens[k].kind is Kind.QUANT:
            j = k + 1
            while _is(tokens, j, Kind.DET, Kind.NUM) or (j < len(tokens) and _mark(tokens[j]) == "after") or (
                    _is(tokens, j, Kind.PRONOUN) and tokens[j].text in {"these", "those"}) or (
                    _is(tokens, j, Kind.PREP) and tokens[j].text == "of" and _is(tokens, j + 1, Kind.DET, Kind.PRONOUN)):
                j += 1  # 'the', 'two', 'following', 'four of these'
            if j > k + 1 and _is(tokens, j, Kind.SEP) and tokens[j].value == ":":
                k = j
        k += 1
    return out


def _ordinal(token: Token) -> int | None:
    """1 for 'first', 2 for 'second', ..., -1 for 'last'."""
    if token.kind is Kind.ORD:
        return int(str(token.value))
    if _mark(token) == "finally" and token.text == "last":
        return -1
    return 1 if _mark(token) == "first" else None


def _gapped_ordinals(sentence: list[Token]) -> list[Token]:
    """'The first robot goes to the first goal, the second to the second': a bare ordinal stands for
    the robot an ordinal named before it in the sentence (before 'to' or a verb), else for 'one' of the
    places an ordinal named ('the first blue room, then the second' is 'the second one')."""
    out: list[Token] = []
    robot: Token | None = None
    place = False
    for k, token in enumerate(sentence):
        out.append(token)
        if _ordinal(token) is None or not _is(sentence, k - 1, Kind.DET):
            continue
        following = sentence[k + 1] if k + 1 < len(sentence) else None
        if following is not None and following.kind is Kind.AGENT:
            robot = following
        elif robot is not None and following is not None and (following.is_(Kind.PREP) and following.text == "to"
                                                               or following.kind is Kind.VERB
                                                               or _names_a_place(sentence, k + 1)):
            out.append(robot)  # 'the second to g2', 'the second fetches g2', 'the second ingredient four'
        elif following is not None and following.kind in {Kind.NOUN, Kind.GENERIC, Kind.COLOUR, Kind.COMPARE}:
            place = True
        elif place and (following is None or following.kind in {Kind.SEP, Kind.AND, Kind.OR, Kind.MARK}):
            out.append(Token(Kind.NUM, "one", 1.0))
    return out


def _names_a_place(tokens: list[Token], i: int) -> bool:
    """Whether a place phrase that an ordinal cannot modify starts at ``i``: 'the second ingredient
    four' (a numbered name), 'the second g2', 'the second the kitchen'."""
    return _is(tokens, i, Kind.NAME, Kind.DET, Kind.QUANT) or (
        _is(tokens, i, Kind.NOUN) and _is(tokens, i + 1, Kind.NUM) and not _is(tokens, i + 2, Kind.UNIT))


def _first_for_each(tokens: list[Token]) -> list[Token]:
    """'keys first for each door' is 'keys before their doors': each door after its own key."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        token = tokens[k]
        if (_mark(token) == "first" and out and out[-1].kind is Kind.NOUN and _is(tokens, k + 1, Kind.PREP)
                and tokens[k + 1].text == "for" and _is(tokens, k + 2, Kind.QUANT) and tokens[k + 2].value == "all"
                and _is(tokens, k + 3, Kind.NOUN)):
            words = " ".join(t.text for t in tokens[k:k + 3])
            out.extend([Token(Kind.MARK, words, "before"), Token(Kind.PAIR, "")])
            k += 3
            continue
        out.append(token)
        k += 1
    return out


def _end_states(tokens: list[Token]) -> list[Token]:
    """'finish with a robot in every goal' says where robots end up, not what they do last."""
    out = list(tokens)
    for k, token in enumerate(tokens):
        if _mark(token) == "finally" and token.text.startswith("finish"):
            j = k + 1
            while _is(tokens, j, Kind.DET, Kind.QUANT, Kind.NUM):
                j += 1
            if _is(tokens, j, Kind.AGENT):
                out[k] = Token(Kind.VERB, token.text, Verb("end"))
    return out


_CAUSATIVES = frozenset({"send", "sends", "sent", "sending", "dispatch", "dispatches", "dispatched", "dispatching",
                         "get", "gets", "getting"})


def _participles(tokens: list[Token]) -> list[Token]:
    """'the observing robot', 'the chosen robot': a verb form between a determiner and 'robot' describes it."""
    return [t for k, t in enumerate(tokens) if not (
        t.kind is Kind.VERB and _is(tokens, k - 1, Kind.DET) and k > 0 and _is(tokens, k + 1, Kind.AGENT)
        and t.text.endswith(("ing", "ed")))]


_PARTICIPLES = frozenset({"done", "seen", "taken", "covered", "visited", "reached", "observed", "collected", "gathered",
                          "picked up", "checked", "entered", "occupied", "filled", "fetched", "grabbed", "surveyed"})
_PLACE_LIST = frozenset({Kind.DET, Kind.QUANT, Kind.NUM, Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.AND})


def _done_to_places(tokens: list[Token], start: int) -> int | None:
    """After 'get': where 'all 4 ingredients | picked up' has its participle, if a list of places comes
    first and a participle right after it; else None."""
    j = start
    while _is(tokens, j, *_PLACE_LIST) or (tokens[j].is_(Kind.SEP, ",") if j < len(tokens) else False):
        j += 1
    named = any(t.kind in {Kind.NOUN, Kind.NAME, Kind.GENERIC} for t in tokens[start:j])
    participle = _is(tokens, j, Kind.VERB) and (tokens[j].text in _PARTICIPLES or tokens[j].text.split()[0].endswith("ed"))
    return j if named and participle else None


def _causatives(tokens: list[Token]) -> list[Token]:
    """'send robot 2 to fetch ingredient 4' is 'robot 2 fetch ingredient 4': a verb that sends a robot
    to do something is dropped, with the 'to' before what it does ('send robot 2 to the kitchen' stays);
    'get someone to observe o2 and someone to observe o3': the second robot after 'and' too; so is
    'get' before places and what is done to them ('get all 4 ingredients picked up')."""
    out: list[Token] = []
    k = 0
    causing = False
    while k < len(tokens):
        token = tokens[k]
        causing = causing and not token.is_(Kind.SEP, ".") and not token.is_(Kind.SEP, ";")
        causative = token.kind is Kind.VERB and token.text in _CAUSATIVES
        if causative or causing and token.kind is Kind.AND:
            j = k + 1
            while _is(tokens, j, Kind.DET, Kind.QUANT, Kind.ORD, Kind.NUM, Kind.AGENT, Kind.AGENT_NAME):
                j += 1
            robots = any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} for t in tokens[k + 1:j])
            to = _is(tokens, j, Kind.PREP) and tokens[j].text == "to"
            if robots and to and _is(tokens, j + to, Kind.VERB) or causative and robots and _is(tokens, j, Kind.VERB):
                out.extend(tokens[k + causative:j])
                k = j + to
                causing = True
                continue
            if causative and (done := _done_to_places(tokens, k + 1)) is not None:
                out.extend(tokens[k + 1:done])  # 'get all 4 ingredients picked up': the places and what is done to them
                k = done
                continue
        out.append(token)
        k += 1
    return out


_LINKING = frozenset({"before", "after", "until"})


def _besides_that(tokens: list[Token]) -> list[Token]:
    """'besides that, ...', 'apart from that, ...': as well, not an exception."""
    out: list[Token] = []
    for k, token in enumerate(tokens):
        if out and out[-1].kind is Kind.EXCEPT and token.is_(Kind.DET) and token.text in {"that", "this"} and (
                k + 1 >= len(tokens) or tokens[k + 1].kind is Kind.SEP):
            out[-1] = Token(Kind.MARK, f"{out[-1].text} {token.text}", "also")
            continue
        out.append(token)
    return out


def _possessives(sentence: list[Token]) -> list[Token]:
    """'a door's key before entering that door' is 'each key before entering its door'; 'door 3's key'
    is 'key 3'; and 'the key before you go through any door' is 'its key' where 'the key' means several.

    A possessive between two place nouns pairs them by number; a later 'that/the door' or 'it' is
    then the door the key belongs to ('nor may it touch a wall': 'it' is the robot).  The donkey case
    marks 'the key' softly: it is paired only if it would otherwise be ambiguous (see
    :meth:`NounPhrases._quantify`)."""
    out: list[Token] = []
    owner: str | None = None
    k = 0
    while k < len(sentence):
        token = sentence[k]
        numbered = _is(sentence, k + 1, Kind.NUM)
        poss = k + 1 + numbered
        if token.kind is Kind.NOUN and _is(sentence, k + 1, Kind.PREP) and sentence[k + 1].text in {"for", "of"} and (
                sentence[k + 2].kind is Kind.QUANT or _mark(sentence[k + 2]) == "every" if k + 2 < len(sentence) else False) \
                and _is(sentence, k + 3, Kind.NOUN) and not sentence[k + 3].plural and sentence[k + 3].value != token.value:
            while out and out[-1].kind in {Kind.DET, Kind.QUANT}:
                out.pop()
            out.extend([Token(Kind.QUANT, "every", "all"), token, Token(Kind.PAIR, "for")])  # 'the key for each door'
            owner = str(sentence[k + 3].value)
            k += 4
            continue
        if token.kind is Kind.NOUN and _is(sentence, poss, Kind.FILLER) and sentence[poss].text == POSSESSIVE \
                and _is(sentence, poss + 1, Kind.NOUN):
            while out and (out[-1].kind in {Kind.DET, Kind.QUANT} or _mark(out[-1]) == "every"):
                out.pop()
            if numbered:
                out.extend([sentence[poss + 1], sentence[k + 1]])  # 'door 3's key': key 3
            else:
                out.extend([Token(Kind.QUANT, "every", "all"), sentence[poss + 1], Token(Kind.PAIR, "'s")])
                owner = str(token.value)
            k = poss + 2
            continue
        if owner is not None and token.kind is Kind.DET and token.text in {"that", "the", "this"} and \
                _is(sentence, k + 1, Kind.NOUN) and sentence[k + 1].value == owner:
            out.append(Token(Kind.PAIR, "its"))  # 'that door': the one the key belongs to
        elif owner is not None and token.is_(Kind.PRONOUN) and token.text == "it" and not _subject_pronoun(sentence, k):
            out.extend([Token(Kind.PAIR, "its"), Token(Kind.NOUN, owner, owner)])
        else:
            out.append(token)
        k += 1
    spans: list[list[Token]] = [[]]
    for token in out:
        spans[-1].append(token)
        if token.kind is Kind.SEP:
            spans.append([])
    return [token for span in spans for token in _soft_pairs(span)]


def _soft_pairs(sentence: list[Token]) -> list[Token]:
    """'get the key before you go through any door': 'the key' is the door's own (see :func:`_possessives`)."""
    quantified = {str(sentence[k + 1].value) for k, t in enumerate(sentence[:-1])
                  if (t.kind is Kind.QUANT or _mark(t) == "every" or t.kind is Kind.PAIR)
                  and sentence[k + 1].kind is Kind.NOUN and not sentence[k + 1].plural}
    quantified |= {str(t.value) for k, t in enumerate(sentence[:-1]) if t.kind is Kind.NOUN and sentence[k + 1].kind
                   is Kind.PAIR and sentence[k + 1].value != "soft"}  # 'door of same number' 
    if not quantified or not any(_mark(t) in _LINKING for t in sentence):
        return sentence
    out: list[Token] = []
    for k, token in enumerate(sentence):
        noun = sentence[k + 1] if k + 1 < len(sentence) else None
        if token.is_(Kind.DET) and token.text == "the" and noun is not None and _softly_paired(sentence, k + 1, quantified):
            out.append(Token(Kind.PAIR, "the", "soft"))
        elif token.kind is Kind.NOUN and _softly_paired(sentence, k, quantified) and not _is(
                sentence, k - 1, Kind.DET, Kind.QUANT, Kind.NUM, Kind.ORD, Kind.COLOUR, Kind.COMPARE, Kind.PAIR,
                Kind.NOUN) and _mark(sentence[k - 1] if k else token) != "every":
            out.extend([Token(Kind.PAIR, "", "soft"), token])  # bare 'key' in 'take key before door of same number'
        else:
            out.append(token)
    return out


def _softly_paired(sentence: list[Token], k: int, quantified: set[str]) -> bool:
    noun = sentence[k]
    return noun.kind is Kind.NOUN and not noun.plural and str(noun.value) not in quantified and not _is(
        sentence, k + 1, Kind.NUM, Kind.PAIR)


def _continues(tokens: list[Token], i: int) -> bool:
    """Whether a relative clause goes on with 'then' ('who must then ...'): what the robot does next."""
    while _is(tokens, i, Kind.FILLER):
        i += 1
    return i < len(tokens) and _mark(tokens[i]) == "then"


def _not_before_tail(tokens: list[Token], i: int) -> bool:
    """'..., then the living room (not before!)', '... but not before': a bare 'not before' ends a clause."""
    negation = tokens[i].kind is Kind.NEG or tokens[i].is_(Kind.EXCEPT) and tokens[i].text == "but not"
    return negation and i + 1 < len(tokens) and _mark(tokens[i + 1]) == "before" and (
        i + 2 >= len(tokens) or tokens[i + 2].kind is Kind.SEP)


def _not_before_clause(tokens: list[Token], i: int) -> bool:
    """'..., but not before you have visited Y': 'not before' followed by what must come first."""
    negation = tokens[i].kind is Kind.NEG or tokens[i].is_(Kind.EXCEPT) and tokens[i].text == "but not"
    return negation and i + 2 < len(tokens) and _mark(tokens[i + 1]) == "before" \
        and not _is(tokens, i + 2, Kind.SEP) and not _is_time_link(tokens, i + 1)


def _ordinal_tail(current: list[Token], tokens: list[Token], i: int) -> bool:
    """'..., the living room second and the master bedroom third': an ordinal after a place ends its clause."""
    return tokens[i].kind is Kind.ORD and int(str(tokens[i].value)) > 1 and _ends_with_noun(current) \
        and current[-1].kind is not Kind.NUM and _ends_clause(tokens, i + 1)


def _pair_follows(tokens: list[Token], i: int) -> bool:
    """'key 4 before door 4 and key 5 before door 5': a new 'X before Y' starts after the 'and'."""
    j = i
    while j < len(tokens) and tokens[j].kind in {Kind.DET, Kind.QUANT, Kind.NUM, Kind.ORD, Kind.COLOUR,
                                                  Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.PAIR}:
        j += 1
    return j > i and j < len(tokens) and _mark(tokens[j]) in {"before", "until"}


def _in_closest(current: list[Token]) -> bool:
    return any(t.kind is Kind.CLOSEST for t in current)


def _exclusion_follows(current: list[Token], tokens: list[Token], i: int) -> bool:
    """'closest to red, other than red', 'closest to red (not the red one)', 'closest to red without
    being red': the comma or 'without' stays inside the phrase when a colour to exclude follows."""
    if not _in_closest(current):
        return False
    j = i + 1 if tokens[i].kind is Kind.SEP else i
    if not (_is(tokens, j, Kind.EXCEPT, Kind.BUT, Kind.NEG) or (j < len(tokens) and _mark(tokens[j]) == "without")):
        return False
    j += 1
    while _is(tokens, j, Kind.NEG, Kind.FILLER, Kind.DET, Kind.REL, Kind.PRONOUN, Kind.COLOURWORD):
        j += 1
    return _is(tokens, j, Kind.COLOUR)


def _gerund_subject(token: Token, current: list[Token]) -> bool:
    """'Touching walls is forbidden': the verb that forbids goes with the gerund it is about."""
    verbs = [t for t in current if t.kind is Kind.VERB]
    return isinstance(token.value, Verb) and token.value.action == "avoid" and len(verbs) == 1 \
        and verbs[0] is next(t for t in current if t.kind not in {Kind.FILLER, Kind.AND, Kind.BUT}) \
        and verbs[0].text.split()[0].endswith("ing")


def _linked_avoidance(token: Token, current: list[Token]) -> bool:
    """'the living room remains off-limits', 'stays strictly forbidden': a stay verb right before an
    avoidance only links it to its place (the clause reads it so, :func:`~.clauses._copula`)."""
    last = next((t for t in reversed(current) if t.kind is not Kind.FILLER), None)
    return last is not None and isinstance(last.value, Verb) and last.value.action == "stay" \
        and isinstance(token.value, Verb) and token.value.action == "avoid"


def _particle(token: Token, current: list[Token]) -> bool:
    """'bring them back', 'within 2 s of each observation': the verb belongs to the clause."""
    if token.text == "back" or (token.value == Verb("visit") and current[-1].kind is Kind.VERB):
        return True
    if current[-1].kind is Kind.VERB and current[-1].text in _GET | {"go", "come"}:
        return True  # 'needs to get observed': a passive; 'go stand in ...': one action
    before = [t for t in current[-3:] if t.kind not in {Kind.QUANT, Kind.DET}]
    return bool(before) and before[-1].kind is Kind.PREP and before[-1].text == "of"


_SUBJECT = {Kind.AGENT, Kind.AGENT_NAME, Kind.DET, Kind.QUANT, Kind.ORD, Kind.NUM}


def _cut_before_verb(current: list[Token]) -> int:
    """Where a second verb's clause begins: its modals, negation and subject move with it."""
    cut = len(current)
    while cut > 0 and current[cut - 1].kind in {Kind.FILLER, Kind.NEG, Kind.MARK, Kind.REL}:
        cut -= 1
    agent = max((k for k in range(cut) if current[k].kind in {Kind.AGENT, Kind.AGENT_NAME}), default=None)
    if agent is not None and all(t.kind in _SUBJECT or _mark(t) == "first" for t in current[agent:cut]):
        start = agent
        while start > 0 and (current[start - 1].kind in _SUBJECT - {Kind.NUM} or _mark(current[start - 1]) == "first"):
            start -= 1
        if start > 0 and current[start - 1].kind in {Kind.AND, Kind.BUT}:
            return start - 1 if start - 1 > 0 else start
        cut = start if start > 0 else cut
    return cut


def _merge_noun_phrases(pieces: list[Piece]) -> list[Piece]:
    """Glue list items cut at commas back on: 'the kitchen, the gym and the yellow room'."""
    merged: list[Piece] = []
    for k, piece in enumerate(pieces):
        following = pieces[k + 1] if k + 1 < len(pieces) else None
        if merged and merged[-1].has_verb and piece.link is None:
            piece.tokens = _without_gapped_preposition(piece.tokens)
        if (merged and piece.link is None and not piece.tails and _only_noun_phrase(piece.tokens)
                and merged[-1].sentence == piece.sentence
                and _ends_with_noun(merged[-1].tokens)
                and not (following and following.link in {"until", "before", "after"} and following.sentence == piece.sentence)):
            glue = [] if piece.tokens[0].kind in {Kind.EXCEPT, Kind.AND, Kind.OR} else [Token(Kind.AND, LIST_COMMA)]
            merged[-1].tokens.extend([*glue, *piece.tokens])
            merged[-1].shown.extend([",", *piece.shown])
            merged[-1].tails |= piece.tails
            merged[-1].comma_after = piece.comma_after
        elif merged and _closes_list(merged[-1], piece):
            merged[-1] = merged[-1].followed_by(piece, shown_glue=[","])  # 'goals g1, g2, g3, and g4 all visited'
        elif merged and _ends_list_with_predicate(merged[-1], piece):
            glued = Piece([Token(Kind.AND, "and"), *piece.tokens], piece.sentence, piece.link, piece.tails,
                          piece.comma_after, piece.shown, piece.runs_on)
            merged[-1] = merged[-1].followed_by(glued, shown_glue=[","])  # 'A, B, C and D within 5 s'
        elif merged and piece.link is None and all(t.kind is Kind.PAIR for t in piece.tokens) \
                and merged[-1].sentence == piece.sentence:
            merged[-1].tokens.extend(piece.tokens)  # 'keys before doors (same number)'
            merged[-1].shown.extend(piece.shown)
        elif (merged and piece.link is None and not piece.tails and _verb_only(piece.tokens)
              and merged[-1].sentence == piece.sentence and merged[-1].link is None
              and not merged[-1].has_verb and starts_noun_phrase(_without_fillers(merged[-1].tokens), 0)):
            merged[-1].tokens.extend(piece.tokens)  # 'the room closest to red, but not red, must be visited'
            merged[-1].shown.extend(piece.shown)
            merged[-1].comma_after, merged[-1].runs_on = piece.comma_after, piece.runs_on
        else:
            merged.append(piece)
    return merged


def _gapped_events(pieces: list[Piece]) -> list[Piece]:
    """'prior to passing door 1 you must have touched key 1, | prior to door 2 key 2': a 'before' or
    'after' piece of two numbered places and no verb, after one said in full in its sentence, is that
    one again with its verbs left out: the link's place with the full link's verb, then the main
    clause's place with the main verb (here: before passing door 2, touch key 2)."""
    out: list[Piece] = []
    full: tuple[Piece, Piece] | None = None
    for k, piece in enumerate(pieces):
        following = pieces[k + 1] if k + 1 < len(pieces) else None
        if piece.link in {"before", "after"} and piece.has_verb and following is not None \
                and following.link is None and following.has_verb and following.sentence == piece.sentence:
            full = (piece, following)
        places = [t for t in piece.tokens if t.kind is not Kind.AND]
        if full is not None and piece.link == full[0].link and piece.sentence == full[0].sentence \
                and [t.kind for t in places] == [Kind.NOUN, Kind.NUM, Kind.NOUN, Kind.NUM]:
            link_verbs, main_verbs = ([t for t in p.tokens if t.kind is Kind.VERB] for p in full)
            out.append(Piece([*link_verbs, *places[:2]], piece.sentence, piece.link, piece.tails, full[0].comma_after,
                             piece.shown[:-2], full[0].runs_on))
            out.append(Piece([*main_verbs, *places[2:]], piece.sentence, None, comma_after=piece.comma_after,
                             shown=piece.shown[-2:]))
        else:
            out.append(piece)
    return out


_GAPPED = frozenset({"to", "into", "through"})


def _without_gapped_preposition(tokens: list[Token]) -> list[Token]:
    """'go to the kitchen, or to the dining room': the verb's preposition said again after the list's
    'or' (or 'and') is the verb's, so the item is a noun phrase of the list."""
    if len(tokens) > 2 and tokens[0].kind in {Kind.AND, Kind.OR} and tokens[1].kind is Kind.PREP \
            and tokens[1].text in _GAPPED and starts_noun_phrase(tokens, 2):
        return [tokens[0], *tokens[2:]]
    return tokens


def _without_fillers(tokens: list[Token]) -> list[Token]:
    return [t for t in tokens if t.kind is not Kind.FILLER]


def _closes_list(before: Piece, piece: Piece) -> bool:
    """Whether ``piece`` is the last item of the list ``before`` is cut from, with its predicate (an
    Oxford comma): 'goals g1, g2, g3, | and g4 all visited', 'the kitchen, the gym, | and the bedroom must be visited'."""
    tokens = piece.tokens
    return (piece.link is None and before.sentence == piece.sentence and not before.has_verb and before.link is None
            and any(t.kind in {Kind.AND, Kind.OR} for t in before.tokens)
            and _ends_with_noun(before.tokens) and _only_noun_phrase(_without_fillers(before.tokens))
            and len(tokens) > 1 and tokens[0].kind in {Kind.AND, Kind.OR} and starts_noun_phrase(tokens, 1))


def _ends_list_with_predicate(before: Piece, piece: Piece) -> bool:
    """Whether ``piece`` is the last items of the list ``before`` is cut from, and the predicate or time
    of the whole list: 'the kitchen, the gym, | the bedroom and the dining room must be visited within
    5 s', 'visit room 1, room 2, | room 3 and room 4 within 5 s' (every item is visited within 5 s; after a
    verb only a time may follow, as in 'visit A, | B and C must be avoided' B and C are the subject)."""
    tokens = piece.tokens
    end = 0
    while end < len(tokens) and (tokens[end].kind in _NP_KINDS - {Kind.PREP, Kind.QUANT} or (
            tokens[end].kind is Kind.QUANT and _is(tokens, end - 1, Kind.AND, Kind.OR))):  # '... and both restrooms'
        end += 1
    items, rest = tokens[:end], tokens[end:]
    if piece.link is not None or piece.tails or before.sentence != piece.sentence or before.link is not None \
            or not rest or not starts_noun_phrase(tokens, 0) or not _ends_with_noun(items) \
            or not any(t.kind in {Kind.AND, Kind.OR} for t in items) or not _ends_with_noun(before.tokens):
        return False
    if before.has_verb:
        return _only_a_time(rest)
    return _only_noun_phrase([t for t in _without_fillers(before.tokens) if _mark(t) != "at_end"])  # 'at the end, A, | B and C ...'


_TIME_WORDS = frozenset({Kind.PREP, Kind.NUM, Kind.UNIT, Kind.TIME, Kind.FILLER, Kind.QUANT, Kind.AGENT, Kind.SEP})


def _only_a_time(tokens: list[Token]) -> bool:
    """'(each) within 5 s', 'by some agent at most 5 s': a time and who, no verb, no link."""
    return any(t.kind is Kind.UNIT for t in tokens) and all(
        t.kind in _TIME_WORDS or (t.kind is Kind.MARK and _mark(t) not in LINKS | {"requires"}) for t in tokens)


def _verb_only(tokens: list[Token]) -> bool:
    """A predicate without its subject: 'must be visited for 3 seconds'."""
    return any(t.kind is Kind.VERB for t in tokens) and not any(
        t.kind in {Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.PRONOUN, Kind.AGENT, Kind.AGENT_NAME}
        for t in tokens)


_NP_KINDS = {Kind.DET, Kind.QUANT, Kind.NUM, Kind.ORD, Kind.COLOUR, Kind.COMPARE, Kind.NOUN, Kind.GENERIC,
             Kind.NAME, Kind.PAIR, Kind.AND, Kind.OR, Kind.COLOURWORD, Kind.EXCEPT, Kind.PREP}
_ONE_NP = frozenset(_NP_KINDS - {Kind.AND, Kind.OR, Kind.PREP, Kind.EXCEPT})
"""The words of one noun phrase: no list glue, no preposition, no exception."""


def _only_noun_phrase(tokens: list[Token]) -> bool:
    body = [t for t in tokens if t.kind not in {Kind.AND, Kind.OR} and not t.is_(Kind.SEP, ",") and _mark(t) != "in_order"]
    return bool(body) and all(t.kind in _NP_KINDS or (k == 0 and _mark(t) == "every") for k, t in enumerate(body)) and (
        starts_noun_phrase(body, 0) or body[0].kind is Kind.EXCEPT)


def _ends_with_noun(tokens: list[Token]) -> bool:
    last = [t for t in tokens if t.kind not in {Kind.FILLER, Kind.MARK}]
    return bool(last) and last[-1].kind in {Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.NUM, Kind.COLOUR, Kind.COMPARE}


_LATER = frozenset({"later", "afterwards", "afterward", "after that", "thereafter", "after"})
"""'2 s later': a delay after the visit before, for the clause that follows."""


_PASSIVE = frozenset({"be", "is", "are", "was", "were", "been", "being"})


def _passive_subject(current: list[Token], cut: int) -> int:
    """'the gym must be entered and the kitchen be visited after it': the place before a passive verb
    is its subject, so the cut moves back to the 'and' before that place (when a verb comes earlier)."""
    start = cut
    while start > 0 and current[start - 1].kind in _ONE_NP:
        start -= 1
    names_place = any(t.kind in _PLACE_WORDS for t in current[start:cut])
    joined = start > 0 and current[start - 1].kind in {Kind.AND, Kind.BUT}
    return start - 1 if names_place and joined and any(t.kind is Kind.VERB for t in current[:start - 1]) else cut


def _subject_pronoun(tokens: list[Token], i: int) -> bool:
    """'until it has visited ...', 'then they both go back': 'it' / 'they' is the robot, not a place
    (but 'they must be visited' is about places)."""
    if tokens[i].kind is not Kind.PRONOUN or not (tokens[i].text in {"it", "them"} or tokens[i].value == "they"):
        return False
    j = i + 1
    passive = False
    while _is(tokens, j, Kind.FILLER, Kind.NEG, Kind.QUANT, Kind.NUM, Kind.UNIT) or (
            j < len(tokens) and _mark(tokens[j]) in {"then", "also", "always", "for_good", "first", "finally"}) or (
            _is(tokens, j, Kind.PREP) and tokens[j].text == "to" and _is(tokens, j - 1, Kind.UNIT)):
        passive |= tokens[j].text in _PASSIVE  # 'it has 2 seconds to reach ...'
        j += 1
    return _is(tokens, j, Kind.VERB) and not passive and not _passive_verb(tokens[j].text)


def _passive_verb(text: str) -> bool:
    """'be visited', 'get visited', 'gets observed', 'is to be entered': a passive verb phrase (its
    subject is the place)."""
    words = text.split()
    if words[0] == "been" and len(words) > 1 and words[1] in {"to", "in", "at", "inside", "into"}:
        return False  # 'until it has been to the gym': active
    return any(w in _PASSIVE for w in words) or (words[0] in _GET and len(words) > 1 and words[-1].endswith("ed"))


_GET = frozenset({"get", "gets", "got", "getting", "gotten"})


TOKEN_REWRITES: tuple[Callable[[list[Token]], list[Token]], ...] = (
    _by_doing, _event_said_again, _each_then, _robot_by_its_deed, _or_same_verb, _fronted_object, _participles, _causatives, _besides_that,
    _within_of, _binders, _but_no, _front_exceptions, _announced_lists, _end_states, _first_for_each,
)
"""The sentence shapes :func:`split` rewrites into plain ones before its rules read the tokens, in the
order applied; each reads what the ones before it leave ('the observing rover' is 'that rover' before
'or' and fronted objects are read; 'get X picked up' loses its 'get' before 'but no' looks for the
quantified head it follows)."""
