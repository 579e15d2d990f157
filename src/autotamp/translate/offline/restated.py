"""Restated counts: a number (or a description) that only says again which places the sentence names anyway.

"Visit three rooms in strict sequence: first the exercise room, next the living room and lastly the
master bedroom", "make your way to one of two rooms, the kitchen or the dining room", "grab each key
before its door (3 of em)" say how many places there are; the places themselves are named beside the
count.  Read as a description, "three rooms" would mean three of the eight rooms.  :func:`drop_restated`
removes such a count, on the tokens before they are cut into clauses, where one rule of
:data:`RESTATEMENTS` finds it and its sentence bears it out:

- a *count head* ("three rooms", "3 stops", "one of two rooms", "two observation spots") right before a
  list, or before a predicate and a colon ("three rooms must be visited: A, B and C"): dropped when the
  list names exactly that many places;
- *all of the places named* ("Hit A, B and C. All three, in any order."): 'all' and a count that is the
  number of places named before it;
- a *count aside* ("(3 of em)", "all seven of em", "there are seven of each", "that's four:"), between
  separators after a kind of place: dropped when the scene has exactly that many of a kind the sentence
  named before it (or, before a colon, the list after it names that many);
- *the following* places ("each of the following rooms: A, B and C"), a head the list after the colon
  names;
- a *description, then its places* ("every room that is neither a bedroom nor a restroom, namely A,
  B and C"): the places, said one by one after a comma;
- a *quantified kind, then its places* ("each of the goal regions along the top wall, g1, g2, g3 and
  g4, should be ..."): every place of the kind by name, between commas; the list goes;
- a *general head, then its places* ("all of the common areas: the kitchen, the dining room and the
  gym"): a quantified 'rooms' or 'areas' before a colon or comma and two or more places; the head goes.

A count the sentence does not bear out stays, and is read (or refused) as before.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from autotamp.translate.offline.lexicon import VISIT_NOUNS, Kind
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.text import Token

__all__ = ["RESTATEMENTS", "Restatement", "drop_restated", "listed_places"]

_PLACE_HEADS = frozenset({Kind.NOUN, Kind.NAME})
_NOUN_PHRASE = frozenset({Kind.DET, Kind.COLOUR, Kind.COLOURWORD, Kind.COMPARE, Kind.NOUN, Kind.NAME, Kind.GENERIC,
                          Kind.QUANT, Kind.ORD, Kind.NUM})
_LIST_GLUE = frozenset({Kind.SEP, Kind.AND, Kind.OR, Kind.FILLER})
_LIST_MARKS = frozenset({"then", "first", "finally", "also"})
"""Marks a list of places may hold between its items ('first the gym, next the kitchen, and lastly ...')."""
_ITEM_PREPOSITIONS = frozenset({"to", "at", "in", "into"})
"""May open an item of a list ('to the kitchen, to the gym'), not follow a place ('the gym in the east')."""
_ITEM_RELATIVES = frozenset({"which", "where"})
"""Open, after a comma, a relative clause about the item before it, which the list passes over."""


@dataclass(frozen=True)
class Restatement:
    """One shape of restatement: ``find`` gives the span ``(start, stop)`` of the restating words that
    the token at ``i`` opens (or counts: the span may start a word or two before it) when the sentence
    bears them out, else None.  Each rule has its rows in ``tests/translate/test_offline_restated.py``."""

    name: str
    find: Callable[[Sequence[Token], int, Scene], tuple[int, int] | None]


_INDEXED = frozenset({Kind.AGENT, Kind.AGENT_NAME, Kind.NOUN, Kind.NAME, Kind.GENERIC})
"""A number right after these is an index ('robot 2 visits o1', 'room 3'), not a count."""


def _is_count(tokens: Sequence[Token], i: int) -> bool:
    token = tokens[i]
    return token.kind is Kind.NUM and isinstance(token.value, float) and token.value.is_integer() \
        and token.value >= 2 and not (i > 0 and tokens[i - 1].kind in _INDEXED)


def _counted_noun(token: Token) -> bool:
    """'rooms', 'places', 'stops', 'observation spots': a plural word for places, in general or of a kind."""
    return (token.kind in {Kind.GENERIC, Kind.NOUN} and token.plural) or token.text in VISIT_NOUNS


def _after_colon(tokens: Sequence[Token], start: int) -> int | None:
    """Where the list after the sentence's colon starts, when no place is named before the colon
    ('three rooms must be visited, in any order: A, B and C')."""
    for j in range(start, len(tokens)):
        if tokens[j].ends_sentence or tokens[j].kind in _PLACE_HEADS:
            return None
        if tokens[j].is_(Kind.SEP, ":"):
            return j + 1
    return None


def listed_places(tokens: Sequence[Token], start: int) -> int:
    """How many places the list from ``start`` names: runs of noun-phrase words with a place's name
    in them, between separators, 'and', 'or' and list marks, up to a verb or the sentence's end.  A list
    that names no place by name counts the places it names by number ('room 5, room 6 and room 7'); a
    number beside a name ('the gym, room 6,') says it again.  A list whose first item opens with 'to' may
    open every item so ('to the kitchen, to the gym'); a relative clause after an item's comma is about
    that item ('the kitchen, which must be reached within 10 s, and then the dining room').  After a colon,
    semicolons may part the items ('three rooms: the gym; the kitchen; the bedroom'), and so may a
    semicolon before 'then' anywhere ('two stops, in order: the gym; then the kitchen')."""
    named, numbered, in_place, by_preposition, i = 0, 0, False, False, start
    opened_after_comma = False  # the item being read opened right after a comma: it may be a verb's subject
    after_colon = start > 0 and tokens[start - 1].is_(Kind.SEP, ":")
    while i < len(tokens) and not (tokens[i].ends_sentence and not _semicolon_in_list(tokens, i, after_colon)):
        token = tokens[i]
        if token.kind in _NOUN_PHRASE:
            if token.kind in _PLACE_HEADS and not in_place:
                named, in_place = named + 1, True
                opened_after_comma = _opened_after_comma(tokens, i, start)
            elif token.kind is Kind.NUM and i > start and tokens[i - 1].kind is Kind.GENERIC and not tokens[i - 1].plural \
                    and not in_place:
                numbered, in_place = numbered + 1, True
        elif token.kind in _LIST_GLUE or (token.kind is Kind.MARK and token.value in _LIST_MARKS):
            in_place = False
            opened_after_comma &= token.kind is Kind.FILLER  # '..., the bedroom is to be entered': still its subject
        elif token.kind is Kind.PREP and token.text in _ITEM_PREPOSITIONS and not in_place and (i == start or by_preposition):
            by_preposition = True  # 'four visits are required: to the kitchen, to the gym, ...': each item says where to
        elif token.kind is Kind.REL and token.text in _ITEM_RELATIVES and i > start \
                and tokens[i - 1].is_(Kind.SEP, ","):
            while i + 1 < len(tokens) and tokens[i + 1].kind is not Kind.SEP:
                i += 1  # 'first the kitchen, which must be reached within 10 s, and then ...': about the item before it
        elif token.kind is not Kind.MARK:
            if token.kind is Kind.VERB and opened_after_comma and named > 1:
                named -= 1  # '..., the pink bedroom, the living room remains forbidden': a clause of its own
            break  # a verb, a preposition, a negation: the list has ended
        i += 1
    return named or numbered


def _semicolon_in_list(tokens: Sequence[Token], i: int, after_colon: bool) -> bool:
    """Whether the ';' at ``i`` parts two items of a list rather than two sentences: after a colon, or
    before 'then' and a place ('the gym; then the kitchen')."""
    return tokens[i].value == ";" and (after_colon or (
        i + 2 < len(tokens) and tokens[i + 1].is_(Kind.MARK, "then") and tokens[i + 2].kind in _NOUN_PHRASE))


def _opened_after_comma(tokens: Sequence[Token], i: int, start: int) -> bool:
    """Whether the noun phrase of the place at ``i`` opens right after a comma (not after 'and' or 'or')."""
    k = i - 1
    while k >= start and tokens[k].kind in _NOUN_PHRASE:
        k -= 1
    return k >= start and tokens[k].is_(Kind.SEP, ",")


def _count_head(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'three rooms in sequence: first A, next B, lastly C', 'one of two rooms, A or B'."""
    if not _is_count(tokens, i) or i + 1 >= len(tokens) or not _counted_noun(tokens[i + 1]):
        return None
    start = i - 1 if i > 0 and tokens[i - 1].kind is Kind.DET else i
    if start > 0 and tokens[start - 1].is_(Kind.QUANT, "any") and tokens[start - 1].text.endswith(" of"):
        start -= 1  # 'one of two rooms, A or B': the 'or' of the list makes the choice
    after = i + 2
    while after < len(tokens) and (tokens[after].kind in {Kind.MARK, Kind.FILLER, Kind.SEP}) and not tokens[after].ends_sentence:
        after += 1
    colon = _after_colon(tokens, i + 2)
    named = {listed_places(tokens, after), listed_places(tokens, colon) if colon is not None else 0}
    return (start, i + 2) if int(tokens[i].value) in named else None


