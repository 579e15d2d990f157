"""Noun phrases: which regions 'both blue rooms', 'the smaller blue room', 'key 2', 'every room
except the kitchen' or 'the room whose colour is closest to red but not red' refer to.

A phrase is read into a :class:`Description` (determiner, quantity, colours, concept, numbers,
comparative, exceptions, ...) and then grounded against the scene's regions into a
:class:`Target`: the regions, and whether the instruction means all of them, any one of them or
any ``k`` of them.  Grounding refuses (:class:`GroundingError`) rather than guessing when a
phrase matches nothing or, being singular, matches several regions.

Colours are read with :mod:`~.colours` against the scene's colours: 'the teal room' is the region
whose colour is nearest teal among those sharing a basic colour with it, and a colour that no
region's colour shares one with ('the orange room' among red and yellow rooms) is refused.
A colour stands before the place ('the jade-tinted chamber') or after it ('a room washed in
vermilion', 'two rooms of a reddish shade', 'the washroom that is red'); alone it names a place
only when it is a basic colour term or a colour of the scene ('go to the red'), since most colour
names are also things ('the sand', 'the sky').  Plural and counted colours: 'the yellow ones' is
every yellow region; 'two rooms of a reddish shade', with no article, is any two of the regions
that colour means (as 'any two rooms' is), where 'the two red rooms' must be exactly two.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from autotamp.translate.offline.colours import matching, nearest, shade
from autotamp.translate.offline.lexicon import FACILITY_CONCEPTS, OTHERS, Kind, Position
from autotamp.translate.offline.positions import PositionError, placed
from autotamp.translate.offline.scene import EXACT, NO_MATCH, Place, Scene
from autotamp.translate.offline.text import LIST_COMMA, Token

__all__ = ["Description", "GroundingError", "Memory", "NounPhrases", "Target", "starts_noun_phrase"]


class GroundingError(ValueError):
    """A phrase names no region of the scene, or more than one where it means one."""


@dataclass(frozen=True)
class Target:
    """Regions an instruction refers to: all of ``parts`` (``all``), any one (``any``) or any ``k``.

    Parts are region names or nested targets ('either both blue rooms or the kitchen').
    ``paired`` marks 'its door' / 'the matching key': each member goes with the member of another
    target that has the same number (``pairing`` "number"), or with the robot it lies straight above
    the start of ("above": 'the goal directly above its starting position').
    """

    mode: str
    parts: tuple[Target | str, ...]
    k: int = 0
    paired: bool = False
    words: str = ""
    listed: bool = False
    """Whether the parts were listed one by one ('the kitchen, the gym and the bedroom'): a list that
    'in that order' or a closing 'finally' turns into a sequence."""
    pairing: str = "number"
    """How a ``paired`` target's members go with the robots: by "number", or "above" their starts."""

    @classmethod
    def of(cls, names: list[str], mode: str, words: str, k: int = 0, paired: bool = False,
           pairing: str = "number") -> Target:
        return cls("all" if len(names) == 1 else mode, tuple(names), k, paired, words, pairing=pairing)

    @property
    def regions(self) -> tuple[str, ...]:
        """Every region named, in order, once."""
        names: list[str] = []
        for part in self.parts:
            names.extend(part.regions if isinstance(part, Target) else (part,))
        return tuple(dict.fromkeys(names))

    @property
    def single(self) -> str | None:
        regions = self.regions
        return regions[0] if len(regions) == 1 else None


@dataclass
class Description:
    """What a noun phrase says about the regions it means (built while reading the phrase)."""

    words: list[str] = field(default_factory=list)
    det: str | None = None
    quant: str | None = None
    count: int | None = None
    ordinals: list[int] = field(default_factory=list)
    numbers: list[int] = field(default_factory=list)
    colours: list[str] = field(default_factory=list)
    """Colour phrases as said ('jade', 'light pink', 'reddish'), resolved against the scene when grounding."""
    not_colours: list[str] = field(default_factory=list)
    colour_word: bool = False
    """Whether a word such as 'shade', 'hue' or 'coloured' was said: 'a shade near red' is a colour."""
    compare: str | None = None
    positions: list[Position] = field(default_factory=list)
    """Where on the map the phrase places its regions ('the upper left goal', 'the goal on the right')."""
    closest: str | None = None
    closest_excluded: list[str] = field(default_factory=list)
    concepts: list[str] = field(default_factory=list)
    generic: bool = False
    names: list[str] = field(default_factory=list)
    pronoun: bool = False
    former: bool = False
    """'the former': the place named before the last one ('the latter' is the last, as 'it')."""
    latter: bool = False
    """'the latter': the last place named, or the other of the pair a 'the former' just named."""
    anaphor: bool = False
    plural: bool = False
    paired: bool = False
    pairing: str = "number"
    soft_paired: bool = False
    """'the key' in 'the key before any door': paired if it matches several regions, else just 'the key'."""
    exceptions: list[Target] = field(default_factory=list)
    partitive: Description | None = None
    others: bool = False
    """'every other room', 'each remaining room': every one but those named before it."""

    @property
    def has_head(self) -> bool:
        return bool(self.concepts or self.generic or self.names or self.pronoun or self.anaphor)

    @property
    def text(self) -> str:
        return " ".join(self.words)


