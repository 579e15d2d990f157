"""The translator's English: word classes, multi-word expressions and region-function synonyms.

Everything here is general robot-instruction vocabulary; nothing names a region of a particular
scenario.  A scene's own words (region names, functions, kinds, agent names) are added to this
vocabulary per translation by :mod:`autotamp.translate.offline.scene`.
"""

from __future__ import annotations

import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from enum import Enum
from functools import cache
from importlib import resources
from types import MappingProxyType

from lemminflect import getAllLemmas

__all__ = [
    "ACTIVITIES",
    "CONCEPTS",
    "NUMBER_WORDS",
    "EXCLUDING_PARTICLES",
    "EXCLUDING_VERBS",
    "OTHERS",
    "ORDINAL_WORDS",
    "FACILITY_CONCEPTS",
    "PASSAGE_CONCEPTS",
    "POSITION_BORDERS",
    "POSITION_PARTS",
    "POSITION_PHRASES",
    "POSITION_PREPOSITIONS",
    "Position",
    "RECURRENT_CONCEPTS",
    "UNITS",
    "CONTRAST_WORDS",
    "QUANTIFIER_PRONOUNS",
    "ORDER_WORDS",
    "TASK_NOUNS",
    "VISIT_NOUNS",
    "NEGATIVE_PREFIXES",
    "Kind",
    "PLACE_KINDS",
    "Sense",
    "Verb",
    "phrase_senses",
    "words",
]


class Kind(Enum):
    """What a token is to the parser."""

    __hash__ = object.__hash__
    """Members are singletons compared by identity: the identity hash keeps that contract, in C
    (Enum's own hashes the name in Python, and the reader tests a kind's membership in a set at every token)."""

    SEP = "separator"  # , ; : .
    NUM = "number"
    ORD = "ordinal"
    UNIT = "time unit"
    TIME = "time word"  # 'time' / 't' in 'by time 20'
    COLOUR = "colour"
    COLOURWORD = "the word colour"
    NOUN = "region noun"  # a concept: kitchen, bathroom, key, charging station, ...
    GENERIC = "generic place noun"  # room, area, region, ...
    NAME = "region name"
    AGENT = "robot noun"
    AGENT_NAME = "agent name"
    DET = "determiner"
    QUANT = "quantifier"
    EXCEPT = "exception"
    BUT = "but"
    AND = "and"
    OR = "or"
    NEG = "negation"
    VERB = "verb"
    MARK = "marker"  # temporal and clause connectives
    PREP = "preposition"
    COMPARE = "comparative"
    CLOSEST = "closest"
    PRONOUN = "pronoun"
    PAIR = "pairing word"  # its, their, matching, with the same number
    REL = "relative pronoun"
    FILLER = "filler"
    UNKNOWN = "unknown"


PLACE_KINDS = frozenset({Kind.NOUN, Kind.NAME, Kind.GENERIC, Kind.COLOUR, Kind.PRONOUN})
"""Tokens that start or are a place phrase ('kitchen', 'room 3', 'rooms', 'the pink one', 'there')."""


@dataclass(frozen=True)
class Verb:
    """A verb's meaning: what the robot does with the region(s) it names.

    ``action`` is one of visit, stay, avoid, end, pass (go through), carry (bring/take X to Y),
    return, lock (is locked/closed: blocked until something happens).  ``concept`` is the kind of
    place the verb implies when no region is named ('recharge' -> a charging station);
    ``recurrent`` verbs with a deadline repeat ('recharge within 10 s' -> every 10 s);
    ``follow_up`` verbs continue what the robot did before ('transmit', 'return').
    """

    action: str
    concept: str | None = None
    recurrent: bool = False
    follow_up: bool = False


@dataclass(frozen=True)
class Sense:
    kind: Kind
    value: object = None


def _word_file(file_name: str) -> str:
    """The text of ``words/FILE_NAME``, a data file of the package."""
    return (resources.files("autotamp.translate.offline") / "words" / file_name).read_text(encoding="utf-8")