def _all_of_them(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'Hit the gym, the kitchen, the bedroom. All three, in any order.', '..., visiting all three', 'all 3
    required': 'all' and a count with no noun after it (fillers may follow), when the instruction has named exactly that many places before
    it; a verb right before it (and the fillers before that verb) goes with it."""
    if not (_is_count(tokens, i) and i > 0 and tokens[i - 1].is_(Kind.QUANT, "all")):
        return None
    if i + 1 < len(tokens) and not (tokens[i + 1].kind in {Kind.SEP, Kind.FILLER} or tokens[i + 1].text in _OF_WHAT
                                    or tokens[i + 1].text == "of"):
        return None
    stop = i + 1 + (i + 1 < len(tokens) and tokens[i + 1].text == "of") + (
        i + 2 < len(tokens) and tokens[i + 1].text == "of" and tokens[i + 2].text in _OF_WHAT)
    while stop < len(tokens) and tokens[stop].kind is Kind.FILLER:
        stop += 1  # 'all 3 required', 'all three please'
    start = i - 1
    if start > 0 and tokens[start - 1].kind is Kind.VERB:
        before = start - 2
        while before >= 0 and tokens[before].kind is Kind.FILLER:
            before -= 1  # ', just get all three'
        if before < 0 or tokens[before].kind is Kind.SEP:
            start = before + 1  # ', visiting all three.'
    named = {(t.text, tokens[k + 1].value if k + 1 < len(tokens) and tokens[k + 1].kind is Kind.NUM else None)
             for k, t in enumerate(tokens[:start]) if t.kind in _PLACE_HEADS}
    closed = stop >= len(tokens) or tokens[stop].kind is Kind.SEP
    return (start, stop) if closed and len(named) == int(tokens[i].value) else None


def _count_aside(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'each key before its door (3 of em)', 'keys before their doors, all seven of them', 'for every
    door, its key first, there are seven of each', 'every goal, there are four, ...', 'that's four: A, B, C, D',
    'each key before the matching door (all five keys)'."""
    if not _is_count(tokens, i):
        return None
    start, stop = i, i + 1
    if i > 0 and tokens[i - 1].is_(Kind.QUANT, "all"):
        start = i - 1
    while start > 0 and (tokens[start - 1].kind is Kind.FILLER or tokens[start - 1].is_(Kind.DET) and tokens[start - 1].text == "that"):
        start -= 1  # 'there are seven', 'that is four'
    counted: str | None = None
    if stop < len(tokens) and tokens[stop].text == "of":
        stop += 1 + (stop + 1 < len(tokens) and tokens[stop + 1].text in _OF_WHAT)
    elif start < i and stop < len(tokens) and tokens[stop].kind is Kind.NOUN and tokens[stop].plural:
        counted, stop = str(tokens[stop].value), stop + 1  # '(all five keys)' after 'each key'
    elif start == i:
        return None  # a bare number is a count of something, not an aside
    closed = stop >= len(tokens) or tokens[stop].kind is Kind.SEP
    if start > 1 and tokens[start - 1].kind is Kind.AND and tokens[start - 2].kind is Kind.SEP:
        start -= 1  # ', and there are seven of each'
    opened = start == 0 or tokens[start - 1].kind is Kind.SEP
    if not (closed and opened):
        return None
    if stop < len(tokens) and tokens[stop].is_(Kind.SEP, ":"):
        return (start, stop + 1) if listed_places(tokens, stop + 1) == int(tokens[i].value) else None
    sentence = _sentence_start(tokens, i)
    kinds = {t.value for t in tokens[sentence:start] if t.kind is Kind.NOUN and isinstance(t.value, str)}
    if counted is not None:  # the kind counted must be every one of a kind said before: 'each key', 'its key'
        kinds = {counted} if _quantified(tokens[sentence:start], counted) else set()
    counts = {len(scene.places_of(kind)) for kind in kinds}
    return (start, stop) if int(tokens[i].value) in counts else None


def _sentence_start(tokens: Sequence[Token], i: int) -> int:
    """Where the sentence of token ``i`` starts: after the last '.' or ';' before it."""
    while i > 0 and not tokens[i - 1].ends_sentence:
        i -= 1
    return i


def _quantified(tokens: Sequence[Token], kind: str) -> bool:
    """Whether ``tokens`` name every place of ``kind``: 'each key', 'every door', 'its key', 'all keys'."""
    return any(t.kind is Kind.NOUN and t.value == kind and k > 0 and (
        tokens[k - 1].kind in {Kind.QUANT, Kind.PAIR} or tokens[k - 1].is_(Kind.MARK, "every"))
        for k, t in enumerate(tokens))


_OF_WHAT = frozenset({"them", "each", "those", "these"})
"""What a count aside counts after 'of': '7 of them', 'seven of each'."""


def _following_head(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'each of the following rooms (in any order): A, B and C', 'the following three rooms: A; B; C': the
    list after the colon (or a dash, written as a comma) is the places (as many as a count says)."""
    if not (tokens[i].is_(Kind.DET) and tokens[i].text == "the" and i + 2 < len(tokens) and tokens[i + 1].text == "following"):
        return None
    head = i + 3 if _is_count(tokens, i + 2) and i + 3 < len(tokens) else i + 2
    if not (tokens[head].kind in {Kind.GENERIC, Kind.NOUN} and tokens[head].plural):
        return None
    colon = next((j for j in range(head + 1, len(tokens)) if tokens[j].kind is Kind.SEP and tokens[j].text in {":", ".", ";"}), None)
    if head + 1 < len(tokens) and tokens[head + 1].is_(Kind.SEP, ",") and listed_places(tokens, head + 2) >= 2:
        colon = head + 1  # 'the following spaces — A, B and C —'
    if colon is None or tokens[colon].text not in {":", ","}:
        return None
    listed = listed_places(tokens, colon + 1)
    if listed < 2 or (head > i + 2 and listed != int(tokens[i + 2].value)):
        return None
    start = i - 1 if i > 0 and tokens[i - 1].kind is Kind.QUANT and tokens[i - 1].text.endswith(" of") else i
    return start, head + 1


def _described_then_listed(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'every room that is neither a bedroom nor a restroom, namely the kitchen, the gym, ...', 'all the
    rooms except the bedrooms, it means A, B and C', 'every room but the bedrooms, namely ...', 'the four
    rooms that are not bedrooms: A, B, C and D': a quantified (or counted) kind of place with a relative
    clause or an exception, then a comma or colon and the places it means, one by one (as many as it
    counts).  After an exception only a colon will do (normalisation writes 'namely' and 'that is' so):
    'every room except the gym, the kitchen and the bedroom' lists the exceptions."""
    quantified = tokens[i].is_(Kind.QUANT, "all") or (tokens[i].kind is Kind.MARK and tokens[i].value == "every")
    counted = tokens[i].kind is Kind.DET and i + 1 < len(tokens) and _is_count(tokens, i + 1)
    j = i + 1 + counted
    while j < len(tokens) and tokens[j].kind is Kind.DET:
        j += 1
    if not (quantified or counted) or j >= len(tokens) or tokens[j].kind not in {Kind.GENERIC, Kind.NOUN}:
        return None
    excepted = j + 2 < len(tokens) and tokens[j + 1].kind in {Kind.EXCEPT, Kind.BUT} \
        and tokens[j + 2].kind is not Kind.SEP
    described = j + 1 < len(tokens) and (tokens[j + 1].kind in {Kind.REL, Kind.EXCEPT, Kind.BUT}
                                         or (tokens[j + 1].is_(Kind.DET) and tokens[j + 1].text == "that"))
    cut = next((k for k in range(j + 1, len(tokens)) if tokens[k].kind is Kind.SEP), None)
    if not described or cut is None or tokens[cut].text not in ({":"} if excepted else {",", ":"}) \
            or any(t.kind is Kind.VERB for t in tokens[j + 1:cut]):
        return None  # 'every room except the gym, the kitchen and the bedroom': one list of exceptions
    listed = listed_places(tokens, cut + 1)
    if listed < 2 or (counted and listed != tokens[i + 1].value):
        return None
    return _fronted_exception(tokens, i), cut + 1


def _fronted_exception(tokens: Sequence[Token], i: int) -> int:
    """Where a description at ``i`` starts, with the exception its sentence opens with ('Apart from the
    bedrooms, which need not be visited, | all remaining rooms, namely ...'): the exception is part of it."""
    start = _sentence_start(tokens, i)
    if start < i and tokens[start].kind is Kind.EXCEPT and tokens[i - 1].is_(Kind.SEP, ",") \
            and not any(t.kind in {Kind.VERB, Kind.QUANT} for t in tokens[start:i]):
        return start
    return i


def _kind_then_its_places(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'each of the blue goal regions along the top wall, g1, g2, g3 and g4, should be ...': a
    quantified kind of place, then, from the comma at ``i``, every place of that kind by name or by kind and
    number ('every goal (goal 1, goal 2, goal 3 and goal 4)'; the list goes)."""
    if not tokens[i].is_(Kind.SEP, ","):
        return None
    j = i - 1
    while j >= 0 and tokens[j].kind in {Kind.COLOUR, Kind.COMPARE}:
        j -= 1
    if j < 1 or tokens[j].kind is not Kind.NOUN or not isinstance(tokens[j].value, str):
        return None
    kind, j = tokens[j].value, j - 1
    while j >= 0 and tokens[j].kind in {Kind.DET, Kind.COLOUR, Kind.COMPARE}:
        j -= 1
    if j < 0 or not (tokens[j].kind is Kind.QUANT or (tokens[j].kind is Kind.MARK and tokens[j].value == "every")):
        return None
    places = scene.places_of(kind)
    numbered = {p.number: p.name for p in places if p.number is not None}
    names, k = set(), i + 1
    while k < len(tokens):
        if tokens[k].kind is Kind.NAME:
            names.add(str(tokens[k].value))
        elif tokens[k].is_(Kind.NOUN, kind) and k + 1 < len(tokens) and tokens[k + 1].kind is Kind.NUM \
                and (name := numbered.get(int(float(tokens[k + 1].value)))) is not None:  # type: ignore[arg-type]
            names.add(name)  # 'goal 1', said by its kind and number
            k += 1
        elif not (tokens[k].kind is Kind.AND or tokens[k].is_(Kind.SEP, ",")):
            break
        k += 1
    if tokens[k - 1].is_(Kind.SEP, ","):
        k -= 1  # the comma that closes the list stays: it ends the clause before what follows
    return (i, k) if len(names) >= 2 and names == {p.name for p in places} else None


_BEFORE_A_BARE_HEAD = frozenset({Kind.FILLER, Kind.VERB, Kind.PREP, Kind.SEP})
"""What may stand right before a plural general word with no determiner of its own ('coverage of | areas')."""


def _general_head_then_places(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'tour all of the common areas: the kitchen, the dining room, the living room and the gym': a
    quantified (or definite) plural general word for places ('rooms', 'areas'), then a colon or comma
    and two or more places one by one; the head only announces them (the list goes on to the sentence's verb)."""
    quantified = tokens[i].is_(Kind.QUANT, "all") or (tokens[i].kind is Kind.MARK and tokens[i].value == "every")
    bare = tokens[i].kind is Kind.GENERIC and (i == 0 or tokens[i - 1].kind in _BEFORE_A_BARE_HEAD)
    if not (quantified or bare or (tokens[i].kind is Kind.DET and tokens[i].text == "the")):
        return None  # 'the common areas, A, B and C', 'coverage of common areas: A, B': the plural is every one
    j = i + 1 if not bare else i
    while j < len(tokens) and tokens[j].kind is Kind.DET:
        j += 1
    if j + 1 >= len(tokens) or not (tokens[j].kind is Kind.GENERIC and tokens[j].plural) \
            or not (tokens[j + 1].kind is Kind.SEP and tokens[j + 1].text in {":", ","}):
        return None
    return (i, j + 2) if listed_places(tokens, j + 2) >= 2 else None


def _pair_item(tokens: Sequence[Token], k: int) -> tuple[tuple[object, object], int] | None:
    """'key 1 for door 1', 'key 2 opens door 2', 'key 3 door 3', 'key 4 before door 4': two kinds of place
    with one number; the kinds, and where the item stops."""
    if not (k + 1 < len(tokens) and tokens[k].kind is Kind.NOUN and tokens[k + 1].kind is Kind.NUM):
        return None
    j = k + 2
    while j < min(k + 4, len(tokens)) and (tokens[j].kind in {Kind.PREP, Kind.VERB}
                                           or tokens[j].is_(Kind.MARK, "before")):
        j += 1  # 'key 1 for door 1', 'door 1 waits on key 1', 'key 1 before door 1'
    if not (j + 1 < len(tokens) and tokens[j].kind is Kind.NOUN and tokens[j + 1].kind is Kind.NUM) \
            or tokens[j + 1].value != tokens[k + 1].value or tokens[j].value == tokens[k].value:
        return None
    return (tokens[k].value, tokens[j].value), j + 2


_PAIR_RANGE = frozenset({"until", "till", "to", "through"})
"""May join the first pair to the last: 'key 1 for door 1 until key 5 for door 5'."""


def _pairs_said_one_by_one(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'grab each key before going through its door, key 1 for door 1 and so on up to 5': after a
    pairing ('its door') in its sentence, from the comma or colon at ``i`` to the sentence's end or the
    next comma, its pairs by number (the same two kinds, one number each, at least two pairs or one and
    'and so on up to 5'): they go.  The pairing may end the clause ('its door, key 1 ...', 'its key first,
    key 1 ...') or come before it ('before its matching key has been picked up (key 1 before door 1, ...)')."""
    if not (tokens[i].kind is Kind.SEP and tokens[i].text in {",", ":"} and _pairing_before(tokens, i)):
        return None
    kinds: set[tuple[object, object]] = set()
    pairs, k = 0, i + 1
    while (item := _pair_item(tokens, k)) is not None:
        kinds.add(item[0])
        pairs, k = pairs + 1, item[1]
        while k < len(tokens) and (tokens[k].kind is Kind.AND or tokens[k].is_(Kind.SEP, ",")
                                   or tokens[k].text in _PAIR_RANGE):
            k += 1
    if k < len(tokens) and tokens[k].kind is Kind.MARK and tokens[k].value == "etc":
        pairs, k = pairs + 1, k + 1
        while k < len(tokens) and tokens[k].kind in {Kind.PREP, Kind.NOUN, Kind.NUM, Kind.AND}:
            k += 1
    while k > i + 1 and (tokens[k - 1].is_(Kind.SEP, ",") or tokens[k - 1].kind is Kind.AND):
        k -= 1  # the comma that closes the list stays, and the 'and' after it
    ends = k >= len(tokens) or tokens[k].kind is Kind.SEP
    return (i, k) if len(kinds) == 1 and pairs >= 2 and ends else None


def _pairing_before(tokens: Sequence[Token], i: int) -> bool:
    """Whether a pairing ('its door') comes before index ``i`` in its sentence, with no number after it
    (the list at ``i`` is the first to number its places)."""
    return any(tokens[k].kind is Kind.PAIR and tokens[k + 1].kind is Kind.NOUN
               and not any(t.kind is Kind.NUM for t in tokens[k + 2:i])
               for k in range(_sentence_start(tokens, i), i - 1))


def _pairing_then_its_kind(tokens: Sequence[Token], i: int, scene: Scene) -> tuple[int, int] | None:
    """'keep out of each door until you have been in its key (keys 1 to 7)': right after a pairing
    ('its key'), from the comma at ``i``, every place of its kind, or of a kind the sentence says 'each'
    of ('each key before its door (keys 1-5)'), by number ('keys 1, 2 and 3') or by name, up to the next
    separator: they go (read with the pairing, they would make every door wait for every key)."""
    if not (tokens[i].is_(Kind.SEP, ",") and i >= 2 and tokens[i - 1].kind is Kind.NOUN and tokens[i - 2].kind is Kind.PAIR):
        return None
    kind = tokens[i - 1].value
    k = i + 1
    named: set[str] = set()
    numbers: set[float] = set()
    sentence = _sentence_start(tokens, i)
    if k < len(tokens) and tokens[k].kind is Kind.NOUN and tokens[k].plural and (
            tokens[k].value == kind or _quantified(tokens[sentence:i], str(tokens[k].value))):
        kind = tokens[k].value  # 'its key (keys 1 to 7)', 'each key before its door (keys 1-5)'
        k += 1
        while k < len(tokens) and (tokens[k].kind in {Kind.NUM, Kind.AND}):
            if tokens[k].kind is Kind.NUM:
                numbers.add(float(tokens[k].value))
            k += 1
    while k < len(tokens) and (tokens[k].kind in {Kind.NAME, Kind.AND}):
        if tokens[k].kind is Kind.NAME:
            named.add(str(tokens[k].value))
        k += 1
    places = scene.places_of(str(kind))
    every = named == {p.name for p in places} if named else \
        all(p.number is not None for p in places) and numbers == {float(p.number) for p in places if p.number is not None}
    closed = k >= len(tokens) or tokens[k].kind is Kind.SEP
    return (i, k) if places and every and closed and (named or numbers) else None


RESTATEMENTS: tuple[Restatement, ...] = (
    Restatement("count head before its list", _count_head),
    Restatement("count aside after a kind", _count_aside),
    Restatement("all of the places named", _all_of_them),
    Restatement("'the following' before its list", _following_head),
    Restatement("a description, then its places", _described_then_listed),
    Restatement("a quantified kind, then its places", _kind_then_its_places),
    Restatement("a general head, then its places", _general_head_then_places),
    Restatement("a pairing, then its pairs", _pairs_said_one_by_one),
    Restatement("a pairing, then every place of its kind", _pairing_then_its_kind),
)
"""The shapes of restatement, tried in this order at each token."""


def drop_restated(tokens: Sequence[Token], scene: Scene) -> list[Token]:
    """``tokens`` without the counts and descriptions that only restate the places their sentence names."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        span = next((s for rule in RESTATEMENTS if (s := rule.find(tokens, i, scene)) is not None), None)
        if span is None:
            out.append(tokens[i])
            i += 1
            continue
        del out[len(out) - (i - span[0]):]
        i = span[1]
    return out