@dataclass
class Memory:
    """What earlier phrases referred to, for 'there', 'it', 'the larger one' and 'its key'."""

    last: Target | None = None
    last_description: Description | None = None
    before_last: Target | None = None
    """The place named before ``last`` ('avoid X until you have been to Y, then go there': X)."""
    latter: Target | None = None
    """The place 'the latter' names after 'the former' made the one before it ``last`` ('A, then B; until the
    former, not the latter': B)."""
    named: set[str] = field(default_factory=set)
    """Every place a phrase has named so far: what 'every other room' leaves out."""


_NP_START = {Kind.DET, Kind.QUANT, Kind.NUM, Kind.ORD, Kind.COLOUR, Kind.COMPARE, Kind.NOUN, Kind.GENERIC,
             Kind.NAME, Kind.PRONOUN, Kind.PAIR, Kind.CLOSEST}
_NOUNISH = {Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.COLOUR, Kind.COMPARE, Kind.ORD, Kind.NUM, Kind.PAIR}
_CLOSEST_GLUE = {Kind.REL, Kind.PREP, Kind.DET, Kind.COLOURWORD, Kind.FILLER, Kind.GENERIC}
_COLOUR_PREPS = frozenset({"in", "of", "with", "near"})
"""Prepositions between a place and its colour: 'a room in red', 'of a reddish shade', 'a shade near red'."""
_COPULAS = frozenset({"is", "are", "was", "were", "be"})
_EXCLUSION_GLUE = {Kind.SEP, Kind.DET, Kind.FILLER, Kind.COLOURWORD, Kind.GENERIC, Kind.PRONOUN, Kind.REL,
                   Kind.NUM}


def _is(tokens: list[Token], i: int, *kinds: Kind) -> bool:
    return i < len(tokens) and tokens[i].kind in kinds


def starts_noun_phrase(tokens: list[Token], i: int) -> bool:
    """Whether a region phrase can start at ``tokens[i]``."""
    if i >= len(tokens):
        return False
    token = tokens[i]
    if token.kind is Kind.MARK and token.value in {"every", "first", "finally"}:
        return _is(tokens, i + 1, *_NOUNISH, Kind.DET, Kind.QUANT)
    if token.kind is Kind.EXCEPT and token.text == "non":
        return _is(tokens, i + 1, Kind.COLOUR)
    if token.kind in {Kind.DET, Kind.QUANT, Kind.NUM, Kind.PAIR}:
        j = i + 1
        while _is(tokens, j, Kind.DET, Kind.QUANT, Kind.NUM, Kind.PAIR) or (_is(tokens, j, Kind.PREP) and tokens[j].text == "of"):
            j += 1  # 'each of the rooms', 'one of its keys'; not 'its at the kitchen'
        pronoun_one = tokens[j - 1].text in {"one", "ones"} and not _is(tokens, j, Kind.REL, Kind.DET, Kind.AGENT)
        return token.kind is Kind.NUM or starts_noun_phrase(tokens, j) or _is(tokens, j, Kind.EXCEPT) \
            or pronoun_one  # 'the one', 'the other ones'; not 'the one who gathers it'
    return token.kind in _NP_START


def _past_commas(tokens: list[Token], j: int) -> int:
    """The index of the first token from ``j`` that is not a comma."""
    while _is(tokens, j, Kind.SEP) and tokens[j].value == ",":
        j += 1
    return j


def _list_goes_on(tokens: list[Token], j: int) -> bool:
    """Whether a list of places goes on after ``j`` ('A, B and C'), so that 'A, the B' is two of its items."""
    return _is(tokens, _past_commas(tokens, j), Kind.AND, Kind.OR)