def _concepts() -> Mapping[str, tuple[str, ...]]:
    """``words/concepts.toml``: each concept with its words."""
    table = tomllib.loads(_word_file("concepts.toml"))
    return MappingProxyType({concept: tuple(names) for concept, names in table.items()})


CONCEPTS: Mapping[str, tuple[str, ...]] = _concepts()
"""Region functions and kinds with the words an instruction may use for them.

A region matches a concept when one of its names (function, kind, name without digits, the
scenario's synonyms) is among the concept's words; 'master bedroom' also matches 'bedroom' by its
head word.
"""

@dataclass(frozen=True)
class Position:
    """Where on the map a phrase places a region, seen from above: some of 'left', 'right', 'top',
    'bottom' and 'centre' ('the upper-left goal': top and left).  The value of a comparative token."""

    directions: frozenset[str]


def _positions() -> tuple[Mapping[str, Position], tuple[str, ...], tuple[str, ...], frozenset[str]]:
    """``words/positions.toml``: each position phrase with its direction; part and border nouns; the
    prepositions that put a position after its region."""
    table = tomllib.loads(_word_file("positions.toml"))
    phrases = {phrase: Position(frozenset({direction}))
               for direction, said in table["directions"].items() for phrase in said}
    return (MappingProxyType(phrases), tuple(table["nouns"]["parts"]), tuple(table["nouns"]["borders"]),
            frozenset(table["prepositions"]["after"]))


POSITION_PHRASES, POSITION_PARTS, POSITION_BORDERS, POSITION_PREPOSITIONS = _positions()
"""'upper' -> top, 'right hand' -> right; 'side', 'corner'; 'wall', 'border'; 'on', 'along' (see positions.py)."""


def _activities() -> Mapping[str, str]:
    """``words/activities.toml``: each verb of what is done in a room, with the room's function."""
    table = tomllib.loads(_word_file("activities.toml"))
    return MappingProxyType({verb: function for function, verbs in table.items() for verb in verbs})


ACTIVITIES: Mapping[str, str] = _activities()
"""'cook' -> kitchen, 'sleep' -> bedroom: 'the place where meals are cooked' names the room by what is done there."""

PASSAGE_CONCEPTS = frozenset({"door", "window"})
"""Places one goes through rather than to: 'the key before its door' orders, it does not ask for a visit."""

FACILITY_CONCEPTS = frozenset({"transmitter", "charging station"})
"""Places that serve a purpose, any one as good as another: 'then transmitter within 2 s' or 'the charger',
with two of them, means either."""

RECURRENT_CONCEPTS = frozenset({"charging station"})
"""Places one keeps coming back to: 'back at a charger within 4 s' means every 4 s."""

NUMBER_WORDS: Mapping[str, int] = MappingProxyType({
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9,
    "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16,
    "seventeen": 17, "eighteen": 18, "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50,
    "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90, "hundred": 100, "a dozen": 12,
})

ORDINAL_WORDS: Mapping[str, int] = MappingProxyType({
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
    "ninth": 9, "tenth": 10,
})

UNITS: Mapping[str, float] = MappingProxyType({
    "second": 1.0, "sec": 1.0, "s": 1.0, "minute": 60.0, "min": 60.0,
})
"""Time units (lemmas) in seconds."""

# -- word classes -------------------------------------------------------------------------------


@cache
def words(name: str) -> tuple[str, ...]:
    """The phrases of the word list ``words/NAME.txt``: one a line, ``#`` starts a comment."""
    lines = (line.partition("#")[0].strip() for line in _word_file(f"{name}.txt").splitlines())
    return tuple(line for line in lines if line)


_CONTINUE = words("continue")
_VISIT = words("visit")
_STAY = words("stay")
_UNVISITED = ("unvisited", "untouched", "unentered", "unreached", "untrodden")
_AVOID = (*words("avoid"), *_UNVISITED,
          *(f"{verb} {state}" for verb in ("remain", "stay", "be left", "go", "be kept", "lie") for state in _UNVISITED))
