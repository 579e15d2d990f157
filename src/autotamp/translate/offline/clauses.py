"""Clauses: an instruction cut into simple clauses, each read into what it asks.

A clause has at most one verb ('go to the kitchen', 'stay there for 5 s', 'never enter the
living room'), the regions it names, its times (deadline, duration, period), the robots it is
about, and the connective that links it to its neighbours (then, before, after, until, while,
without).  Clauses without a verb ('then the bedroom') take the verb of the clause before.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from autotamp.translate.offline.lexicon import Kind, Verb
from autotamp.translate.offline.phrases import NounPhrases, Target, starts_noun_phrase
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.text import POSSESSIVE, Token, is_base_form

__all__ = ["Clause", "ClauseError", "Crew", "Deadline", "read_clause", "split"]

LINKS = {"then", "finally", "first", "before", "after", "until", "while", "without", "beforehand"}
"""Markers that link a clause to its neighbours.  Relative clauses ('each robot that gathers an
ingredient', 'whoever gathers one') get the link ``given``: an event the next clause follows."""

_TRAILING = {"then", "finally", "first", "beforehand"}
_TIME_AFTER_MARK = {Kind.NUM, Kind.TIME}
_STARTS_CLAUSE = {Kind.VERB, Kind.NEG, Kind.AGENT, Kind.AGENT_NAME, Kind.REL}


class ClauseError(ValueError):
    """A clause the translator cannot read; the message names its words."""


@dataclass(frozen=True)
class Crew:
    """Which robot(s) a clause is about.

    ``named``: one robot (``name``); ``some``: some robot (``any``); ``every``: each robot
    (``all``); ``group``: each of the robots of the clauses before ('each then returns');
    ``same``: the robot of the clause before ('that robot', 'whoever').
    """

    kind: str
    name: str | None = None


@dataclass(frozen=True)
class Deadline:
    hi: float
    absolute: bool = False
    lo: float = 0.0


@dataclass
class Clause:
    """What one clause asks (see the module docstring)."""

    tokens: list[Token]
    sentence: int
    link: str | None = None
    tails: set[str] = field(default_factory=set)
    negated: bool = False
    verb: Verb | None = None
    target: Target | None = None
    source: Target | None = None
    """What 'bring X to Y' fetches (X) before it goes to ``target`` (Y)."""
    crew: Crew | None = None
    deadline: Deadline | None = None
    duration: float | None = None
    period: float | None = None
    longest: float | None = None
    """N in 'for more than N seconds' (with 'no'/'never': the longest time allowed)."""
    always: bool = False
    may: bool = False
    only: bool = False
    in_order: bool = False
    at_end: bool = False
    binder: bool = False
    optional: bool = False
    """'the bedroom does not need to be visited': it asks for nothing."""
    alternative: Target | None = None
    """For a place named only by a pronoun, the place named before the one it stands for: 'avoid X
    until you have been to Y, then go there' cannot mean Y again."""
    comma_after: bool = False
    runs_on: bool = False
    shown: str = ""
    """The clause as the instruction says it, connectives included."""

    @property
    def words(self) -> str:
        return self.shown or " ".join(t.text for t in self.tokens if t.kind is not Kind.SEP)

    @property
    def is_modifier_only(self) -> bool:
        """'Within ten seconds,' / 'By the end,': times or markers for a neighbouring clause."""
        return self.verb is None and self.target is None and self.crew is None and not self.negated and (
            self.deadline is not None or self.duration is not None or self.period is not None or self.at_end
            or self.always or self.longest is not None)

    @property
    def action(self) -> str | None:
        return self.verb.action if self.verb else None

    @property
    def is_subject_only(self) -> bool:
        return self.crew is not None and self.verb is None and self.target is None and not self.negated


# -- splitting --------------------------------------------------------------------------------


@dataclass
class _Piece:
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


def _is(tokens: list[Token], i: int, *kinds: Kind) -> bool:
    return 0 <= i < len(tokens) and tokens[i].kind in kinds


def _mark(token: Token) -> str | None:
    return str(token.value) if token.kind is Kind.MARK else None


def _ends_clause(tokens: list[Token], i: int) -> bool:
    return i >= len(tokens) or tokens[i].kind in {Kind.SEP, Kind.AND, Kind.OR, Kind.BUT} or (
        _mark(tokens[i]) in LINKS and not _is(tokens, i + 1, *_TIME_AFTER_MARK))


def _starts_clause(tokens: list[Token], i: int) -> bool:
    if i >= len(tokens):
        return False
    token = tokens[i]
    if token.kind in _STARTS_CLAUSE or _mark(token) in LINKS | {"always", "also", "only", "may", "at_end", "within"}:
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
    """'..., and each key is to be entered before ...', '... and ingredient 4 by robot 2': after 'and', a
    place phrase followed by its own (passive) verb or by 'by <robot>' starts a clause of its own
    ('and that every key is taken ...': after the fillers)."""
    while _is(tokens, i, Kind.FILLER):
        i += 1
    if not starts_noun_phrase(tokens, i) or tokens[i].kind is Kind.PRONOUN:
        return False
    j = i
    while _is(tokens, j, *_NP_KINDS - {Kind.AND, Kind.OR, Kind.PREP, Kind.EXCEPT}) or (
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
    while _is(tokens, j, *_SUBJECT_GAP) or (j < len(tokens) and _mark(tokens[j]) in {"also", "only", "always"}):
        j += 1
    return j > gap and _is(tokens, j, Kind.VERB) and _passive_verb(" ".join(t.text for t in tokens[gap:j + 1]))


def _but_no(tokens: list[Token]) -> list[Token]:
    """'every room, but no bedrooms and no restrooms' is 'every room except bedrooms and restrooms'."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        j = k + tokens[k].is_(Kind.SEP, ",")
        if _is(tokens, j, Kind.BUT) and _is(tokens, j + 1, Kind.NEG) and tokens[j + 1].text in {"no", "not"} \
                and starts_noun_phrase(tokens, j + 2) and out and _quantified_head_end(out) == len(out):
            out.append(Token(Kind.EXCEPT, "but not"))
            k = j + 2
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
    if _is(tokens, i + 1, Kind.PREP) and tokens[i + 1].text == "to" and starts_noun_phrase(tokens, i + 2):
        return True  # '..., after to the big blue room'
    if _is(tokens, i + 1, Kind.NOUN, Kind.NAME) and _ends_clause(tokens, i + 2 + _is(tokens, i + 2, Kind.NUM)) \
            and any(t.kind is Kind.VERB for t in tokens[:i]) and not any(
                t.kind is Kind.ORD or _mark(t) in {"finally", "first"} for t in tokens[:i]):
        return True  # 'go kitchen or dining room, after bedroom': no article, no verb: afterwards
    j = i + 1
    while _is(tokens, j, Kind.DET, Kind.QUANT, Kind.AGENT, Kind.AGENT_NAME, Kind.NUM, Kind.FILLER) or (
            _is(tokens, j, Kind.PRONOUN) and tokens[j].value == "they") or (
            j == i + 1 and _is(tokens, j, Kind.PRONOUN) and tokens[j].text == "it" and _is(tokens, j + 1, Kind.FILLER)):
        j += 1  # 'after it should go to bedroom': 'it' is the robot when a modal follows
    return _is(tokens, j, Kind.VERB) and is_base_form(tokens[j].text.split()[0]) and _verbs_ahead(tokens, i) == 1 \
        and (j == i + 1 or any(t.kind in {Kind.AGENT, Kind.AGENT_NAME, Kind.PRONOUN} or t.is_(Kind.QUANT)
                               for t in tokens[i + 1:j]))


def _leading_ordinal(tokens: list[Token], i: int) -> bool:
    """'second the bedroom', 'third, the kitchen': an ordinal (after the first) before a place is a step."""
    return _is(tokens, i, Kind.ORD) and int(str(tokens[i].value)) > 1 and _is(
        tokens, i + 1, Kind.DET, Kind.PREP, Kind.COLOUR, Kind.NAME) and not (
        _is(tokens, i + 1, Kind.SEP) or (_is(tokens, i + 1, Kind.DET) and _is(tokens, i + 2, Kind.AGENT)))


def _first_place_before(pieces: list[_Piece], sentence: int) -> bool:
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
    while _is(tokens, j, *_NP_KINDS - {Kind.AND, Kind.OR, Kind.PREP, Kind.EXCEPT}):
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
    """After a comma: more region names, the last after 'and'/'or' ('o2, o3 and o4')."""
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
            return False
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


def _in_sequence(pieces: list[_Piece], sentence: int) -> bool:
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
    """'for each door enter its key first': the 'for each door' before a verb is a phrase of its own."""
    out: list[Token] = []
    for k, token in enumerate(tokens):
        out.append(token)
        if token.kind is Kind.NOUN and k >= 2 and _is(tokens, k + 1, Kind.VERB) and (
                tokens[k - 1].kind is Kind.QUANT or _mark(tokens[k - 1]) == "every") \
                and tokens[k - 2].is_(Kind.PREP) and tokens[k - 2].text == "for":
            out.append(Token(Kind.SEP, ",", ","))
    return out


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
        if token.is_(Kind.SEP, ".") or token.is_(Kind.SEP, ";"):
            out.append([])
    return [sentence for sentence in out if sentence]


_TOPIC_PRONOUNS = frozenset({"them", "it", "those", "these"})


def _topic(sentence: list[Token]) -> list[Token]:
    """'doors: only after their keys' -> 'doors only after their keys'; 'goals: all of them' -> 'all of goals'.

    A sentence that opens with a place phrase and a colon says what to do with that place: the
    phrase stands for the first pronoun (or a bare 'each': 'goals 1-4: some robot reaches each')
    after the colon, or else heads the rest.
    """
    colon = next((k for k, t in enumerate(sentence) if t.is_(Kind.SEP, ":")), None)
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


_ALSO_EXCEPT = frozenset({"apart from", "besides", "aside from", "other than"})
"""Exception words that also mean 'in addition to' when nothing quantified follows."""


def _quantified_head_end(tokens: list[Token]) -> int | None:
    """The index after the first quantified place phrase ('every room', 'each room'), if any."""
    for k, token in enumerate(tokens):
        if (token.kind is Kind.QUANT and token.value == "all" or _mark(token) == "every") and _is(tokens, k + 1, *_HEAD):
            end = k + 1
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
    """'one of the two: A or B', 'all of the following: A, B' -> 'one of A or B', 'all of A, B'."""
    out: list[Token] = []
    k = 0
    while k < len(tokens):
        out.append(tokens[k])
        if tokens[k].kind is Kind.QUANT:
            j = k + 1
            while _is(tokens, j, Kind.DET, Kind.NUM) or (j < len(tokens) and _mark(tokens[j]) == "after") or (
                    _is(tokens, j, Kind.PRONOUN) and tokens[j].text in {"these", "those"}):
                j += 1  # 'the', 'two', 'following'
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


def _causatives(tokens: list[Token]) -> list[Token]:
    """'send robot 2 to fetch ingredient 4' is 'robot 2 fetch ingredient 4': a verb that sends a robot
    to do something is dropped, with the 'to' before what it does ('send robot 2 to the kitchen' stays);
    'get someone to observe o2 and someone to observe o3': the second robot after 'and' too."""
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
    then the door the key belongs to.  The donkey case marks 'the key' softly: it is paired only if
    it would otherwise be ambiguous (see :meth:`NounPhrases._quantify`)."""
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
        elif owner is not None and token.is_(Kind.PRONOUN) and token.text == "it":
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


def split(tokens: list[Token]) -> list[_Piece]:
    """Cut the instruction into clause-sized pieces at separators, connectives and second verbs."""
    tokens = _but_no(_binders(_within_of(_besides_that(_causatives(_participles(tokens))))))
    tokens = _first_for_each(_end_states(_announced_lists(_front_exceptions(tokens))))
    tokens = [token for sentence in _sentences(tokens) for token in _gapped_ordinals(_topic(_possessives(sentence)))]
    pieces: list[_Piece] = []
    current: list[Token] = []
    shown: list[str] = []
    tails: set[str] = set()
    link: str | None = None
    sentence = 0

    def flush(comma: bool = False, runs_on: bool = False) -> None:
        nonlocal current, shown, tails, link
        if current:
            pieces.append(_Piece(current, sentence, link, tails, comma, shown, runs_on))
            current, shown, tails, link = [], [], set(), None

    skip = 0
    for i, token in enumerate(tokens):
        mark = _mark(token)
        if skip:
            skip -= 1
            continue
        if _not_before_tail(tokens, i) and (current or pieces):
            (pieces[-1].tails if not current else tails).add("not_before")  # 'then Y (not before!)'
            (pieces[-1].shown if not current else shown).append("not before")
            skip = 1
        elif token.kind is Kind.SEP and token.value == "," and _exclusion_follows(current, tokens, i):
            current.append(token)
        elif token.is_(Kind.SEP, ",") and current and any(t.kind is Kind.NEG for t in current) and all(
                t.kind in {Kind.NEG, Kind.FILLER} or _mark(t) in {"always", "also"} for t in current):
            pass  # 'Never, at any point, enter ...': the negation goes with what follows
        elif token.is_(Kind.SEP, ",") and current and any(_mark(t) == "within" for t in current) and all(
                t.kind in {Kind.FILLER, Kind.NUM, Kind.UNIT, Kind.AND} or _mark(t) == "within" for t in current) \
                and pieces and not _ends_clause(tokens, i + 1):
            pass  # '..., and after observing, within 2 s, that rover ...': the deadline goes with what follows
        elif token.is_(Kind.SEP, ",") and current and any(_mark(t) == "at_end" for t in current) and all(
                t.kind is Kind.FILLER or _mark(t) == "at_end" for t in current) and not _ends_clause(tokens, i + 1):
            pass  # 'Please ensure that, at the end, every goal is occupied': the marker goes with what follows
        elif (_closing_at_end(tokens, i) or (token.kind is Kind.VERB and token.value.action == "end"
                                             and _closing_step(tokens, i))) \
                and _in_sequence(pieces, sentence) and all(t.kind in {Kind.AND, Kind.FILLER} for t in current):
            current = []  # 'first A, then B, and finish up in C' / '..., at the end to C': C is the last stop
            link = "finally"
            shown.append(token.text)
        elif mark == "at_end" and _ends_clause(tokens, i + 1) and _in_sequence(pieces, sentence) and _only_noun_phrase(
                [t for t in current if t.kind not in {Kind.AND, Kind.FILLER}]):
            link = "finally"  # 'first A, after that B, and C at the end': C is the last stop
            shown.append(token.text)
        elif token.is_(Kind.FILLER) and token.text == "having" and not current and _is(tokens, i + 1, Kind.VERB):
            link = link or "after"  # 'having observed, ...': once it has observed
            shown.append(token.text)
        elif token.is_(Kind.SEP, ",") and current and next(
                (t for t in reversed(current) if t.kind is not Kind.FILLER), current[-1]).kind in {Kind.OR, Kind.AND} \
                and _aside_then_noun(tokens, i + 1):
            while _is(tokens, i + 1 + skip, Kind.FILLER) or (skip and tokens[i + skip].kind is Kind.FILLER
                                                            and _is(tokens, i + 1 + skip, Kind.SEP) and tokens[i + 1 + skip].value == ","):
                skip += 1  # 'the kitchen or, if you prefer, the dining room': the list goes on, without the aside
        elif token.is_(Kind.SEP, ",") and current and _list_item_ends(current) and _list_continues(tokens, i + 1):
            current.append(token)  # 'o1, o2, o3 and o4 must each be observed': one list, not three clauses
        elif token.is_(Kind.SEP, ":") and current and [t.kind for t in current if t.kind is not Kind.FILLER] == [Kind.VERB] \
                and not any(t.kind is Kind.VERB for t in tokens[i + 1:_next_sep(tokens, i + 1)]):
            pass  # 'Charging: every rover at least every 4 s': the verb of the verbless clause after it
        elif token.kind is Kind.SEP:
            flush(comma=token.value == "," and not _is(tokens, i + 1, Kind.AND, Kind.OR, Kind.BUT))
            sentence += token.value in {".", ";"}
        elif mark == "until" and _is(tokens, i + 1, Kind.MARK) and tokens[i + 1].text == "then" and current \
                and _ends_clause(tokens, i + 2) and not all(t.kind in {Kind.AND, Kind.BUT} for t in current):
            tails.add("until_then")  # 'stay out of the kitchen until then': until the visit said before
            shown.append(f"{token.text} then")
            skip = 1
        elif (_leading_ordinal(tokens, i) or (_is(tokens, i, Kind.ORD) and int(str(token.value)) > 1 and _is(
                tokens, i + 1, Kind.NOUN, Kind.GENERIC) and _first_place_before(pieces, sentence))) \
                and all(t.kind in {Kind.AND, Kind.BUT, Kind.FILLER} for t in current) \
                and pieces and pieces[-1].sentence == sentence:
            current = []  # '..., second the bedroom': the next stop
            link = "then"
            tails.update({"then", f"ord:{token.value}"})
            shown.append(token.text)
        elif _ordinal_tail(current, tokens, i):
            tails.update({"then", f"ord:{token.value}"})  # 'the exercise room first, the living room second'
            shown.append(token.text)
            flush()
        elif token.kind is Kind.NEG and current and current[-1].kind in {Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.NUM} \
                and _is(tokens, i + 1, Kind.VERB) and is_base_form(tokens[i + 1].text.split()[0]) \
                and not any(t.kind is Kind.VERB for t in current[1:]) and not any(t.kind is Kind.NEG for t in current):
            flush()  # 'then bedroom dont go living room': a verbless clause ends before its neighbour's negation
            current.append(token)
            shown.append(token.text)
        elif mark == "requires" and current:
            flush()  # 'each door requires its key (first)': the door only after its key
            link = "after"
            current.append(Token(Kind.MARK, "only", "only"))
            shown.append(token.text)
        elif _not_before_clause(tokens, i) and (current or pieces):
            flush()  # 'go to X, but not before you have visited Y': X only after Y
            link = "after"
            current.append(Token(Kind.MARK, "only", "only"))
            skip = 1
        elif mark == "then" and token.text == "then" and current and all(
                t.kind in {Kind.AGENT, Kind.AGENT_NAME, Kind.NUM, Kind.DET, Kind.QUANT, Kind.ORD} for t in current) \
                and any(t.kind in {Kind.AGENT, Kind.AGENT_NAME} for t in current):
            pass  # 'r1 -> ingredient 1': the robot goes to it
        elif mark == "then" and current and any(t.is_(Kind.PRONOUN, "they") for t in current) and all(
                t.kind in {Kind.AND, Kind.BUT, Kind.QUANT, Kind.FILLER} or t.is_(Kind.PRONOUN, "they") for t in current):
            link = link or "then"  # '..., they then return': the subject stays with its verb
            shown.append(token.text)
        elif mark == "after" and all(t.kind in {Kind.AND, Kind.BUT} for t in current) and pieces \
                and pieces[-1].sentence == sentence and _afterwards(tokens, i):
            current = []
            link = "then"  # '..., after go to the bedroom': afterwards
            shown.append(token.text)
        elif mark == "without" and _exclusion_follows(current, tokens, i):
            current.append(token)
            shown.append(token.text)
        elif mark in LINKS and not (mark in {"before", "after"} and _is_time_link(tokens, i)) and not (
                mark in {"first", "finally"} and _is(tokens, i + 1, Kind.NOUN, Kind.GENERIC, Kind.AGENT, Kind.COLOUR,
                                                     Kind.NUM)):
            if mark in {"first", "finally"} and current and current[-1].kind is Kind.VERB and _is(
                    tokens, i + 1, Kind.PREP, Kind.DET, Kind.NOUN, Kind.NAME, Kind.COLOUR, Kind.QUANT):
                tails.add(mark)  # 'go first to the kitchen', 'take you first to ...'
                shown.append(token.text)
            elif (mark in _TRAILING or mark in {"after", "before"}) and _ends_clause(tokens, i + 1) and current and not all(
                    t.kind in {Kind.AND, Kind.BUT, Kind.FILLER} for t in current):
                tails.add({"after": "then", "before": "beforehand"}.get(mark, mark))  # 'the bedroom after' = afterwards
                if mark in {"first", "finally"}:
                    tails.add("ord:1" if mark == "first" else "ord:99")
                shown.append(token.text)
            elif link in {"after", "before", "until"} and mark in {"first", "then"} and all(
                    t.kind in {Kind.FILLER, Kind.AND, Kind.BUT} or _mark(t) == "only" for t in current):
                shown.append(token.text)  # 'only after you have first visited ...': still the 'after' clause
            elif mark in {"after", "before", "until"} and current and all(
                    t.kind in {Kind.FILLER, Kind.AND, Kind.BUT} or _mark(t) == "only" for t in current):
                link = mark  # 'but only after ...': the words before it go with it
                shown.append(token.text)
            else:
                if mark == "then" and token.text in _LATER and current and current[-1].kind is Kind.UNIT:
                    if not any(_mark(t) in {"within", "max"} for t in current):
                        delay = " ".join(t.text for t in current[-2:])
                        raise ClauseError(f"'{delay} {token.text}': say 'within {delay}' (a delay of exactly "
                                          "that long cannot be said)")
                    tails.add("then")  # 'at most 2 s later, reach ...': the times go with what follows
                only = mark == "then" and (token.text == "only then" or (current and _mark(current[-1]) == "only"))
                if only and current and _mark(current[-1]) == "only":
                    current.pop()
                flush()
                link = mark if link is None or mark in {"until", "before", "after", "without"} else link
                if only and pieces:
                    tails.add("not_before")  # 'A, and only then B': not B before A
                shown.append(token.text)
        elif token.kind in {Kind.AND, Kind.OR, Kind.BUT} and current and not _in_closest(current) and (
                _starts_clause(tokens, i + 1) or current[-1].kind in {Kind.UNIT, Kind.MARK}
                or (tails & _TRAILING and _mark(tokens[i - 1]) in _TRAILING)  # 'A first and B after that'
                or _ordered_pair_follows(tokens, i + 1)  # 'all goals and each key before its door'
                or _leading_ordinal(tokens, i + 1)  # 'first the kitchen and second the bedroom'
                or (not (pieces and pieces[-1].sentence == sentence) and _later_place(tokens, i + 1))
                or (any(t.kind in {Kind.VERB, Kind.AGENT, Kind.AGENT_NAME} for t in current)
                    and _new_subject(tokens, i + 1))
                or (token.kind is Kind.BUT and not starts_noun_phrase(tokens, i + 1))
                or (link in {"before", "until"} and _pair_follows(tokens, i + 1))):
            flush()
        elif token.kind is Kind.REL or (token.kind is Kind.DET and token.text == "that" and current
                                        and current[-1].kind is Kind.AGENT):
            if current and current[-1].kind is Kind.AGENT:
                flush()
                # 'some robot, which then ...', 'by a robot that reaches ...' (its own clause, no main verb after)
                link = "then" if _continues(tokens, i + 1) or _verbs_ahead(tokens, i) == 1 else "given"
                shown.append(token.text)
            elif all(t.kind in {Kind.AND, Kind.BUT} for t in current):  # ', and whichever robot ...'
                current = []
                whoever = token.text.startswith(("whoever", "whichever"))
                if not whoever and pieces and _ends_with_noun(pieces[-1].tokens):
                    tails.add("relative")  # 'the kitchen, which you must reach within 10 s': about the kitchen
                link = "given" if whoever else link or "then"
                shown.append(token.text)
                if whoever:
                    current.append(token)
            else:
                current.append(token)
                shown.append(token.text)
        elif token.kind is Kind.VERB and any(t.kind is Kind.VERB for t in current) and not _particle(token, current) \
                and not _gerund_subject(token, current):
            cut = _cut_before_verb(current)
            carried = current[cut:]
            current = current[:cut]
            shown = shown[:len(shown) - len(carried)]
            flush(comma=True, runs_on=True)  # 'after observing it has to ...': the next clause's verb begins
            current, shown = carried + [token], [t.text for t in carried] + [token.text]
        else:
            current.append(token)
            if token.kind is not Kind.SEP and (shown or token.kind not in {Kind.AND, Kind.OR, Kind.BUT}):
                shown.append(token.text)
    flush()
    return _merge_noun_phrases(pieces)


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


def _merge_noun_phrases(pieces: list[_Piece]) -> list[_Piece]:
    """Glue list items cut at commas back on: 'the kitchen, the gym and the yellow room'."""
    merged: list[_Piece] = []
    for k, piece in enumerate(pieces):
        following = pieces[k + 1] if k + 1 < len(pieces) else None
        if (merged and piece.link is None and not piece.tails and _only_noun_phrase(piece.tokens)
                and merged[-1].sentence == piece.sentence
                and _ends_with_noun(merged[-1].tokens)
                and not (following and following.link in {"until", "before", "after"} and following.sentence == piece.sentence)):
            glue = [] if piece.tokens[0].kind in {Kind.EXCEPT, Kind.AND, Kind.OR} else [Token(Kind.AND, "and")]
            merged[-1].tokens.extend([*glue, *piece.tokens])
            merged[-1].shown.extend([",", *piece.shown])
            merged[-1].tails |= piece.tails
            merged[-1].comma_after = piece.comma_after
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


def _without_fillers(tokens: list[Token]) -> list[Token]:
    return [t for t in tokens if t.kind is not Kind.FILLER]


def _verb_only(tokens: list[Token]) -> bool:
    """A predicate without its subject: 'must be visited for 3 seconds'."""
    return any(t.kind is Kind.VERB for t in tokens) and not any(
        t.kind in {Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.PRONOUN, Kind.AGENT, Kind.AGENT_NAME}
        for t in tokens)


_NP_KINDS = {Kind.DET, Kind.QUANT, Kind.NUM, Kind.ORD, Kind.COLOUR, Kind.COMPARE, Kind.NOUN, Kind.GENERIC,
             Kind.NAME, Kind.PAIR, Kind.AND, Kind.OR, Kind.COLOURWORD, Kind.EXCEPT, Kind.PREP}


def _only_noun_phrase(tokens: list[Token]) -> bool:
    body = [t for t in tokens if t.kind not in {Kind.AND, Kind.OR} and not t.is_(Kind.SEP, ",") and _mark(t) != "in_order"]
    return bool(body) and all(t.kind in _NP_KINDS or (k == 0 and _mark(t) == "every") for k, t in enumerate(body)) and (
        starts_noun_phrase(body, 0) or body[0].kind is Kind.EXCEPT)


def _ends_with_noun(tokens: list[Token]) -> bool:
    last = [t for t in tokens if t.kind not in {Kind.FILLER, Kind.MARK}]
    return bool(last) and last[-1].kind in {Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.NUM, Kind.COLOUR}


# -- reading one clause -----------------------------------------------------------------------

_MEANINGFUL = {Kind.NUM, Kind.ORD, Kind.UNIT, Kind.COLOUR, Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.COMPARE,
               Kind.CLOSEST, Kind.UNKNOWN, Kind.AGENT, Kind.AGENT_NAME, Kind.VERB}


def read_clause(piece: _Piece, phrases: NounPhrases, scene: Scene) -> Clause:
    """Everything ``piece`` says; :class:`ClauseError` naming the words it could not use."""
    tokens = piece.tokens
    clause = Clause(tokens, piece.sentence, piece.link, set(piece.tails), comma_after=piece.comma_after,
                    runs_on=piece.runs_on,
                    shown=" ".join(piece.shown).replace(" ,", ","))
    used: set[int] = set()
    clause.optional = any(t.is_(Kind.FILLER, "optional") for t in tokens)
    _read_times(clause, tokens, used)
    _read_crew(clause, tokens, used, scene)
    _read_verb(clause, tokens, used)
    _read_targets(clause, tokens, used, phrases)
    if clause.target is not None and pronoun_only(tokens):
        clause.alternative = phrases.memory.before_last
    _read_marks(clause, tokens, used)
    if clause.action == "visit" and clause.duration is not None and clause.target is None \
            and clause.verb.concept is None and not clause.negated:  # type: ignore[union-attr]
        clause.verb = Verb("stay")  # '(reached and) occupied for 3 seconds'
    left = [t.text for i, t in enumerate(tokens) if i not in used and (t.kind in _MEANINGFUL or (
        t.kind is Kind.EXCEPT and not (t.text in _ALSO_EXCEPT and all(u.kind is Kind.FILLER for u in tokens[:i]))))]
    if left:
        raise ClauseError(f"could not use {' '.join(repr(w) for w in left)} in '{clause.words}'")
    return clause


def _number(token: Token) -> float:
    return float(str(token.value))


def _read_times(clause: Clause, tokens: list[Token], used: set[int]) -> None:
    """Deadlines ('within 10 s', 'by time 20'), durations ('for 5 s'), periods ('every 4 s')."""
    for i, token in enumerate(tokens):
        if token.kind is not Kind.NUM or i in used:
            continue
        has_unit = _is(tokens, i + 1, Kind.UNIT)
        if not has_unit and _is(tokens, i + 1, Kind.AGENT, Kind.NOUN, Kind.GENERIC):
            continue  # 'by at least one robot', 'by two rovers': a count, not a time
        seconds = _number(token) * (_number(tokens[i + 1]) if has_unit else 1.0)
        before = [j for j in range(max(0, i - 4), i) if j not in used]
        cue = _time_cue(tokens, before)
        if cue is None and not has_unit and not (_is(tokens, i - 1, Kind.TIME) and _is(tokens, i + 1, Kind.MARK)
                                                 and _mark(tokens[i + 1]) in {"within", "max"}):
            continue  # ('at time 20 at the latest' is a deadline)
        span = {i, i + 1} if has_unit else {i}
        after = i + 2 if has_unit else i + 1
        kind, start = cue if cue is not None else ("", i)
        if has_unit and _is(tokens, after, Kind.MARK) and tokens[after].text in _LATER:
            if _is(tokens, after + 1, Kind.MARK) and _mark(tokens[after + 1]) in {"max", "within"}:
                kind = "within"  # '2 s later at most'
                span.add(after + 1)
            elif kind not in {"within", "by"}:
                raise ClauseError(f"'{token.text} {tokens[i + 1].text} {tokens[after].text}': say 'within "
                                  f"{token.text} {tokens[i + 1].text}' (a delay of exactly that long cannot be said)")
        if kind == "" and _is(tokens, after, Kind.MARK) and _mark(tokens[after]) in {"max", "within", "start_ref"}:
            kind = "by" if _mark(tokens[after]) == "start_ref" or _is(tokens, i - 1, Kind.TIME) else "within"
            span.add(after)  # '10 s max', '10 s at most', 'time 20 at the latest' 
            span.add(after)
        elif kind == "" and _is(tokens, after, Kind.PREP) and tokens[after].text == "in" and not _is(
                tokens, after + 1, Kind.DET, Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.PRONOUN):
            kind = "by"
            span.add(after)
        elif kind == "" and any(tokens[j].is_(Kind.VERB) and tokens[j].value.action == "stay" for j in before):
            kind = "for"  # 'after spending five seconds in ...', 'wait 3 s'
        elif kind == "" and any(tokens[j].text in {"have", "has", "got"} for j in before):
            kind = "within"
        if kind == "":
            kind = "for"
        _set_time(clause, kind, seconds, token)
        used.update(span | set(range(start, i)))


_LATER = frozenset({"later", "afterwards", "afterward", "after that", "thereafter", "after"})
"""'2 s later': a delay after the visit before, for the clause that follows."""


def _time_cue(tokens: list[Token], before: list[int]) -> tuple[str, int] | None:
    """The word that says what a number of seconds is: within, by, for, every, before, after."""
    for j in reversed(before):
        token = tokens[j]
        mark = _mark(token)
        if mark in {"within", "every", "before", "after", "longer"}:
            return ("by" if mark == "before" else "after" if mark == "after" else mark), j
        if token.kind is Kind.PREP and token.text in {"by", "for", "in"}:
            return {"by": "by", "for": "for", "in": "within"}[token.text], j
        if token.kind not in {Kind.TIME, Kind.DET, Kind.FILLER} and mark not in {"at_least", "only", "max", "first"}:
            return None
    return None


def _set_time(clause: Clause, kind: str, seconds: float, token: Token) -> None:
    if kind == "for":
        clause.duration = seconds
    elif kind == "every":
        clause.period = seconds
    elif kind == "longer":
        clause.longest = seconds
    elif kind == "after":
        clause.deadline = Deadline(float("inf"), True, seconds)
    else:
        clause.deadline = Deadline(seconds, kind == "by")


def _read_crew(clause: Clause, tokens: list[Token], used: set[int], scene: Scene) -> None:
    """The robot(s) the clause is about: 'robot 2', 'the second robot', 'some robot', 'each rover'."""
    for i, token in enumerate(tokens):
        if i in used:
            continue
        crew: Crew | None = None
        span = {i}
        if token.kind is Kind.AGENT_NAME:
            crew = Crew("named", str(token.value))
        elif token.kind is Kind.AGENT:
            crew, span = _robot_phrase(tokens, i, scene)
        elif token.kind is Kind.REL and token.text.startswith(("whoever", "whichever")):
            crew = Crew("same")
        elif token.kind is Kind.QUANT and token.value == "all" and (
                _is(tokens, i + 1, Kind.VERB, Kind.MARK, Kind.FILLER) or (
                _is(tokens, i + 1, Kind.PRONOUN) and tokens[i + 1].text == "them")) and token.text != "every":
            crew, span = Crew("group"), {i, i + 1} if _is(tokens, i + 1, Kind.PRONOUN) else {i}
        elif token.is_(Kind.PRONOUN, "they") and _subject_pronoun(tokens, i):
            crew = Crew("group")  # 'then they both go back'
        elif token.kind is Kind.PRONOUN and token.text == "them" and scene.multi_agent and clause.crew is None \
                and any(isinstance(t.value, Verb) and t.value.action in {"carry", "return"} for t in tokens):
            crew = Crew("group")
        if crew is not None:
            used.update(span)
            if scene.multi_agent:
                clause.crew = clause.crew or crew
            elif crew.kind == "named" and crew.name not in scene.scenario.agent_names:
                raise ClauseError(f"'{token.text}': this scenario has one robot, {scene.robots[0].name}")


def _robot_phrase(tokens: list[Token], i: int, scene: Scene) -> tuple[Crew, set[int]]:
    span = {i}
    number: int | None = None
    quant: str | None = None
    j = i - 1
    while j >= 0 and (tokens[j].kind in {Kind.DET, Kind.QUANT, Kind.ORD, Kind.MARK, Kind.PREP}
                      or tokens[j].is_(Kind.NEG) and tokens[j].text == "no" or tokens[j].is_(Kind.NUM, 1.0)):
        token = tokens[j]
        if token.kind is Kind.NEG:
            quant = "all"  # 'no rover may ...': every rover must not
            j -= 1
            continue
        if token.kind is Kind.ORD:
            number = int(str(token.value))
        elif _mark(token) == "first":
            number = 1
        elif _mark(token) == "finally" and token.text == "last":
            number = scene.robots[-1].number
        elif token.kind is Kind.QUANT or _mark(token) == "every":
            quant = quant or ("all" if _mark(token) == "every" else str(token.value))  # the nearest decides
        elif token.kind is Kind.DET and token.text in {"a", "an"}:
            quant = quant or "any"
        elif token.kind is Kind.NUM and token.value == 1.0:
            quant = quant or "any"  # '(at least) one robot'
        elif _mark(token) == "at_least":
            pass
        elif token.kind is Kind.PREP and token.text not in {"by", "with", "of"}:
            break
        span.add(j)
        j -= 1
    if _is(tokens, i + 1, Kind.NUM):
        number = int(_number(tokens[i + 1]))
        span.add(i + 1)
    elif _is(tokens, i + 1, Kind.PAIR) and tokens[i + 1].text in _INDEX_WORDS:
        span.add(i + 1)
        return Crew("every"), span  # 'robot i goes to goal i': each robot, to the goal of its number
    if number is not None:
        robot = scene.robot(number)
        if robot is None:
            names = ", ".join(r.name for r in scene.robots)
            have = f"one robot, {names}" if len(scene.robots) == 1 else f"robots {names}"
            raise ClauseError(f"'{tokens[i].text} {number}': this scenario has {have}")
        return Crew("named", robot.name), span
    if quant == "all":
        return Crew("every"), span
    if quant == "any":
        return Crew("some"), span
    if tokens[i].plural:
        return Crew("team"), span  # 'the robots must recharge': as the task says (visits by some, the rest by each)
    return Crew("same"), span


_INDEX_WORDS = frozenset({"i", "j", "k", "n"})
_ALWAYS_MARKS = {"always"}


def _read_verb(clause: Clause, tokens: list[Token], used: set[int]) -> None:
    verbs = [(i, t) for i, t in enumerate(tokens) if t.kind is Kind.VERB and i not in used]
    if len(verbs) > 1 and isinstance(verbs[0][1].value, Verb) and verbs[0][1].value.action == "end" \
            and verbs[1][0] == verbs[0][0] + 1 and verbs[1][1].text.endswith("ing"):
        used.add(verbs[0][0])  # 'end up visiting the living room': eventually visit it
        verbs = verbs[1:]
    if verbs:
        clause.verb = _main_verb([t.value for _, t in verbs])
        used.update(i for i, _ in verbs)


def _read_marks(clause: Clause, tokens: list[Token], used: set[int]) -> None:
    """Negation and the markers that modify the clause (after the phrases took their own words)."""
    for i, token in enumerate(tokens):
        if i in used:
            continue
        mark = _mark(token)
        if token.kind is Kind.NEG:
            if clause.negated and "never" not in {token.text, *(t.text for t in tokens[:i] if t.kind is Kind.NEG)}:
                raise ClauseError(f"'{clause.words}' says 'not' twice; say what must or must not happen")
            clause.negated = True
            used.add(i)
        elif mark in _ALWAYS_MARKS:
            clause.always = True
        elif mark == "may":
            clause.may = True
        elif mark == "only":
            clause.only = True
        elif mark == "in_order":
            clause.in_order = True
        elif mark == "at_end":
            clause.at_end = True
        elif token.kind is Kind.PREP and token.text == "for" and clause.verb is None and (
                _is(tokens, i + 1, Kind.QUANT, Kind.DET) or (i + 1 < len(tokens) and _mark(tokens[i + 1]) == "every")):
            clause.binder = True


def _main_verb(verbs: list[object]) -> Verb:
    """The verb that decides a clause with several ('end up occupied', 'bring it back')."""
    order = ("end", "return", "stay", "avoid", "lock", "pass", "carry", "visit")
    chosen = [v for v in verbs if isinstance(v, Verb)]
    best = min(chosen, key=lambda v: order.index(v.action))
    implied = next((v for v in chosen if v.concept), None)
    if implied is not None and best.action in {"visit", "return"}:
        return implied if best.action == "visit" else Verb("return", implied.concept, implied.recurrent, True)
    return best


def _read_targets(clause: Clause, tokens: list[Token], used: set[int], phrases: NounPhrases) -> None:
    """The regions named; for 'bring it to X' the place after 'to'."""
    found: list[tuple[int, Target]] = []
    i = 0
    while i < len(tokens):
        if i in used or not starts_noun_phrase(tokens, i) or tokens[i].kind is Kind.PREP or _subject_pronoun(tokens, i):
            i += 1
            continue
        read = phrases.read_list(tokens, i, every=_is(tokens, i - 1, Kind.NEG) and tokens[i - 1].text == "no")
        if read is None:
            i += 1
            continue
        target, end = read
        used.update(range(i, end))
        found.append((i, target))
        i = end
    if clause.action in {"carry", "return"} and len(found) > 1:
        destinations = [(i, t) for i, t in found
                        if _is(tokens, i - 1, Kind.PREP) and tokens[i - 1].text in {"to", "into"}] or found[-1:]
        objects = [t for i, t in found if (i, t) not in destinations and tokens[i].kind is not Kind.PRONOUN]
        if clause.action == "carry" and objects:
            clause.source = objects[0]  # 'bring ingredient 1 to the cooking room': fetch it first
        found = destinations
    targets = list(dict.fromkeys(t for _, t in found))
    if len(targets) == 1:
        clause.target = targets[0]
    elif targets:
        parts = tuple(t.single or t for t in targets)
        clause.target = Target("all", parts, words=" and ".join(t.words for t in targets), listed=True)


_PASSIVE = frozenset({"be", "is", "are", "was", "were", "been", "being"})


def _subject_pronoun(tokens: list[Token], i: int) -> bool:
    """'until it has visited ...', 'then they both go back': 'it' / 'they' is the robot, not a place
    (but 'they must be visited' is about places)."""
    if tokens[i].kind is not Kind.PRONOUN or not (tokens[i].text in {"it", "them"} or tokens[i].value == "they"):
        return False
    j = i + 1
    passive = False
    while _is(tokens, j, Kind.FILLER, Kind.NEG, Kind.QUANT, Kind.NUM, Kind.UNIT) or (
            j < len(tokens) and _mark(tokens[j]) in {"then", "also", "always"}) or (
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


def pronoun_only(tokens: list[Token]) -> bool:
    """Whether a clause names its place only by a pronoun ('stay there')."""
    return any(t.kind is Kind.PRONOUN for t in tokens) and not any(
        t.kind in {Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR} for t in tokens)