class NounPhrases:
    """Reads and grounds region phrases in one scene, remembering them for later pronouns."""

    def __init__(self, scene: Scene, memory: Memory) -> None:
        self.scene = scene
        self.memory = memory

    # -- reading ------------------------------------------------------------------------------
    def read_list(self, tokens: list[Token], i: int, every: bool = False,
                  exception: bool = False, implied: str | None = None) -> tuple[Target, int] | None:
        """A coordinated list of phrases ('the kitchen, the gym and the yellow room') from ``i``.

        ``every``: the phrase follows 'no' ('no wall contact'), so a bare singular means all of them.
        ``implied``: the kind of place the verb implies ('observe all 4': observation spots), the head
        of a counted phrase that says none.
        """
        if not starts_noun_phrase(tokens, i):
            return None
        either = tokens[i].is_(Kind.QUANT, "any") and tokens[i].text in {"either", "either of", "one of", "any one of",
                                                                          "any of", "whichever", "whichever of"}
        description, j = self.read(tokens, i)
        if implied is not None and not description.has_head and description.count and not description.colours:
            description.concepts = [implied]  # 'observe all 4'
        if description.count == 2 and tokens[i].text.startswith("both") and not description.plural \
                and _is(tokens, j, Kind.AND):
            description.count = None  # 'both the kitchen and the gym': a correlative, not a count
        if every and description.quant is None:
            description.quant = "all"
        quant = description.quant
        article = description.det if exception and description.det in {"a", "an"} else None
        members = [self.ground(description)]
        disjunctive = either
        last_named = bool(description.numbers or description.names)
        while True:
            k = _past_commas(tokens, j)
            aside = k > j or (_is(tokens, k, Kind.AND) and tokens[k].text == LIST_COMMA)  # after a comma, not 'and'
            if _is(tokens, k, Kind.AND, Kind.OR) or (_is(tokens, k, Kind.NEG) and tokens[k].text == "nor"):
                disjunctive |= tokens[k].kind is not Kind.AND
                k += 1
                if exception and _is(tokens, k, Kind.NEG) and tokens[k].text in {"no", "not"}:
                    k += 1  # 'but no bedrooms and no restrooms' 
            elif k == j:
                break
            if _is(tokens, k, Kind.PREP) and tokens[k].text in {"to", "into", "in", "at", "through"}:
                k += 1  # 'to the kitchen or to the dining room'
            if not starts_noun_phrase(tokens, k) or _is(tokens, k, Kind.NUM) and not _is(tokens, k + 1, *_NOUNISH):
                break
            description, j = self.read(tokens, k)
            if quant is not None and description.quant is None and description.det is None and not description.numbers:
                description.quant = quant  # 'any bedroom or restroom', 'every key and door'
            if article is not None and description.quant is None and description.det is None and not description.numbers:
                description.det = article  # 'that is not a bedroom or restroom': any restroom too
            if aside and self._names_again(description, members[-1]):
                continue  # 'door 2 - the red one -', 'key 2, the yellow key that opens it': said of the place just named
            member = self.ground(description)
            if aside and last_named and len(members) == 1 and description.det == "the" and not description.plural \
                    and not (description.numbers or description.names) and member.single not in {None, members[0].single} \
                    and not _list_goes_on(tokens, j):
                raise GroundingError(f"'{members[0].words}' is named, then described as "
                                     f"'{' '.join(_words(tokens[k:j]))}', which is {member.single}: which one is meant?")
            last_named = bool(description.numbers or description.names)
            if set(member.regions) != set(members[-1].regions):
                members.append(member)  # else 'the small blue room (the gym)', 'every goal, each goal': said again
        if len(members) == 1:
            return members[0], j
        words = " ".join(_words(tokens[i:j]))
        if any(m.paired and any(set(m.regions) & set(other.regions) for other in members if other is not m) for m in members):
            raise GroundingError(f"'{words}' lists a place that goes with another ('its ...') beside places of its own "
                                 "kind: say which goes with which, or name the pairs ('key 1 before door 1')")
        parts = tuple(m.single or m for m in members)
        target = Target("any" if disjunctive else "all", parts, words=words, listed=not disjunctive)
        self.memory.last = target
        return target, j

    def _names_again(self, d: Description, last: Target) -> bool:
        """Whether a singular 'the ...' phrase right after one named place describes that place (an aside:
        'the red one', 'the yellow key'), not another."""
        if last.single is None or d.det != "the" or d.plural or d.quant or d.count or d.names or d.pronoun \
                or (d.anaphor and self.memory.last_description is None):
            return False
        places = self._filter(self._inherit(d) if d.anaphor else d)
        exact = [p for p in places if any(self.scene.match(p, c) == EXACT for c in d.concepts)]
        names_another = len(exact) == 1 and exact[0].name != last.single  # 'the master bedroom, the bedroom': two
        return last.single in {p.name for p in places} and not names_another

    def read(self, tokens: list[Token], i: int) -> tuple[Description, int]:
        """One phrase from ``i``: its description and the index after it."""
        d = Description()
        start = i
        while i < len(tokens):
            token = tokens[i]
            kind = token.kind
            if kind is Kind.DET and not d.has_head:
                d.det = d.det or token.text
            elif kind in {Kind.DET, Kind.REL} and token.text in {"that", "which"} and d.has_head and \
                    _is(tokens, i + 1, Kind.FILLER) and _is(tokens, i + 2, Kind.COLOUR):
                d.colours.append(str(tokens[i + 2].value))  # 'the washroom that is red'
                i += 2
            elif kind in {Kind.DET, Kind.REL} and token.text in {"that", "which"} and d.has_head and \
                    (neg := i + 1 + _is(tokens, i + 1, Kind.FILLER)) and _is(tokens, neg, Kind.NEG) and \
                    starts_noun_phrase(tokens, neg + 1):  # 'every room that is not a bedroom or a restroom'
                if _is(tokens, neg + 1, Kind.COLOUR) and not _is(tokens, neg + 2, Kind.NOUN, Kind.GENERIC):
                    i = neg + 1  # 'that is neither blue nor green', 'that is not blue or green': none of them
                    while _is(tokens, i, Kind.COLOUR) and not _is(tokens, i + 1, Kind.NOUN, Kind.GENERIC):
                        d.not_colours.append(str(tokens[i].value))
                        more = _is(tokens, i + 1, Kind.OR, Kind.AND, Kind.NEG) and _is(tokens, i + 2, Kind.COLOUR)
                        i += 2 if more else 1
                        if not more:
                            break
                    continue
                found = self.read_list(tokens, neg + 1, exception=True)
                if found is None:
                    break
                exception, i = found
                d.exceptions.append(exception)
                continue
            elif kind is Kind.QUANT and not d.has_head:
                d.quant = str(token.value)
                d.count = 2 if token.text.startswith("both") else d.count
            elif kind is Kind.MARK and token.value == "every" and not d.has_head:
                d.quant = "all"
            elif kind is Kind.MARK and token.value in {"first", "finally"} and not d.has_head and \
                    _is(tokens, i + 1, Kind.NOUN, Kind.GENERIC, Kind.COLOUR, Kind.AND):
                d.ordinals.append(1 if token.value == "first" else -1)
            elif kind is Kind.NUM:
                if _is(tokens, i + 1, Kind.UNIT):
                    break  # 'the red restroom 5 s': a time, not a number of the place
                if d.has_head and not d.pronoun:
                    if token.value != int(float(str(token.value))):
                        break
                    d.numbers.append(int(float(str(token.value))))
                    if _is(tokens, i + 1, Kind.AND, Kind.OR) and _is(tokens, i + 2, Kind.NUM) \
                            and not _is(tokens, i + 3, Kind.UNIT):
                        if _is(tokens, i + 1, Kind.OR) and d.quant is None:
                            d.quant = "any"  # 'transmitter 1 or 2': either of them
                        i += 1
                elif token.text in {"one", "ones"} and not _is(tokens, i + 1, Kind.NOUN, Kind.GENERIC, Kind.COLOUR,
                                                                Kind.COMPARE, Kind.PREP):
                    d.anaphor = True
                    d.plural = token.text == "ones"  # 'the yellow ones'
                elif _is(tokens, i + 1, Kind.UNIT):
                    break
                else:
                    d.count = int(float(str(token.value)))
            elif kind is Kind.ORD and not d.has_head:
                d.ordinals.append(int(str(token.value)))
                if _is(tokens, i + 1, Kind.AND) and _is(tokens, i + 2, Kind.ORD, Kind.DET):
                    i += 1
                    if _is(tokens, i + 1, Kind.DET):
                        i += 1
            elif kind is Kind.COLOUR and not d.has_head:
                d.colours.append(str(token.value))
            elif kind is Kind.COLOUR and not d.colours and _is(tokens, i - 1, Kind.NOUN, Kind.GENERIC) \
                    and not _is(tokens, i + 1, Kind.NOUN, Kind.GENERIC, Kind.NAME, Kind.COLOUR):
                d.colours.append(str(token.value))  # 'the restroom red': a colour after its head
            elif kind is Kind.EXCEPT and token.value == OTHERS and d.has_head:
                d.others = True  # 'every room othersaid': the normaliser's word for 'every other room'
            elif kind is Kind.EXCEPT and token.text == "non" and _is(tokens, i + 1, Kind.COLOUR):
                d.not_colours.append(str(tokens[i + 1].value))
                i += 1
            elif (colour := self._colour_after(tokens, i, d)) is not None:
                d.colours.append(str(tokens[colour].value))  # 'a room washed in vermilion', 'a shade near red'
                d.colour_word = True
                i = colour
            elif kind is Kind.COMPARE and isinstance(token.value, Position):
                d.positions.append(token.value)  # before its head or after it ('the goal on the right')
            elif kind is Kind.COMPARE and d.has_head and d.plural and (d.concepts or d.generic or d.colours):
                raise GroundingError(f"'{' '.join(_words(tokens[start:i + 1]))}': say which one ('the smaller blue "
                                     "room first, then the larger one')")
            elif kind is Kind.COMPARE and not d.has_head:
                d.compare = str(token.value)
            elif kind is Kind.COLOURWORD or (kind is Kind.FILLER and token.text == "number" and d.has_head
                                              and _is(tokens, i + 1, Kind.NUM)):
                d.colour_word |= kind is Kind.COLOURWORD  # 'the room whose colour ...', 'key number 4'
            elif kind is Kind.NOUN:
                if d.names or d.pronoun or d.anaphor or (d.concepts and not _is(tokens, i - 1, Kind.NOUN)):
                    break
                if not (d.concepts and not self.scene.places_of(str(token.value))):
                    d.concepts.append(str(token.value))  # else 'the goal spots': a head the scene has none of
                d.plural = token.plural
            elif kind is Kind.GENERIC:
                if d.concepts or d.names:
                    pass  # 'the kitchen area', 'the goal region'
                elif d.pronoun and d.count is not None and not d.generic:
                    d.generic = True  # 'these three rooms': the places named before, counted
                elif d.has_head:
                    break
                else:
                    d.generic = True
                    d.plural = token.plural
            elif kind is Kind.NAME:
                if d.has_head and not (d.concepts and not d.names and not d.pronoun and not d.anaphor):
                    break  # after a kind of place, a name is in apposition: 'transmitter t1', 'spots o1, o2'
                d.names.append(str(token.value))
            elif kind is Kind.PRONOUN:
                if d.has_head:
                    break
                d.pronoun = True
                d.former, d.latter = token.value == "former", token.value == "latter"
                d.plural = token.text in {"them", "those", "these"}
            elif kind is Kind.PAIR and token.value == "soft":
                d.det, d.soft_paired = "the", True
            elif kind is Kind.PAIR:
                d.paired = True
                d.pairing = "above" if token.value == "above" else d.pairing
            elif kind is Kind.PREP and token.text == "of" and not d.has_head and starts_noun_phrase(tokens, i + 1):
                inner, i = self.read(tokens, i + 1)
                d.partitive = inner
                d.words.extend(_words(tokens[start:i]))
                return d, i
            elif (closest := self._closest_ahead(tokens, i)) is not None:
                i = self._read_closest(tokens, closest, d) - 1
            elif kind in {Kind.EXCEPT, Kind.BUT} and d.has_head and self._exception_follows(tokens, i):
                j = i + 1 + (tokens[i + 1].kind is Kind.NEG) if kind is Kind.BUT else i + 1
                found = self.read_list(tokens, j, exception=True)
                if found is None:
                    break
                exception, i = found
                d.exceptions.append(exception)
                continue
            else:
                break
            i += 1
        if d.compare is not None and d.det == "the" and not d.has_head and not d.positions \
                and self.memory.last_description is not None:
            d.anaphor = True  # 'the larger of the two blue rooms, then the smaller': the smaller one
        d.words.extend(_words(tokens[start:i]))
        return d, i

    @staticmethod
    def _exception_follows(tokens: list[Token], i: int) -> bool:
        j = i + 1 + (tokens[i].kind is Kind.BUT and _is(tokens, i + 1, Kind.NEG))
        return starts_noun_phrase(tokens, j) and not (_is(tokens, j, Kind.NUM) and _is(tokens, j + 1, Kind.UNIT))

    @staticmethod
    def _colour_after(tokens: list[Token], i: int, d: Description) -> int | None:
        """Index of the colour that the words from ``i`` lead up to after a place or a colour word
        ('rooms | of a reddish shade', 'the room | washed in vermilion', 'a shade | near red'); None if none."""
        if not (d.has_head or _is(tokens, i - 1, Kind.COLOURWORD)):
            return None
        j, said = i, _is(tokens, i - 1, Kind.COLOURWORD)
        while _is(tokens, j, Kind.COLOURWORD, Kind.PREP, Kind.DET) and (
                tokens[j].kind is not Kind.PREP or tokens[j].text in _COLOUR_PREPS):
            said |= tokens[j].kind is not Kind.DET
            j += 1
        if not said or not _is(tokens, j, Kind.COLOUR) or _is(tokens, j + 1, Kind.NOUN, Kind.GENERIC, Kind.NAME):
            return None
        return j

    @staticmethod
    def _closest_ahead(tokens: list[Token], i: int) -> int | None:
        """Index of a 'closest' word that the tokens from ``i`` lead up to ('whose colour is closest')."""
        for j in range(i, min(i + 6, len(tokens))):
            if tokens[j].kind is Kind.CLOSEST:
                return j
            if tokens[j].kind not in _CLOSEST_GLUE:
                return None
        return None

    def _read_closest(self, tokens: list[Token], i: int, d: Description) -> int:
        """'closest to red but not red' from the 'closest' word at ``i``; returns the index after."""
        j = i + 1
        while _is(tokens, j, Kind.PREP, Kind.COLOURWORD, Kind.FILLER, Kind.DET):
            j += 1
        if not _is(tokens, j, Kind.COLOUR):
            raise GroundingError(f"'{' '.join(_words(tokens[i:j + 1]))}' needs a colour to be close to")
        d.closest = str(tokens[j].value)
        j += 1
        excluding, end = False, j
        while j < len(tokens):
            token = tokens[j]
            if token.kind in {Kind.EXCEPT, Kind.NEG, Kind.BUT} or token.is_(Kind.MARK, "without"):
                excluding = True
            elif token.kind is Kind.COLOUR and excluding:
                d.closest_excluded.append(str(token.value))
                end = j + 1
            elif token.kind in {Kind.OR, Kind.AND} and excluding and _is(tokens, j + 1, Kind.COLOUR, Kind.NEG):
                pass  # 'but not red or pink', 'not red and not pink'
            elif token.kind not in _EXCLUSION_GLUE or (token.kind is Kind.SEP and token.value != ",") \
                    or token.text in _COPULAS:
                break  # '... but not red is the pink bedroom': what it is, not more colours left out
            elif token.kind in {Kind.GENERIC, Kind.PRONOUN, Kind.NUM, Kind.FILLER} and excluding:
                end = j + 1
            j += 1
        return end

    # -- grounding ----------------------------------------------------------------------------
    def ground(self, d: Description) -> Target:
        """The regions ``d`` refers to; remembered for later pronouns."""
        target = self._ground(d)
        if not d.pronoun:
            if self.memory.last is not None and set(self.memory.last.regions) != set(target.regions):
                self.memory.before_last = self.memory.last
            self.memory.last = target
            self.memory.latter = None
            if not d.others:
                self.memory.named.update(target.regions)
            if not d.anaphor:
                self.memory.last_description = d.partitive or d
        elif d.former:  # 'the former' names the place before the last: it is the last named now
            self.memory.before_last, self.memory.last = self.memory.last, target
            self.memory.latter = self.memory.before_last
        return target

    def _ground(self, d: Description) -> Target:
        if d.former:
            if self.memory.before_last is None:
                raise GroundingError(f"'{d.text}' refers to no two places mentioned before it")
            return self.memory.before_last
        if d.latter and self.memory.latter is not None:
            return self.memory.latter
        if d.pronoun:
            if self.memory.last is None:
                raise GroundingError(f"'{d.text}' refers to no place mentioned before it")
            if d.count is not None and d.count != len(self.memory.last.regions):
                raise GroundingError(f"'{d.text}' counts {d.count} places, but the places named before it are "
                                     f"{len(self.memory.last.regions)}: {', '.join(self.memory.last.regions)}")
            return self.memory.last
        own_colour = d.anaphor and bool(d.colours)
        bare_one = d.anaphor and d.det == "the" and not d.plural and not (
            d.colours or d.compare or d.ordinals or d.numbers or d.positions or d.closest or d.not_colours)
        if d.anaphor:
            d = self._inherit(d)
        if d.partitive is not None:
            inner = d.partitive
            outer_quant, outer_count = d.quant, d.count
            d = replace(inner, words=d.words, det=d.det or inner.det, quant=outer_quant or inner.quant,
                        compare=d.compare or inner.compare, ordinals=d.ordinals or inner.ordinals,
                        count=inner.count if outer_quant != "any" or d.count is None else d.count,
                        plural=inner.plural and outer_quant != "any" and d.compare is None and not d.ordinals)
            if d.compare or d.ordinals:
                d.quant, d.count, d.det = None, None, "the"
            if inner.pronoun and outer_count is not None and not (d.compare or d.ordinals):
                last = self.memory.last  # 'all four of these': the places named before, if four; else counted below
                if last is not None and len(last.regions) == outer_count:
                    return last
                d.count = outer_count
        if d.ordinals and not d.has_head and not d.colours and not d.compare:
            raise GroundingError(f"'{d.text}': say which places the ordinal counts ('the second key')")
        self._check_bare_colours(d)
        places = self._filter(d)
        if d.others:
            if not self.memory.named:
                raise GroundingError(f"'{d.text.replace(' ' + OTHERS, '')}' (every other one): other than which? "
                                     "name the places it leaves out")
            places = [p for p in places if p.name not in self.memory.named]
        if not places and own_colour:  # 'the kitchen, then the blue ones': blue places, not blue kitchens
            d = replace(d, concepts=[], generic=True)
            places = self._filter(d)
        if not places:
            raise GroundingError(f"no region matches '{d.text}'; the regions are {self.scene.region_list()}")
        if bare_one and len(places) > 1:  # 'the second robot the next one along': a particular one, unsaid
            raise GroundingError(f"'{d.text}' could mean {' or '.join(p.name for p in places)}; say which (by name, "
                                 "colour or position)")
        return self._quantify(d, places)

    def _check_bare_colours(self, d: Description) -> None:
        """A colour alone names places ('go to the red') only when it is a basic colour term or a
        scene colour: 'the sand' or 'the sky' may be a thing rather than a colour."""
        if d.has_head or d.colour_word or d.closest:
            return
        palette = {p.colour.casefold() for p in self.scene.places}
        for colour in d.colours:
            found = shade(colour)
            if found is not None and not found.basic and colour.casefold() not in palette:
                raise GroundingError(f"'{d.text}': '{colour}' names no place by itself; say which place has "
                                     f"that colour ('the {colour} room')")

    def _inherit(self, d: Description) -> Description:
        """'the yellow one', 'the larger one': the head (and colour) of the phrase before; 'the
        yellow ones' with no phrase before: every yellow place."""
        previous = self.memory.last_description
        if previous is None and d.colours:
            return replace(d, anaphor=False, generic=True)
        if previous is None:
            raise GroundingError(f"'{d.text}' refers to no place mentioned before it")
        return replace(d, anaphor=False, concepts=list(previous.concepts), det=d.det or "a",
                       generic=previous.generic or not previous.concepts,
                       colours=d.colours or ([] if d.closest else list(previous.colours)))

    def _filter(self, d: Description) -> list[Place]:
        scene = self.scene
        if d.names:
            places = [p for p in scene.places if p.name in d.names]
        else:
            wants_obstacles = any(scene.match(p, c) for c in d.concepts for p in scene.places if p.region.obstacle)
            places = [p for p in scene.places if wants_obstacles or not p.region.obstacle]
        for concept in d.concepts:
            places = [p for p in places if scene.match(p, concept) != NO_MATCH]
        if d.generic and not d.concepts and not d.names and "room" in " ".join(d.words):
            rooms = [p for p in places if p.region.kind == "room"]
            places = rooms or places
        palette = self._palette(obstacles=any(p.region.obstacle for p in places))
        for colour in d.colours:
            places = self._coloured(d, colour, places, palette)
        unwanted = self._colours_of(d.not_colours, palette)
        places = [p for p in places if p.colour not in unwanted]
        if d.numbers:
            places = [p for p in places if (p.number if p.number is not None else p.order + 1) in d.numbers]
        if d.ordinals:
            ranked = sorted(places, key=lambda p: (p.number is None, p.number or 0, p.order))
            picked = {ranked[n - 1 if n > 0 else n].name for n in d.ordinals if -len(ranked) <= n - (n > 0) < len(ranked)}
            places = [p for p in places if p.name in picked]
        if d.closest is not None:
            excluded = self._colours_of([*d.closest_excluded, *d.not_colours], palette)
            colours = [c for c in dict.fromkeys(p.colour for p in places) if c not in excluded]
            best = nearest(d.closest, colours)
            places = [p for p in places if p.colour == best]
        for exception in d.exceptions:
            kept = [p for p in places if p.name not in exception.regions]
            if len(kept) == len(places):
                raise GroundingError(f"'{d.text}': the exception '{exception.words}' leaves out nothing; "
                                     "say 'every room except ...' or what to avoid")
            places = kept
        many = d.plural or d.quant == "all" or (d.count or 0) > 1
        for position in d.positions:
            try:
                places = placed(places, position, many, scene.scenario.workspace, d.text)
            except PositionError as error:
                raise GroundingError(str(error)) from None
        if d.compare is not None and len(places) > 1:
            extreme = (min if d.compare == "min" else max)(p.size for p in places)
            places = [p for p in places if abs(p.size - extreme) <= 1e-9 * max(1.0, extreme)]
            if len(places) > 1:
                tied = ", ".join(p.name for p in places)
                raise GroundingError(f"'{d.text}': {tied} are the same size; say which")
        return places

    def _palette(self, obstacles: bool) -> tuple[str, ...]:
        """The scene's colours: of its regions, and of its obstacles where the phrase is about one."""
        return tuple(dict.fromkeys(p.colour for p in self.scene.places if obstacles or not p.region.obstacle))

    def _coloured(self, d: Description, colour: str, places: list[Place], palette: tuple[str, ...]) -> list[Place]:
        """The places of the scene colours ``colour`` means; refused when it means none of them."""
        meant = matching(colour, palette)
        if not meant:
            raise GroundingError(f"no region matches '{d.text}'; the regions are {self.scene.region_list()}; "
                                 f"none of their colours ({', '.join(palette)}) is {colour} or near it")
        return [p for p in places if p.colour in meant]

    @staticmethod
    def _colours_of(colours: list[str], palette: tuple[str, ...]) -> set[str]:
        """The scene colours any of ``colours`` means ('not red', 'but not crimson')."""
        return {meant for colour in colours for meant in matching(colour, palette)}

    def _quantify(self, d: Description, places: list[Place]) -> Target:
        names = [p.name for p in places]
        if d.soft_paired and len(names) > 1 and all(p.number is not None for p in places):
            d = replace(d, paired=True)
        text = d.text
        if d.count is not None and 1 < d.count < len(names) and d.colours and d.quant is None and d.det is None:
            d = replace(d, quant="any")  # 'two rooms of a reddish shade': any two of them
        universal = d.quant == "all" or d.paired or (d.plural and d.quant is None) or (
            d.count is not None and d.count > 1 and d.quant != "any") or (
            len(d.numbers) + len(d.ordinals) > 1 and d.quant != "any")
        if d.quant == "any" and d.count is not None and d.count > 1:
            if d.count > len(names):
                raise GroundingError(f"'{text}' asks for {d.count} of only {len(names)} regions: {', '.join(names)}")
            return Target.of(names, "k", text, k=d.count)
        if universal:
            if d.count is not None and d.count != len(names) and d.det == "the" \
                    and len(named := [n for n in names if n in self.memory.named]) == d.count:
                return Target.of(named, "all", text)  # 'the three rooms': the three named before it
            if d.count is not None and d.count != len(names):
                raise GroundingError(f"'{text}' means {d.count} regions but {len(names)} match: {', '.join(names)}")
            return Target.of(names, "all", text, paired=d.paired, pairing=d.pairing)
        bare_obstacles = d.det is None and d.quant is None and not d.numbers and all(p.region.obstacle for p in places)
        if d.quant == "any" or d.det in {"a", "an"} or (d.anaphor and d.det is None) or self._any_facility(d) \
                or bare_obstacles:  # 'never touch wall': any wall
            return Target.of(names, "any", text)
        if len(names) > 1:
            names = self._prefer(d, places)
        if len(names) > 1 and (earlier := self._mentioned(d, names)) is not None:
            return earlier
        if len(names) > 1:
            raise GroundingError(f"'{text}' could mean {' or '.join(names)}; say which (by name, colour or size)")
        return Target.of(names, "all", text)

    def _mentioned(self, d: Description, names: list[str]) -> Target | None:
        """'that key' after 'key 2', 'the ingredient' after 'each ingredient': a definite phrase that says
        no more than its kind stands for the places of that kind named just before (the last or the one
        before it: 'door 2 stays shut until that key'); after 'that', a colour may say it again ('that red
        door', where those places are red; not 'the yellow one', which may be another)."""
        said_again = d.det == "that" and not d.anaphor
        bare = not ((d.colours and not said_again) or d.numbers or d.ordinals or d.compare or d.closest or d.names
                    or d.exceptions)
        if d.det not in {"that", "this", "the"} or not bare:
            return None
        return next((earlier for earlier in (self.memory.last, self.memory.before_last)
                     if earlier is not None and set(earlier.regions) <= set(names)), None)

    @staticmethod
    def _any_facility(d: Description) -> bool:
        """'(the) transmitter' among two transmitters: any one serves (see FACILITY_CONCEPTS)."""
        return bool(d.concepts) and all(c in FACILITY_CONCEPTS for c in d.concepts) and d.det in {None, "the"} \
            and not (d.colours or d.numbers or d.ordinals or d.compare or d.closest or d.names or d.exceptions)

    def _prefer(self, d: Description, places: list[Place]) -> list[str]:
        """The one region a singular phrase means among several: an exact function, then its name."""
        if d.concepts:
            exact = [p for p in places if all(self.scene.match(p, c) == EXACT for c in d.concepts)]
            places = exact or places
        if len(places) > 1:
            named = [p for p in places if p.name.casefold() in set(d.words)]
            places = named or places
        return [p.name for p in places]


def _words(tokens: list[Token]) -> list[str]:
    return [t.text for t in tokens]