"""Verbs of avoidance: the word list, and a place said to stay unvisited ('the lounge remains
unentered', 'door 2 untouched until key 2')."""
_LOCK = words("lock")
_PASS = words("pass")
_CARRY = words("carry")
_RETURN = words("return")
_END = words("end")
_OBSERVE = words("observe")
_TRANSMITTED = ("it", "them", "this", "that", "each one", "the data", "its data", "their data", "the findings", "the results",
                "the observation", "each observation", "the observations", "the readings", "the images")
_TRANSMIT = (*words("transmit"), *(f"{verb} {sent}" for verb in words("transmit") for sent in _TRANSMITTED))
"""Verbs of transmitting, also with what is sent ('relay the findings', 'beam from it' as the lexer
writes 'beam it from'): the data, not a place."""
_RECHARGE = words("recharge")

_MARKS: Mapping[str, Iterable[str]] = {
    "then": ("then", "and then", "second stop", "next stop", "third stop", "your second stop", "your next stop",
             "the second stop", "the next stop", "your third stop", "after that", "afterwards", "afterward", "subsequently", "next", "later",
             "thereafter", "after which", "followed by", "followed", "once that is done", "once done", "when done",
             "when that is done", "after this", "following that", "from there", "then after", "and after that",
             "only then", "right after that", "immediately after", "after doing so", "having done so", "onwards",
             "afterwards go", "after this is done", "after that is done", "once this is done", "when this is done",
             "once finished", "once complete", "when complete", "once you are done", "when you are done",
             "once you are finished", "when you are finished", "after you are done", "then later",
             "straight after", "straight afterwards", "directly after", "directly afterwards", "soon after",
             "right afterwards", "immediately afterwards", "and afterwards", "and next", "then next",
             "thereupon", "upon which", "secondly", "thirdly", "fourthly", "second of all", "third of all", "whereupon", "in turn then", "next up", "following this",
             "following which", "after which point", "from there on", "comes next", "come next",
             "at that point", "at this point", "at which point",
             *(f"{w} {t} {v} {d}" for w in ("once", "when", "after") for t in ("that", "this", "it")
               for v in ("is", "has been") for d in ("done", "accomplished", "achieved", "complete", "completed", "finished"))),
    "finally": ("finally", "lastly", "last", "at last", "as a last step", "last of all", "and finally",
                "finish with", "last stop", "final stop", "final destination", "last destination",
                "final location", "the last stop", "the final stop", "the final destination", "your last stop",
                "your final stop", "your final destination", "final step", "the last step", "as the last step",
                "as your last stop", "as your final stop", "to finish", "to end", "to conclude", "in the end of it",
                "ultimately", "at the very end of the route", "as a final step", "as the final step",
                *(f"{d} {w}destination" for d in ("your", "the", "its") for w in ("", "eventual ", "ultimate ")),
                *(f"is {d} {w}destination" for d in ("your", "the", "its") for w in ("", "eventual ", "ultimate ", "final "))),
    "first": ("first stop", "your first stop", "the first stop", "first", "firstly", "your first port of call",
              "first port of call", "your first call", "your first destination", "first of all", "to begin", "to start", "initially", "to begin with",
              *(f"{verb} {particle}" for verb in ("start", "begin", "commence", "starting", "beginning", "commencing")
                for particle in ("with", "by", "at", "in", "off with", "off in", "off at"))),
    "before": ("before", "prior to", "ahead of", "earlier than", "precede", "precedes", "preceding", "come before",
               "comes before"),
    "requires": ("requires", "require", "required first", "requires first", "needs first", "is gated by",
                 "depends on", "depend on"),
    "beforehand": ("beforehand", "before that", "in advance", "before this", "before then", "first of", "earlier",
                   "prior to that", "prior to this", "prior to then", "ahead of that", "ahead of this",
                   "any earlier", "sooner", "any sooner", "prematurely", "ahead of time", "early", "too early", "too soon"),
    "after": ("after", "once", "as soon as", "following", "when", "after having", "right after", "just after",
              "immediately after having"),
    "until": ("until", "till", "unless", "up until", "untill", "until after", "till after", "unless and until", "til",
              "until such time as", "till such time as", "until the time that", "until the moment that",
              "up to the point", "up to the moment", "up till", "pending"),
    "while": ("while", "whilst", "meanwhile", "during", "all the while", "at the same time", "as you",
              "along the way", "on the way", "making sure", "ensuring"),
    "without": ("without",),
    "within": ("within", "in under", "in less than", "in at most", "at most", "no later than", "not later than", "at latest", "at the very latest",
               "in no more than", "no more than", "under", "less than", "at the latest", "inside of"),
    "every": ("every", "once every", "at least every", "at least once every", "within every", "each and every"),
    "always": ("always", "at all time", "the whole time", "the entire time", "all the time", "throughout",
               "the entire run", "the whole run", "for the entire run", "for the whole run", "throughout the run",
               "during the entire run", "during the whole run", "at every moment", "at any moment in time",
               "at any point", "at any time", "ever", "constantly", "continuously", "for the whole task",
               "during the whole task", "the entire task", "the whole task",
               "at all", "for the entire task", "at any moment", "throughout the task", "for the duration",
               "for the whole duration", "for the entire duration", "start to finish", "from start to finish",
               "for the entirety of the run", "for the entirety of the task", "from beginning to end", "from first moment to last"),
    "for_good": ("permanently", "forever", "for good", "for ever", "once and for all", "indefinitely", "until the end",
                 "till the end", "until the very end", "to the end",
                 *(f"eventually {a}{w}" for a in ("", "and ") for w in ("always", "forever", "permanently", "for good")),
                 *(f"{f}from {w} {o}{u}" for f in ("", "and ") for w in ("then", "that point", "that moment")
                   for o in ("on", "onward", "onwards", "forward") for u in (" without interruption", " uninterrupted", " continuously")),
                 "thereafter without interruption", "ever after"),
    "only": ("only", "only ever"),
    "also": ("also", "too", "as well", "additionally", "in addition", "plus", "furthermore", "moreover",
             "on top of that", "what is more", "in addition to that", "as well as that",
             "likewise", "and also", "further", "beyond that", "and additionally", "over and above that",
             "not to mention"),
    "at_end": ("at the end", "by the end", "in the end", "when the task concludes", "when the task ends",
               "at the end of the task", "when finished", "at the finish", "by the end of the task",
               "when the task is over", "when you finish", "when it finishes",
               "when everything is done", "once everything is done", "when all is done", "once all is done",
               "when all is said and done", "at the very end", "by the very end", "when everything is finished",
               "once everything is finished", "when the task is done", "once the task is done",
               "when the task is finished", "once the task is finished", "when the mission ends",
               "when the mission is over", "at the close", "at the conclusion", "at the end of it all",
               "when all is finished", "when it is all over", "once it is all over", "when it is over",
               "in the final state", "in the final configuration", "for the final state", "at the end of the run",
               "when the run ends", "by the finish", "at completion", "upon completion", "on completion",
               "when finishing", "when done with everything", "once done with everything", "the final state",
               "final state", "in the final state", "the end state", "end state", "in the end state",
               *(f"{w} {t}" for w in ("at", "by", "when", "once") for t in ("the final time", "the final moment", "the last moment", "the last time step")),
               *(f"{w} {t}" for w in ("when", "once", "by the time") for t in ("the time is up", "time is up", "time runs out", "the time runs out", "the time is over", "time is over", "everything is over")),
               "the final configuration", "final configuration", "the final position", "the final positions",
               *(f"by the time {t}" for t in ("we are done", "you are done", "it is done", "the robots are done", "they are done"))),
    "max": ("max", "maximum", "at most", "tops", "or less", "or sooner", "or earlier", "at the most", "or more often",
            "or more frequently"),
    "longer": ("more than", "longer than", "in excess of"),
    "in_order": ("in that order", "in this order", "in order", "in the order given", "in the given order",
                 "one after another", "one after the other", "in sequence", "sequentially", "that order", "this order",
                 "in that sequence", "in this sequence", "in the order listed", "in the listed order", "as listed",
                 "that sequence", "this sequence", "each after the previous one", "each visited after the previous one",
                 "each one after the previous one"),
    "at_least": ("at least", "at a minimum", "minimum"),
    "may": ("may", "can", "is allowed to", "are allowed to", "allowed to", "is permitted to", "permitted to",
            "are permitted to", "is able to", "be allowed to", "is allowed", "are allowed", "is permitted",
            "is only allowed", "are only allowed", "is only permitted"),
    "etc": ("and so on", "and so forth", "so on", "so forth", "etc", "and etc", "et cetera", "and et cetera",
            "and so on and so forth", "so on and so forth"),
    "start_ref": ("from the start", "from the beginning", "since the start", "into the task", "into the run",
                  "from now", "from the outset", "after the start", "of the start",
                  "from the very start", "since the beginning", "from time zero", "from time 0", "from go",
                  "from the get go", "after starting", "of starting", "since starting", "after you start",
                  "after the beginning"),
}

def _framing() -> tuple[str, ...]:
    """Discourse framing that adds nothing: 'with that in mind', 'within those rules', 'is it possible
    to', 'one of them is enough', and remarks that something does not matter or is not needed (about
    what a pronoun names: 'those do not need to be visited' after an exception; 'it does not matter
    which one' after a team visit)."""
    this = ("that", "this", "these", "those", "the above", "all that", "all this")
    framing = [f"with {t} in mind" for t in this] + [f"keeping {t} in mind" for t in this]
    framing += [f"{w} {t} {r}" for w in ("within", "under", "following", "respecting", "obeying")
                for t in this for r in ("rule", "rules", "constraint", "constraints", "condition", "conditions")]
    framing += [f"with {t} {r} in place" for t in this for r in ("rule", "rules", "constraint", "constraints")]
    framing += ["it does not matter", "it is not important", "it is irrelevant", "it does not matter at all"]
    framing += [f"which {a} {v} {w}" for a in ("robot", "one", "rover") for v in ("reaches", "goes to", "visits", "takes", "gets")
                for w in ("which goal", "which one", "which")]
    framing += [f"{v} which {w}" for v in ("reaches", "goes to", "visits", "takes", "gets", "reach", "go to", "visit")
                for w in ("goal", "one", "place", "spot", "ingredient")]
    framing += ["goes where", "does what", "who goes where", "which robot goes where", "which one goes where", "who does what", "which robot does what"]
    framing += [f"{w} any {a} of {r}{y}" for w in ("with", "under", "in") for a in ("assignment", "allocation", "distribution")
                for r in ("robots", "the robots", "rovers") for y in ("", " you like", " you want")]
    framing += [f"{t} {c}" for t in ("the trip back", "the return", "the return trip", "the way back", "going back", "returning")
                for c in ("can take longer", "may take longer", "can take as long as needed", "has no deadline",
                          "is not timed", "can be slower")]
    framing += [f"{q} {a} {m} do {o}" for q in ("any", "some", "either") for a in ("robot", "rover", "one", "of them")
                for m in ("can", "may", "could", "is allowed to") for o in ("it", "that", "this", "them")]
    framing += [f"any {a} {m} {v} any {n}" for a in ("robot", "rover", "one") for m in ("may", "can", "is allowed to")
                for v in ("reach", "go to", "visit", "take", "observe", "fetch", "do") for n in ("goal", "spot", "ingredient", "one", "of them")]
    framing += [f"it would be {d}{a} if" for a in ("splendid", "great", "nice", "good", "wonderful", "ideal", "lovely",
                                                   "excellent", "perfect", "best", "appreciated", "helpful")
                for d in ("", "greatly ", "most ", "much ", "very much ", "really ", "very ", "so ")]
    framing += [f"i would {v} it if" for v in ("appreciate", "like", "love", "prefer")]
    framing += ["respecting that", "respecting the rule that", "with the rule that", "on condition that",
                "provided that", "regarding that", "bearing in mind that"]
    framing += ["is it possible that", "is it possible to", "it is possible to", "would it be possible to", "is it possible for the robot to",
                "remember", "taking care to", "taking care", "take care", "being careful to", "between them",
                "among them", "amongst them", "between the robots", "among the robots", "we just need", "all we need is"]
    enough = ("is sufficient", "is enough", "will do", "suffices", "is fine", "would be enough", "is all that is needed")
    framing += [f"{s} {e}" for s in ("one of them", "one of the two", "either one", "either", "any one of them", "one")
                for e in enough]
    framing += [f"whichever is {a}" for a in ("easier", "closer", "nearer", "quicker", "faster", "convenient",
                                              "more convenient", "shorter")]
    framing += [f"{s} {v}" for s in ("sequence", "the sequence", "order", "the order") for v in (
        "is not important", "is unimportant", "is irrelevant", "is free", "is open", "any", ": any")]
    framing += [f"no {d} for {t}" for d in ("deadline", "time limit", "time constraint", "deadline is needed")
                for t in ("that part", "that", "this part", "this", "the second part", "the return")]
    who = ("", "it", "which robot", "which one", "which robot it is", "which one it is", "who", "which rover",
           "who does it", "which robot does it", "which rover it is")
    matters = ("does not matter", "is not important", "is irrelevant", "is unimportant", "matters not", "no matter")
    acts = ("goes", "goes to", "reaches", "visits", "takes", "gets", "grabs", "picks up", "collects", "fetches", "gathers",
            "observes")
    framing += [f"{i}{m} which {a} {v} {w}" for i in ("", "it ") for m in ("does not matter", "is irrelevant", "no matter")
                for a in ("robot", "rover") for v in acts
                for w in ("which", "which one", "where", "which goal", "which ingredient", "which spot")]
    tails = ("", " which one", " from which one", " by which one", " which robot", " who", " who does it",
             " which robot does it", " which", " which of them", " which rover")
    framing += [f"{w} {m}{t}".strip() for w in who for m in matters for t in tails]  # "(it) is not important which one"
    needless = ("do not need to be visited", "does not need to be visited", "need not be visited",
                "are not needed", "is not needed", "are not required", "is not required", "can be skipped",
                "may be skipped", "are optional", "is optional", "do not have to be visited",
                "does not have to be visited", "need not be entered", "do not need to be entered")
    framing += [f"{p} {n}" for p in ("those", "these", "they", "which", "them", "it") for n in needless]
    return tuple(framing)


_FRAMING = _framing()
_ADVERBS = words("adverbs")

_FILLERS = (*words("fillers"), *_FRAMING, *_ADVERBS)
_FILLERS = _FILLERS + tuple(f.replace("order", "sequence") for f in _FILLERS if "order" in f)

_OPTIONAL = words("optional")
"""A clause that says something need not happen asks for nothing: 'the bedroom does not need to be visited'."""

CONTRAST_WORDS = frozenset(words("contrast"))
"""Words of contrast the translator cannot read ('rather than', 'instead of'): never skipped."""

QUANTIFIER_PRONOUNS = frozenset(words("quantifier_pronouns"))
"""'everything', 'nothing', 'anywhere': an unknown word that quantifies over places is never skipped."""

ORDER_WORDS = frozenset(words("order_words"))
"""'order', 'sequence', 'subsequent': an unknown phrase with one of them, or next to one, is never skipped."""

TASK_NOUNS = frozenset(words("task_nouns"))
"""'objectives', 'legs', 'conditions': plural nouns for parts of a task; a count before one is skipped with it."""

VISIT_NOUNS = frozenset({"stops", "visits", "calls", "destinations", "stations", "checkpoints", "waypoints"})
"""Plural nouns of visits the lexer may read as verbs: after a number they count places ('3 stops'),
after a word about the order they are what it orders ('the sequence of visits')."""

SEQUENCE_VERBS = frozenset(words("sequence_verbs"))
"""Lemmas of verbs that order two events: an unknown word that is one of them is never skipped."""

EXCLUDING_PARTICLES = frozenset(words("excluding"))
"""Particles that keep the robot out of what they follow ('keep the kitchen off your route'): never
skipped, unless a preposition of motion follows ('then off to the bedroom')."""

EXCLUDING_VERBS = frozenset(lemma for w in (*words("except"), *words("avoid")) if " " not in w and "-" not in w
                            for lemma in (w, *getAllLemmas(w).get("VERB", ())))
"""The one-word verbs of exception and avoidance ('skip', 'omit', 'banned') with their lemmas ('ban'): an
unknown word that is an inflection of one ('the bedrooms may be skipped', 'a total ban') says what is left
out, and is never skipped."""

NEGATIVE_PREFIXES = ("un", "non")
"""An unknown word that starts so ('unvisited', 'nonessential') may negate: never skipped."""

_PREPS = ("to", "into", "in", "at", "on", "of", "from", "with", "by", "through", "toward", "towards", "via",
          "inside", "within", "over", "around", "up", "out", "for", "onto", "near")
_DETS = ("the", "a", "an", "this", "that", "these", "those", "my")
_QUANTS: Mapping[str, str] = {
    "all": "all", "every": "all", "each": "all", "both": "all", "every single": "all", "each and every": "all",
    "all the": "all", "any": "any", "some": "any", "either": "any", "one of": "any", "any one of": "any",
    "any of": "any", "either of": "any", "all of": "all", "each of": "all", "both of": "all", "every one of": "all",
    "each one of": "all", "each single one of": "all", "every single one of": "all",
    "whichever": "any",
}
_EXCEPT = words("except")
_NEG = words("negation")
_COMPARE: Mapping[str, str] = {
    "smaller": "min", "smallest": "min", "small": "min", "little": "min", "tiny": "min", "lesser": "min",
    "littler": "min", "tinier": "min", "tiniest": "min", "littlest": "min", "compact": "min", "cramped": "min",
    "modest": "min", "snug": "min", "cosy": "min", "cozy": "min",
    "larger": "max", "largest": "max", "large": "max", "bigger": "max", "biggest": "max", "big": "max",
    "huge": "max", "greater": "max", "great": "max", "spacious": "max", "roomy": "max", "vast": "max",
    "sizeable": "max", "sizable": "max",
}
_CLOSEST = words("closest")
_COLOURWORDS = ("colour", "coloured", "in colour", "hue", "shade", "tint", "tone", "colour of", "with a colour",
                "painted", "shown in", "marked in", "drawn in")
_GENERIC = words("generic")
_AGENTS = words("agents")
_PRONOUNS = ("there", "it", "them", "that one", "this one", "those", "these", "that room", "this room",
             "the same room", "that place", "that region", "that spot", "the same place", "in there", "inside it",
)
_DONE = words("done")
"""'until you have done so', 'once you have done that': the visit just asked for, as verb and object."""
_PAIR = words("pairing")
OTHERS = "othersaid"
"""What normalisation writes after the head of 'every other room' / 'each remaining room' (every one
but the places named before it); the lexicon reads it as an exception word of its own."""
_PAIR_ABOVE = words("pairing_above")
"""'the goal directly above its starting position': each robot with the place above its start."""
_REL = ("who", "which", "whoever", "whom", "whichever robot", "whichever rover", "whichever agent", "whose",
        "where", "which is where", "in which", "wherein")
_TIME = ("time", "t", "the time", "time t", "second mark")


def _spelling(word: str) -> str:
    """British spelling for the handful of words that have two."""
    return word.replace("color", "colour").replace("center", "centre")


def phrase_senses() -> Mapping[str, Sense]:
    """Every multi-word and single-word entry (written as lemmas joined by spaces) and its sense."""
    table: dict[str, Sense] = {}

    def put(phrases: Iterable[str], sense: Sense) -> None:
        for phrase in phrases:
            table.setdefault(_spelling(phrase), sense)

    put(_NEG, Sense(Kind.NEG))
    put(_PAIR, Sense(Kind.PAIR))
    put(_PAIR_ABOVE, Sense(Kind.PAIR, "above"))
    put((OTHERS,), Sense(Kind.EXCEPT, OTHERS))
    put(_EXCEPT, Sense(Kind.EXCEPT))
    put(_CLOSEST, Sense(Kind.CLOSEST))
    for mark, phrases in _MARKS.items():
        put(phrases, Sense(Kind.MARK, mark))
    put(_CONTINUE, Sense(Kind.VERB, Verb("visit", follow_up=True)))
    put(_VISIT, Sense(Kind.VERB, Verb("visit")))
    put(_STAY, Sense(Kind.VERB, Verb("stay")))
    put(_AVOID, Sense(Kind.VERB, Verb("avoid")))
    put(_LOCK, Sense(Kind.VERB, Verb("lock")))
    put(_PASS, Sense(Kind.VERB, Verb("pass")))
    put(_CARRY, Sense(Kind.VERB, Verb("carry", follow_up=True)))  # 'pick it up and bring it to Y' goes on
    put(_RETURN, Sense(Kind.VERB, Verb("return", follow_up=True)))
    put(_END, Sense(Kind.VERB, Verb("end")))
    put(_OBSERVE, Sense(Kind.VERB, Verb("visit", concept="observation spot")))
    put(_TRANSMIT, Sense(Kind.VERB, Verb("visit", concept="transmitter", follow_up=True)))
    put(_RECHARGE, Sense(Kind.VERB, Verb("visit", concept="charging station", recurrent=True)))
    for concept, words in CONCEPTS.items():
        put(words, Sense(Kind.NOUN, concept))
    put(_COLOURWORDS, Sense(Kind.COLOURWORD))
    put(_GENERIC, Sense(Kind.GENERIC))
    put(_AGENTS, Sense(Kind.AGENT))
    put(_PRONOUNS, Sense(Kind.PRONOUN))
    put(("the former",), Sense(Kind.PRONOUN, "former"))
    put(("the latter",), Sense(Kind.PRONOUN, "latter"))
    put(_DONE, Sense(Kind.PRONOUN, "done"))
    put(("they", "they both", "they all", "the two of them", "both robots", "both rovers"), Sense(Kind.PRONOUN, "they"))
    put(_REL, Sense(Kind.REL))
    put(_TIME, Sense(Kind.TIME))
    put(("but", "yet", "however", "though", "although", "whereas"), Sense(Kind.BUT))
    put(("and", "n", "as well as", "along with", "together with", "in addition to"), Sense(Kind.AND))  # 'n' twice: an index
    put(("or", "or else", "alternatively", "or alternatively", "or otherwise", "or instead", "or perhaps"), Sense(Kind.OR))
    for word, mode in _QUANTS.items():
        put((word,), Sense(Kind.QUANT, mode))
    for word, direction in _COMPARE.items():
        put((word,), Sense(Kind.COMPARE, direction))
    for word, value in NUMBER_WORDS.items():
        put((word,), Sense(Kind.NUM, float(value)))
    for word, value in ORDINAL_WORDS.items():
        put((word,), Sense(Kind.ORD, value))
    for word, seconds in UNITS.items():
        put((word,), Sense(Kind.UNIT, seconds))
    put(_DETS, Sense(Kind.DET))
    put(_PREPS, Sense(Kind.PREP))
    put(_OPTIONAL, Sense(Kind.FILLER, "optional"))
    put(_FILLERS, Sense(Kind.FILLER))
    for phrase, position in POSITION_PHRASES.items():
        put((phrase,), Sense(Kind.COMPARE, position))
    put(POSITION_PARTS, Sense(Kind.UNKNOWN, "part"))  # known words ('side' is not 'site'), no meaning alone
    return table
