"""Rewrites: the regular-expression steps of normalisation, as a declared table (:data:`REWRITES`).

:func:`~.text.normalise` lower-cases the text, makes its punctuation plain, runs the sentence-shape
passes of :mod:`~.text` (numbered steps, ranges, 'respectively', parallel lists, ...) and then
:func:`apply_rewrites`: each :class:`Rewrite` of :data:`REWRITES` in order, every match of its
pattern replaced.  The rewrites come in groups, applied in this order: :data:`SHAPES`,
:data:`TEMPORAL_OPERATORS`, :data:`SYMBOLS`, :data:`SPELLINGS`, :data:`PHRASINGS`, :data:`CONTRACTIONS`,
:data:`REMARKS`, :data:`NOTATION` and :data:`PUNCTUATION`.

To read a new wording, add a rewrite: a unique ``name``, its ``pattern`` and ``replacement``, a short
``example`` phrase it changes (lower case, as the rewrite sees it) and what it makes of it
(``expected``), in the group and at the place where it must apply (:data:`REWRITES` says where
order matters).  ``tests/translate/test_offline_rewrites.py`` then checks the example.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from functools import partial

from re import _constants as _sre_constants  # the standard library's own parser of patterns (Python 3.11+)
from re import _parser as _sre_parser

from lemminflect import getAllLemmas
from matplotlib.colors import CSS4_COLORS, XKCD_COLORS

from autotamp.translate.offline.lexicon import ACTIVITIES, NUMBER_WORDS, ORDINAL_WORDS, OTHERS, words

__all__ = [
    "CONTRACTIONS", "NOTATION", "PHRASINGS", "POSSESSIVE", "PUNCTUATION", "REMARKS", "REWRITES", "SHAPES",
    "SPELLINGS", "SYMBOLS", "TEMPORAL_OPERATORS", "Rewrite", "apply_rewrites",
]

_COLOUR_WORDS = "|".join(sorted({name.removeprefix("xkcd:") for name in (*CSS4_COLORS, *XKCD_COLORS)
                                  if name.removeprefix("xkcd:").isalpha()}, key=len, reverse=True))
"""One-word colour names (matplotlib's CSS4 and xkcd tables), longest first, for a colour in brackets."""

_TIME_WORDS = (r"(?:one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|[a-z]+teen|[a-z]+ty|half|a few|few"
               r"|several|time|times|window|deadline|limit|period|interval|span|seconds?|secs?|minutes?|mins?"
               r"|rules?|constraints?|limits?|bounds?|reason|reach|range|sight|view)")
"""Words after 'within' that make it a time ('within ten seconds', 'within the time limit') or a frame
('within those rules'), not a place."""

_ORDINAL_SECONDS = {"fifth": 5, "tenth": 10, "fifteenth": 15, "twentieth": 20, "thirtieth": 30, "fortieth": 40, "fiftieth": 50}
"""'by the twentieth second': the time of day an ordinal second names."""

_ORDINAL_OF = {value: word for word, value in ORDINAL_WORDS.items()}
"""'first' for 1: the word of a numbered ordinal ('1st', '2nd')."""

_COMPARATIVE = {"small": "smaller", "big": "bigger", "large": "larger", "little": "smaller"}
"""'the blue room more small': the comparative a non-native writer spells with 'more'."""

_FOLLOWS = r"\b(?:(?:is|are|has|have) )?(?:to )?follows?"
"""'follows', 'is to follow': the verb of the two rewrites that read who follows whom."""

_NOT_THE_OTHER = (rf"not (?!(?:the |a |an )?(?:{_COLOUR_WORDS}) ones?\b)"
                  r"(?!(?:before|after|until|till|yet|earlier|sooner|then|first|last|now|ever)\b)(?:the |a |an )?")
"""'not the master ...' in an aside that says which place is meant: not 'not the red one' (an exclusion
after 'closest to red') nor 'not before' (an order)."""

_ROBOT_NOUN = r"(robot|rover|agent)s?"
_COUNT = r"(?:\d+|one|two|three|four|five|six|seven|eight|nine|ten)"
_MAY_EVER = r"(?:(?:may|can|should|must|will|shall) )?(?:ever )?"
_SPAN = r"(\w+ ?(?:seconds?|secs?|s))"
_NEXT_PLACE = r"(?:its |their |a |the |any )?(?:next )?(?:visit to |stop at |charge at |recharge at )?(?:a |the )?([a-z0-9 ]+?)"
"""The words of 'no rover may ever be away from its next stop at c1 or c2 for more than 4 s'."""

_SET_ASIDE = "(?:" + "|".join(words("set_aside")) + r")(?: (?:" + "|".join(words("set_aside")) + "))*"
"""One or more words of ``words/set_aside.txt``: 'master', 'big master'."""

_UNDONE = "unreached|unvisited|unobserved|untouched|unoccupied|uncollected|ungathered|unattended|behind"
"""'left unvisited', 'uncollected': a visit not yet made (with 'no ...', every place visited)."""

def _activity(verb: str, particle: str | None) -> str | None:
    """The function of the room ``verb`` (any inflection: 'cooked', 'works out') names, by
    :data:`~.lexicon.ACTIVITIES`, or None."""
    for lemma in getAllLemmas(verb).get("VERB", ()) or (verb,):
        for said in ((f"{lemma} {particle}",) if particle else ()) + (lemma,):
            if said in ACTIVITIES:
                return ACTIVITIES[said]
    return None


def _room_where(match: re.Match[str]) -> str:
    """'the place where meals are prepared' -> 'the kitchen': the first verb of what is done there that
    names a room (the words after it stay); unchanged if none does."""
    words = match.group(1).split()
    for k, word in enumerate(words):
        if word in {"not", "never", "no", "nobody", "cannot"} or word.endswith("n't"):
            break  # 'the room where you must not eat' says which room by what is not done there
        particle = words[k + 1] if k + 1 < len(words) and words[k + 1] in {"up", "out"} else None
        function = _activity(word, particle)
        if function is not None:
            rest = words[k + 1 + (particle is not None):]
            return " ".join([f"the {function}", *rest]) + (" " if match.group(1).endswith(" ") else "")
    return match.group(0)


def _rooms_for(match: re.Match[str]) -> str:
    """'those meant for sleeping or for washing up' -> 'the bedrooms or the restrooms' (unchanged if a
    verb names no room)."""
    gerunds = re.findall(r"\b([a-z]+ing)(?: (up|out))?", match.group(0)[match.start(1) - match.start(0):])
    functions = [_activity(verb, particle) for verb, particle in gerunds]
    if not functions or None in functions:
        return match.group(0)
    return " or ".join(f"the {function}s" for function in dict.fromkeys(functions))


_THIRD_PERSON = {"are": "is", "have to": "has to", "need to": "needs to"}
"""'both are then to' -> 'then each is to': the verb for one robot."""

_KIND_NOUNS = re.compile(r"\b(ingredients|spots|goals|keys|doors|rooms|stations|transmitters|chargers)\b")


def _each_of_the_count(match: re.Match[str]) -> str:
    """'the ingredients ... each of the 4 gets picked up' -> 'each of the 4 ingredients': the plural
    kind said last before the count (unchanged if none was)."""
    kinds = _KIND_NOUNS.findall(match.string[:match.start()])
    return f"{match.group(0)} {kinds[-1]}" if kinds else match.group(0)


_NOT_A_PAIRING = re.compile(r"\b(?:not|never|no|avoid|then|before|after|until|while|within|stay|wait|\d+ ?(?:s|secs?|seconds?))\b")


def _restated_pairs(match: re.Match[str]) -> str:
    """'its own goal: the first robot to the first goal, the second to the second, and so on' -> 'its
    own goal': the list only spells out the pairing (unchanged if it says more: an order, a time, a 'not')."""
    tail = match.group(0)[len(match.group(1)):]
    return match.group(0) if _NOT_A_PAIRING.search(tail) else match.group(1)


def _said_before(match: re.Match[str], pattern: str | re.Pattern[str], ends: str = ".;") -> bool:
    """Whether ``pattern`` is found before ``match`` in its sentence (which ``ends`` end)."""
    return re.search(pattern, re.split(f"[{ends}]", match.string[:match.start()])[-1]) is not None


_MOTION_TARGET = re.compile(r"\b(?:head|heads|go|goes|proceed|proceeds|travel|travels|move|moves|return|returns|make for"
                            r"|makes for) (?:straight )?(?:for|to|into|towards?|on to) "
                            r"((?:the )?[a-z]+(?: [a-z]+)?? (?:room|station|area|\w+ ?\d+))\b")


def _there_likewise(match: re.Match[str]) -> str:
    """'X should head for the cooking room; likewise, once Y ..., it too should head there': 'there' is
    where the clause before 'likewise' went (unchanged if that clause names no place it goes to)."""
    before = re.split(r"[.]", match.string[:match.start()])[-1]
    targets = _MOTION_TARGET.findall(before)
    return match.group(0)[:-len("there")] + targets[-1] if targets else match.group(0)


def _stop_as_before(match: re.Match[str]) -> str:
    """'first stop: A. second: B': 'second stop:' where a numbered stop was said before (else it stays:
    'two goals: first, A; second, B' lists two tasks)."""
    noun = re.search(r"\bfirst (stop|destination|leg|step|visit)\s*:", match.string[:match.start()])
    return f"{match.group(1)} {noun.group(1)}:" if noun else match.group(0)


_HOLD_OR_KEEP_OUT = re.compile(r"\b(?:stay|stays|wait|waits|remain|remains|linger|hold|holds|keep|keeps|rest|park|sit|dwell"
                               r"|avoid|not|never|no|forbidden|off|out|closed|shut|locked|blocked)\b")


def _until_as_deadline(match: re.Match[str]) -> str:
    """'picked up by some robot until 5 seconds' (a non-native 'by'): 'within 5 seconds', where the clause
    holds no stay or avoidance that 'until' would end ('wait there until 5 s' stays)."""
    return match.group(0) if _said_before(match, _HOLD_OR_KEEP_OUT, ",;.:") else f"within {match.group(1)}"


_GUARD_SAID = re.compile(r"\b(?:until|till|unentered|off[- ]limits|forbidden|before (?:you )?(?:so much as )?(?:setting foot|set foot"
                         r"|entering|enter|going into|go into))\b")


def _only_after_a_guard(match: re.Match[str]) -> str:
    """'X must stay unentered until Y; only then enter X': 'then', where the guard that 'only' would say
    was said before it (unchanged where it was not: 'only then' says it)."""
    return match.group(1) + match.group(2) if _GUARD_SAID.search(match.string[:match.start()]) else match.group(0)


def _after_to(match: re.Match[str]) -> str:
    """'after to visit X, ...' -> 'after visiting X, ...'; '... and after to go to Y' -> '... and afterwards go to Y'
    (the going comes after what was said before it)."""
    joined, verb = match.group(1), match.group(2)
    if joined and verb == "go":
        return f"{joined}afterwards go"
    return f"{joined or ''}after {verb}ing"


def _each_observation_then(match: re.Match[str]) -> str:
    """', each observation followed within 2 s by a visit to' -> ', each then within 2 s reach' where the
    observations were asked for before it in the sentence (said first, it stays: the follow-up comes first)."""
    said = _said_before(match, r"\b(?:observ|cover|check)")
    return f", each then within {match.group(1)} reach" if said else match.group(0)


def _timed_stay_restated(match: re.Match[str]) -> str:
    """', staying inside the whole time' after a stay 'for 5 s' in its sentence: the stay said again
    (dropped); without a time before it, it stays: it asks for a stay to the end."""
    return "" if _said_before(match, r"\bfor (?:a |an |at least )?[a-z0-9.]+ ?(?:s|secs?|seconds?)\b") else match.group(0)


_ASSIGNED = r"(?:(?:is|are) (?:assigned|allocated|allotted|given|left)|falls|fall|belongs|belong)"
"""The verb of 'goal 1 is assigned to robot 1', 'ingredient 1 falls to robot 1', 'g2 belongs to robot 2'."""
_ASSIGNED_ITEM = re.compile(rf"(?:^|,|;|\band)\s*(?:and )?([a-z]+ ?\d+) (?:{_ASSIGNED} )?"
                            rf"(?:to|for) ({_ROBOT_NOUN} ?\d+)")


def _assigned(match: re.Match[str]) -> str:
    """'goal 1 is assigned to robot 1, goal 2 to robot 2 and goal 3 to robot 3' -> 'robot 1 goes to goal 1;
    robot 2 goes to goal 2; robot 3 goes to goal 3' (the gapped items had run into one list)."""
    return "; ".join(f"{m.group(2)} goes to {m.group(1)}" for m in _ASSIGNED_ITEM.finditer(match.group(0)))


def _waiver_for_named(match: re.Match[str]) -> str:
    """', no time limit for dining room' after the dining room was named: it waives what is not asked (dropped);
    about a place not named before, it stays (and is refused: the place would be lost)."""
    return "" if re.search(rf"\b{re.escape(match.group(1))}\b", match.string[:match.start()]) else match.group(0)


_EACH_AFTER = re.compile(rf"\b({_ROBOT_NOUN} ?\d+) (after|once) ([^,;.]+)")


_BY_EACH_AFTER = re.compile(rf"\bby ({_ROBOT_NOUN} ?\d+) [^,;.]*?(after|once) ([^,;.]+)")


def _goes_after_each(items: re.Pattern[str], event: Callable[[str], str], match: re.Match[str]) -> str:
    """The visit of ``match``'s place said for each robot of its ``items`` (each a match of ``items``:
    the robot, 'after' or 'once', and that robot's own event, as ``event`` writes it): 'robot 1 goes to
    the cooking room after picking up ingredient 1; robot 2 goes ...'."""
    place = match.group("place")
    return "; ".join(f"{m.group(1)} goes to {place} {m.group(3)} {event(m.group(4).strip())}"
                     for m in items.finditer(match.group("items")))


_each_after = partial(_goes_after_each, _EACH_AFTER, str)
"""'both robots go to the cooking room: robot 1 after picking up ingredient 1, robot 2 after ...'."""
_each_visits_after = partial(_goes_after_each, _BY_EACH_AFTER,
                             partial(re.sub, r"^(?:it|they) (?:has|have|had) ", "having "))
"""'the cooking room should be visited by both robots: by robot 1 at some point after it has picked up
ingredient 1, and by robot 2 ...' ('after it has picked up' is 'after having picked up')."""


_CORNER = r"(?:top|bottom|upper|lower)[- ]?(?:left|right)(?: one)?"
_NUMBERS = {"two": 2, "three": 3, "four": 4, "2": 2, "3": 3, "4": 4}


def _corners_restated(match: re.Match[str]) -> str:
    """'the four observation spots, bottom-left, top-left, bottom-right and top-right,' -> 'the four
    observation spots': all four corners, one per place counted, only say where the places are (fewer
    say which of them: 'the two spots, top-left and bottom-right', which stays)."""
    corners = {re.sub(r"[- ]|one$|upper|lower", lambda m: {"upper": "top", "lower": "bottom"}.get(m.group(0), ""), c)
               for c in re.findall(_CORNER, match.group("corners"))}
    counted = _NUMBERS[match.group("n")] if match.group("n") else 4  # 'every corner spot, top-left, ...': four
    return re.sub(r" corner ", " ", match.group("counted")) + " " if len(corners) == 4 == counted else match.group(0)


_SAYS_AVOID = re.compile(r"\b(?:not|never|no|avoid\w*|forbidden|off[- ]limits|prohibited|banned|out of bounds|barred|closed)\b")


def _prohibition_label(match: re.Match[str]) -> str:
    """'Prohibition: the dining room' -> 'avoid the dining room'; the label alone goes where the sentence
    after it says the avoidance itself ('Prohibition: the dining room may not be entered')."""
    rest = re.split(r"[.;]", match.string[match.end():], maxsplit=1)[0]
    return match.group(1) + ("" if _SAYS_AVOID.search(rest) else "avoid ")


_DONE_BEFORE = re.compile(r"\b(collect|grab|get|pick up|enter|visit|reach|obtain|take|fetch)s? (?:the )?([a-z]+ ?\d+)\b")


def _before_you_do(match: re.Match[str]) -> str:
    """'collect key 2 (door 2 must not be entered before you do)' -> '... before you collect key 2': the
    last visit said before it (unchanged if none was)."""
    done = _DONE_BEFORE.findall(match.string[:match.start()])
    return f"before you {done[-1][0]} {done[-1][1]}" if done else match.group(0)


def _kind_numbers(kind: str, numbers: str) -> str:
    """'door', '1, 2 and 3' -> 'doors 1 and 2 and 3': numbers of one kind of place as one phrase (a comma
    would cut it)."""
    return f"{kind.removesuffix('s')}s {' and '.join(re.findall(r'[0-9]+', numbers))}"


def _slashed_numbers(match: re.Match[str]) -> str:
    """'door1/2/3', 'keys 1/2/3' -> 'doors 1 and 2 and 3': numbers of one kind of place, between slashes."""
    return _kind_numbers(match.group(1), match.group(2) + match.group(3))


def _listed_numbers(match: re.Match[str]) -> str:
    """'ingredient stations - 1, 2, 3 and 4 -', 'every goal region (1, 2, 3 and 4)' -> 'ingredients 1 and 2 and
    3 and 4'."""
    return _kind_numbers(match.group(1), match.group(2))


def _colour_kept(match: re.Match[str]) -> str:
    """'yellow (not the red one)' -> 'yellow'; '(the red one, not the yellow one)' -> '(the red one)': the
    bracket the aside closes stays closed."""
    closes = match.group(0).rstrip().endswith(")") and "(" not in match.group(0)
    return match.group(1) + match.group(2) + (")" if closes else "")


def _bare(participle: str) -> str:
    """The bare verb of a participle (and its particle) by lemminflect's lemma table: 'picked up' -> 'pick up'."""
    verb, _, particle = participle.partition(" ")
    return " ".join([getAllLemmas(verb)["VERB"][0], *particle.split()])


def _listed_with_or(match: re.Match[str]) -> str:
    """'g1/g2/g3 - each needs a visitor' -> 'g1 and g2 and g3, each ...': a bare list of places that
    'each' then takes one by one lists them, whatever joins them (not 'either A or B': a choice)."""
    items = match.group(2)
    if re.search(r"\b(?:either|whichever|one of)\b", items):
        return match.group(0)
    return match.group(1) + re.sub(r"\s+or\s+", " and ", items) + ", "


def _visits_listed(match: re.Match[str]) -> str:
    """', a visit to B' after 'a visit to A' in its sentence -> ', B': one list of the places visited."""
    said = _said_before(match, r"\b(?:a|one) (?:visit|trip|call|stop|journey) (?:to|at|in|into)\b", ends=".;:")
    return f", {match.group(1) or ''}" if said else match.group(0)


def _location_aside(match: re.Match[str]) -> str:
    """', located just beneath X,' goes; but ', next to the living room,' after 'first to the gym' is the next step."""
    step = match.group(0).lstrip(", ").startswith("next to") and _said_before(match, r"\bfirst\b")
    return match.group(0) if step else ","


def _choice_in_brackets(match: re.Match[str]) -> str:
    """'any of {kitchen, dining}', 'one of (g1/g2)': the places in the brackets, as a choice."""
    items = re.split(r"\s*(?:,|/|\bor\b|\band\b)\s*", match.group(1))
    return " or ".join(item.strip() for item in items if item.strip())


def _bar_between(match: re.Match[str]) -> str:
    """'stay 3 s in g2 | grab k2', 'a1 -> X | a2 -> Y': a spaced bar between two parts of two words or more,
    outside brackets, separates tasks ('; '); between single words or in brackets it is a choice ('or')."""
    text, start, end = match.string, match.start(), match.end()
    before = re.split(r"[;.|(]", text[:start])[-1]
    after = re.split(r"[;.|)]", text[end:])[0]
    inside = text[:start].count("(") > text[:start].count(")")
    return "; " if not inside and len(before.split()) >= 2 and len(after.split()) >= 2 else match.group(0)


_ANY_ROBOT_ASIDE = (rf"\s*\(\s*(?:by )?(any|some|whichever|either|one) (?:of the )?{_ROBOT_NOUN}"
                    r"(?:\s*,\s*in any (?:allocation|assignment|distribution|split|combination|order))?\s*\)")
"""'(any rover)', '(by some robot)', '(by either agent, in any allocation)': who does it, said in brackets."""

_EVENT_MARKS = {"before": "before that", "until": "until then", "till": "until then", "after": "after that",
                "once": "after that"}
"""What 'before / until / after that has happened' says: the mark, about the event just named."""

POSSESSIVE = "possessiveof"
"""What normalisation writes for a possessive 's ('a door's key'); :mod:`~.splitting` reads it between
two place nouns and drops it elsewhere."""


@dataclass(frozen=True, slots=True)
class Rewrite:
    """One step of normalisation: every match of ``pattern`` becomes ``replacement``."""

    name: str
    pattern: re.Pattern[str]
    replacement: str | Callable[[re.Match[str]], str]
    """A template, as for :meth:`re.Pattern.sub` (``\\1`` is the first group), or a function of the match."""
    example: str
    """A short phrase the rewrite changes, as normalisation has it by then (lower case)."""
    expected: str
    """What the rewrite alone makes of ``example``."""
    literals: tuple[str, ...] = ()
    """Strings one of which every match holds (:func:`required_literals`): a text with none of them is
    left as it is, unscanned; none known (empty) scans every text."""

    @classmethod
    def of(cls, name: str, pattern: str, replacement: str | Callable[[re.Match[str]], str], example: str,
           expected: str) -> Rewrite:
        """The rewrite with ``pattern`` compiled (once: the tables are built at import)."""
        compiled = re.compile(pattern)
        return cls(name, compiled, replacement, example, expected, required_literals(compiled))

    def apply(self, text: str) -> str:
        """``text`` with every match of the pattern replaced."""
        literals = self.literals
        if literals and not (literals[0] in text if len(literals) == 1 else any(map(text.__contains__, literals))):
            return text  # the common case, run 777 times a text: one substring test, no generator
        return self.pattern.sub(self.replacement, text)


_MOST_CHOICES = 12
"""The most strings a pre-filter tries: past that (a choice of 949 colour names) scanning is cheaper."""

_Choice = tuple[str, ...]
"""Strings one of which every match holds."""


def required_literals(pattern: re.Pattern[str]) -> _Choice:
    """Strings one of which every match of ``pattern`` holds (empty if none is known), read from the
    pattern's parse tree: a run of plain characters, through groups and repeats of at least one, or
    one run from each branch of a choice (at most :data:`_MOST_CHOICES`) or each character of a class
    of plain characters; never through a range or a negated class, an optional part or a look-around.  Of the candidates of a sequence the most selective is kept: the
    longest shortest string, then the fewest strings.  (The parse tree is that of the standard
    library's ``re`` parser.)"""
    if pattern.flags & re.IGNORECASE:
        return ()
    return _best(_choices(_sre_parser.parse(pattern.pattern, pattern.flags)))


def _best(choices: Iterable[_Choice]) -> _Choice:
    return max(choices, key=lambda c: (min(map(len, c)), -len(c)), default=())


def _choices(items: Iterable[tuple[object, object]]) -> list[_Choice]:
    """Every choice the sequence ``items`` guarantees: its runs of literals and its parts' best choices."""
    found: list[_Choice] = []
    current: list[str] = []
    for op, argument in items:
        if op is _sre_constants.LITERAL:
            current.append(chr(argument))  # type: ignore[arg-type]
            continue
        if current:
            found.append(("".join(current),))
            current = []
        part: _Choice = ()
        if op is _sre_constants.SUBPATTERN:
            part = _best(_choices(argument[-1]))  # type: ignore[index]
        elif op in {_sre_constants.MAX_REPEAT, _sre_constants.MIN_REPEAT} and argument[0] >= 1:  # type: ignore[index]
            part = _best(_choices(argument[2]))  # type: ignore[index]
        elif op is _sre_constants.BRANCH:
            branches = [_best(_choices(branch)) for branch in argument[1]]  # type: ignore[index]
            if all(branches):
                part = tuple(dict.fromkeys(s for branch in branches for s in branch))
        elif op is _sre_constants.IN and all(kind is _sre_constants.LITERAL for kind, _ in argument):  # type: ignore[union-attr]
            part = tuple(chr(code) for _, code in argument)  # type: ignore[union-attr]  # '[\u2713\u2714]': one of its characters
        if 0 < len(part) <= _MOST_CHOICES:
            found.append(part)
    if current:
        found.append(("".join(current),))
    return found


SHAPES: tuple[Rewrite, ...] = (
    Rewrite.of("observe o1,o2,o3,o4 -> transmit",
               r"\b(observe|visit|cover|check) ((?:[a-z]+ ?\d+\s*,\s*)+[a-z]+ ?\d+)\s*(?:->|=>|\bthen\b)\s*(?=transmit|(?:a |the )?transmitter|t1 or t2)",
               r"\1 \2, each then ", "observe o1,o2,o3,o4 -> transmit within 2 s", "observe o1,o2,o3,o4, each then transmit within 2 s"),
    Rewrite.of("observe (any rover), transmitter within 2 s", r"\b(observed?(?:\s*\((?:any|some|whichever) (?:rover|robot|agent)\))?)\s*,\s*"
               r"(?=(?:a |the |any |some )?transmitters?\b)", r"\1, then ", "spots 1-4: observe (any rover), transmitter within 2 s",
               "spots 1-4: observe (any rover), then transmitter within 2 s"),
    Rewrite.of("after 5 seconds spent in",
               r"\b(after|following|once you have had|when you have had) (\w+ ?(?:seconds?|secs?|s)) (?:spent|passed|stayed|waited|"
               r"of waiting|of staying) (in|inside|within|at)\b", r"\1 spending \2 \3",
               "but only after 5 seconds spent in the red restroom", "but only after spending 5 seconds in the red restroom"),
    Rewrite.of("a five-second residence in", r"\b(\w+[- ](?:seconds?|secs?|s)) (?:residence|sojourn|linger|stopover)\b", r"\1 stay",
               "once a five-second residence in the red restroom", "once a five-second stay in the red restroom"),
    Rewrite.of("a 5-second stay", r"\b(?:a|an) (\w+)[- ]seconds? (?:stay|wait|pause|rest|break|halt)\b",
               r"staying for \1 seconds", "make a 5-second stay in the gym", "make staying for 5 seconds in the gym"),
    Rewrite.of("key before door every time",
               r"\b(?:the |a )?([a-z]+?)s? (?:first,? (?:and )?then|before) (?:its |the |their |a )?(?:matching |own )?([a-z]+?)s?,? (?:every|each) time\b",
               r"each \1 before its \2", "key first, then its door, every time", "each key before its door"),
    Rewrite.of("a1 to g1 up to a4 to g4",
               r"\b([a-z]+\d+ (?:to|goes to|go to|in|into|at) [a-z]+\d+),? (?:up to|through|thru|until|till|all the way to) "
               r"(?=[a-z]+\d+ (?:to|goes to|go to|in|into|at) [a-z]+\d+\b)", r"\1, and so on up to ",
               "a1 to g1 up to a4 to g4", "a1 to g1, and so on up to a4 to g4"),
    Rewrite.of("rooms x2", r"\b((?:[a-z]+ )?[a-z]+s)\s+x\s*(\d)\b", r"\2 \1", "visit blue rooms x2", "visit 2 blue rooms"),
    Rewrite.of("rooms 1,5,6,8", r"\b([a-z]+) (\d+(?:,\d+)+),(\d+)\b", lambda m: f"{m.group(1)} {m.group(2).replace(',', ', ')} and {m.group(3)}",
               "rooms 1,5,6,8: each at least once", "rooms 1, 5, 6 and 8: each at least once"),
    Rewrite.of("room x1", r"\b((?:[a-z]+ )?[a-z]+) x ?1\b", r"one \1", "blue rooms x2, yellow room x1", "blue rooms x2, one yellow room"),
    Rewrite.of("all three of the following", r"\ball (?:two|three|four|five|six|seven|\d) of the following\b", "each of the following",
               "call at all three of the following rooms: a, b and c", "call at each of the following rooms: a, b and c"),
    Rewrite.of("without ever ... before",
               r"\bwithout (?:ever )?(?=(?:having )?\w+ing\b[^,;.]*\b(?:before \w|beforehand|in advance|earlier|prematurely))", "never ",
               "without ever entering the gym before the kitchen", "never entering the gym before the kitchen"),
)
"""Sentence shapes read before the symbols and the spellings."""

_NAMED = r"(?=\s*(?:[\[(!~]|not\b|f\b|[a-z]+(?:_|\s?\d)))"
"""What a temporal operator of STL shorthand comes before: a bracket, a negation, 'F', a numbered name."""

TEMPORAL_OPERATORS: tuple[Rewrite, ...] = (
    Rewrite.of("F[0,inf]", r"\bf_?\s*\[\s*0\s*,\s*(?:inf|\u221e)\s*\]", " eventually ", "f[0,inf] g[0,3] goal2",
               " eventually  g[0,3] goal2"),
    Rewrite.of("G[0,inf]", r"\bg_?\s*\[\s*0\s*,\s*(?:inf|\u221e)\s*\]", " always ", "g[0,inf] !wall1", " always  !wall1"),
    Rewrite.of("G[0,3] goal2", r"\bg_?\s*\[\s*0\s*,\s*(\d+(?:\.\d+)?)\s*\](?!\s*(?:!|~|not\b))", r" stay for \1 s in ",
               "g[0,3] goal2 eventually", " stay for 3 s in  goal2 eventually"),
    Rewrite.of("G F[0,4]", r"\bg\b" + _NAMED, " always ", "g f[0,4] charge; g !door1", " always  f[0,4] charge;  always  !door1"),
    Rewrite.of("F[0,10]", r"\bf_?\s*\[\s*0\s*,\s*(\d+(?:\.\d+)?)\s*\]", r" within \1 s ", "f[0,10] kitchen", " within 10 s  kitchen"),
    Rewrite.of("F<=10", r"\bf\s*(?:<=|\u2264|=<|<)\s*(\d+(?:\.\d+)?)(?:\s*(?:s|secs?|seconds?)\b)?", r" within \1 s ",
               "f<=10 kitchen, then dining rm", " within 10 s  kitchen, then dining rm"),
    Rewrite.of("F goal1", r"\bf\b(?=\s*(?:[\[(!~]|[a-z]))", " eventually ", "f goal1, f kitchen", " eventually  goal1,  eventually  kitchen"),
    Rewrite.of("!door2", r"(?<![a-z0-9!?.])[!~]\s*(?=[a-z(])", " not ", "!door2 u key2, ~ kitchen, no gym first!! then",
               " not door2 u key2,  not kitchen, no gym first!! then"),
    Rewrite.of("F[0,4](c1|c2)", r"\b(within \d+(?:\.\d+)? s|eventually|always) *\(\s*([^()]+?)\s*\)", r"\1 \2",
               "always within 4 s (c1|c2), eventually(goal1)", "always within 4 s c1|c2, eventually goal1"),
)
"""The temporal operators of STL written as shorthand ('F<=10 kitchen', 'G F[0,4] charge', 'G !kitchen') as
words, before :data:`SYMBOLS` (whose ``at most`` reads '<='); 'U' between places ('!door2 U key2') is read
before the rewrites, by normalisation's first pass (:func:`~.text.normalise`)."""

SYMBOLS: tuple[Rewrite, ...] = (
    Rewrite.of("arrow", r"-+>|=>", " then ", "kitchen -> bedroom", "kitchen  then  bedroom"),
    Rewrite.of("at most", r"<=|\u2264|=<", " at most ", "stay <= 10 s", "stay  at most  10 s"),
    Rewrite.of("at least", r">=|\u2265", " at least ", "stay >= 10 s", "stay  at least  10 s"),
    Rewrite.of("under", r"(?<=\s)<(?=\s*\d)", " under ", "within < 10 s", "within  under  10 s"),
    Rewrite.of("more than", r"(?<=\s)>(?=\s*\d)", " more than ", "no rover >4 s without a charger",
               "no rover  more than 4 s without a charger"),
    Rewrite.of("i.e.", r"\bi\.\s?e\.\s*,?", "that is,", "(i.e., that the rover enters t1)", "(that is, that the rover enters t1)"),
    Rewrite.of("cross mark", r"\s*[\u2717\u2718\u274c]\s*", " forbidden ", "door i \u2717 until key i", "door i forbidden until key i"),
    Rewrite.of("check mark", r"\s*[\u2713\u2714\u2705]", " ", "goals 1-5 \u2713; keys 1-7", "goals 1-5 ; keys 1-7"),
)
"""Arrows and comparison signs as words."""

SPELLINGS: tuple[Rewrite, ...] = (
    Rewrite.of("thru", r"\bthru\b", "through", "go thru door 1", "go through door 1"),
    Rewrite.of("wihtout", r"\b(?:wihtout|witout|withou|whitout|wthout|withotu|wiht out)\b", "without", "stay there wihtout leaving",
               "stay there without leaving"),
    Rewrite.of("it's door", r"\bit'?s (?=(?:door|key|goal|own|matching|corresponding)\b)", "its ", "before entering it's door",
               "before entering its door"),
    Rewrite.of("secnds", r"\b(?:secnds?|secconds?|seconsd|secods?|secnods?|seocnds?|sceonds?|secinds?|seconfs?|secondss)\b", "seconds",
               "stay for 3 secnds, within 5 secconds", "stay for 3 seconds, within 5 seconds"),
    Rewrite.of("tme", r"\b(?:at any|at no|any|no) tme\b", lambda m: m.group(0)[:-3] + "time", "never enter it at any tme",
               "never enter it at any time"),
    Rewrite.of("1st", r"\b([1-9])(?:st|nd|rd|th)\b", lambda m: _ORDINAL_OF[int(m.group(1))], "kitchen 1st, the 2nd key",
               "kitchen first, the second key"),
    Rewrite.of("befor", r"\bbefor\b", "before", "each key befor its door", "each key before its door"),
    Rewrite.of("after of this", r"\b(after|before) of (?=this|that|it\b|\d|the\b|[a-z]+ \d)", r"\1 ",
               "and after of this you visit, before of 20 seconds", "and after this you visit, before 20 seconds"),
    Rewrite.of("gotta", r"\bgotta\b", "have to", "you gotta go", "you have to go"),
    Rewrite.of("is not allow", r"\b(is|are) not allow\b", r"\1 not allowed", "kitchen is not allow at any time", "kitchen is not allowed at any time"),
    Rewrite.of("onse", r"\bonse\b", "once", "onse it arrives", "once it arrives"),
    Rewrite.of("ocupied", r"\bocupied\b", "occupied", "must be ocupied", "must be occupied"),
    Rewrite.of("no later than second five", r"\b(no later than|not later than|within|by|before) second (\w+)\b", r"\1 time \2",
               "some agent enters it no later than second five", "some agent enters it no later than time five"),
    Rewrite.of("gonna", r"\bgonna\b", "going to", "it is gonna visit", "it is going to visit"),
    Rewrite.of("wanna", r"\bwanna\b", "want to", "i wanna visit", "i want to visit"),
    Rewrite.of("b4", r"\bb4\b", "before", "b4 the gym", "before the gym"),
    Rewrite.of("w/o", r"\bw/o\b", "without", "go w/o stopping", "go without stopping"),
    Rewrite.of("w/", r"\bw/", "with ", "go w/ a key", "go with  a key"),
    Rewrite.of("u", r"\bu\b", "you", "u must go", "you must go"),
    Rewrite.of("ur", r"\bur\b", "your", "ur robot", "your robot"),
    Rewrite.of("pls", r"\bpls\b", "please", "pls go", "please go"),
    Rewrite.of("thx", r"\bthx\b", "thanks", "go to the gym, thx", "go to the gym, thanks"),
    Rewrite.of("tho", r"\btho\b", "though", "avoid the gym tho", "avoid the gym though"),
    Rewrite.of("don t", r"\bdon t\b", "do not", "don t enter", "do not enter"),
    Rewrite.of("dont", r"\b(do|does|did|is|are|was|were|should|must|could|would|have|has)nt\b", r"\1 not",
               "u dont have to, it doesnt matter", "u do not have to, it does not matter"),
    Rewrite.of("can t", r"\bcan t\b", "can not", "you can t enter", "you can not enter"),
    Rewrite.of("won t", r"\bwon t\b", "will not", "it won t enter", "it will not enter"),
    Rewrite.of("teh", r"\bteh\b", "the", "teh gym", "the gym"),
    Rewrite.of("no sooner has X than", r"\bno sooner (?:has|have|had|does|did|is|was) (.+?) than\b", r"once \1,",
               "no sooner has a rover observed a spot than it must be at a transmitter",
               "once a rover observed a spot, it must be at a transmitter"),
    Rewrite.of("than for then",
               r"(?<!more )(?<!less )(?<!other )(?<!rather )(?<!longer )(?<!later )(?<!fewer )"
               r"(?<!greater )(?<!sooner )(?<!earlier )(?<!smaller )(?<!larger )(?<!bigger )(?<!late )(?<!often )"
               r"\bthan\b", "then",
               "the gym, than the kitchen", "the gym, then the kitchen"),  # not after a comparative: 'more than'
    Rewrite.of("immediatly", r"\bimmediatly\b", "immediately", "immediatly after", "immediately after"),
    Rewrite.of("afterward", r"\bafterward\b", "afterwards", "afterward, the gym", "afterwards, the gym"),
    Rewrite.of("outta", r"\boutta\b", "out of", "stay outta the kitchen", "stay out of the kitchen"),
    Rewrite.of("rm", r"\brm(s?)\b", r"room\1", "exercise rm, living rm, all rms", "exercise room, living room, all rooms"),
    Rewrite.of("pre-gym", r"\bpre-(?=[a-z])", "before ", "living rm forbidden pre-gym", "living rm forbidden before gym"),
    Rewrite.of("lil", r"\blil\b", "little", "the lil blue room", "the little blue room"),
    Rewrite.of("in any time", r"\b(?:in|on|during) any time\b", "at any time", "the kitchen is not allowed to enter in any time.",
               "the kitchen is not allowed to enter at any time."),
    Rewrite.of("stay ther", r"\b(stay|stays|staying|wait|waits|waiting|remain|remains|remaining|linger|lingers|be|hang out|hanging out|park|sit) (?:ther|their)\b", r"\1 there",
               "stay ther for 5 seconds", "stay there for 5 seconds"),
    Rewrite.of("rbt", r"\brbt(?= ?\d|s?\b)", "robot", "rbt1 g1 / rbt2 g2", "robot1 g1 / robot2 g2"),
    Rewrite.of("door1/2/3", r"\b([a-z]+) ?(\d+)((?: ?/ ?\d+)+)\b", _slashed_numbers,
               "door1/2/3 locked until keys 1/2/3", "doors 1 and 2 and 3 locked until keys 1 and 2 and 3"),
    Rewrite.of("key_i", r"\b([a-z]{2,})_([ijkn])\b", r"\1 \2", "keys 1-3 (key_i before door_i)", "keys 1-3 (key i before door i)"),
    Rewrite.of("ingr", r"\bingr(s?)\b\.?", r"ingredient\1", "fetch ingr. 1, then ingrs 2-4", "fetch ingredient 1, then ingredients 2-4"),
    Rewrite.of("resp.", r"\bresp\b\.?", "respectively", "keys 1-3 before doors 1-3 resp.", "keys 1-3 before doors 1-3 respectively"),
)
"""Informal spellings that are not typos of one word: 'thru', 'gotta', 'b4', 'w/o'."""

PHRASINGS: tuple[Rewrite, ...] = (
    Rewrite.of("deadline 10 s:", rf"(^|[.;,:]\s*)(?:(?:the|a) )?(?:pick-?up |arrival |visit )?deadline\s*(?:of\s*)?:?\s*(?:t\s*=\s*)?{_SPAN}"
               r"\s*(?::|-|for|to reach|to get to)?\s*", r"\1within \2 ",
               "deadline 10s: cyan rm. deadline: 20 s for arriving at the restroom",
               "within 10s cyan rm. within 20 s arriving at the restroom"),
    Rewrite.of("prohibition:", r"(^|[.;,]\s*)(?:prohibitions?|(?:prohibited|forbidden|banned)(?: areas?| zones?| rooms?| regions?)?|"
               r"no[- ]go(?: zones?| areas?)?|off[- ]limits|exclusions?|keep[- ]out(?: zones?)?)\s*:\s*", _prohibition_label,
               "prohibition: the dining room, at all times. forbidden: gym. prohibition: the gym may not be entered",
               "avoid the dining room, at all times. avoid gym. the gym may not be entered"),
    Rewrite.of("follow-up:", r"(^|[.;,]\s*)(?:follow[- ]?ups?|afterwards|after that|after|next|then|later)(?: steps?| tasks?| legs?| stops?)?"
               r"(?:\s*\((?:untimed|no deadline|no time limit|not timed)\))?\s*:\s*", r"\1then ",
               "follow-up step (untimed): go on to the dining room. after: purple rm", "then go on to the dining room. then purple rm"),
    Rewrite.of("and before taking X,", r",?\s*\band (before|after|once|until) (?=(?:[a-z]+ing|take|enter|visit|reach|get|pick|grab) [^,;.]+,)",
               r"; \1 ", "take the keys, and before taking key i, do not enter door i.",
               "take the keys; before taking key i, do not enter door i."),
    Rewrite.of("with no gap exceeding 4 s", r",?\s*\bwith no (?:gap|interval|break|pause|stretch|period)s?(?: between (?:visits|charges|recharges))? "
               r"(?:exceeding|longer than|of more than|over|above|greater than|beyond)\s+", " at least every ",
               "all rovers periodically recharge at c1 or c2, with no gap exceeding 4 s.",
               "all rovers periodically recharge at c1 or c2 at least every 4 s."),
    Rewrite.of("so that it is never more than 4 s from its next visit",
               rf"\s+so that (?:it|they|each|each one) (?:is|are|will be) never more than {_SPAN} (?:away )?from (?:its|their) next "
               r"(?:charging[- ]station |charger |charging |station )?(?:visit|stop|charge|recharge)\b", r" at least every \1",
               "every rover keeps recharging so that it is never more than four seconds from its next charging station visit.",
               "every rover keeps recharging at least every four seconds."),
    Rewrite.of(", while every rover", r",?\s*\b(?:while|whilst|meanwhile)\s*,?\s+(?=(?:every|each|all|no) (?:(?:two|three|four|\d) )?(?:rovers?|robots?|agents?)\b)",
               "; ", "o2 and o3 each be reached by some rover, while every rover keeps recharging",
               "o2 and o3 each be reached by some rover; every rover keeps recharging"),
    Rewrite.of("each ingredient, some robot has to collect", r"(^|[.;]\s*)((?:each|every|all) [a-z]+(?: ?\d+)?)\s*,\s*((?:some|any|one|a|the same) "
               r"(?:robot|agent|rover|bot)s?(?: (?:has to|have to|must|should|needs to|need to|will|can|shall))?) "
               r"((?:collect|pick up|get|grab|visit|reach|observe|fetch|take)s?)\b(?! (?:it|them|one|each|every|the|a|an|all)\b)",
               r"\1\3 \4 \2", "each ingredient, some robot has to collect within 5 seconds", "some robot has to collect each ingredient within 5 seconds"),
    Rewrite.of("three rooms are to be visited in strict order:",
               r"(^|[.;]\s*)(?:(?:the following|these) )?(?:(?:two|three|four|five|\d) (?:rooms|places|locations|stops|regions) (?:are|must be|"
               r"should be|have to be|need to be) (?:to be )?(?:visited|toured|covered) (?:in (?:strict |this |the following )?order|in sequence|"
               r"one after another|in turn|strictly in order)|(?:a )?(?:two|three|four|five|\d)[- ]stage (?:tour|route|trip|journey|plan))\s*:",
               r"\1in this order:", "three rooms are to be visited in strict order: a, then b. a three-stage tour: c, d",
               "in this order: a, then b. in this order: c, d"),
    Rewrite.of("the bedroom whose walls are pink", rf"\b([a-z]*room) whose (?:walls|paint|colour|color) (?:are|is) (?:painted )?({_COLOUR_WORDS})\b",
               r"\2 \1", "the bedroom whose walls are pink should host the robot", "the pink bedroom should host the robot"),
    Rewrite.of("at a stretch", r"\b(?:at a stretch|in one go|in a row|on end)\b", "straight",
               "for at least three seconds at a stretch, five seconds in a row", "for at least three seconds straight, five seconds straight"),
    Rewrite.of("room on the left wall", r"(?<=room) (?:on|by|along|against) the (left|right|top|bottom|upper|lower)(?: side)? wall\b", r" on the \1",
               "the exercise room on the left wall, then", "the exercise room on the left, then"),
    Rewrite.of("[ ] cyan", r"\[\s*\]|[\u2610\u2611\u2612\u25a1\u25a2]", ", ", "[ ] cyan [ ] blue \u2610 gym", ",  cyan ,  blue ,  gym"),
    Rewrite.of("all rooms - {A, B}", r"\b((?:all|every|each) [a-z]+) ?[-\u2212] ?\{([^{}]+)\}", r"\1 except \2",
               "all rooms \u2212 {bedrooms, restrooms}", "all rooms except bedrooms, restrooms"),
    Rewrite.of("in the 20 first seconds", r"\bin the (\d+|[a-z]+) first (seconds?|secs?)\b", r"within the first \1 \2",
               "in the 20 first seconds go to the restroom", "within the first 20 seconds go to the restroom"),
    Rewrite.of("the room of exercise", r"\bthe room of (exercise|dining|living|cooking|sleeping)\b", r"the \1 room",
               "you go first to the room of exercise", "you go first to the exercise room"),
    Rewrite.of("Deadline: X by t = 20", r"(^|[.;]\s*)deadline\s*:\s*(?=[^.;:]*\b(?:by|within|before|no later than)\b)", r"\1",
               "mission brief. deadline: yellow restroom by t = 20 s.", "mission brief. yellow restroom by t = 20 s."),
    Rewrite.of("blue (big)", rf"\b({_COLOUR_WORDS}) \(\s*(big|bigger|biggest|large|larger|largest|small|smaller|smallest|little)(?: one)?\s*\)",
               r"\2 \1", "cyan, blue (big), blue (small)", "cyan, big blue, small blue"),
    Rewrite.of("X kitchen", r"(^|[;.,]\s*)x (?=(?:the )?[a-z]{3,})", r"\1avoid ", "smaller bedroom, wait 3s; x kitchen", "smaller bedroom, wait 3s; avoid kitchen"),
    Rewrite.of("first A; second B", r"(\bfirst\b[^.;]*);\s*(?=second (?!(?:robot|rover|agent|bot)s?\b)[a-z])", r"\1, ",
               "first kitchen within 10 sec; second dining", "first kitchen within 10 sec, second dining"),
    Rewrite.of("any of {A, B}", r"\b(?:any|one|either) of (?:the )?[({]\s*([^(){}]+?)\s*[)}]", _choice_in_brackets,
               "any of {kitchen, dining} then bdrm, one of (g1/g2)", "kitchen or dining then bdrm, g1 or g2"),
    Rewrite.of("before small", r"\b(before|after|until|till) (?:the )?(small|smaller|big|bigger|large|larger|little)(?=\s*(?:[,;.)]|$))",
               r"\1 the \2 one", "do not enter big one before small.", "do not enter big one before the small one."),
    Rewrite.of("someone", r"\b(?:some|any)(?:one|body)\b", "some robot", "someone visits o1", "some robot visits o1"),
    Rewrite.of("first stop: A. second: B", r"\b(second|third|fourth|fifth|last|final)\s*:", _stop_as_before,
               "first stop: the kitchen. second: the bedroom", "first stop: the kitchen. second stop: the bedroom"),
    Rewrite.of("likewise, ... head there", r"\blikewise\b[^.;]*?\b(?:head|go|proceed|travel|move|return|make its way)(?: on)? there\b",
               _there_likewise, "a1 should head for the cooking room; likewise, once a2 has ingredient 4, it too should head there",
               "a1 should head for the cooking room; likewise, once a2 has ingredient 4, it too should head the cooking room"),
    Rewrite.of(", after everyone go", r"([,;]\s*)after,? (?:every ?one|everybody|each one|each of them|all|both),? (go|head|move|proceed|return|come)(?:e?s)?\b",
               r"\1afterwards every robot \2", "robot 2 takes ingredient 4, after every one go to the cooking room",
               "robot 2 takes ingredient 4, afterwards every robot go to the cooking room"),
    Rewrite.of("every one goes", r"\bevery one(?= (?:goes|heads|moves|proceeds|returns|travels|comes|makes|then)\b)",
               "every robot", "afterwards every one goes to the cooking room", "afterwards every robot goes to the cooking room"),
    Rewrite.of("everyone", r"\bevery(?:one|body)\b", "every robot", "everyone goes home", "every robot goes home"),
    Rewrite.of("observed by whichever rovers are convenient",
               rf"\bby whichever {_ROBOT_NOUN}(?: (?:are|is|happen to be|happens to be|seem|seems) (?:most )?"
               r"(?:convenient|available|handy|closest|nearest|best placed|free|suitable|nearby))?(?=\s*[,;.)]|$)", "by some robot",
               "o2 and o3 are both observed by whichever rovers are convenient.", "o2 and o3 are both observed by some robot."),
    Rewrite.of("the one who observes", r"\b(?:the one|he|she) who (?=(?:then )?(?:[a-z]+(?:s|ed)|took|got|went|came|did|saw|found|held|brought)\b)",
               "whoever ",
               "the one who observes a spot then has two seconds", "whoever observes a spot then has two seconds"),
    Rewrite.of("whoever took one, he must", r"\b((?:whoever|the (?:robot|rover|agent) who) [a-z]+(?: up)? (?:one|it|them)),\s*(?:he|she|it|they) (?=(?:must|should|has|have|will|then)\b)",
               r"\1 ", "the robot who took one, he must go", "the robot who took one must go"),
    Rewrite.of("whichever robot enters it is to",
               r"\b(whoever|whichever (?:robot|rover|agent)) ([a-z]+s(?: up)?) (it|them|one) (?:is|are) (?:then )?to\b",
               r"\1 \2 \3 then is to", "whichever agent enters it is then to proceed to the cooking room",
               "whichever agent enters it then is to proceed to the cooking room"),
    Rewrite.of("nobody", r"\b(?:nobody|no one)\b", "no robot", "nobody enters the gym", "no robot enters the gym"),
    Rewrite.of("none of them can", r"\bnone of (?:them|you|the (?:robots|rovers|agents))(?= (?:can|may|should|must|is allowed to|will)\b)",
               "no robot", "keep all three rovers topped up; none of them can go more than 4 s without a charger",
               "keep all three rovers topped up; no robot can go more than 4 s without a charger"),
    Rewrite.of("none of", r"\bnone of (?:the )?", "no ", "enter none of the bedrooms", "enter no bedrooms"),
    Rewrite.of("not going out more", r"\bnot (?:going|getting|coming|moving) out (?:more|anymore|any more|again)\b", "never leaving",
               "one robot staying and not going out more.", "one robot staying and never leaving."),
    Rewrite.of("a charging schedule that never leaves them more than 4 s away from a visit to a charger",
               r"\bkeeps? to an? (?:charging|recharging) (?:schedule|routine|rhythm) that never leaves (?:them|it|any rover|any of them) (?:more|longer) than "
               r"(\w+ ?(?:seconds?|secs?|s)) away from (?:a |the |its next |their next )?(?:visit to (?:a |the )?)?(?:green )?(?:chargers?|charging stations?)\b",
               r"recharge at least every \1", "all three rovers keep to a charging schedule that never leaves them more than four seconds away from a "
               "visit to a green charging station.", "all three rovers recharge at least every four seconds."),
    Rewrite.of("never leave",
               r"\b(?:never|(?:does|do|will|did)(?: not|n't| ?nt)|not|no longer) (?:ever )?(?:leaves?|leaving|exits?|exiting|departs?|departing)"
               r"(?: from)?(?: it| there| that place| that spot| again)*\b",
               "stays there forever", "enter it and never leave it again", "enter it and stays there forever"),
    Rewrite.of("within the next n seconds", r"\b(within|in|inside|during) the (?:next|following|coming|subsequent|ensuing|opening|initial|"
               r"starting) (?=\w+ ?(?:seconds?|secs?|s)\b)",
               lambda m: "within " if m.group(1) == "during" else f"{m.group(1)} ",
               "reach a charger within the next 4 seconds, a transmitter during the next 2 s",
               "reach a charger within 4 seconds, a transmitter within 2 s"),
    Rewrite.of("the deadline for reaching it is n s",
               r"\b(?:the |your |a |its )?(?:deadline|time limit) (?:for|on) (\w+ing\b[^,;.]*?) (?:is|will be|of) "
               r"(?=\w+ ?(?:seconds?|secs?|s)\b)", r"\1 within ",
               "your deadline for reaching the bathroom is 20 seconds", "reaching the bathroom within 20 seconds"),
    Rewrite.of("has 2 s to reach", r"\b(?:has|have|gets?|got|is given|are given)(?: only| just| at most| no more than)? "
               r"(\w+ ?(?:seconds?|secs?|s)) (?:to|in which to) ([a-z][a-z0-9 ]*?)(?=\s*(?:[,;.!?)]|$|\band\b))",
               r"must \2 within \1",
               "whoever observes it has 2 secs to reach a transmitter", "whoever observes it must reach a transmitter within 2 secs"),
    Rewrite.of("a 5 second limit on", r"\b(?:an? |the )?(\w+)[- ](seconds?|secs?|s) (?:time )?(?:limit|deadline|window) (?:on|for) ",
               r"within \1 \2, ", "5 second limit on grabbing every ingredient", "within 5 second, grabbing every ingredient"),
    Rewrite.of("within a mere two seconds", r"\b(within|in|inside) an? (?:mere|brief|short|scant|quick|swift|tight) (?=\w+ ?(?:seconds?|secs?|s)\b)",
               r"\1 ", "who must then, within a mere two seconds, reach a transmitter", "who must then, within two seconds, reach a transmitter"),
    Rewrite.of("within a place", rf"\bwithin\b(?!\s+(?:(?:the|a|an|that|this|those|these|your|its|their) )?"
               rf"(?:(?:first|next|same|allotted|given) )?(?:\d|{_TIME_WORDS}\b))", "in",
               "spend 3 s within goal 2, within 10 s", "spend 3 s in goal 2, within 10 s"),
    Rewrite.of("or, alternatively,", r"\bor\s*,?\s*(?:alternatively|instead)\s*,?\s*", "or ",
               "the kitchen or, alternatively, the dining room", "the kitchen or the dining room"),
    Rewrite.of("until that has happened",
               r"\b(before|until|till|after|once) (?:that|this|it|so) (?:has |have |had |is |was )?(?:happens?|happened|occurs?|occurred|"
               r"takes? place|took place|taken place|done|been done|complete|completed|the case)\b(?! so\b)",
               lambda match: _EVENT_MARKS[match.group(1)],
               "do not enter door 2 until that has happened", "do not enter door 2 until then"),
    Rewrite.of("but it must follow a visit to", r"\bbut it (?:must|should|has to|is to) (?:follow|succeed) (?:a visit to |an entry into |the visit to |a stay in )?",
               "but only after ", "a visit to the kitchen is required, but it must follow a visit to the yellow restroom",
               "a visit to the kitchen is required, but only after the yellow restroom"),
    Rewrite.of("is to follow a visit to", rf"{_FOLLOWS} (?=(?:(?:a|an|the|your) )?(?:visit|trip|call|stop|stopover)s? (?:to|at|in)\b)",
               "after ",
               "a visit to the bedroom is to follow a visit to the kitchen", "a visit to the bedroom after a visit to the kitchen"),
    Rewrite.of("a visit to it follows", rf"{_FOLLOWS}(?: (?:it|that|this|them|thereafter|afterwards|after|next))?"
               r"(?=\s*(?:[,;.)]|$|and\b|at any\b|later\b|some time\b|at some\b|whenever\b|with no\b|without\b))", "afterwards",
               "the kitchen follows at any later moment", "the kitchen afterwards at any later moment"),
    Rewrite.of("the entry into any door must be preceded by the entry into its key",
               r"\b(?:the )?(?:entry into|passage through|entering|passing through) (any|each|every|a) door (?:must|should|has to|is to) be preceded by "
               r"(?:the )?(?:entry into|entering|visiting|a visit to|collecting) (?:the |its )?(?:corresponding |matching |own )?key\b",
               r"no door may be entered before its key", "the entry into any door must be preceded by the entry into the corresponding key",
               "no door may be entered before its key"),
    Rewrite.of("preceded by", r"\b(?:(?:is|are|being) )?(?:preceded|prefaced) by\b", "after",
               "the bedroom, preceded by the kitchen", "the bedroom, after the kitchen"),
    Rewrite.of("hold the key",
               r"\b(?:already )?(?:hold|holds|holding|possess|possesses|possessing|have got|has got|carry|carries|carrying)"
               r"(?= (?:(?:the|its|their|a|that|each|every|all|his|her) )?(?:[a-z]+ ){0,2}?keys?\b)"
               r"(?![^,;.]*\bfor \w+ ?(?:seconds?|secs?|s)\b)", "have collected",
               "you must already hold the key bearing the same number", "you must have collected the key bearing the same number"),
    Rewrite.of("once you have been there,",
               r",?\s*(?:and )?once (?:it|you|the robot|they|it's|you're|they're) (?:is |are |has |have |gets? |got )?"
               r"(?:been |gotten |arrived )?(?:in |inside |in )?there\b,?\s*", " and then ",
               "the kitchen, and once you have been there, the bedroom", "the kitchen and then the bedroom"),
    Rewrite.of("keep entirely clear of", r"\b(keep|keeps|keeping|kept|stay|stays|staying|remain|remains|remaining|steer|steers|steering)"
               r" (?:entirely|completely|fully|strictly|totally|safely|wholly|always|far) (?=clear\b|away\b|out\b)", r"\1 ",
               "all while keeping entirely clear of the gym", "all while keeping clear of the gym"),
    Rewrite.of("refrain, without exception, from", r"\brefrain(s|ing)?\b\s*,?[^,;.]*?,?\s*\bfrom (?=\w+ing\b)", r"refrain\1 from ",
               "refrain, at all times, from entering the gym", "refrain from entering the gym"),
    Rewrite.of("keep a safe distance from", r"\bkeep(?:ing)? (?:a |your |at )?(?:safe |good |healthy |respectful |wide )?distance (?:from|to)\b",
               "keep away from", "kindly keep a safe distance from every wall", "kindly keep away from every wall"),
    Rewrite.of("zero wall contact", r"\bzero (\w+) (?:contacts?|touch(?:es|ing)?|collisions?|entr(?:y|ies)|visits?|hits?)\b",
               r"no \1 contact", "zero wall contact", "no wall contact"),
    Rewrite.of("walls = lava", r"(?:(?<=^)|(?<=[,;.:(]\s)|(?<=[,;.:(]))\s*([a-z0-9]+(?: [a-z0-9]+){0,2}) ?= ?"
               r"(?:lava|off limits|off-limits|forbidden|no go|no-go|poison|danger|deadly|death)\b",
               r" avoid \1", "kitchen first, dining room = off limits", "kitchen first, avoid dining room"),
    Rewrite.of("wall-free", r"\b(walls?|obstacles?|collisions?|contact|crash|crashes|bump|bumps)[- ]free\b", r"no \1 contact",
               "collect the keys; wall-free", "collect the keys; no wall contact"),
    Rewrite.of("any robot per goal", r"\b(?:any|some|one|a) (robot|rover|agent|drone)s? (?:per|for each|for every) ([a-z]+)\b",
               r"each by some \1", "all four goals visited; any robot per goal", "all four goals visited; each by some robot"),
    Rewrite.of("per ingredient:", r"(^|[.;]\s*)per (?=[a-z])", r"\1for each ", "per ingredient 1-4: some agent collects it",
               "for each ingredient 1-4: some agent collects it"),
    Rewrite.of("recharges often enough that it", r"\b(?:re)?charges? (?:often|frequently|regularly) enough (?:that|so that) (?:it|they|each) ",
               "", "every rover recharges often enough that it never spends", "every rover never spends"),
    Rewrite.of("never more than 4 s away from a charger",
               r"\b(?:(?:is |are |be )?never (?:be |spends? |goes? |go |is |are )?(?:more|longer) than|"
               r"(?:be |is |are |stay |remain )?(?:at most|no more than|not more than)) "
               r"(\w+) ?(seconds?|secs?|s) (?:away from|off|from) (?:a |the |its |their |any )?(?:next )?(?:visit to )?(?:a |the )?"
               r"([a-z0-9 ]+?)(?=\s*(?:[,;.()]|$))", r"visit \3 at least every \1 \2",
               "each rover must never be more than 4 seconds away from its next visit to c1 or c2",
               "each rover must visit c1 or c2 at least every 4 seconds"),
    Rewrite.of("keeps returning to c1 so that it visit charge at least every",
               r"\b(?:keeps?|keeping) (?:returning|going back|coming back|heading back|getting back) to ([a-z0-9 ]+?),? so (?:that )?"
               r"(?:it|they|each|he|she) (?:must )?visits? (?:its |the |a )?(?:next )?(?:charge|charger|charging)s? at least every\b",
               r"visits \1 at least every", "every rover keeps returning to c1 or c2 so that it visit charge at least every 4 s",
               "every rover visits c1 or c2 at least every 4 s"),
    Rewrite.of("remains within 4 s of its next recharge",
               rf"\b(?:remains?|stays?|is|are|keeps?|be)(?:,? at all times,?| always)? within {_SPAN} of (?:its|their|a|the) next "
               r"(?:recharge|recharging|charge|charging|visit to a charger|charging visit)s?\b(?:,? at all times)?",
               r"recharges at least every \1",
               "while every rover remains, at all times, within four seconds of its next recharge",
               "while every rover recharges at least every four seconds"),
    Rewrite.of("at no time may any of the rovers", rf"\b(?:at no (?:time|point|moment)|under no circumstances) (?:may|can|should|shall) (?:any (?:of the |one of the )?)?{_ROBOT_NOUN}\b",
               r"no \1 may ever", "at no time may any of the rovers be more than four seconds away",
               "no rover may ever be more than four seconds away"),
    Rewrite.of("no rover more than 4 s away from a charger",
               rf"\bno {_ROBOT_NOUN} {_MAY_EVER}(?:be|remain|stay|go|spend) (?:more|longer) than {_SPAN} away from {_NEXT_PLACE}"
               r"(?=\s*(?:[,;.)]|$))", r"every \1 must visit \3 at least every \2",
               "no rover can ever be more than 4 seconds away from its next stop at c1 or c2",
               "every rover must visit c1 or c2 at least every 4 seconds"),
    Rewrite.of("no rover away from a charger for more than 4 s",
               rf"\bno {_ROBOT_NOUN} {_MAY_EVER}(?:be|remain|stay|go|spend|wander) away from {_NEXT_PLACE} "
               rf"for (?:more|longer) than {_SPAN}", r"every \1 must visit \2 at least every \3",
               "no robot may ever remain away from the charging stations for more than 4 seconds",
               "every robot must visit charging stations at least every 4 seconds"),
    Rewrite.of("never away from a charger for more than 4 s",
               rf"\bnever (?:be |is |stays? |remains? |goes? )?away from {_NEXT_PLACE} for (?:more|longer) than {_SPAN}",
               r"visit \1 at least every \2", "it is never away from charging for longer than 4 seconds",
               "it is visit charging at least every 4 seconds"),
    Rewrite.of("no longer than 4 s between charges",
               r"\b(?:(?:should|must|may|can|will) )?(?:never|not|no) (?:ever )?(?:go|goes|spend|spends|let|pass|last)? ?(?:any )?(?:longer|more) "
               r"than (\w+ ?(?:seconds?|secs?|s)) between (?:two )?(?:charges|recharges|charging stops|charging visits|top ?ups)\b",
               r"recharge at least every \1", "the rovers should never go longer than four seconds between charges",
               "the rovers recharge at least every four seconds"),
    Rewrite.of("between the two of you", r"\b(?:between|among|amongst) (?:(?:the|you) (?:two|three|four|both|all)(?: of (?:you|them))?|(?:all|both) of (?:you|them))\b,?",
               "", "between the two of you, collect every ingredient", " collect every ingredient"),
    Rewrite.of("whichever is nearer of A and B",
               r"\bwhichever(?: (?!(?:of|between|among|order|sequence|robot|rover|agent|one)\b)[a-z]+){1,4} (?:of|between|among) (?=(?:the )?[a-z])",
               "one of ",
               "stop in whichever is more convenient of the kitchen and the gym", "stop in one of the kitchen and the gym"),
    Rewrite.of("one of: A, B", r"\bone (?:of|from|out of|among)\s*:\s*|\bone from (?=(?:the )?[a-z]+(?: room)?(?:,| and| or)\s)", "one of ",
               "one of: kitchen, dining room. then bedroom. visit one from kitchen and dining room",
               "one of kitchen, dining room. then bedroom. visit one of kitchen and dining room"),
    Rewrite.of("after is go", r"(?<=, )after is (?=(?:to )?(?:go|come|move|head|walk|travel|proceed|enter|visit)\b)", "after that ",
               "stay in room 2 for 5 s, after is go to room 3", "stay in room 2 for 5 s, after that go to room 3"),
    Rewrite.of("after to visit", r"\b((?:and|then) )?after to (visit|enter|reach|go|observ)e?\b", _after_to,
               "after to visit the kitchen, go to the gym; after to observe; take it and after to go to the cooking room",
               "after visiting the kitchen, go to the gym; after observing; take it and afterwards go to the cooking room"),
    Rewrite.of("starting beside X,",
               r"(^|[.;]\s*)(?:starting|beginning)(?: out)? (?:beside|near|next to|close to|by|between) [^;.]*?,\s*"
               r"(?=(?!(?:and|or|then|but)\b)[a-z]{2,}\b)",
               r"\1", "beginning near keys 1, 3 and 6, the robot should reach goal 1", "the robot should reach goal 1"),
    Rewrite.of("which in turn",
               r"\b(after|before) ((?:the |a )?(?:[a-z]+ ){0,3}?[a-z]+)(?: (?:has|have) been visited| is visited)?,? which in turn "
               r"(?:(?:is to be|should be|must be|has to be|is) (?:visited|reached|entered) |(?:should|must|is to|has to) happen |comes )?"
               r"(after|before)\b", r"\1 \2, and \2 \3",
               "the master bedroom after the living room, which in turn is to be visited after the gym",
               "the master bedroom after the living room, and the living room after the gym"),
    Rewrite.of("each robot that picked one up",
               r"\b(?:(?:each|every|any) (robot|rover|agent) (?:that|which|who) (?:has )?(?:picked|picks|collected|collects|gathered|gathers|"
               r"grabbed|grabs|took|takes|fetched|fetches|observed|observes|made|makes) (?:one|it|them|an ingredient|a spot)(?: up)?"
               r"|the (robot|rover|agent) (?:that|which|who) made it)\b",
               lambda m: f"that {m.group(1) or m.group(2)}", "each robot that picked one up should then head on; the agent who made it",
               "that robot should then head on; that agent"),
    Rewrite.of("the robot which is collecting",
               r"\b(?:(?:each|every|any) (?:collecting|gathering|observing|visiting|fetching) (robot|rover|agent)s?|(?:the|each|every|any) "
               r"(robot|rover|agent) (?:which|that|who) (?:is |was )?(?:collecting|gathering|observing|fetching)(?: it| them)?)\b",
               lambda m: f"that {m.group(1) or m.group(2)}", "the robot which is collecting should go; with each collecting agent proceeding",
               "that robot should go; with that agent proceeding"),
    Rewrite.of("(any rover) then", _ANY_ROBOT_ASIDE + r"(?=\s*,?\s*(?:(?:with|and) )?(?:then|collector|the collector|that robot|that rover|that agent)\b)",
               r" by \1 \2",
               "o1 and o2 each observed (any rover) then t1", "o1 and o2 each observed by any rover then t1"),
    Rewrite.of("(any rover)", _ANY_ROBOT_ASIDE, r", by \1 \2,",
               "observe spots 2 and 3 (any robot).", "observe spots 2 and 3, by any robot,."),
    Rewrite.of("then after visiting", r"\b(?:and )?then,? after (?=[a-z]+ing\b)", "after ",
               "go to the gym, then after visiting the gym go to the living room",
               "go to the gym, after visiting the gym go to the living room"),
    Rewrite.of("o1, o2, o3, o4, each", r"\b((?:[a-z]+ ?\d+\s*,\s*)+)([a-z]+ ?\d+)\s*,\s*each\b",
               lambda m: f"{m.group(1).rstrip().rstrip(',')} and {m.group(2)}, each",
               "observe o1, o2, o3, o4, each then within 2 s reach a transmitter.",
               "observe o1, o2, o3 and o4, each then within 2 s reach a transmitter."),
    Rewrite.of("recharge inside each four seconds", r"\b(?:inside|within|in) (?:each|every) (?=\w+ ?(?:seconds?|secs?|s)\b)", "every ",
               "all the rovers must to recharge inside each four seconds", "all the rovers must to recharge every four seconds"),
    Rewrite.of("must all 4 seconds come", r"\b(must|should|has to|have to|needs? to|is to|are to)(?: to)? all (?=\w+ ?(?:seconds?|secs?|s)\b)",
               r"\1 every ", "every robot must all 4 seconds come to a charging station",
               "every robot must every 4 seconds come to a charging station"),
    Rewrite.of("after the observing the robot",
               r"\bafter (?:the|its|his|their) (?:[a-z]+ing|observation|collection|pick ?up|visit)(?: of it)?,? "
               r"(?=(?:the|that|this|it|he|she|they) (?:robot|rover|agent|one|must|should|has|have|goes|go|needs?)\b)", "after that, ",
               "and after the observing the robot must within 2 seconds be at a transmitter",
               "and after that, the robot must within 2 seconds be at a transmitter"),
    Rewrite.of("it must stay untouched", r"\b(it|that room|this room|that one) (must|should|is to|has to|will|shall|needs to) "
               r"(?:stay|remain|be kept|be left) (?:untouched|unvisited|unentered|unreached|off[- ]limits|closed|shut|forbidden|out of bounds)\b",
               r"\1 \2 not be entered", "the living room is your destination, yet it must stay untouched until the gym",
               "the living room is your destination, yet it must not be entered until the gym"),
    Rewrite.of("the order is egal", r"\b(?:the )?(?:order|sequence) (?:is|it is) (?:egal|equal|indifferent|free|open|all the same|the same)\b",
               "in any order", "visit the gym and the kitchen, the order is egal", "visit the gym and the kitchen, in any order"),
    Rewrite.of("the bedroom which is pink", rf"\bthe ([a-z]+(?: room)?) (?:which|that) is ({_COLOUR_WORDS})\b(?! or\b)", r"the \2 \1",
               "go to the bedroom which is pink", "go to the pink bedroom"),
    Rewrite.of("any one of the two", r"\s*,?\s*\b(?:any|either) (?:one )?of the (?:two|both)\b(?=\s*(?:[,;.)]|$))", "",
               "kitchen or dining room, any one of the two, then", "kitchen or dining room, then"),
    Rewrite.of("go until goal 2", r"\b(go|come|walk|drive|move|travel|run)s? until (?=(?:the )?[a-z]+ ?\d)", r"\1 to ",
               "go until goal 2 and stay there", "go to goal 2 and stay there"),
    Rewrite.of("robot number 1", r"\b(robot|rover|agent|goal|key|door|ingredient|spot)s? (?:number|no\.?|nr\.?|num\.?) ?(?=\d)", r"\1 ",
               "robot number 1 goes to goal number 1", "robot 1 goes to goal 1"),
    Rewrite.of("in same way", r"\bin (?:the )?same way\b", "likewise", "and in same way robot 2 to goal 2", "and likewise robot 2 to goal 2"),
    Rewrite.of("does not go out anymore", r"\b(?:does|do|will|should|must|may) not (?:go out|leave|come out|get out|exit|move)(?: from there| of it| there)?"
               r" (?:anymore|any more|again|ever again|any longer)\b", "never departs", "who stays there and does not go out anymore",
               "who stays there and never departs"),
    Rewrite.of("not more rare than every", r"\bnot (?:more rare|rarer|less often|less frequently|less frequent|more seldom) th[ae]n\b", "at least",
               "must recharge not more rare than every 4 seconds", "must recharge at least every 4 seconds"),
    Rewrite.of("observation requirement:", r"(^|[.;]\s*)(?:(?:observation|charging|recharging|gathering|collection|goal|key|door|visit|order|"
               r"timing|standing|general|main|mission|task|delivery|transmission|ingredient|route)s? )?(?:requirements?|rules?|constraints?|conditions?"
               r"|discipline|assignments?|duty|duties|coverage|outline|checklist|pairings?|summary|overview|list|plan)(?: for ((?:all|every|each)"
               r"(?: (?:two|three|four|\d))? (?:rovers?|robots?|agents?)))?(,\s*(?:order|sequence) (?:unimportant|free|open|irrelevant|unconstrained)"
               r"|\s*\(\s*(?:unordered|any order|in any order|order free)\s*\))?\s*(?::|are as follows\s*:)",
               lambda m: m.group(1) + (f"{m.group(2)}:" if m.group(2) else "") + (" in any order:" if m.group(3) else ""),
               "goal assignments are as follows: a1 to g1. standing requirement for all three rovers: none may. checklist, order unimportant: a. "
               "visit list (unordered): b", " a1 to g1. all three rovers: none may.  in any order: a.  in any order: b"),
    Rewrite.of("end config ->", r"\bend (?:config(?:uration)?|state|position|arrangement)s?\s*(?::|then\b)", "in the final state:",
               "end config then every blue goal occupied", "in the final state: every blue goal occupied"),
    Rewrite.of("r1: g1 / r2: g2", r"\s+/\s+(?=(?:r|a|robot|rover|agent|bot) ?\d+\s*:)", " ; ", "r1: ingr1 then cr / r2: ingr4 then cr",
               "r1: ingr1 then cr ; r2: ingr4 then cr"),
    Rewrite.of("and before that do not enter", r"\bbefore (?:this|that)(?: happens| is done| has happened)?,?\s+"
               r"(?=(?:you )?(?:do not|don'?t|do n't|dont|must not|mustn'?t|may not|should not|shall not|cannot|can not|never)\b)", "until then ",
               "visit key 2, and before that do not enter door 2", "visit key 2, and until then do not enter door 2"),
    Rewrite.of("none may go more than", r"\bnone(?: of them)? (?=(?:may|can|shall|should|must|will|is to|is allowed to) (?:ever )?(?:go|be|remain|stay|spend)\b)",
               "no robot ", "all three rovers: none may go more than 4 s without a charger",
               "all three rovers: no robot may go more than 4 s without a charger"),
    Rewrite.of("each before door", r"\beach before (?:the |a )?(door|key)s?\b", r"each before its \1", "keys 1-7 each before door",
               "keys 1-7 each before its door"),
    Rewrite.of("the door it opens", r"\bthe (door|gate) (?:that |which )?it (?:opens|unlocks|belongs to)\b", r"its \1",
               "each key before crossing the door it opens", "each key before crossing its door"),
    Rewrite.of("work its way through", r"\bwork (?:its|your|their|his) way (?:through|to|round|around)\b", "visit",
               "the robot should work its way through goals 1 and 2", "the robot should visit goals 1 and 2"),
    Rewrite.of("before it may enter, the robot", r"(^|[.;]\s*)before it (?=(?:may|can|is allowed to|is permitted to|enters?|goes|passes)\b)",
               r"\1before the robot ", "before it may enter any door, the robot must", "before the robot may enter any door, the robot must"),
    Rewrite.of("the key with the same number", r"\bthe (key|door|goal|ingredient)s? (?:with|bearing|that bears|that has|having|of) the "
               r"(?:same|matching) (?:number|index|numeral|#)( as (?:itself|it|themselves|them))?\b",
               lambda m: f"its own {m.group(1)}" if m.group(2) else f"its {m.group(1)}",
               "until you have stepped into the key with the same number; every robot to the goal bearing the same number as itself",
               "until you have stepped into its key; every robot to its own goal"),
    Rewrite.of("it falls to a2 to gather", rf"\b(?:it (?:falls|is up|is left) to|it is the job of) ((?:{_ROBOT_NOUN} )?[a-z]+ ?\d+) to\b",
               r"\1 must", "it falls to agent a2 to gather ingredient 4", "agent a2 must gather ingredient 4"),
    Rewrite.of("and to a1 to gather", rf"\band to ((?:{_ROBOT_NOUN} )?[a-z]+ ?\d+) to (?=(?:gather|collect|fetch|get|pick|visit|reach|go|take)\b)",
               r"and \1 must ", "agent a2 must gather ingredient 4 and to agent a1 to gather ingredient 1",
               "agent a2 must gather ingredient 4 and agent a1 must gather ingredient 1"),
    Rewrite.of("the sleeping quarters and the lavatories", r"\bthe (?:sleeping|sleep) quarters(?=\s*,?\s*(?:and|or) (?:the |both |all )?[a-z]+s\b)",
               "the bedrooms", "every room except the sleeping quarters and the lavatories",
               "every room except the bedrooms and the lavatories"),
    Rewrite.of("and like this until robot 4", r"\b(?:and )?(?:like this|like that|so on|in this way) (?:until|till|up to) ",
               "and so on up to ", "robot 1 in goal 1, robot 2 in goal 2, and like this until robot 4 in goal 4",
               "robot 1 in goal 1, robot 2 in goal 2, and so on up to robot 4 in goal 4"),
    Rewrite.of("picked by some robot until 5 seconds", r"\buntil ((?:\d+|one|two|three|four|five|six|seven|eight|nine|ten|fifteen|twenty|thirty) ?"
               r"(?:seconds?|secs?|s))\b(?! (?:have|has) (?:passed|elapsed|gone))", _until_as_deadline,
               "each ingredient must be picked by some robot until 5 seconds; wait in the gym until 5 s",
               "each ingredient must be picked by some robot within 5 seconds; wait in the gym until 5 s"),
    Rewrite.of("keeping every rover within 4 s of a charger,", r"(^|[.;]\s*)keeping (?=(?:every|each|all|all the|both) (?:rovers?|robots?|agents?)\b)",
               r"\1keep ", "keeping every rover, at all times, within 4 s of a charger, observe o1", "keep every rover, at all times, within 4 s of a charger, observe o1"),
    Rewrite.of("left alone until", r"\b(be|is|are|stays?|remains?) left alone (?=(?:until|till|before|unless)\b)", r"\1 left untouched ",
               "each door must be left alone until its key has been entered", "each door must be left untouched until its key has been entered"),
    Rewrite.of("the same agent may handle more than one", r"\s*[;,]?\s*\b(?:the same|one|a single) (?:agent|robot|rover) (?:may|can|is allowed to) "
               r"(?:handle|take|collect|do|fetch|gather|observe|cover) (?:more than one|several|multiple|two or more|both)(?: of them| [a-z]+s?)?(?=\s*(?:[.;]|$))",
               "", "some agent enters it and then the cooking room; the same agent may handle more than one ingredient.",
               "some agent enters it and then the cooking room."),
    Rewrite.of("whenever it manages", r"\s*,?\s*\bwhenever (?:it|they|you|he|she) (?:manages?|can|likes?|wants?|wish(?:es)?|is ready|are ready)(?=\s*(?:[.;,]|$))",
               "", "each robot that picked one up should then head on to the cooking room, whenever it manages.",
               "each robot that picked one up should then head on to the cooking room."),
    Rewrite.of("kitchen first go, then bedroom go",
               r"\b(first|firstly|(?:first|firstly|then|last|lastly|finally)(?: (?!(?:not|never|no|do|don|dont|must|may|you)\b)[a-z]+){1,3}?)"
               r" (?:go|visit|enter|reach)(?=\s*(?:[,;.]|$))", r"\1", "exercise room first visit, then living room, last master bedroom go.",
               "exercise room first, then living room, last master bedroom."),
    Rewrite.of(", last master bedroom", r"([,;]\s*)(?:and )?last(?= (?:the |to |in )?[a-z])(?! (?:of|one|time|step|stop)\b)", r"\1finally",
               "exercise room first, then living room, last master bedroom.", "exercise room first, then living room, finally master bedroom."),
    Rewrite.of("3 seconds stay there", r"\b(\d+|one|two|three|four|five|six|seven|eight|nine|ten) (seconds?|secs?|s) (stay|wait|remain|rest)"
               r"((?: there| inside| in it)?)(?=\s*(?:[,;.]|$|and\b))", r"\3\4 for \1 \2", "goal 2 go and 3 seconds stay there.",
               "goal 2 go and stay there for 3 seconds."),
    Rewrite.of("until Y; only then X", r"(?<=[;:.,-])(\s*)only (then|after that|thereafter|afterwards)\b", _only_after_a_guard,
               "the living room stays unentered until the gym; only then go into it", "the living room stays unentered until the gym; then go into it"),
    Rewrite.of("and after it must go", r"\b(and |then )?after,? (it|he|she|they|the robot|the agent|the rover) (?=(?:must|should|has to|have to|needs? to|goes|go|will|can|is to)\b)",
               lambda m: f"{m.group(1) or ''}afterwards {m.group(2)} ", "stay there during 5 seconds, and after it must to go to the master bedroom",
               "stay there during 5 seconds, and afterwards it must to go to the master bedroom"),
    Rewrite.of("and after, it must", r"(^|[,;.]\s*|\band )after\s*,\s*(?=[a-z])(?!(?:every ?one|everybody|each one|each of them|all|both)\b)",
               r"\1afterwards, ",
               "enter the kitchen before 10 seconds, and after, it must visit the dining room", "enter the kitchen before 10 seconds, and afterwards, it must visit the dining room"),
    Rewrite.of("the bedroom is to follow", r"([;,.]\s*)((?:the )?[a-z0-9 ]+?(?:\s*\([^()]*\))?) (?:is to|must|should|will|shall|has to) (?:follow|come next|come after)"
               r"(?=\s*(?:[.;]|$))", r"\1then \2", "the kitchen must be entered first; the bedroom (pink) is to follow.",
               "the kitchen must be entered first; then the bedroom (pink)."),
    Rewrite.of("bedrooms and restrooms no need", r"(^|[.;]\s*)((?:the )?[a-z][a-z ]*?) (?:are |is )?(?:no need|not needed|not necessary|unnecessary)(?=\s*(?:[.;]|$))",
               r"\1no need to visit \2", "visit the kitchen. bedrooms and restrooms no need.", "visit the kitchen. no need to visit bedrooms and restrooms."),
    Rewrite.of("should any goal remain untouched, the task is incomplete",
               r"\b(?:should|if) (?:any|a|one) ([a-z ]+?) (?:remain|be left|stay|is left|remains|stays|be) (?:untouched|unvisited|unreached|unentered|unobserved)"
               r"(?: by [a-z ]+?)?,\s*(?:then )?the (?:task|mission|job|run) (?:is|would be|will be|counts as) (?:incomplete|failed|a failure|unfinished|not done)\s*(?=[;,.])",
               r"every \1 must be visited", "should any blue goal remain untouched by all four agents, the task is incomplete; each",
               "every blue goal must be visited; each"),
    Rewrite.of("sequence unconstrained", r"(?:\s*,)?\s*\b(?:the )?(?:order|sequence)(?: of (?:the )?visits)? (?:is |being |left )?"
               r"(?:unconstrained|unrestricted|unimportant|irrelevant|not fixed|not prescribed)\b", " in any order",
               "required visits, sequence unconstrained: the gym; the kitchen", "required visits in any order: the gym; the kitchen"),
    Rewrite.of("it is within 5 s that", r"(^|[.;:]\s*)it is ((?:in|within|by|at|from|after|before|only after|only once) [^.;]{1,80}?) that (?=[a-z])",
               r"\1\2, ", "it is within a five-second window that every ingredient has to be picked up",
               "within a five-second window, every ingredient has to be picked up"),
    Rewrite.of("and to stay there", r"\b(and|then) to (?=(?:stay|wait|remain|linger|visit|enter|reach|take|collect|pick|observe|avoid)\b)", r"\1 ",
               "go to the red restroom and to stay there during 5 seconds", "go to the red restroom and stay there during 5 seconds"),
    Rewrite.of("must to go", r"\b(must|should|can|may|will|shall|could|would|cannot|must not|may not|should not) to (?=[a-z]+\b)", r"\1 ",
               "and afterwards it must to go to the master bedroom", "and afterwards it must go to the master bedroom"),
    Rewrite.of("before that you take", r"\b(before|until|till) that (?=(?:you|it|he|she|they|we|the robot|the rover|the agent) [a-z])", r"\1 ",
               "do not enter any door before that you take its key", "do not enter any door before you take its key"),
    Rewrite.of("every door before its key you do not enter",
               r"\b((?:every|each|any|no|the|a) [a-z0-9 ]+?) (before|until|till) ([a-z0-9' ]+?) (you|it|the robot|they) "
               r"(do not|does not|must not|may not|should not|cannot|can not|shall not) (enter|go through|pass through|cross|open|use)\b",
               r"\4 \5 \6 \1 \2 \3", "every door before its key you do not enter",
               "you do not enter every door before its key"),
    Rewrite.of("must reach after a transmitter", r"\b(reach|go to|visit|enter|get to|arrive at) after (?=(?:a|an|one|some) )", r"then \1 ",
               "this rover must reach after a transmitter in two seconds at most", "this rover must then reach a transmitter in two seconds at most"),
    Rewrite.of("they have got 2 seconds after to reach",
               r"\b(?:they|it|he|she|the rover|that rover|the robot|that robot)(?: have got| has got|'ve got|'s got| have| has| get| gets| got) (\w+ ?(?:seconds?|secs?|s)) "
               r"(?:after|afterwards|after that|then|later) (?:to )?(reach|get to|go to|visit|enter|arrive at)(?:ing)?\b",
               r"then within \1 \2",
               "observed by somebody, and they have got 2 seconds after to reach a transmitter",
               "observed by somebody, and then within 2 seconds reach a transmitter"),
    Rewrite.of("the living room, it is forbidden to enter", r"(^|[.;]\s*)((?:the )?[a-z]+(?: [a-z]+)?),\s*it is (forbidden|not allowed|prohibited|banned) to (?:enter|go in|go into|visit)\b",
               r"\1\2 is \3", "the pink one. the living room, it is forbidden to enter during all the time.",
               "the pink one. the living room is forbidden during all the time."),
    Rewrite.of("but it is off-limits until", r"\bit (is|remains|stays)(?=(?: (?:strictly|absolutely|totally|completely|still))?"
               r" (?:off[- ]limits|forbidden|prohibited|banned|out of bounds|not allowed|barred|closed|to be avoided)\b)", r"that place \1",
               "go to the living room, but it is off-limits until the gym has been visited",
               "go to the living room, but that place is off-limits until the gym has been visited"),
    Rewrite.of("whether you start with A, B or C matters not",
               r"\bwhether (?:you|it|the robot) (?:start|begin|go first|begin your tour|start your tour)(?: with| at| in| from)? ([^;.]+?) or "
               r"([^;.,]+?) (?:matters not|does not matter|is not important|is unimportant|is irrelevant|is immaterial|is up to you|"
               r"is your call|is of no (?:importance|consequence))\s*(?:[;,:]\s*(?:what matters is (?:only )?(?:that )?)?)?",
               r"visit \1 and \2 in any order; ",
               "whether you start with the restroom, the living room or the gym matters not; what matters is that all three are",
               "visit the restroom, the living room and the gym in any order; all three are"),
    Rewrite.of("after then go", r"\bafter then\b", "then", "in 10 seconds reach kitchen, after then go dining room.",
               "in 10 seconds reach kitchen, then go dining room."),
    Rewrite.of("and after, the bedroom", r"\b(and|,) after\s*,\s*(?=(?:the|a|an|room|to)\b)", r"\1 then ",
               "you must visit the kitchen and after, the bedroom which is pink.",
               "you must visit the kitchen and then the bedroom which is pink."),
    Rewrite.of("no time limit for the dining room", r",?\s*(?:with )?no (?:particular |special )?(?:time limit|deadline|time constraint|rush|hurry|"
               r"time pressure)s? (?:for|on) (?:the )?([a-z0-9 ]+?)(?=\s*[,;.)]|$)", _waiver_for_named,
               "after then go dining room, no time limit for dining room.", "after then go dining room."),
    Rewrite.of("as the final leg", r"\b(?:and,? )?as (?:the|a|your) (?:final|last|closing|concluding) (?:leg|step|stop|stage|part|destination|port of call)\b",
               "finally", "continue to room 5; and, as the final leg, make your way to room 3.",
               "continue to room 5; finally, make your way to room 3."),
    Rewrite.of("deliver it by entering the cooking room",
               r"\b(deliver|bring|take|carry|drop off|hand in)(s?)(?: it| them| the ingredients?| each| one)? (?:by|through) (?:entering|visiting|"
               r"going to|going into|reaching)\b", r"enter\2",
               "who must thereafter deliver it by entering the cooking room.", "who must thereafter enter the cooking room."),
    Rewrite.of("a five-second window in which", r"\b(?:there is |you have |we have |the robots have )?(?:a|an|one) (\w+)[- ](?:seconds?|secs?|s) "
               r"(?:window|period|interval|time frame|timeframe|span) (?:in which|within which|during which|in that)\b", r"within \1 seconds",
               "there is a five-second window in which all four ingredients must be gathered",
               "within five seconds all four ingredients must be gathered"),
    Rewrite.of("2 second inside", r"\b(\d+|one|two|three|four|five|ten) (seconds?|secs?|s) (?:inside|within)"
               r"(?= (?:go|goes|reach|reaches|arrive|arrives|get|gets|must|should|has to|have to|enter|enters|visit|visits)\b)",
               r"within \1 \2", "after observe, 2 second inside go to any transmitter.", "after observe, within 2 second go to any transmitter."),
    Rewrite.of("point of observation", r"\b(point|place|spot|site|location)(s?) of observation\b", r"observation \1\2",
               "each point of observation has to be observed by any rover", "each observation point has to be observed by any rover"),
    Rewrite.of("linger, uninterrupted, for five seconds", r",\s*(?:uninterrupted|unbroken|continuously|without interruption|without a break)\s*,",
               " ", "where you are to linger, uninterrupted, for five seconds;", "where you are to linger  for five seconds;"),
    Rewrite.of("the order is not negotiable", r"\b(?:and )?(?:the|this) (?:order|sequence|ordering) is (?:not negotiable|non-negotiable|fixed|"
               r"strict|mandatory|binding)\b", "in this order",
               "then master bedroom - and the order is not negotiable. then c - this ordering is mandatory.",
               "then master bedroom - in this order. then c - in this order."),
    Rewrite.of("order no problem", r"\b(?:the )?(?:order|sequence|ordering|which one first)(?: is)?(?: entirely| completely| totally)? (?:no problem|"
               r"not important|unconstrained|up to the planner|up to the robot|arbitrary|irrelevant)\b|\(\s*(?:unordered|any order)\s*\)|"
               r"\bin (?:whichever|whatever) (?:order|sequence) (?:you|it) (?:find|like|choose|prefer|want|see fit)(?: most [a-z]+| best)?\b",
               "in any order", "each one time at least, order no problem. the sequence is entirely up to the planner.",
               "each one time at least, in any order. in any order."),
    Rewrite.of("your goal, meanwhile, is to", r"\b(?:your|the) (?:goal|aim|objective|task|job|mission)(?:,? (?:meanwhile|moreover|however|"
               r"then|also|here|now),?)? is to\b", "", "your goal, meanwhile, is to spend an uninterrupted three seconds",
               " spend an uninterrupted three seconds"),
    Rewrite.of("wrap it up in", r"\bwrap (?:it|things|everything|the tour) up (?:in|at)\b", "finally go to",
               "then the living room, then wrap it up in the master bedroom", "then the living room, then finally go to the master bedroom"),
    Rewrite.of("don't even think about the living room", r"\b(?:do not|don't|dont|never) (?:even )?think (?:about|of) (?:entering |going (?:in)?to |visiting )?",
               "do not enter ", "do not even think about the living room till", "do not enter the living room till"),
    Rewrite.of("the living room is no longer forbidden", r"\s*\b(?:the [a-z ]+?|it) (?:is|becomes) no longer (?:forbidden|off[- ]limits|prohibited|"
               r"banned|out of bounds|closed|barred)\b", "",
               "once that visit is done, the living room is no longer forbidden - and", "once that visit is done, - and"),
    Rewrite.of("inside of two seconds", r"\binside of (?=\w+ ?(?:seconds?|secs?|s)\b)|\bin (?:not|no) more than (?=\w+ ?(?:seconds?|secs?|s)\b)",
               "within ", "and, inside of two seconds, enter either transmitter", "and, within two seconds, enter either transmitter"),
    Rewrite.of("the delivery itself is not bound by the limit",
               r"[;,]?\s*the (?:delivery|return|second leg|trip|visit|arrival)(?: itself)? (?:is|being) not (?:bound|limited|constrained|"
               r"subject) (?:by|to) (?:the|any|that) [^;,.]*?(?:limit|deadline|window)\b", "",
               "carry it to the cooking room; the delivery itself is not bound by the five-second limit.", "carry it to the cooking room."),
    Rewrite.of("in this maze", r"\s*\b(?:in|of|within) (?:this|the) maze\b", "", "every door in this maze is locked", "every door is locked"),
    Rewrite.of("adn", r"\b(?:adn|nad)\b", "and", "robot 3 to goal 3 adn robot 4 to goal 4", "robot 3 to goal 3 and robot 4 to goal 4"),
    Rewrite.of("target: pink bedroom", r"(^|[.;]\s*)(?:target|destination)\s*:\s*", r"\1go to ", "target: pink bedroom, dwell 3 s.",
               "go to pink bedroom, dwell 3 s."),
    Rewrite.of("to round off the task", r"\s*\bto (?:round off|conclude|wrap up|close out|top off) (?:the|your|this) "
               r"(?:task|tour|run|mission|job|route)\b", "", "a visit to the master bedroom is required to round off the task.",
               "a visit to the master bedroom is required."),
    Rewrite.of("once both have been visited in this order,", r"\bonce (?:both|all three|all of them|these|they|the two) (?:have|has) been (?:visited|reached|entered)"
               r"(?: in (?:this|that|the given) order)?\s*,\s*", "then ",
               "the smaller one before the larger one; once both have been visited in this order, the robot should move on",
               "the smaller one before the larger one; then the robot should move on"),
    Rewrite.of("to be taken in precisely that order", r"\b(?:to be )?(?:taken|visited|done|followed|made|completed) in (?:precisely |exactly |strictly )?"
               r"(?:that|this|the given|the listed|the stated) order\b", "in this order",
               "and finally the green master bedroom) to be taken in precisely that order.",
               "and finally the green master bedroom) in this order."),
    Rewrite.of(", put simply,", r",\s*(?:put simply|simply put|in short|in brief|briefly|in a word|to put it simply|in plain terms)\s*,", " ",
               "your objective, put simply, is coverage", "your objective  is coverage"),
    Rewrite.of("except of", r"\bexcept of\b", "except", "make a visit in each room except of bedrooms", "make a visit in each room except bedrooms"),
    Rewrite.of("the order is like you want", r"\b(?:the )?(?:order|sequence) (?:is )?(?:like|as) you (?:want|like|wish|prefer)\b", "in any order",
               "except bedrooms and restrooms, the order is like you want.", "except bedrooms and restrooms, in any order."),
    Rewrite.of("two visits and one prohibition:",
               r"(^|[.;]\s*)(?:(?:your |the )?(?:objective|task|mission|plan|assignment) (?:comprises|consists of|has|involves|includes) )?"
               r"(?:two|three|four|one|\d) (?:ordered |sequential |separate |distinct )?(?:visits?|stops?|tasks?|rules?|requirements?|"
               r"conditions?)(?: and (?:one|two|a|\d) (?:standing |permanent |general )?(?:prohibitions?|bans?|restrictions?|avoidances?|rules?|constraints?))?\s*:", r"\1",
               "two visits and one prohibition: the yellow restroom", " the yellow restroom"),
    Rewrite.of(", for its part,", r",\s*for (?:its|their|his|her|our) part\s*,", " ",
               "the purple dining room, for its part, stays off-limits", "the purple dining room  stays off-limits"),
    Rewrite.of("the dining room never enter in it", r"\b(the [a-z ]+?) (?:you )?never (?:enter|go) (?:in|into|inside) it\b", r"never enter \1",
               "the dining room never enter in it.", "never enter the dining room."),
    Rewrite.of("all the way to 5", r",?\s*(?:and )?all the way (?:up )?(?:to|through|till|until) (?=(?:\d|door|key|goal|robot|ingredient|spot)\b)",
               ", and so on up to ", "key 1 before door 1, key 2 before door 2, all the way to 5", "key 1 before door 1, key 2 before door 2, and so on up to 5"),
    Rewrite.of("respect the key-before-door rule for all seven pairs:",
               r"\b(?:respect|observe|obey|follow|honou?r|apply|enforce|keep to)(?:ing)? (?:the |this )?[a-z -]+ rule(?: for (?:all|each|every) [a-z ]+?)?\s*:", "",
               "throughout, respect the key-before-door rule for all seven pairs: door 1 only after key 1",
               "throughout,  door 1 only after key 1"),
    Rewrite.of("and so until key 5", r"\band so (?:until|till|up to|to)\b", "and so on up to",
               "key 1 before door 1, and so until key 5 before door 5.", "key 1 before door 1, and so on up to key 5 before door 5."),
    Rewrite.of("whoever's closest, before 's is expanded", r",?\s*\bwhoever's (?:closest|nearest|free|available)\s*,?", " ",
               "within 5 secs, whoever's closest, then that robot", "within 5 secs  then that robot"),
    Rewrite.of("as a standing rule for the whole team,", r",?\s*as a (?:standing|general|permanent|fixed) rule"
               r"(?: for (?:the whole team|everyone|all robots|all rovers|the team))?\s*,", " ",
               "each by some rover; and, as a standing rule for the whole team, no rover may", "each by some rover; and  no rover may"),
    Rewrite.of("the rovers share three duties:", r"(^|[.;]\s*)the (?:rovers|robots|agents|team) (?:share|have|are given) (?:two|three|four|\d) "
               r"(?:duties|tasks|jobs|responsibilities|requirements)\s*:", r"\1", "the rovers share three duties: observe every blue spot",
               " observe every blue spot"),
    Rewrite.of("at intervals never exceeding four seconds",
               r"\bat intervals (?:never exceeding|of at most|of no more than|not exceeding|no longer than|of under) "
               r"|\b(?:in|at) (?:the )?(?:maximum|most) (?:each|every) ", "at least every ",
               "all rovers are obliged to visit c1 or c2 at intervals never exceeding four seconds.",
               "all rovers are obliged to visit c1 or c2 at least every four seconds."),
    Rewrite.of("until the second 20", r"\b(?:until|by|before|till) (?:the )?(?:second|time) (\d+)\b(?! (?:seconds?|secs?|s)\b)", r"by time \1",
               "until the second 20 you must be in the yellow restroom", "by time 20 you must be in the yellow restroom"),
    Rewrite.of("before that ten seconds pass",
               r"\bbefore (?:that |the )?(\w+) (seconds?|secs?|s) (?:pass|passes|have passed|has passed|elapse|elapses|have elapsed|are over|run out)\b",
               r"within \1 \2", "enter in the kitchen before that ten seconds pass, then", "enter in the kitchen within ten seconds, then"),
    Rewrite.of("five seconds, no fewer,", r"\s*(?:,|\s[-\u2013\u2014]+)\s*(?:no fewer|no less|not less|not fewer|at the very least|at minimum|minimum|at least)\s*(?:,|[-\u2013\u2014]+\s)", " ",
               "spend five seconds, no fewer, within the red restroom", "spend five seconds  within the red restroom"),
    Rewrite.of("the order in which you tour them is of no consequence",
               r"\b(?:and )?the (?:order|sequence)(?: in which [^,;.]+?| (?:you|it) (?:take|choose|follow|use))? (?:is|are) "
               r"(?:of no (?:consequence|importance|significance)|immaterial|irrelevant|unimportant|not of importance|not important)"
               r"(?: whatsoever| at all)?\b", "in any order",
               "must be visited; the order in which you tour them is of no consequence whatsoever.", "must be visited; in any order."),
    Rewrite.of("among the rooms,", r"(^|[.;]\s*)(?:among|of) (?:all )?(?:the )?(?:rooms|places|regions)(?: of the house)?\s*,\s*", r"\1",
               "among the rooms, find the one whose colour", "find the one whose colour"),
    Rewrite.of("kitchen entry: never", r"\b((?:the )?[a-z]+(?: [a-z]+)?) (?:entry|entries|access|visits?)\s*:\s*(?:never|none|forbidden|prohibited|"
               r"not allowed|banned)\b", r"never enter \1", "dwell 3 s. kitchen entry: never.", "dwell 3 s. never enter kitchen."),
    Rewrite.of("plan a route that", r"(^|[.;:]\s*)(?:please )?(?:plan|choose|pick|find|take|design|devise|work out|chart|plot) (?:a|the|your|one) "
               r"(?:route|path|trajectory|course|way) (?:that|which)\s+", r"\1",
               "plan a route that first passes through room 1", "first passes through room 1"),
    Rewrite.of("sitting in the middle of the house,", r",\s*(?:sitting|located|situated|lying|placed|found) (?:in|at) the (?:very )?"
               r"(?:middle|centre|center|heart) of the (?:house|map|floor ?plan|layout|home|flat)\s*,", ",",
               "the living room, sitting in the middle of the house, is to be avoided", "the living room, is to be avoided"),
    Rewrite.of("located just beneath the master bedroom,",
               r",\s*(?:(?:sitting|located|situated|lying|placed|found) )?(?:on the (?:right|left)(?: side)?,? )?(?:just |directly |right |immediately )?"
               r"(?:beneath|below|under|above|next to|beside|to the (?:left|right) of) the [a-z ]+?,", _location_aside,
               "the pink bedroom, located on the right just beneath the master bedroom, while; first to a, next to the b, then c",
               "the pink bedroom, while; first to a, next to the b, then c"),
    Rewrite.of("hold your position", r"\bhold (?:your|its|the|that|this) (?:position|ground|place|spot)\b", "stay",
               "enter the red restroom and hold your position there for five seconds", "enter the red restroom and stay there for five seconds"),
    Rewrite.of("whoever's closest", r",?\s*\b(?:whoever|whichever (?:robot|agent|rover|one)) (?:is|happens to be) (?:closest|nearest|nearer|free|"
               r"available|handy)\s*,?", " by some robot, ",
               "get all 4 ingredients grabbed within 5 secs, whoever is closest, then that robot",
               "get all 4 ingredients grabbed within 5 secs by some robot,  then that robot"),
    Rewrite.of("5 second limit to pick up", r"\b(?:a |an |the )?(\w+)[- ](?:seconds?|secs?|s) (?:limit|deadline|time limit|cutoff|cut-off) "
               r"(?:to|for) (?=[a-z])", r"within \1 seconds ", "5 second limit to pick up every ingredient", "within 5 seconds pick up every ingredient"),
    Rewrite.of("for i equal to 1, 2 and 3", r"\b([ijkn]) (?:equal to|equals|equalling|being) (?=\d)", r"\1 = ",
               "door i cannot be entered until key i has been, for i equal to 1, 2 and 3;",
               "door i cannot be entered until key i has been, for i = 1, 2 and 3;"),
    Rewrite.of("collected regardless", r",?\s*\b(?:regardless|in any case|in any event|no matter what)\b(?=\s*[,;.]|$)", "",
               "all three keys are to be collected regardless.", "all three keys are to be collected."),
    Rewrite.of("one of two,", r",\s*(?:just |only )?(?:one|either one) of (?:the )?(?:two|both|them|those two)\s*,", ",",
               "go to the kitchen or else to the dining room, one of two, and after this", "go to the kitchen or else to the dining room, and after this"),
    Rewrite.of("each robot making for the goal that shares its index",
               rf",?\s*(?:each|every) {_ROBOT_NOUN} (?:making for|heading for|going to|taking|reaching|bound for) (?:the|its) (?:[a-z]+ )?"
               r"(?:goal|one) (?:that shares|sharing|with|bearing|of) (?:its|the same) (?:index|number|numeral|digit)\b", "",
               "g1 by a1, each robot making for the blue goal that shares its index.", "g1 by a1."),
    Rewrite.of("the one at ingredients 1", r"\bthe (?:one|ingredient|item) (?:at|in|from|kept at|stored at|found at) (?=[a-z]+ ?\d+\b)", "",
               "(a1 the one at ingredients 1, a2 the one at ingredients 4)", "(a1 ingredients 1, a2 ingredients 4)"),
    Rewrite.of("that door's key", r"\b(?:that|this|the same|the said|said|the) (?:door|gate)'s (key)\b", r"its \1",
               "do not go into any door before you have got that door's key", "do not go into any door before you have got its key"),
    Rewrite.of("its door: 1 with 1, 2 with 2", r"(\bits (?:own |matching |corresponding )?(?:door|key|goal))\s*[:,]\s*"
               r"(?:\d+ ?(?:with|to|for|->|-) ?\d+(?:\s*,\s*(?:and )?|\s+and\s+)?){2,}(?=\s*(?:[.;]|$))", r"\1",
               "pick up each key before using its door: 1 with 1, 2 with 2, 3 with 3.", "pick up each key before using its door."),
    Rewrite.of("the key of it", r"\bthe (key|door|goal|ingredient|transmitter)s? (?:of it|for it|belonging to it|of its own)\b", r"its \1",
               "no door you enter before you have taken the key of it.", "no door you enter before you have taken its key."),
    Rewrite.of("prior to having entered", r"\b(before|prior to|until) having (?:first )?(?:been to|been in|visited|reached|entered|gone to|"
               r"called at|collected|picked up|stepped into|obtained|grabbed)(?= (?:the|a|an|room|goal|key|its|each|every)\b)", r"\1 visiting",
               "do not step into a red door prior to having entered the key of the same number",
               "do not step into a red door prior to visiting the key of the same number"),
    Rewrite.of("having been to", r"\bhaving (?:been to|been in|visited|reached|entered|gone to|called at)(?= (?:the|a|an|room|goal|key)\b)",
               "after visiting", "subsequently, having been to the gym, proceed to the living room",
               "subsequently, after visiting the gym, proceed to the living room"),
    Rewrite.of("a three-second occupation of", r"\b(?:(?:spend|make|do|perform|have|carry out|complete) )?(?:a |an )?(?:continuous |uninterrupted |unbroken |sustained )?(\w+)[- ](?:seconds?|secs?|s) "
               r"(?:occupation|occupancy|presence|stay|dwell|wait|pause|sojourn) (?:of|in|inside|at|within) ",
               r"stay for \1 seconds in ", "a continuous three-second occupation of goal 2", "stay for three seconds in goal 2"),
    Rewrite.of("in whatever order the robot prefers",
               r"\bin (?:whatever|whichever|any) (order|sequence) (?:(?:the robots?|it|they|you) (?:prefers?|likes?|chooses?|wants?|wish(?:es)?|sees? fit)"
               r"|(?:is|seems|proves) (?:most )?(?:convenient|best|easiest|efficient))\b",
               r"in any \1", "are to be visited, in whatever order the robot prefers, in whatever order is convenient",
               "are to be visited, in any order, in any order"),
    Rewrite.of("if X is entered, the task is failed",
               r"\b(?:if|should) ((?:the )?[a-z0-9 ]+?) (?:is|be|ever be|is ever|get|gets) (?:entered|visited|touched)(?: at any (?:point|time|moment))?"
               r",\s*(?:the (?:task|mission|run)|it|you) (?:is|has|have) (?:failed|lost)\b", r"never enter \1",
               "if the kitchen is entered at any point, the task is failed; beyond that", "never enter the kitchen; beyond that"),
    Rewrite.of("in less of 2 seconds", r"\bin less (?:of|then) ", "in less than ", "reach one transmitter in less of 2 seconds",
               "reach one transmitter in less than 2 seconds"),
    Rewrite.of("subsequent to that", r"\bsubsequent(?:ly)? to (?:that|this|it)\b", "after that",
               "and, subsequent to that, to proceed to the dining room", "and, after that, to proceed to the dining room"),
    Rewrite.of("whatever route is chosen,", r"\b(?:whatever|whichever) (?:route|path|way|order|robots?) (?:is|are|gets?) (?:chosen|taken|picked|sent where)\b,?",
               "", "whatever route is chosen, it must include the cyan room", " it must include the cyan room"),
    Rewrite.of("(1 before 1, 2 before 2)", r"\s*\(\s*(\d+) before \1(?:\s*,\s*(\d+) before \2)*(?:\s*,?\s*(?:and )?(\d+) before \3)?\s*\)", "",
               "keys before their doors (1 before 1, 2 before 2, 3 before 3), no", "keys before their doors, no"),
    Rewrite.of("key 1 until key 7", r"\b(key|door|goal)s? ?(\d+)(?: before (?:door|key)s? ?\2)? (?:until|till) \1s? ?(\d+)(?: before (?:door|key)s? ?\3)?\b",
               r"\1s \2 to \3", "before the door of it (key 1 until key 7)", "before the door of it (keys 1 to 7)"),
    Rewrite.of("only once key i has been entered may door i be crossed",
               r"(^|[.;,]\s*)(?:and )?only (after|once) ([^,;.]+?) (?:may|can) ((?:the )?(?:door|gate) ?[a-z0-9]*) (?:be )?(?:crossed|entered|"
               r"passed(?: through)?|used|opened|gone through|traversed)\b", r"\1\4 may be entered only \2 \3",
               "and only once key i has been entered may door i be crossed", "door i may be entered only once key i has been entered"),
    Rewrite.of("a visit to A, a visit to B", r"(?<=[a-z0-9]),\s*(and |or )?(?:a|one|then a) (?:visit|trip|call|stop|journey) (?:to|at|in|into) (?=(?:the |a )?[a-z])",
               _visits_listed, "in this exact order, a visit to the gym, a visit to the kitchen, and a visit to the bedroom",
               "in this exact order, a visit to the gym, the kitchen, and the bedroom"),
    Rewrite.of("at no point may 4 s elapse without visiting",
               r"\b(?:at no (?:point|time|moment|juncture) (?:may|can|should|must)|never (?:let|letting|allowing)|without ever (?:letting|allowing)) "
               r"(?:more than )?(\w+) (seconds?|secs?|s) (?:to )?(?:elapse|pass|go by)\s+without (?:it |them |each |a rover |the rover |any rover )?"
               r"(?:visiting|reaching|entering|a (?:stop|visit|call) (?:at|to)|stopping at|going to|recharging at|charging at) ",
               r"no robot may go more than \1 \2 without visiting ",
               "at no point may four seconds elapse without it visiting c1 or c2",
               "no robot may go more than four seconds without visiting c1 or c2"),
    Rewrite.of("giving X a wide berth", r"\bgiv(e|es|ing|en) ((?:the |a )?[a-z ]+?) (?:a )?(?:wide|broad|good|clear) berth\b",
               lambda m: f"{'avoiding' if m.group(1) == 'ing' else 'avoid'} {m.group(2)}",
               "while giving the central living room a wide berth for the whole of its run",
               "while avoiding the central living room for the whole of its run"),
    Rewrite.of("watch the walls", r"\b(?:watch|mind)(?: out for)? ((?:the )?walls?)\b", r"avoid \1", "no door before its key. watch the walls",
               "no door before its key. avoid the walls"),
    Rewrite.of("should the robot wish to complete this task,",
               r"\b(?:should|if) (?:the robot|you|it|the robots|they) (?:wish(?:es)?|want(?:s)?|is|are|hopes?) to (?:complete|succeed(?: at| in)?|"
               r"finish|accomplish|fulfil|fulfill|pass)(?: (?:this|the|its|your|their) (?:task|mission|job|assignment))?\s*,?", "",
               "should the robot wish to complete this task, it must proceed", " it must proceed"),
    Rewrite.of("constitutes the task", r"\s*,?\s*\b(?:constitutes?|makes? up|forms?|amounts? to) (?:the|your|this|its) (?:whole )?(?:task|mission|job|assignment)\b",
               "", "followed by a visit to the dining room, constitutes the task.", "followed by a visit to the dining room."),
    Rewrite.of("but not enter", r"\bbut not (?=(?:enter|go|visit|touch|pass|cross|use)\b)", "but do not ",
               "stay there 3 seconds, but not enter door 2 before", "stay there 3 seconds, but do not enter door 2 before"),
    Rewrite.of("should the robot approach door 2, it must already have been in key 2",
               r"\b(?:should|if|when|whenever) (?:the robot|it|you) (?:approach|approaches|enter|enters|reach|reaches|pass through|passes through|"
               r"go through|goes through|use|uses|cross|crosses) ((?:the )?(?:door|gate) ?[a-z0-9]*),\s*(?:it|you|the robot) must (?:already )?"
               r"have (?:been (?:in|to|at|inside)|entered|visited|collected|picked up|reached) ((?:the )?[a-z]+ ?[a-z0-9]*)\b",
               r"\1 only after \2", "should the robot approach door 2, it must already have been in key 2; key 2",
               "door 2 only after key 2; key 2"),
    Rewrite.of("respect the pairing of keys with doors, such that",
               r"\b(?:respect|observe|honou?r|keep to|obey) the (?:pairing|matching|correspondence)(?: of [a-z]+ (?:with|and|to) [a-z]+)?,?\s*"
               r"(?:such that|so that|meaning that|i\.e\.|namely)?", "",
               "and respect the pairing of keys with doors, such that no red door is ever crossed",
               "and  no red door is ever crossed"),
    Rewrite.of("with X to follow thereafter",
               r",?\s*\bwith ((?:a |the )?(?:trip|visit|journey|call|stop) (?:to|at) )?((?:the |a )?[a-z0-9 ]+?)(\s*\([^()]*\))?\s+(?:to follow|following|coming next|to come next)"
               r"(?: (?:at some point|at some later point|later|afterwards|thereafter|after that|at a later time|in due course|next))*\b",
               lambda m: f", then {m.group(1) or ''}{m.group(2)}{m.group(3) or ''}",
               "stay put there for 5 s, with a trip to the master bedroom following at some point thereafter",
               "stay put there for 5 s, then a trip to the master bedroom"),
    Rewrite.of("it is the kitchen that must be visited first",
               r"\bit is ((?:the )?[a-z ]+?) that (must|should|is to|has to|needs to|ought to) be (visited|reached|entered|occupied)\b",
               r"\1 \2 be \3", "it is the kitchen that must be visited first, with", "the kitchen must be visited first, with"),
    Rewrite.of("upon entering", r"\bupon (?=(?:entering|reaching|arriving|visiting|getting|observing|collecting|picking|grabbing|fetching)\b)",
               "after ", "upon entering the exercise room, make for the living room", "after entering the exercise room, make for the living room"),
    Rewrite.of("having reached that,", r"\bhaving (?:reached|visited|entered|done|got to|gotten to|arrived at|been to) (?:that|this|it|there|that one)\b",
               "after that", "the large blue room; having reached that, continue to", "the large blue room; after that, continue to"),
    Rewrite.of("X before both", r"\b(?:before|ahead of|prior to) (?:both|all|all of them|both of them|the other two|the others|either)\b(?! of\b)",
               "first", "the living room before it, and the exercise room before both.", "the living room before it, and the exercise room first."),
    Rewrite.of("either the left or the right transmitter",
               r"\b(?:either )?the (left|right|top|bottom|upper|lower|leftmost|rightmost|first|second)(?: one)? or the "
               r"(left|right|top|bottom|upper|lower|leftmost|rightmost|first|second) ([a-z]+)\b", r"the \1 \3 or the \2 \3",
               "reach either the left or the right transmitter within 2 seconds",
               "reach the left transmitter or the right transmitter within 2 seconds"),
    Rewrite.of("the task is complete once", r"\b(?:the|your|this|the robot's|the robots') (?:task|mission|job|run|assignment|work) (?:is|will be|counts as) "
               r"(?:complete|completed|done|finished|accomplished|over|fulfilled|successful)(?: only)? (?:once|when|as soon as|after)\b",
               "make sure that", "the task is complete once you have entered the large blue room", "make sure that you have entered the large blue room"),
    Rewrite.of("once X, the task is complete", r"(^|[.;:]\s*)(?:once|when|as soon as|after) ([^.;:]+?),\s*(?:the|your|this) (?:task|mission|job|run) "
               r"(?:is|will be) (?:complete|completed|done|finished|accomplished|over|fulfilled)\s*(?=[.;]|$)", r"\1make sure that \2",
               "once every one of g1 through g4 has been entered by some robot, the task is complete.",
               "make sure that every one of g1 through g4 has been entered by some robot."),
    Rewrite.of("not until X may you Y", r"(^|[.;,]\s*)not (?:until|till|before) ([^,;.]+?) (may|can|should|will|shall) (you|the robot|it|we) ((?:(?!\s-+\s)[^,;.])+)",
               r"\1\4 \3 \5 only after \2", "not until you have entered key 2 may you pass through door 2; besides",
               "you may pass through door 2 only after you have entered key 2; besides"),
    Rewrite.of("it is ingredient 1 that robot a1 must collect",
               r"\b(it is|and) ((?:the )?[a-z]+ ?\d+) that ((?:(?:robot|rover|agent) )?[a-z]*\d+|the (?:first|second|third|fourth) (?:robot|rover|agent)) "
               r"(must|should|is to|has to|will|needs to|is going to) ([a-z]+(?: up)?)\b",
               lambda m: f"{'and ' if m.group(1) == 'and' else ''}{m.group(3)} {m.group(4)} {m.group(5)} {m.group(2)}",
               "it is ingredient 1 that robot a1 must collect and ingredient 4 that robot a2 must collect",
               "robot a1 must collect ingredient 1 and robot a2 must collect ingredient 4"),
    Rewrite.of("all be observed, each by some rover",
               r"\b(?:all )?((?:must |should |to |will )?(?:be|are|get|gets) (?:observed|visited|reached|covered|entered|collected|picked up))"
               r"\s*,\s*each by(?= (?:some|a|one|at least one) (?:robot|rover|agent)\b)", r"each \1 by", "o1 and o2 all be observed, each by some rover which then arrives",
               "o1 and o2 each be observed by some rover which then arrives"),
    Rewrite.of("do not let any of you", r"\b(?:do not|don't|never) (?:let|allow|permit) (?:any|a single|either|one) of (?:you|them|us)"
               r"(?: (robot|rover|agent)s)? (?:to )?", lambda m: f"no {m.group(1) or 'robot'} may ",
               "and never let any of you go more than 4 secs without", "and no robot may go more than 4 secs without"),
    Rewrite.of("do not let any rover", rf"\b(?:do not|don't|never) (?:let|allow|permit) (?:any|a single|a|one) {_ROBOT_NOUN} (?:to )?",
               r"no \1 may ", "and do not let any rover go more than 4 s without charging",
               "and no rover may go more than 4 s without charging"),
    Rewrite.of("which starts next to X,",
               r",\s*(?:which|who|that) (?:starts|begins|is starting|stands)(?: out)? (?:beside|near|next to|close to|by|between|at) "
               r"[^,;.]*?,\s*", " ", "the robot, which starts next to keys 1 and 2, should visit goal 1",
               "the robot should visit goal 1"),
    Rewrite.of("while honouring the doors:",
               r"\b(?:while |whilst |and )?(?:respect(?:ing)?|honou?r(?:ing)?|observ(?:e|ing)|obey(?:ing)?|abid(?:e|ing) by|"
               r"follow(?:ing)?)(?: throughout)? the (?:[a-z'-]+ ){0,3}?(?:rules?|locks?|pairings?|discipline|doors|"
               r"constraints?|conditions?)(?=\s*(?::|\(|\s-|,))", " ",
               "visit both goals while honouring the doors: keys 1 to 5 first", "visit both goals  : keys 1 to 5 first"),
    Rewrite.of("split the ingredients between you however.", r"\bsplit (?:up )?the (ingredients|goals|spots|keys) (?:between|among) (?:you|yourselves)"
               r"(?: (?:however|as you like|any way|as you wish|as you see fit))?\s*[.;]\s*", r"the \1: ",
               "split the ingredients between you however. each one gets picked up", "the ingredients: each one gets picked up"),
    Rewrite.of("split the 4 ingredients however you want,",
               r"\bsplit (?:up )?the (?:\d+ |two |three |four )?(ingredients|goals|spots|keys) (?:however|any way|as) (?:you|u) "
               r"(?:want|like|wish|prefer|see fit)\s*[.;,]\s*(?:just )?", r"the \1: ",
               "split the 4 ingredients however u want, just make sure each one gets grabbed", "the ingredients: make sure each one gets grabbed"),
    Rewrite.of("each of the 4 (of the kind said before)", r"\b(?:each|every one|all) of the (?:\d+|two|three|four|five|six|seven)\b"
               r"(?= (?:gets?|got|is|are|must|should|has|have|needs?|will|can|be)\b|\s*[,.;]|$)",
               _each_of_the_count, "split up the ingredients however, just make sure each of the 4 gets picked up",
               "split up the ingredients however, just make sure each of the 4 ingredients gets picked up"),
    Rewrite.of("split the work however you want",
               r"\b(?:split|share|divide)(?: up)? (?:it|them|the work|the ingredients|the tasks?|the jobs?|the load|the goals)(?: up)?"
               r"(?=(?: however| as| between| among)\b)(?: however (?:you|they) (?:want|like|see fit|please|wish)"
               r"| as (?:you|they) (?:see fit|like|wish|please))?(?: (?:between|among) (?:the |you )?(?:two |three |four )?"
               r"(?:robots|bots|agents|rovers|of you|of them))?", "",
               "split the ingredients however you want between the two robots, just", ", just"),
    Rewrite.of("no deadline imposed on the latter", r"\b((?:deadline|rush|hurry|time limit|limit|time constraint|time pressure)s?"
               r"(?: (?:is |being )?imposed)?) (?:on|for) the (?:latter|former)\b", r"\1",
               "with no particular deadline imposed on the latter.", "with no particular deadline imposed."),
    Rewrite.of("your arrival at the kitchen occurs within",
               r"\b(?:your |its |the robot's |the )?(?:arrival|entry) (?:at|in|into) ((?:the )?[a-z0-9 ]+?) (?:(?:must|should|has to|is to) )?"
               r"(?:occurs?|happens?|takes? place|is made|be made|comes?)(?= (?:within|by|before|no later than|in under|inside)\b)",
               r"arrive at \1", "ensure that your arrival at the kitchen occurs within ten seconds, and",
               "ensure that arrive at the kitchen within ten seconds, and"),
    Rewrite.of("and that a visit to X follows thereafter",
               r"\b(?:that )?(?:a|one|the) (?:visit|trip|stop|call) (?:to|at|in) ((?:the |a )?[a-z0-9 ]+?) "
               r"(?:(?:follows|comes next|comes afterwards|comes after that|is next)(?: thereafter| afterwards| after that| later| next)?"
               r"|afterwards|thereafter)(?=\s*[,;.)]|$)", r"then visit \1",
               "your arrival at the kitchen occurs within ten seconds, and that a visit to the dining room follows thereafter.",
               "your arrival at the kitchen occurs within ten seconds, and then visit the dining room."),
    Rewrite.of("until the horizon", r"\b(?:until|till|up to|to) the (?:time )?horizon\b", "until the end",
               "each be continuously occupied by some single robot until the horizon.",
               "each be continuously occupied by some single robot until the end."),
    Rewrite.of("until finish", r"\buntil (?:the )?finish\b", "until the end", "it stays there until finish",
               "it stays there until the end"),
    Rewrite.of("when this is finish", r"\b(is|are|be) finish\b", r"\1 finished", "when this is finish, go",
               "when this is finished, go"),
    Rewrite.of("it means", r",\s*(?:it|that|this) means?\b", ", namely", "not the bedrooms, it means kitchen, living room",
               "not the bedrooms, namely kitchen, living room"),
    Rewrite.of("note that", r"\b(?:please )?note,? (?:however,? |though,? |also,? )?that\b", "",
               "stay there; note, however, that key 2 comes first", "stay there;  key 2 comes first"),
    Rewrite.of("a full 5 seconds", r"\ba full (?=\w+ (?:seconds?|secs?|s)\b)", "", "for a full five seconds",
               "for five seconds"),
    Rewrite.of("whenever, at the end", r"\s+whenever(?=\s*(?:[.;!?]|$))", "", "then the dining room whenever.",
               "then the dining room."),
    Rewrite.of("respect the rule that",
               r"\b(?:in doing so,? )?(?:while )?(?:respect|respecting|observe|observing|obey|obeying|follow|following|honou?r|"
               r"honou?ring|abide by|abiding by|(?:and )?subject(?: also)? to) the (?:standing )?(?:rule|constraint|condition|"
               r"requirement|restriction)s? that\b", " , ",
               "make your way to goal 1; in doing so, respect the rule that door 1 stays shut",
               "make your way to goal 1;  ,  door 1 stays shut"),
    Rewrite.of("subject also to never", r"\bsubject(?: also)? to (?=(?:never|not|no|avoiding)\b)", "",
               "and subject also to never touching a wall", "and never touching a wall"),
    Rewrite.of("without once", r"\bwithout (?:once|even once|ever once)\b", "without ever",
               "without once brushing a wall", "without ever brushing a wall"),
    Rewrite.of("for all seven key-door pairs",
               r",?\s*\bfor (?:all|each of the|every one of the|both)(?: \w+)? (?:key ?-? ?door|key and door|key/door) pairs?\b", "",
               "each key before its door, for all seven key-door pairs, and", "each key before its door, and"),
    Rewrite.of("conclude your tour in",
               r"\b(?:conclude|end|finish|complete|wrap up) (?:your|the|its|this) (?:tour|route|trip|journey|run|itinerary|round|visits|task)"
               r" (?:in|at|with a visit to|with) ", "finally go to ",
               "the gym, and conclude your tour in the green room", "the gym, and finally go to the green room"),
    Rewrite.of("culminate with a visit to", r"\b(?:culminate|culminating|conclude|concluding|end|ending|finish|finishing) "
               r"(?:with|in) (?:a |your |the )?(?:visit|stop|call|trip) (?:to|at|in)\b", "finally go to",
               "a stop at the kitchen and culminate with a visit to the pink bedroom",
               "a stop at the kitchen and finally go to the pink bedroom"),
    Rewrite.of("conclude by heading", r"\b(?:conclude|concluding|finish|finishing|end|ending|wrap up|wrapping up|close|closing)"
               r"(?: (?:up|off))?(?: (?:your|the|its|this) (?:tour|route|trip|journey|run|itinerary|round|visits|task))? by (?=[a-z]+ing\b)", "finally ",
               "and then conclude by heading to the bedroom", "and then finally heading to the bedroom"),
    Rewrite.of("each one must be observed",
               r"(?<=[a-z0-9] )each one (must|should|has to|needs to|shall) be (?=(?:observed|visited|reached|collected|entered|gathered)\b)",
               r"\1 each be ", "the observation spot 2 and spot 3 each one must be observed", "the observation spot 2 and spot 3 must each be observed"),
    Rewrite.of("bring the sequence to a close by",
               r"\b(?:bring|draw) (?:your|the|its|this) (?:tour|route|trip|journey|run|itinerary|round|sequence|visits)"
               r" to (?:a|an|its) (?:close|end|conclusion) (?:by|with)\b", "finally",
               "room 5, and bring the sequence to a close by entering room 3", "room 5, and finally entering room 3"),
    Rewrite.of("bring the sequence to a close at X",
               r"\b(?:bring|draw) (?:your|the|its|this) (?:tour|route|trip|journey|run|itinerary|round|sequence|visits)"
               r" to (?:a|an|its) (?:close|end|conclusion) (?:at|in)\b", "finally go to",
               "and bring the sequence to a close at the green room.", "and finally go to the green room."),
    Rewrite.of("once both have been visited",
               r"\bonce (?:both|all|all three|these|they|those|both of them|all of them) (?:have|has) been (?:visited|reached|entered)"
               r"(?: in (?:this|that|the given|the stated) order)?,? (?:the robot |you |it )?(?:should|must|will|can)?\s*",
               "then ", "once both have been visited in this order, the robot should move on to the green room",
               "then move on to the green room"),
    Rewrite.of("for as long as X has not been reached",
               r"\b(?:for )?(?:as long as|so long as|while) (.+?) (?:has|have) not (?:yet )?been (?:reached|visited|entered)\b",
               r"until \1 has been visited", "keep out of the gym for as long as the kitchen has not yet been reached",
               "keep out of the gym until the kitchen has been visited"),
    Rewrite.of("until such time as", r"\buntil such (?:a )?time as\b", "until", "until such time as the gym has been entered",
               "until the gym has been entered"),
    Rewrite.of("within 10 s of starting", r"\b(seconds?|secs?|s) of (?:starting|the start|setting off|departure|departing)\b",
               r"\1", "enter the kitchen within ten seconds of starting", "enter the kitchen within ten seconds"),
    Rewrite.of("inside first 10 s", r"\b(?:inside|in|within|during) (?:the )?first (\w+) (seconds?|secs?|s)\b", r"within \1 \2",
               "reach the kitchen inside first 10 s", "reach the kitchen within 10 s"),
    Rewrite.of("so that it arrives within", r",? so (?:that )?it (?:arrives|gets there|reaches it|is there) (?=(?:within|by|in) \w+ (?:seconds?|secs?|s)\b)",
               " ", "go to the restroom so that it arrives within 20 seconds", "go to the restroom within 20 seconds"),
    Rewrite.of("(either one)", r"\s*\(\s*(?:either|any|whichever) one\s*\)", "", "get to a transmitter (either one) within 2 s",
               "get to a transmitter within 2 s"),
    Rewrite.of("a1 ... a4", r"(?<=\d)\s*,?\s*\.\.\.\s*,?\s*(?=[a-z]+ ?\d)", ", and so on up to ",
               "robot 1 to goal 1 ... robot 4 to goal 4", "robot 1 to goal 1, and so on up to robot 4 to goal 4"),
    Rewrite.of("which ever", r"\bwhich ever\b", "whichever", "a robot, which ever one", "a robot, whichever one"),
    Rewrite.of("prior to that visit", r"\b(?:prior to|before) (?:that|this|the said|the) (?:visit|stop|call|event)\b",
               "before that", "never enter the gym prior to that visit", "never enter the gym before that"),
    Rewrite.of("before doing so", r"\b(?:prior to|before) (?:doing|having done) (?:so|that|this|it)\b", "before that",
               "without setting foot in door 2 before doing so", "without setting foot in door 2 before that"),
    Rewrite.of("inside of", r"\b(inside|outside) of\b", r"\1", "wait inside of room 2", "wait inside room 2"),
    Rewrite.of("without leaving", r",?\s*\bwithout (?:ever )?(?:leaving|departing|exiting|stepping out|going out|coming out)"
               r"(?: (?:of |from )?(?:it|there|the room))?\b", " ",
               "linger there without leaving for five seconds", "linger there  for five seconds"),
    Rewrite.of("rm5", r"\brm ?(\d)", r"room \1", "avoid rm5 till rm6", "avoid room 5 till room 6"),
    Rewrite.of("key1<door1", r"\b([a-z]+ ?(?:\d+|[ijkn]\b))\s*<\s*(?=[a-z]+ ?(?:\d|[ijkn]\b))", r"\1 before ", "key1<door1, key2<door2",
               "key1 before door1, key2 before door2"),
    Rewrite.of("either will suffice", r",?\s*\b(?:either|any|whichever)(?: one)?(?: of them)? (?:will|would|shall) (?:do|suffice)\b",
               "", "room 1 or room 8, either will suffice, then room 4", "room 1 or room 8, then room 4"),
    Rewrite.of("upon completing it", r"\b(?:up)?on (?:completing|finishing|concluding) (?:it|that|this|that visit|this visit|"
               r"(?:its|the|their) (?:pickup|pick-up|collection|visit|task|observation)s?)\b",
               "after that", "and upon completing it, go to the bedroom", "and after that, go to the bedroom"),
    Rewrite.of("which serves as", r"\b(which|that) serves as\b", r"\1 is", "the cyan room, which serves as the kitchen",
               "the cyan room, which is the kitchen"),
    Rewrite.of("lining the upper wall", r"\b(?:lining|flanking|bordering|running along|arranged along|set along|placed along|strung along) (?=the\b)",
               "along ", "the four goal zones lining the upper wall", "the four goal zones along the upper wall"),
    Rewrite.of("at the heart of the house", r"\b(?:at|in) the (?:very )?(?:heart|core) of the (?:house|home|map|building|floor plan|layout)\b",
               "in the centre", "the living room at the heart of the house", "the living room in the centre"),
    Rewrite.of("the blue room more small", r"\bthe ((?:[a-z]+ )?(?:room|one|area)) more (small|big|large|little)\b",
               lambda m: f"the {_COMPARATIVE[m.group(2)]} {m.group(1)}", "first the blue room more small, then the blue room more big",
               "first the smaller blue room, then the bigger blue room"),
    Rewrite.of("and for finish", r"\b(?:and )?(?:(?:for|at|in) (?:the )?finish(?:ing)?\b(?! line)|in the final(?= to\b))", "finally",
               "and for finish to the green room", "finally to the green room"),
    Rewrite.of("bed/bath rooms", r"\bbed ?(?:/|or|and|&) ?bath ?rooms\b", "bedrooms and bathrooms",
               "(bed/bath rooms not required)", "(bedrooms and bathrooms not required)"),
    Rewrite.of("tucked away in", r"\btucked (?:away )?(?=(?:in|along|into|at|on)\b)", "",
               "the kitchen, tucked away in the lower-left corner", "the kitchen, in the lower-left corner"),
    Rewrite.of("sometime after", r"\b(?:some ?time|at some point) after(?:wards?)?(?=\s*(?:[.;!?]|$))", "later",
               "dining room sometime after.", "dining room later."),
    Rewrite.of("one member of the team", r"\b(?:at least )?(?:one|a|some|any) (?:member|members|unit|individual) of the (?:robot |rover )?"
               r"(?:team|fleet|group|squad|crew|swarm)\b", "some robot", "attained by at least one member of the robot team",
               "attained by some robot"),
    Rewrite.of("one of you two", r"\b(?:one|either|any) of you(?: two| three| both| all)?\b", "some robot",
               "picked up by one of you two", "picked up by some robot"),
    Rewrite.of("leave no goal unreached",
               rf"\b(?:leave|let) no (\w+(?: (?!remains?\b|stays?\b)\w+)?) (?:be )?(?:left )?(?:{_UNDONE}|out)\b", r"visit every \1",
               "leave no goal unreached", "visit every goal"),
    Rewrite.of("no goal left unvisited",
               r"\b(?:(?:it is required|make sure|ensure|see to it|so) that |let )?no (\w+(?: (?!(?:be|may|must|should|can|shall|is|will|"
               r"remains?|stays?|left|are|goes|go|gets)\b)\w+)?) (?:(?:may|must|should|can|shall|is to|will) )?(?:be |remains? |stays? |is |are |goes |go |gets )?(?:left )?"
               rf"(?:{_UNDONE})(?: (?:after|beyond|past) the (\w+)[ -]second mark| (?:once|after|when) (\w+) seconds? (?:have|has) (?:passed|elapsed))?\b",
               lambda m: f"every {m.group(1)} must be visited" + next((f" within {n} seconds" for n in m.groups()[1:] if n), ""),
               "it is required that no goal be left unvisited; no key remains uncollected once five seconds have passed",
               "every goal must be visited; every key must be visited within five seconds"),
    Rewrite.of("must accomplish the following:",
               r"\b(?:(?:must|should|will|shall|is to|are to|has to|have to) )?(?:accomplish|achieve|do|complete|carry out|perform)"
               r" the following(?: tasks?| things?)?\s*:", "", "your fleet must accomplish the following: every spot",
               "your fleet  every spot"),
    Rewrite.of("by whoever", r"\bby whoever(?: (?:does it|is free|is available|can|wants|likes|is closest))?\b", "by some robot",
               "get spots 2 and 3 checked by whoever", "get spots 2 and 3 checked by some robot"),
    Rewrite.of("the restroom that is coloured red", r"\b(that|which) (is|are) (?:coloured|colored|painted|tinted|shaded)(?: in)? (?=[a-z])",
               r"\1 \2 ", "enter the restroom that is coloured red (not the yellow one)",
               "enter the restroom that is red (not the yellow one)"),
    Rewrite.of("for 5 s, staying inside the whole time",
               r",\s*(?:staying|remaining|keeping|being) (?:inside|in there|there|within|put)(?: it)?"
               r" (?:the whole time|throughout|all the while|the entire time|all along|without a break)(?=\s*[,;.]|$)",
               _timed_stay_restated, "wait in the red restroom for 5 s, staying inside the whole time, and afterwards",
               "wait in the red restroom for 5 s, and afterwards"),
    Rewrite.of("the one coloured pink", r",\s*the one (?:coloured|colored|painted|that is|which is|in) ([a-z]+)\b", r", the \1 one",
               "the bedroom, the one coloured pink, and", "the bedroom, the pink one, and"),
    Rewrite.of("proceed from A to B", r"\b(proceed|go|move|travel|head|journey|walk|drive|pass)(s|es)? from ((?:the |a )?[a-z ]+?) "
               r"(?:to|into|on to|onto) ", r"\1\2 to \3, then to ",
               "proceed from the gym to the living room", "proceed to the gym, then to the living room"),
    Rewrite.of("all rooms, but X you need not visit",
               r"\b((?:all|every|each)(?: of)?(?: the)? (?:rooms?|places?|areas?|regions?|locations?|spots?)),? (?:but|only) ((?!not\b)(?:the |a )?[a-z ]+?),? "
               r"(?:(?:you|they|it|these|those) )?(?:do |does )?(?:not|no|don't|doesn't) (?:need|have)(?: to)? (?:visit|go|enter|be visited|do)\b[^,;.:]*",
               r"\1 except \2", "visit all the rooms, only the bedrooms you don't need to visit.", "visit all the rooms except the bedrooms."),
    Rewrite.of("twofold: first, A; second, B", r"\b(?:is|are) (?:two|three) ?-?fold\s*:\s*(?:first(?:ly)?\s*,\s*([^;]*);\s*second(?:ly)?\s*,)?",
               lambda match: f": {match.group(1)}; also," if match.group(1) is not None else ":",
               "your task is twofold: first, visit the gym; second, avoid the kitchen", "your task : visit the gym; also, avoid the kitchen"),
    Rewrite.of("two conditions: first, A; second, B",
               r"\b((?:conditions|requirements|rules|provisos|constraints|parts|things|tasks|points)(?: [a-z]+){0,3}\s*:)"
               r"\s*first(?:ly)?\s*,\s*([^;]*);\s*(?:and )?second(?:ly)?\s*,\s*(?:([^;]*);\s*(?:and )?third(?:ly)?\s*,\s*)?",
               lambda match: f"{match.group(1)} " + "; also, ".join(g for g in match.groups()[1:] if g) + "; also, ",
               "two conditions apply: first, visit the gym; second, avoid the kitchen",
               "two conditions apply: visit the gym; also, avoid the kitchen"),
    Rewrite.of("two goals: first, A; second, B", r"(\b(?:two|three) (?:goals|requirements|conditions|rules|tasks|objectives|parts|things|aims)\b[^:;.]*:\s*)"
               r"first,\s*([^;]+);\s*(?:and )?second,\s*",
               lambda m: m.group(0) if re.search(r"\b(?:sequence|order|succession|sequential)", m.group(1)) else f"{m.group(1)}{m.group(2)}; ",
               "two goals for the team: first, o2 and o3 each get observed; second, every rover recharges",
               "two goals for the team: o2 and o3 each get observed; every rover recharges"),
    Rewrite.of("; second,", r"(^|[;.]\s*)(second|third|fourth|fifth)(?=\s*,\s|\s+and then\b)", r"\1\2ly",
               "first, get to the kitchen; second, go to the dining room", "first, get to the kitchen; secondly, go to the dining room"),
    Rewrite.of("until this the", r"\b(until|till) (?:this|that)(?=\s*(?:[,;.]|(?:the|you|it|no|never)\b))", r"\1 then",
               "first the exercise room, and until this the living room is off limits", "first the exercise room, and until then the living room is off limits"),
    Rewrite.of("of all the rooms,", r"(^|[.;]\s*)of all (?:the )?(?:rooms|places|regions|areas|spaces),\s*", r"\1",
               "of all the rooms, the one closest to red is the pink bedroom", "the one closest to red is the pink bedroom"),
    Rewrite.of("between you", r",?\s*\b(?:between|among|amongst) (?:you|yourselves|the (?:two|three|four) of you|you (?:two|three|four))\b",
               "", "grab all four ingredients within 5 seconds between you, and", "grab all four ingredients within 5 seconds, and"),
    Rewrite.of("whichever robot performed a given pickup",
               r"\b(whoever|whichever (?:robot|rover|agent)) (?:performed|made|did|carried out) (?:a|the|that|each|any) "
               r"(?:given |particular )?(?:pickup|pick up|pick-up|collection)\b", r"\1 collected it",
               "with whichever robot performed a given pickup then returning", "with whichever robot collected it then returning"),
    Rewrite.of("your route should consist of two stops",
               r"\b(?:your |the |this |its )?(?:route|tour|task|objective|mission|plan|itinerary|trip|job|assignment|journey)"
               r"(?: should| must| will| is to| shall)? (?:consists?|comprises?|be made up|is made up|is composed|be composed|involves?|entails?) (?:of )?"
               r"(?=(?:two|three|four|five|\d) (?:sequential |consecutive |successive |ordered |separate |distinct )?(?:stops|visits|destinations|legs|calls)\b)",
               "make ", "your route should consist of two stops, taken in order:", "make two stops, taken in order:"),
    Rewrite.of("two stops, taken in order",
               r",\s*(?:taken|made|visited|done|performed) (in (?:this |that |the given |the following )?(?:order|sequence))\b", r", \1",
               "make two stops, taken in order: (1) the kitchen", "make two stops, in order: (1) the kitchen"),
    Rewrite.of("two sequential visits",
               r"\b((?:two|three|four|five|\d) )(?:sequential|consecutive|successive|ordered) (stops|visits|destinations|legs|calls)\b",
               r"\1\2 in order", "make two sequential visits, the kitchen followed by", "make two visits in order, the kitchen followed by"),
    Rewrite.of("in order: (a) ... (b) ...", r"\bin (?:this |that |the following )?order\s*:\s*\((?:a|1|i)\)([^.]*)",
               lambda m: re.sub(r"[;,]?\s*(?:(?:and )?then,? )?\((?:[b-h]|[2-9]|ii|iii|iv|v|vi)\)\s*", "; then ", m.group(1)),
               "the following, in order: (a) the kitchen; (b) the bedroom.", "the following,  the kitchen; then the bedroom."),
    Rewrite.of("neither bedroom nor either restroom is required",
               r"(?:(?<=[;,.:(])|^)\s*(?:but |and |while )?neither [^;,.()]+? nor [^;,.()]+? (?:is|are) "
               r"(?:required|needed|necessary|mandatory|obligatory|compulsory|called for)(?=\s*[;,.)]|$)", "",
               "must each be entered at least once; neither bedroom nor either restroom is required.",
               "must each be entered at least once;."),
    Rewrite.of("which you should reach after",
               r",\s*which (?:you|it|the robot) (should|must|are to|is to|need to|needs to|have to|has to|ought to|will) "
               r"(?:reach|visit|enter|get to|arrive at) (?=(?:only )?(?:after|once)\b)", r", which \1 be visited ",
               "your destination is the bedroom, which you should reach after having stopped at the kitchen",
               "your destination is the bedroom, which should be visited after having stopped at the kitchen"),
    Rewrite.of("which you need not enter",
               r",\s*which (?:you|it|the robot|they) (?:need not|do not need to|don't need to|needn't|do not have to|don't have to) "
               r"(?:enter|visit|go into|go to)\b", ", which need not be entered",
               "except the bedrooms and the restrooms, which you need not enter.",
               "except the bedrooms and the restrooms, which need not be entered."),
    Rewrite.of("(a) ... (b) ...", r"\(([b-h])\)\s*|\(a\)\s*(?=.*\(b\))|(?<=[:;] )[a-h]\)\s+(?=.*\bb\) )|(?<=; )[b-h]\)\s+", "",
               "three rules: (a) visit the gym; (b) avoid the kitchen", "three rules: visit the gym; avoid the kitchen"),
    Rewrite.of("first, A; second, B",
               r"(?<=[;.])\s*(?:and )?(?:second|third|fourth|fifth)(?:ly)?\s*,\s*(?:and )?",
               " then ", "first, visit the gym; second, the kitchen; and third, the bedroom",
               "first, visit the gym; then the kitchen; then the bedroom"),
    Rewrite.of("rather than the green one", r"\s*,?\s*\b(?:rather than|instead of|as opposed to|(?:as )?distinct from|as against|in contrast to|"
               r"(?:and )?not to be confused with) (?:the |a |an )?[a-z0-9 ]+?(?=\s*(?:[,;.)]|$))",
               "", "the bedroom, the one coloured pink rather than the green master bedroom, and",
               "the bedroom, the one coloured pink, and"),
    Rewrite.of("the master bedroom is not the one meant",
               r"(?:(?<=[;,(.:])|^)\s*(?:(?:please )?(?:note|mind|remember|bear in mind) that |(?:and |but )?)?(?:the |a )?[a-z0-9 ]+? "
               r"(?:is|are|is certainly|is definitely) not (?:the one |the ones |the room |the place |what is |what's )?"
               r"(?:meant|intended|referred to|in question|being referred to|i mean|we mean|i am referring to|i'm referring to)"
               r"(?= ?[;,).]|$)",
               "", "head over to the bedroom; note that the master bedroom is not the one meant.",
               "head over to the bedroom;."),
    Rewrite.of("the one whose hue comes nearest to red without being red",
               rf"\b(?![^,;.]*?\b(?:is|are|was) (?:the|a)\b)(?:the )?(?:one|room|place|region) (?:whose|with the|having the) (?:hue|colou?r|shade|tint) "
               rf"(?:comes |is |lies |sits )?(?:nearest|closest) "
               rf"to ({_COLOUR_WORDS})(?P<not>,? (?:without (?:actually |quite |in fact )?being|but (?:is )?not(?: actually| quite)?) \1)?\b",
               lambda m: f"the room closest to {m.group(1)}" + (f" but not {m.group(1)}" if m.group("not") else ""),
               "seek out the one whose hue comes nearest to red without actually being red, that is",
               "seek out the room closest to red but not red, that is"),
    Rewrite.of("almost red but not quite",
               rf"\b(?:almost|nearly|not quite|just short of) ({_COLOUR_WORDS})\b(?: but not(?: quite| really| exactly)?(?: \1)?)?",
               r"closest to \1 but not \1", "the room that is almost red but not quite", "the room that is closest to red but not red"),
    Rewrite.of("the not-quite-red bedroom", r"\bthe not[- ]quite[- ]([a-z]+) ([a-z]+)\b", r"the \2 closest to \1 but not \1",
               "hold 3 s in the not-quite-red bedroom", "hold 3 s in the bedroom closest to red but not red"),
    Rewrite.of("door 2 must not be entered before you do", r"\bbefore you do(?: so| that| it)?\b", _before_you_do,
               "collect key 2 (door 2 must not be entered before you do)", "collect key 2 (door 2 must not be entered before you collect key 2)"),
    Rewrite.of("until you have.", r"\b(until|untill|till|til|before|unless) (you|it|the robot|they) (have|has|did|do)(?=\s*(?:[,;.!?)]|$))",
               r"\1 \2 \3 done so", "do not enter door 2 until you have.", "do not enter door 2 until you have done so."),
    Rewrite.of("the team's goal is to",
               r"\b(?:the )?(?:team(?:'s| s)|your|our|the robots(?:'|'s)?|the overall|the main|the) (?:goal|aim|objective|task|mission) (?:here )?(?:is|will be) (?:to )?"
               r"(?=(?:gather|collect|visit|reach|observe|fetch|cover|get|bring|have|make)\b)", "",
               "the team's goal is to gather ingredients 1, 2, 3 and 4", "gather ingredients 1, 2, 3 and 4"),
    Rewrite.of("your team", r"\s*\b(?:by )?(?:your|the|our) (?:team|fleet|crew|squad)(?: possessiveof| 's|'s)?\b(?! of)",
               "", "your team should finish with every goal filled; covered by the team", " should finish with every goal filled; covered"),
    Rewrite.of("some member of the team",
               r"\b(?:some|any|a|one|whichever|every) (?:(?:member|one) of (?:the|your) (?:team|fleet|crew|group)|team member|teammate)s?\b",
               "some robot", "emptied by some member of the team", "emptied by some robot"),
    Rewrite.of("at no time should a rover",
               r"\b(?:at no (?:time|point|moment)|never|under no circumstances) (?:should|may|must|can|shall|does|will|is) "
               r"(?:a|any) (robot|rover|agent|drone)\b", r"no \1 should ever", "at no time should a rover go",
               "no rover should ever go"),
    Rewrite.of("no less often than every", r"\b(?:no|not) less (?:often|frequently) than (?=(?:once )?every\b)", "at least ",
               "visit a charger no less often than every 4 seconds", "visit a charger at least every 4 seconds"),
    Rewrite.of("not more than 2 s later", r"\bnot (more|longer) than (?=\w+ ?(?:seconds?|secs?|s) later\b)", r"no \1 than ",
               "arrive at a transmitter not more than 2 seconds later", "arrive at a transmitter no more than 2 seconds later"),
    Rewrite.of("2 seconds later max", r"\b(?:like |about |around )?(\w+) ?(seconds?|secs?|s) later,? (?:max|maximum|at most|tops|at the latest)\b",
               r"within \1 \2", "gets to a transmitter like 2 seconds later max", "gets to a transmitter within 2 seconds"),
    Rewrite.of("not later as 4 seconds", r"\bnot later as\b", "not later than", "every rover must go to charge not later as 4 seconds", "every rover must go to charge not later than 4 seconds"),
    Rewrite.of("not later of n s", r"\b(?:not|no) (?:later|more late|after) (?:of|than)?\s*(?=\w+ ?(?:seconds?|secs?|s)\b)", "within ",
               "be in the restroom not later of 20 seconds", "be in the restroom within 20 seconds"),
    Rewrite.of("following that stay",
               r"\b(?:(?:following|after|upon|on|once) (?:(?:completing|finishing|concluding|having completed|having finished) )?"
               r"|having (?:completed|finished|concluded) )(?:that|this|the|its|your) (?:stay|visit|wait|pause|stop|dwell)\b",
               "after that", "visited at some point following that stay; upon completing that visit, go",
               "visited at some point after that; after that, go"),
    Rewrite.of("the other, smaller blue room", r"\b(the|an?) other\s*,\s*(?=(?:smaller|larger|bigger|tinier|tiny|little|big|huge)\b)",
               r"\1 other ", "and before that, the other, smaller blue room", "and before that, the other smaller blue room"),
    Rewrite.of("the smaller, pink bedroom", r"\b(smaller|smallest|larger|largest|bigger|biggest|tiny|little|big|huge)\s*,\s*"
               r"(?!(?:and|or|then|but|after|before|followed)\b)(?=[a-z])", r"\1 ",
               "the smaller, pink-hued bedroom", "the smaller pink-hued bedroom"),
    Rewrite.of("in this order shall the rooms be visited:", r"\bin (?:this|the following) (?:precise |exact |strict )?order (?:shall|should|must|will|are to) "
               r"(?:the )?(?:rooms|places|regions) be visited\s*:", "in this order:",
               "in this precise order shall the rooms be visited: first, the gym", "in this order: first, the gym"),
    Rewrite.of(". ordered.", r"\s*[.;]\s*(?:ordered|in order|sequentially|in (?:that|this) order|in sequence)\s*(?=[.;!?]|$)",
               ", in this order", "exercise room, living room, master bed. ordered.", "exercise room, living room, master bed, in this order."),
    Rewrite.of("becomes your next destination",
               r"\b(?:becomes|is|will be|should be|must be) your (?:next|subsequent|following) (?:destination|stop|port of call|target|objective|goal)\b",
               "is visited next", "the living room becomes your next destination", "the living room is visited next"),
    Rewrite.of("must ultimately be visited",
               r"\b(must|should|shall|has to|have to|needs? to|are to|is to|are|is|be) ultimately (be|reached|visited|entered)\b", r"\1 eventually \2",
               "none of the doors may be entered earlier than its key, and all four goals must ultimately be visited",
               "none of the doors may be entered earlier than its key, and all four goals must eventually be visited"),
    Rewrite.of("X is where you are ultimately headed",
               r"(^|[.;:]\s*)((?:the |your )?[a-z0-9 ]+?) is where (?:you|the robot) (?:are|is|should be|must be|will be) "
               r"(?:(ultimately|finally|eventually|in the end) )?(?:headed|heading|going|bound)\b",
               lambda m: f"{m.group(1)}{'finally ' if m.group(3) else ''}go to {m.group(2)}",
               "the master bedroom is where you are ultimately headed, but", "finally go to the master bedroom, but"),
    Rewrite.of("time n the latest", r"\b(time \d+) the latest\b", r"\1 at the latest",
               "by time 20 the latest", "by time 20 at the latest"),
    Rewrite.of("by second n", r"\bby second (?=\d|[a-z]+ty\b|ten\b)", "by time ", "by second 20", "by time 20"),
    Rewrite.of("in the house", r"\b(?:in|of|around) the (?:house|home|building|apartment|flat|place|maze|map|grid|arena|workspace)\b", "",
               "every room in the house", "every room "),
    Rewrite.of("oh", r"(^|[.;,?!]\s*)oh,?\s+", r"\1", "oh, and avoid the gym", "and avoid the gym"),
    Rewrite.of("the catch is", r"\b(?:the )?catch is(?: that)?\b", "",
               "the catch is that you avoid the gym", " you avoid the gym"),
    Rewrite.of("and that it",
               r"\b(and|but|or),? that (?=(?:it|they|the robots?|some robot|robot \d+|each|every|no|none|"
               r"whichever|whoever|any|all|both)\b)", r"\1 ",
               "make sure that it visits a, and that it avoids b", "make sure that it visits a, and it avoids b"),
    Rewrite.of("before ever entering",
               r"\b(visit|go to|reach|enter) ([a-z ]+?) before (?:ever|even) (?:entering|going into|visiting|reaching|"
               r"going to) ([a-z ]+?)(?=\s*(?:[,;.]|$))", r"do not enter \3 until you \1 \2",
               "visit the gym before ever entering the kitchen", "do not enter the kitchen until you visit the gym"),
    Rewrite.of("before setting foot in X, first",
               r"(^|[.;]\s*)before (?:ever |even )?(?:setting foot in|stepping into|going into|you (?:ever |even )?"
               r"(?:set foot in|step into|go into)) ([a-z0-9 ]+?),\s*(?:first,?\s*)?", r"\1do not enter \2 until you ",
               "before setting foot in the kitchen, first visit the gym", "do not enter the kitchen until you visit the gym"),
    Rewrite.of("before you ever set foot in",
               r"(?<=[a-z0-9)]) before (?:you )?(?:ever|even) (?:enter(?:ing)?|set(?:ting)? foot (?:in|into|inside)|"
               r"step(?:ping)? (?:in|into|inside)|go(?:ing)? (?:in|into|inside)|pass(?:ing)? through) "
               r"([a-z0-9 ]+?)(?=\s*(?:[,;.]|$))", r", not entering \1 until then",
               "lead you to the gym before you ever set foot in the kitchen, then the kitchen",
               "lead you to the gym, not entering the kitchen until then, then the kitchen"),
    Rewrite.of("forbidden until",
               r"\b(?:stays?|remains?|is|are|be) (?:off[- ]limits|forbidden|out of bounds) (?=until\b)",
               "is off limits ", "the gym stays forbidden until later", "the gym is off limits until later"),
    Rewrite.of("only after ... may you",
               r"(^|[.;,]\s*)only (after|once) (?!\w+ing\b|you\b|having\b|it\b|we\b|the robot (?:has|is|was)\b)"
               r"([^,;.]+?) (may|can|should|must|will|do|shall) (you|the robot|it|we) ((?:(?!\s-+\s)[^,;.])+)",
               r"\1\5 \4 \6 only \2 \3",
               "only after the gym may you enter the kitchen", "you may enter the kitchen only after the gym"),
    Rewrite.of("up to that point", r"\b(?:up (?:to|until|till) (?:that|this) (?:point|moment|time|visit)|up (?:to|till) then)\b", "until then",
               "with door 2 avoided up to that point", "with door 2 avoided until then"),
    Rewrite.of("until then,", r"(^|[.;:]\s*|\band\s+|\bbut\s+)until then,\s*([^.;]+?)(?=\s*(?:[.;]|$))", r"\1\2 until then",
               "visit the gym; until then, the kitchen is forbidden",
               "visit the gym; the kitchen is forbidden until then"),
    Rewrite.of("at some later point", r"\bat (?:some|a|any) (?:later|subsequent|future) (?:point|time|stage|moment)(?: in time)?\b", "later",
               "at some later point visit the gym", "later visit the gym"),
    Rewrite.of("and after you go visiting X.", r"\band after (?=(?:you|it|the robot) (?:go |then )?(?:visit|visiting|go to|enter|reach|head to)"
               r"[^,;.:]*(?:[.;]|$))", "and afterwards ",
               "in ten seconds you must be arrived to the kitchen, and after you go visiting the dining room.",
               "in ten seconds you must be arrived to the kitchen, and afterwards you go visiting the dining room."),
    Rewrite.of("and after, each of them goes", r"\band after,? (?=(?:each of them|each one|each|both of them|both|they) (?:then )?(?:must |should |will )?"
               r"(?:go|goes|head|heads|return|returns|come|comes|proceed|proceeds|move|moves|travel|travels)\b)", "and afterwards ",
               "and after each of them goes back in the cooking room", "and afterwards each of them goes back in the cooking room"),
    Rewrite.of("after a1 ... and a2 ..., both go", r"(^|[.;:]\s*)(?:after|once) ((?:[^,;.]*?\b(?:a|robot |agent )\d\b){2}[^,;.]*),\s*"
               r"(?=(?:both|each|they|the two)\b)", r"\1\2, and after that ",
               "after a1 picks up ingredient 1 and a2 ingredient 4, both go to the cooking room",
               "a1 picks up ingredient 1 and a2 ingredient 4, and after that both go to the cooking room"),
    Rewrite.of("and the bedroom later", r"\band ((?:the |an? )(?:[a-z0-9]+ ){0,3}?(?!seconds?\b|secs?\b|s\b)[a-z0-9]+) later(?=\s*[,;.)]|$)",
               r"and later \1",
               "reaching the kitchen at some point and the bedroom later.", "reaching the kitchen at some point and later the bedroom."),
    Rewrite.of("without a delay exceeding 2 s",
               r"\bwithout (?:a |any )?(?:delay|wait|pause|gap) (?:exceeding|of more than|longer than|greater than|beyond) "
               r"(?=\w+ ?(?:seconds?|secs?|s)\b)", "within ",
               "and then, without a delay exceeding two seconds, arrive at a transmitter",
               "and then, within two seconds, arrive at a transmitter"),
    Rewrite.of("then, within", r"\b(?:(and)\s*,|then,)\s*within (?:an? |the )?(\w+)[- ]?(seconds?|secs?|s)"
               r"(?: window| period| interval| span)?,\s*",
               lambda m: f"{'and ' if m.group(1) else ''}then within {m.group(2)} {m.group(3)} ",
               "and then, within a two second window, enter t1", "and then within two second enter t1"),
    Rewrite.of("(no deadline)", r"\(\s*(?:no (?:deadline|time limit)|untimed|not timed)\s*\)", "",
               "visit the gym (no deadline), then the kitchen (untimed)", "visit the gym , then the kitchen "),
    Rewrite.of("(pink, not master)",
               rf"\(\s*({_COLOUR_WORDS})\s*,\s*(?:but )?{_NOT_THE_OTHER}(?:(?:{_COLOUR_WORDS}) )?{_SET_ASIDE}(?: ones?| [a-z]*rooms?)?\s*\)",
               r"(\1)", "kitchen -> bedroom (pink, not master).", "kitchen -> bedroom (pink)."),
    Rewrite.of("(not the master one, the pink one)",
               rf"\(\s*not (?:the |a )?{_SET_ASIDE}(?: ones?| [a-z]*rooms?)?\s*,\s*(?:but )?(the (?:{_COLOUR_WORDS}) one)\s*\)", r"(\1)",
               "then bedroom (not the master one, the pink one).", "then bedroom (the pink one)."),
    Rewrite.of("coloured yellow (not the red one)",
               rf"\b({_COLOUR_WORDS})((?: [a-z]+)?)(?:\s*\(\s*|,\s*|\s+-+\s+)not the (?!\1\b)(?:{_COLOUR_WORDS}) ones?"
               r"(?: (?:near|at|in|on|along|by) the (?:top|bottom|left|right|middle|centre|upper [a-z]+|lower [a-z]+))?"
               r"\s*(?:\)|(?=,|\s+-+\s|[.;]))",
               _colour_kept, "the restroom coloured yellow (not the red one), and", "the restroom coloured yellow, and"),
    Rewrite.of("restroom (red)", rf"\b((?:(?:master|living|dining|exercise|cooking|guest|main|observation|ingredient) )?[a-z]+) ?"
               rf"\(\s*(?:the )?({_COLOUR_WORDS})(?: one)?\s*\)", r"\2 \1",
               "the restroom (red) for 5 s, then bedroom(the pink one)", "the red restroom for 5 s, then pink bedroom"),
    Rewrite.of("restroom, the red one,", rf"\b((?:(?:master|living|dining|exercise|cooking|guest|main) )?[a-z]*room),\s*"
               rf"the ({_COLOUR_WORDS}) one(?=\s*(?:[,;.]|$))", r"\2 \1",
               "go to the restroom, the red one, for 5 s", "go to the red restroom, for 5 s"),
    Rewrite.of("(room 2, not the yellow one)", r"\(\s*(room \d+)\s*,\s*(?:but )?not the [a-z]+ ones?\s*\)", r"(\1)",
               "the red restroom (room 2, not the yellow one) and", "the red restroom (room 2) and"),
    Rewrite.of("(not the other one)",
               rf"(?<=\w)\s*\(\s*(?:the (?:[a-z]+ )?[a-z]*(?:one|room)(?: on the [a-z]+)?\s*,?\s*|(?:(?:on the |in the )?(?!not\b)[a-z]+(?: [a-z]+)?\s*,\s*){{1,3}})?"
               rf"(?:but |and )?{_NOT_THE_OTHER}[a-z ]+?(?:,\s*mind you)?\s*\)", "",
               "the bedroom (the pink one, not the master bedroom), then the bedroom (pink, on the right, not the master bedroom)",
               "the bedroom, then the bedroom"),
    Rewrite.of("the pink one, not the master",
               rf"\bone((?: (?:on|in|at) the [a-z -]+?)?),? (?:but )?{_NOT_THE_OTHER}{_SET_ASIDE}(?: ones?| [a-z]*rooms?)?"
               r"(?=\s*(?:[,;.)?!]|\s-\s|$))", r"one\1",
               "the bedroom - the pink one, not the big master one - then", "the bedroom - the pink one - then"),
    Rewrite.of("bedroom, not master",
               rf"\b(?<!every )(?<!each )(?<!any )(?<!other )([a-z]*room)(?: only)?(?:,|\s+-+)\s+(?:but )?{_NOT_THE_OTHER}"
               rf"(?:(?:{_COLOUR_WORDS}) )?{_SET_ASIDE}(?: one| \1)?(?=\s*(?:[;.)?!]|\s-\s|$|,\s*(?:the |a )?{_SET_ASIDE} \1))", r"\1",
               "then the pink coloured bedroom, not the green master bedroom. then bedroom only, not master bedroom.",
               "then the pink coloured bedroom. then bedroom."),
    Rewrite.of("not the master one, but the pink one",
               rf"\bnot (?:the |a |an )?{_SET_ASIDE}(?: [a-z]*rooms?| ones?| suite)?,? but (the (?:[a-z]+ ){{1,2}}one)\b", r"\1",
               "the bedroom - not the master bedroom, but the pink one - is", "the bedroom - the pink one - is"),
    # a parenthesis or aside that says which place is not meant disambiguates: it asks for no avoidance;
    # '(not the red one)' after 'closest to red' is an exclusion and '(not before!)' an order: both stay
    Rewrite.of("by the twentieth second", r"\b(by|before|no later than) the (tenth|fifth|fifteenth|twentieth|thirtieth|fortieth|fiftieth) second\b",
               lambda m: f"{m.group(1)} time {_ORDINAL_SECONDS[m.group(2)]}", "by the twentieth second at the latest, be in the restroom",
               "by time 20 at the latest, be in the restroom"),
    Rewrite.of("deadline of",
               r"\b(?:with )?(?:a )?(?:deadline|time limit)(?: of)?:? (?=\w+ (?:seconds?|secs?|s)\s*(?:[,;.)]|$))",
               "within ", "visit the gym, deadline of 10 s", "visit the gym, within 10 s"),
    Rewrite.of("everywhere", r"\beverywhere\b", "every place", "go everywhere", "go every place"),
    Rewrite.of(", into which you must not wander",
               r",\s*(into|in|to|through|inside) which (you|it|the robot|the agent) ((?:must|may|should|can|shall|are to|is to)"
               r"(?: not| never)? )?([a-z]+)\b", r", and \2 \3\4 \1 it",
               "and only then the living room, into which you must not wander beforehand",
               "and only then the living room, and you must not wander into it beforehand"),
    Rewrite.of("when finish,", r"\b(?:when|once|after) (?:you )?(?:finish|finished|are finish|done)\s*,", "then,",
               "wait inside it five second. when finish, move to master bedroom", "wait inside it five second. then, move to master bedroom"),
    Rewrite.of("upon the conclusion of that sojourn", r"\b(?:upon|on|after) the (?:conclusion|completion|end) of (?:that|this|the) "
               r"(?:sojourn|stay|wait|pause|interval|period|visit)\b", "then", "upon the conclusion of that sojourn, make your way",
               "then, make your way"),
    Rewrite.of("upon its completion", r"\b(?:only )?(?:upon|on|after|following) (?:its|their|that|this|the) (?:completion|conclusion|end|arrival)\b",
               "afterwards", "only upon its completion should you proceed to the bedroom", "afterwards should you proceed to the bedroom"),
    Rewrite.of("once that vigil is over",
               r"\b(once|when|after) (?:that|the|this|your|its) (?:[a-z]+ )?(?:vigil|wait|waiting|stay|pause|interval|period|"
               r"dwell|halt|rest|break|sojourn) (?:is|has been|has) (?:over|done|complete|completed|finished|ended|elapsed|passed)\b",
               r"\1 that is done", "and once that vigil is over, call upon the master bedroom",
               "and once that is done, call upon the master bedroom"),
    Rewrite.of("once you have,", r"\b(once|when|after) you(?:'ve| ve| have)(?: (?:done (?:so|that|it)|been there|visited it))?(?=\s*,)", r"\1 that is done",
               "the living room is off limits until you've visited the exercise room. once you have, head on into it",
               "the living room is off limits until you've visited the exercise room. once that is done, head on into it"),
    Rewrite.of("following that arrival", r"\b(?:following|after) (?:that|this) (?:arrival|visit|stay|entry|pickup)\b", "after that",
               "following that arrival, the dining room is to be entered", "after that, the dining room is to be entered"),
    Rewrite.of("prior to that collection", r"\b(prior to|before|ahead of) (that|this) (?:collection|visit|pickup|pick-up|event|"
               r"moment|stop|step|entry|observation)\b", r"\1 \2", "door 2 not be entered prior to that collection",
               "door 2 not be entered prior to that"),
    Rewrite.of("before anything involving", r"\b(before|prior to|ahead of) (?:having |doing )?anything (?:to do with|involving|"
               r"concerning|related to|that involves)\b", r"\1", "visit the gym before having anything to do with the living room",
               "visit the gym before the living room"),
    Rewrite.of("bedrooms and bathrooms you can skip", r"(^|[.;,]\s*)((?:the )?[a-z]+(?: and (?:the )?[a-z]+)?) you (?:can|may) (?:skip|ignore)\b",
               r"\1\2 are not needed", "any order. bedrooms and bathrooms you can skip", "any order. bedrooms and bathrooms are not needed"),
    Rewrite.of("everything that", r"\beverything(?= (?:that|which|except|but|apart|other than|besides|not)\b)", "every place",
               "everything that is not a bedroom, hit it once", "every place that is not a bedroom, hit it once"),
    Rewrite.of("door needs its key",
               r"\b((?:door|gate|passage)s?(?: \d+)?) needs? "
               r"(?=(?:its|their|the matching|the corresponding|key|keys)\b)",
               r"\1 requires ", "each door needs its key first", "each door requires its key first"),
    Rewrite.of("when you're done",
               r"(^|[.;,]\s*)(?:when|once|after) (?:you|it|the robot|they)(?: are| is| have| has|'re|'ve) "
               r"(?:done|finished)(?: there| with that| with it| with this)?\s*,", r"\1then,",
               "when you're done there, go to the gym", "then, go to the gym"),
    Rewrite.of("are all visited, each by some robot",
               r"\b(are|is|get|gets) (?:all |both )?(\w+ed),? each by (?:at least one|some|a|any|one) (robot|rover|agent)\b",
               r"\1 each \2 by some \3", "o1 and o2 are all visited, each by at least one rover",
               "o1 and o2 are each visited by some rover"),
    Rewrite.of("with each goal reached by at least one robot",
               r",?\s*\bwith (?:each|every) ([a-z]+) (?:being )?(?:reached|visited|entered|covered|occupied) by "
               r"(?:at least one|some|a|any|one) (robot|rover|agent)\b", r", each \1 by some \2",
               "they reach every goal, g1 through g4, with each goal reached by at least one robot.",
               "they reach every goal, g1 through g4, each goal by some robot."),
    Rewrite.of("each by some robot",
               r"\b(must|should|needs? to|ha(?:s|ve) to|are to|is to) (be \w+),? each by (?:some|a|any|one) "
               r"(robot|rover|agent)\b", r"\1 each \2 by some \3",
               "o1 and o2 must be observed, each by a rover", "o1 and o2 must each be observed by some rover"),
    Rewrite.of("but not needed for",
               r"\bbut (?:it|that|this|a visit|visiting|going) (?:is|are) not (?:needed|required|necessary) "
               r"(?:for|in|at|to) ", "except ",
               "every room, but a visit is not needed for the gym", "every room, except the gym"),
    Rewrite.of("not yet, first",
               r"(n't|\bnot|\bnever) ([^,;.]*?) yet\s*,\s*(?:but |and )?(?:first )?([^,;.]*?) first\b",
               r"\1 \2 until you \3",
               "do not enter the gym yet, visit the kitchen first", "do not enter the gym until you visit the kitchen"),
    Rewrite.of("over n s without",
               r"\b(go(?:es)?|be|is|are|stays?) (?:over|beyond) (?=\w+ (?:seconds?|secs?|s) without\b)",
               r"\1 more than ", "never go over 10 s without charging", "never go more than 10 s without charging"),
    Rewrite.of("there until the end", r"\b(stay|remain|wait|sit)(s?) there (?:until|till|to|through) the (?:very )?"
               r"(?:end|finish)\b", r"\1\2 there", "stay there until the end", "stay there"),
    Rewrite.of("the door with its number",
               r"\bthe (?:[a-z]+ )?(door|goal|key)s? (?:that|which) (?:shares?|has|have|carries|carry|bears?) "
               r"(?:its|their) (?:own )?number\b", r"its \1",
               "key 1 before the door that shares its number", "key 1 before its door"),
    Rewrite.of("the key with that number",
               r"\bthe (?:[a-z]+ )?(door|goal|key)s? (?:with|of|having|bearing|carrying) (?:that|the same|the matching|"
               r"its|their|his|her|same) (?:number|index|label|digit)\b", r"its \1",
               "stay out of each door till you touch the key with that number", "stay out of each door till you touch its key"),
    Rewrite.of("door of number i", r"\b(door|key|goal|robot|rover|agent)s? (?:of|with) (?:the )?number (\w+)\b",
               r"\1 \2", "door of number i before key of number i", "door i before key i"),
    Rewrite.of("numbered the same", r"(^|[.;?!]\s*)[^.;?!]*\b(?:are|is) numbered the same(?: way)?\s*(?=[.;?!]|$)",
               r"\1", "keys and doors are numbered the same.", "."),
    Rewrite.of("there are n pairs",
               r"(^|[.;?!]\s*)(?:so )?there(?: is| are|'s|'re) (?:\w+ (?:\w+ )?\w+ and \w+ (?:\w+ )?\w+|\w+ such pairs|\w+ \w+)"
               r"(?: to match(?: them)?| that match(?: them)?)?(?: in this one| here)?\s*(?=[.;?!]|$)", r"\1",
               "there are three such pairs here.", "."),
    Rewrite.of("there are n of them", r",\s*there (?:is|are) (?:\w+|all \w+) of them\b", "",
               "visit the doors, there are five of them", "visit the doors"),
    Rewrite.of("at the latest by", r"\bat (?:the )?(?:very )?latest,? (?:at|by|on) (?=time\b|t\s*=)", "by ",
               "at the latest by time 20", "by time 20"),
    Rewrite.of("s after,", r"\b(seconds?|secs?|s) after(?=\s*,)", r"\1 afterwards",
               "within 2 s after, reach t1", "within 2 s afterwards, reach t1"),
    Rewrite.of("within n s of each observation",
               r"\bwithin (\w+) (seconds?|secs?|s) (?:of|after) (?:(?:that|this|the|each|every|its|their) "
               r"(?:observation|visit|pick ?up)|that|this|doing so|having done so)\b", r"then within \1 \2",
               "reach t1 within 2 s of each observation", "reach t1 then within 2 s"),
    Rewrite.of("occupied for 3 s", r"\b(be|is|are) occupied(?= (?:[a-z]+ )?(?:[a-z]+ )?for \w+ ?(?:seconds?|secs?|s)\b)", r"\1 held",
               "goal 2 is to be occupied without interruption for three seconds", "goal 2 is to be held without interruption for three seconds"),
    Rewrite.of("occupied", r"\b(stays?|remains?|be|is|are) occupied\b", r"\1",
               "the kitchen must be occupied at the end", "the kitchen must be at the end"),
    Rewrite.of("picked by", r"\bpicked by\b", "picked up by", "o1 is picked by a robot", "o1 is picked up by a robot"),
    Rewrite.of("one robot or another", r"\bone (robot|rover|agent|drone) or (?:another|the other)\b", r"some \1",
               "one robot or another visits o1", "some robot visits o1"),
    Rewrite.of("some robot or other", r"\bsome (robot|rover|agent|drone) or (?:other|another)\b", r"some \1",
               "some rover or other visits o1", "some rover visits o1"),
    Rewrite.of("while not being", r"\b(?:while|but) not being\b", "without being",
               "the room closest to red while not being red", "the room closest to red without being red"),
    Rewrite.of("after this the", r"\b(before|after) (?:it|this)(?= (?:the|a|an)\b)", r"\1 that",
               "the gym and after this the kitchen", "the gym and after that the kitchen"),
    Rewrite.of("go and wait",
               r"\b(?:go|come|head|try) and (?=(?:wait|stay|remain|linger|visit|get|pick|grab|fetch|collect|check|"
               r"look|see|observe|spend|find|touch)\b)", "", "go and wait in the kitchen", "wait in the kitchen"),
    Rewrite.of("after collecting, each",
               r"\b(?:after|once) (?:collecting|gathering|fetching|picking up|grabbing|getting|retrieving|taking)"
               r"(?: it| them| (?:its|their) \w+)?,\s*(?:each(?: robot| rover| agent| one| of you| of them)?|they|both(?: of them| of you)?)\b",
               "afterwards, they", "after collecting them, both of them return",
               "afterwards, they return"),  # after robots named one by one
    Rewrite.of("after collecting,",
               r"\b(after|once|when) (collecting|gathering|fetching|picking up|grabbing|getting|retrieving|taking)"
               r"(?=\s*,)", r"\1 \2 it", "after collecting, return", "after collecting it, return"),
    Rewrite.of("pick one:", r"\b(?:pick|choose|select) (?:one|either)(?: of them| of these)?\s*:", "either",
               "pick one: the gym or the kitchen", "either the gym or the kitchen"),
    Rewrite.of("already", r"\balready\b", "", "once it has already visited", "once it has  visited"),
    Rewrite.of("the i-th", r"\bthe i ?-? ?th ([a-z]+)", r"\1 i", "the i-th door", "door i"),
    Rewrite.of("the one that observes it",
               r"\b(?:the|(?:(?<=\bbut )|(?<=\bwith )|(?<=\band ))(?:a|any|every)) (?:one|robot|rover|agent|drone)s? (?:that|which) "
               r"(?:has |have |had )?(?:observes?|observed|"
               r"visits?|visited|collects?|collected|grabs?|grabbed|gathers?|gathered|picks? up|picked up|picks?|picked|takes?|took|"
               r"fetch(?:es)?|fetched) "
               r"(?:it|them|one|something|anything|(?:a|an|the|that)(?: given| particular| certain| specific)? (?:spot|ingredient|item|one))"
               r"(?: up)?\b",
               "that robot",
               "the one that observes it has to reach t1", "that robot has to reach t1"),
    Rewrite.of("after in 2 seconds",
               r"\b(?:and )?(?:right |just |immediately |straight )?after(?:wards)?,? (?:in|within|inside)(?: maximum| at most)? "
               r"(?=\w+ (?:seconds?|secs?|s)\b)",
               "and then within ", "and after in 2 seconds go to t1", "and then within 2 seconds go to t1"),
    Rewrite.of("each observation followed within 2 s by a visit to",
               rf",?\s*(?:with |and )?each (?:such )?observation,? (?:being |is |to be |must be |should be )?followed,?\s*"
               rf"within (\w+ (?:seconds?|secs?|s)),?\s*by (?:(?:that|the same|the observing|the) (?:rover|robot|agent)"
               rf"(?:'s| {POSSESSIVE}) )?(?:a )?(?:visit to|arrival (?:at|in)|trip to|entry (?:to|into))",
               _each_observation_then,
               "every spot is covered, each observation followed within two seconds by a visit to t1",
               "every spot is covered, each then within two seconds reach t1"),
    Rewrite.of("after each one they've got 2 seconds to get to",
               r",?\s*(?:and,? )?after (?:each|every)(?: one| visit| observation| of them)?,? (?:they|it|the rover|that rover|you)"
               r"(?: have| has|'ve|'s)? (?:must|need to|have to|has to) (?=(?:get|go|reach|head|make)\b)", ", each then ",
               "get someone to each spot, and after each one they've must get to t1 within 2 seconds",
               "get someone to each spot, each then get to t1 within 2 seconds"),
    Rewrite.of("make sure you've grabbed the key first",
               r"\b(?:make sure|ensure|be sure)(?: that)? (?:you've|you have|you) (?:already )?(?:grabbed|got|gotten|picked up|"
               r"collected|visited|entered|fetched|taken|been to)(?= (?:the|its|their|that|each|every|a)\b[^.;]*\bfirst\b)", "get",
               "for each door make sure you've grabbed the matching key first", "for each door get the matching key first"),
    Rewrite.of("and, after each one, get to",
               r",?\s*(?:and,? )?after (?:each|every)(?: one| visit| observation| of them| such visit)?,\s*"
               r"(?=(?:get|go|head|reach|travel|move|proceed|drive|make)\b)", ", each then ",
               "observe every spot and, after each one, get to t1", "observe every spot, each then get to t1"),
    Rewrite.of("the robot responsible",
               r"\b(?:the|that|this) (robot|rover|agent|drone)s? (?:responsible|in question|concerned|involved)"
               r"(?: for (?:it|that|this|them|each (?:one|[a-z]+)|the [a-z]+|each))?\b",
               r"that \1", "the rover responsible must arrive at a transmitter", "that rover must arrive at a transmitter"),
    Rewrite.of("the responsible robot", r"\bthe responsible (robot|rover|agent|drone)\b", r"that \1",
               "the responsible rover then transmits", "that rover then transmits"),
    Rewrite.of("whichever robot does the gathering",
               r"\b(?:whichever|whatever|the|any) (robot|rover|agent|drone) (?:that |which |who )?(?:does|did|performs|performed|made|makes) "
               r"(?:the|each|that|this|a|a given|any given) (?:gathering|collecting|collection|observing|observation|picking up|pick ?up|fetching|visit)\b",
               r"that \1", "whichever robot does the gathering must then head; the agent that makes a given visit goes",
               "that robot must then head; that agent goes"),
    Rewrite.of("following their respective pick-ups (ingredient 1 for a1, ingredient 4 for a2),",
               rf"\b(?:following|after) (?:their|its|the) (?:respective |own )?(?:pick[- ]?ups?|collections?|retrievals?|visits?)\s*"
               r"\(\s*([a-z]+ \d+) (?:for|by) ((?:(?:robot|rover|agent) )?[a-z]* ?\d+)\s*,\s*(?:and )?([a-z]+ \d+) (?:for|by) "
               r"((?:(?:robot|rover|agent) )?[a-z]* ?\d+)\s*\)\s*,\s*",
               r"\2 takes \1 and \4 takes \3; after that, ",
               "following their respective pick-ups (ingredient 1 for a1, ingredient 4 for a2), both agents go",
               "a1 takes ingredient 1 and a2 takes ingredient 4; after that, both agents go"),
    Rewrite.of("after each one reach a transmitter",
               r"\bafter each (?:one|spot)\b,?(?= (?:reach|get|go|head|hit|visit|touch|enter)\b)", "after each observation",
               "cover all four blue spots, after each one reach a red transmitter", "cover all four blue spots, after each observation reach a red transmitter"),
    Rewrite.of("after their respective pickups",
               r"\bafter (?:their|its|his|her|each) (?:respective |own )?(?:pick ?ups?|visits?|observations?|collections?|stops?)\b",
               "afterwards", "heading to the cooking room after their respective pickups", "heading to the cooking room afterwards"),
    Rewrite.of("with each spot's observer reaching a transmitter inside 2 seconds after the observation",
               r"\bwith each (?:spot(?:'s| s)|spot possessiveof) observer reaching (.+?) (?:within|inside|in|inside of) (\w+ ?(?:s|secs?|seconds?)) after the observation\b",
               r"and after observing a spot, the observing robot must reach \1 within \2",
               "with each spot's observer reaching a transmitter inside 2 seconds after the observation",
               "and after observing a spot, the observing robot must reach a transmitter within 2 seconds"),
    Rewrite.of("the gatherer",
               r"\b(?:the |its |their |each |every )?(?:gatherer|collector|fetcher|picker|retriever|observer)s?\b",
               "that robot", "the gatherer returns", "that robot returns"),
    Rewrite.of("(and so on)", r"\(([^()]*)\b(?:and so on|and so forth|etc\.?)(?: up to \w+| through \w+| to \w+)?\s*\)", "",
               "each door needs its key (door 3 needs key 3 and so on)", "each door needs its key "),  # an example
    Rewrite.of("after its visit",
               r"\b(?:after|following) (?:its|their|each|every|that|this|the)(?: such)? (?:visit|pick ?up|collection|observation|gathering)s?"
               r"\b(?! of)",
               "afterwards", "after its visit, reach t1", "afterwards, reach t1"),
    Rewrite.of(", all of you, and", r",\s*((?:all|each|every one|both) of (?:you|them))\s*,\s*(?=and\b)", r", \1 ; ",
               "keep charging every 4s or less, all of you, and get eyes on", "keep charging every 4s or less, all of you ; and get eyes on"),
    Rewrite.of("all of you", r"(?<!between )(?<!among )(?<!amongst )\b(?:all|both) of you\b(?! (?:robot|rover|agent)s?\b)",
               "every robot", "and all of you have to recharge", "and every robot have to recharge"),
    Rewrite.of("each must reach its designated goal", r"((?:\ba\d (?:to|->) g\d\b[^.;]*){2,})[;.,]\s*(?:and )?each(?: robot| agent| one| of them)? "
               r"(?:(?:must|should|has to|will) )?(?:eventually )?(?:reach|enter|go to|get to) (?:its|their) "
               r"(?:own |designated |assigned |allotted |allocated )?goal(?: at some point| eventually)?(?=\s*(?:[.;]|$))", r"\1",
               "direct a4 to g4, a3 to g3; each must reach its designated goal at some point.", "direct a4 to g4, a3 to g3."),
    Rewrite.of("keep all three rovers charged by having each of them visit",
               rf"\bkeep (?:all (?:three |the )?|the |every |each )?{_ROBOT_NOUN} charged by having each of them (visit|reach|enter)\b",
               r"each \1 must \2", "keep all three rovers charged by having each of them visit c1 or c2", "each rover must visit c1 or c2"),
    Rewrite.of("each of you ... your own number", r"\beach of (?:you|them)\b(?=[^.;]*\b(?:your|its|their|his|her) (?:own )?(?:number|goal)\b)",
               "each robot", "each of you head to the goal with your own number", "each robot head to the goal with your own number"),
    Rewrite.of("each of them",
               r"\b(?:each|both|all) of (?:you|them)\b|\beach(?= (?:then|should|must|has to|needs to|will|returns?|"
               r"goes|heads?|carries|brings|takes)\b)", "they", "each of you must return", "they must return"),
    Rewrite.of("brings its ingredient to",
               r"\b(carr(?:y|ies)|brings?|takes?|delivers?) (?:(?:its|their|his|her) (?:own )?[a-z]+ (?:back )?|(?:it|them) (?:on|over|along) )to\b",
               "returns to", "brings its ingredient back to the kitchen, which then carries it on to the", "returns to the kitchen, which then returns to the"),
    Rewrite.of("after this,", r"\b(after|before) (?:it|this)(?=\s*(?:[,;.!?)]|and\b|$))", r"\1 that",
               "the kitchen, and the gym after this", "the kitchen, and the gym after that"),
    Rewrite.of("until key 2, which you must do eventually,",
               r",?\s*\(?\s*\bwhich (?:you |it |the robot )?(?:must|do need to|need to|needs to|has to|have to|should|will) (?:do|collect|enter|reach|happen|"
               r"be done|visit|pick up|get)(?: it)?(?: (?:eventually|at some point|in any case|anyway|later|too|as well))?\s*\)?(?=\s*(?:[,;.]|$))",
               lambda m: "" if _said_before(m, r"\b(?:until|before|till)\b") else m.group(0),
               "keep out of door 2 until you have entered key 2 (which you must do eventually), and stay in goal 2",
               "keep out of door 2 until you have entered key 2, and stay in goal 2"),
    Rewrite.of("which it must do",
               r"\bwhich (it|you|the robot|they) (has to|have to|must|should|needs to|need to|is to|ought to) do\b",
               r"which \1 \2 reach", "which it must do within 10 s", "which it must reach within 10 s"),
    Rewrite.of("transmit (t1 or t2) <=2s after each",
               r"(?:<=|=<|\u2264|within|in under|in|at most|no more than) ?((?:\d+|[a-z]+) ?(?:s|secs?|seconds?)) after each(?: one| observation| spot| visit)?\b",
               r"within \1 of each observation", "transmit (t1 or t2) <=2s after each", "transmit (t1 or t2) within 2s of each observation"),
    Rewrite.of("after each", r"\bafter (?:each|every)(?: one| visit| observation| time| of them| such visit)?"
               r"(?=\s*(?:[,;.!?)]|$))", "after", "reach t1 after every visit", "reach t1 after"),
    Rewrite.of("; transmitter within 2 s each",
               r"([;.]\s*(?:an? |the )?[a-z]+ )within (\w+ ?(?:seconds?|secs?|s)) (?:of |after )?(?:each|every one)(?: of them)?"
               r"(?=\s*(?:[,;.)]|$))", r"\1within \2 after",
               "o1 to o4 observed; transmitter within 2 s each.", "o1 to o4 observed; transmitter within 2 s after."),
    Rewrite.of("after,", r"(^|[;,.]\s*)after\s*,", r"\1afterwards,",
               "visit the gym, after, the kitchen", "visit the gym, afterwards, the kitchen"),
    Rewrite.of("obs", r"\bobs\b", "observation", "after each obs", "after each observation"),
    Rewrite.of("stay inside n s",
               r"\b(stay|remain|wait|linger|rest|hold|dwell|pause|loiter|idle)(s|ing)? (?:there )?(?:inside|in there|in it|there) "
               r"(?=(?:\d|one|two|three|four|five|six|seven|eight|nine|ten)\w* (?:seconds?|secs?|s)\b)", r"\1\2 for ",
               "red restroom: hold inside 5 s", "red restroom: hold for 5 s"),
    Rewrite.of("inside n s",
               r"\binside(?: of)?(?: an?| the)?(?= (?:\d+(?:\.\d+)?|one|two|three|four|five|six|seven|eight|nine|ten|twenty|thirty)"
               r"[- ]?(?:seconds?|secs?|s|minutes?|mins?)\b)",
               "within", "inside 10 s", "within 10 s"),
    Rewrite.of("in each n seconds",
               r"\b(?:in|within|not later than|no later than) (?:each|every) (?=\w+ (?:seconds?|secs?|s)\b)", "every ",
               "charge in each 4 seconds", "charge every 4 seconds"),
    Rewrite.of("during n s after",
               r"\b(?:in|during) (?=\w+ (?:seconds?|secs?|s) after(?:wards)?\b)", "within ",
               "arrive to a transmitter during 2 seconds after", "arrive to a transmitter within 2 seconds after"),
    Rewrite.of("each 4 seconds", r"(?<!for )(?<!of )\beach (?=\d+ ?(?:seconds?|secs?|s)\b)", "every ",
               "come to a charging station each 4 seconds at least", "come to a charging station every 4 seconds at least"),
    Rewrite.of("go after to", r"\bafter (?=to\b)", "afterwards ", "the robot who takes it must go after to the cooking room",
               "the robot who takes it must go afterwards to the cooking room"),
    Rewrite.of("must after go", r"\b(must|should|shall|will|can|has to|have to|needs? to) after\b(?= \w)", r"\1 afterwards",
               "the robot who takes it must after go to the cooking room",
               "the robot who takes it must afterwards go to the cooking room"),
    Rewrite.of("dining room never enter",
               r"(^|[,;.:]\s*(?:and )?|\band )(?!(?:you|it|they|he|she|the robot|the rover|a robot|robots?|rovers?|and|or|but|then|so|also)\b)"
               r"((?:the )?[a-z]+(?: [a-z]+)?) (?:you )?(?:never|must not|do not|not) (?:enter|go in|go into|visit|touch)(?: it| there)?"
               r"(?=\s*(?:[.;,]|$))", r"\1never enter \2",
               "visit the kitchen, and dining room never enter.", "visit the kitchen, and never enter dining room."),
    Rewrite.of("once that interval has elapsed",
               r"\bonce (?:that|this|the) (?:interval|period|time|stay|wait|pause|duration|stretch)(?: of \w+ \w+)? "
               r"(?:has|have|is) (?:elapsed|passed|gone by|over|up|done|finished|complete|completed)\b", "then",
               "remain inside it; once that interval has elapsed, make your way", "remain inside it; then, make your way"),
    Rewrite.of("in every n-second window",
               r"\b(?:(?:at least )?once )?in (?:each|every|any) (\w+)[- ]seconds? (?:window|period|interval|span)\b",
               r"at least once every \1 seconds", "charge in every 4-second window",
               "charge at least once every 4 seconds"),    Rewrite.of("bearing that constraint in mind,",
               r"\b(?:bearing|keeping|having|with) (?:that|this|these|those|the above|all (?:this|that))(?: [a-z]+)? in mind\s*,?\s*", "",
               "bearing that constraint in mind, visit the kitchen", "visit the kitchen"),
    Rewrite.of("as a standing rule for the whole mission,",
               r"\bas an? (?:standing|general|permanent|constant|firm|fixed|blanket|overarching) (?:rule|requirement|condition|constraint|"
               r"order|instruction|obligation)(?: (?:for|throughout|during) (?:the (?:whole|entire) (?:mission|run|task|journey|trip|route)|"
               r"all (?:three |two |four )?(?:rovers|robots|agents)))?\b", "always",
               "and, as a standing rule for the whole mission, refrain from entering", "and, always, refrain from entering"),
    Rewrite.of("keep you outside from", r"\bkeep (?:you |yourself )?outside (?:from|of)\b", "keep out of",
               "keep you outside from living room", "keep out of living room"),
    Rewrite.of("3 seconds or so", r"\b(\w+ ?(?:seconds?|secs?|s)) or so\b", r"\1",
               "park yourself there for 3 seconds or so, oh", "park yourself there for 3 seconds, oh"),
    Rewrite.of("don't enter at no moment", r"\b(?:do not|don't|dont|never) (enter|go in|go into|go inside) at no (?:moment|time|point)\b",
               r"never \1", "in the kitchen don't enter at no moment", "in the kitchen never enter"),
    Rewrite.of("making contact with", r"\b(mak(?:e|es|ing)|com(?:e|es|ing) in(?:to)?) contact with\b",
               lambda m: "touching" if m.group(1).endswith("ing") else "touch",
               "all without making contact with any wall", "all without touching any wall"),
    Rewrite.of("the matching key, key 2,", r"\bthe (?:matching|corresponding|associated|right) (key|door), (\1 ?\d+),", r"\2",
               "until the matching key, key 2, has been collected", "until key 2 has been collected"),
    Rewrite.of("a deadline of 5 s for the collection of",
               r"\b(?:there is |with )?(?:an? )?(?:deadline|time limit)(?: of)? (\w+ ?(?:seconds?|secs?|s)) for (?:the )?"
               r"(?:(?:collection|gathering|pick-?up|picking up|visiting) of|gathering|collecting|picking up)\b", r"within \1, collect",
               "there is a deadline of five seconds for the collection of every ingredient",
               "within five seconds, collect every ingredient"),
    Rewrite.of("it is of no concern which", r"\bit is (?:of no concern|no concern of ours|of no importance|of no consequence) (?=which|who)\b",
               "it does not matter ", "it is of no concern which robot reaches which target", "it does not matter which robot reaches which target"),
    Rewrite.of("for the remainder", r"\bfor the remainder(?: of the (?:run|mission|time|task|horizon))?\b", "until the end",
               "stays put for the remainder.", "stays put until the end."),
    Rewrite.of("it only becomes accessible once",
               r"\b(?:only )?becomes? (?:accessible|available|permitted|allowed|open|enterable|fair game) (?:only )?(once|after|when)\b",
               r"may be entered only \1", "it only becomes accessible once you have been to the gym",
               "it may be entered only once you have been to the gym"),
    Rewrite.of("tour the house as follows:", r"\b(?:please )?tour the (?:house|home|flat|apartment|rooms)(?: as follows)?\s*:\s*", "",
               "please tour the house as follows: first the gym", "first the gym"),
    Rewrite.of("the exercise one", r"(?<!not )\bthe (exercise|living|dining|cooking|master) one\b",
               lambda m: f"the {m.group(1)} {'bedroom' if m.group(1) == 'master' else 'room'}",
               "the little blue room (the exercise one), then", "the little blue room (the exercise room), then"),
    Rewrite.of("with no detour through", r"\b(?:with )?no (?:detours?|short ?cuts?|cutting) (?:through|via|into|across) ", "without entering ",
               "exercise room first, with no detour through the living room beforehand", "exercise room first, without entering the living room beforehand"),
    Rewrite.of("without passing through X on the way",
               r"\b(without (?:passing|going|cutting|travelling|traveling) (?:through|into|across) (?:the )?[a-z ]+?) (?:on the way|en route|along the way)\b",
               r"\1 beforehand", "without passing through the living room on the way,", "without passing through the living room beforehand,"),
    Rewrite.of("X | Y between tasks", r"\s+\|\|?\s+", _bar_between,
               "a1 -> ingredients1 -> cooking room | a2 -> ingredients4, (kitchen | dining room) first | avoid: gym",
               "a1 -> ingredients1 -> cooking room; a2 -> ingredients4, (kitchen | dining room) first; avoid: gym"),
    Rewrite.of("transmit (t1/t2)", r"\btransmit \(\s*(t\d)\s*(?:/|or|,)\s*(t\d)\s*\)", r"reach \1 or \2",
               "observe all 4 spots; transmit (t1/t2) <= 2s after.", "observe all 4 spots; reach t1 or t2 <= 2s after."),
    Rewrite.of("a1/g1", r"\b(a\d)\s*/\s*(g\d)\b", r"\1 to \2", "pairs: a1/g1, a2/g2", "pairs: a1 to g1, a2 to g2"),
    Rewrite.of("pairs, eventually:", r"(^|[.;]\s*)(?:pairs|pairings|assignments|matches),?\s*(eventually)?\s*:", r"\1\2:",
               "pairs, eventually: a1 to g1", "eventually: a1 to g1"),
    Rewrite.of("Go.", r"(?<=[.;!])\s*(?:now )?go(?: go)*\s*[.!]*\s*$", "", "a3 to g3, a4 to g4. go.", "a3 to g3, a4 to g4."),
    Rewrite.of("each o_i", r"\b(?:for )?(?:each|every|all) ([ogkt])_i\b",
               lambda m: "each " + {"o": "observation spot", "g": "goal", "k": "key", "t": "transmitter"}[m.group(1)],
               "each o_i: some rover observes", "each observation spot: some rover observes"),
    Rewrite.of("keep its stretches away from the chargers to no more than 4 s",
               r"\bkeeps? (?:its|their) (?:stretches|spells|periods|time) away from (?:the |a )?(?:charging stations?|chargers?|charging) "
               r"(?:to|at|under) (?:no more than|at most|a maximum of) (\w+ ?(?:seconds?|secs?|s))\b", r"recharge at least every \1",
               "every rover must keep its stretches away from the charging stations to no more than four seconds",
               "every rover must recharge at least every four seconds"),
    Rewrite.of("transmission must follow observation swiftly:",
               r"(^|[.;]\s*)(?:transmission|transmitting|sending) (?:must|should|has to) (?:follow|come after) (?:the )?(?:observation|observing)"
               r"(?: (?:swiftly|quickly|promptly|closely|fast|soon))?\s*:\s*", r"\1",
               "transmission must follow observation swiftly: for each spot", "for each spot"),
    Rewrite.of("a robot sitting in it", rf"\b(a|some) {_ROBOT_NOUN} (?:sitting|parked|staying|remaining|stationed|settled) "
               r"(?=in it (?:for good|forever|permanently|until the end)\b)",
               r"\1 \2 ", "each goal ends up with a robot sitting in it for good", "each goal ends up with a robot in it for good"),
    Rewrite.of("either robot may handle any of them", rf",?\s*(?:and )?(?:either|any|each) {_ROBOT_NOUN} (?:may|can) "
               r"(?:handle|take|do|collect|gather|pick up|fetch|grab|observe|visit) (?:any|each|either|all) (?:of them|one)\b", "",
               "all four ingredients need gathering, and either robot may handle any of them;", "all four ingredients need gathering;"),
    Rewrite.of("recharging is mandatory and frequent:", r"(^|[.;]\s*)(?:recharging|charging) is (?:mandatory|required|compulsory|essential)"
               r"(?: and (?:frequent|regular|constant|recurring))?\s*:\s*", r"\1",
               "recharging is mandatory and frequent: at every moment", "at every moment"),
    Rewrite.of("one, A; the other, B", r"(?<=:)\s*(?:the )?(?:one|first),\s*([^;]+);\s*(?:and )?the (?:other|second),\s*", r" \1; ",
               "two requirements apply: one, collect key 2; the other, occupy goal 2", "two requirements apply: collect key 2; occupy goal 2"),
    Rewrite.of("arrange your path however you see fit", r"\barrange (?:your|the) (?:path|route|itinerary|tour|visits)(?: however (?:you )?(?:see fit|like|wish|please|want))?"
               r"(?:,\s*provided (?:that )?(?:each|all|every one)(?: of them)? (?:is|are) visited)?", "in any order",
               "arrange your path however you see fit, provided each is visited.", "in any order."),
    Rewrite.of("before you must visit X, after it Y", r"(^|[.;]\s*)before (?=you (?:must|should|have to|need to) (?:visit|go|enter)\b[^.;]*\bafter\b)",
               r"\1first ", "before you must visit exercise room, after it the living room", "first you must visit exercise room, after it the living room"),
    Rewrite.of("twenty seconds is the deadline for reaching X",
               r"\b(\w+ ?(?:seconds?|secs?|s)) (?:is|are|will be) the (?:deadline|time limit|limit) for (reaching|entering|getting to|arriving at) ",
               r"\2 within \1 ", "twenty seconds is the deadline for reaching the yellow restroom;",
               "reaching within twenty seconds the yellow restroom;"),
    Rewrite.of("with the proviso that", r",?\s*\bwith the (?:proviso|condition|stipulation|requirement) that\b", "; and",
               "a stay in goal 2 is required, with the proviso that key 2 be entered", "a stay in goal 2 is required; and key 2 be entered"),
    Rewrite.of("and that the door stays", r"\band that (?=(?:the|a|an|every|each|all|no) [a-z0-9 ]+? (?:stays?|remains?|is|are|be|must|should)\b)", "and ",
               "key 2 be entered and that the red door 2 stay unentered", "key 2 be entered and the red door 2 stay unentered"),
    Rewrite.of("before it the door 2 is forbidden", r"\bbefore (?:it|that|this),? ((?:the )?[a-z]+ ?\d*) (?:is|stays|remains) "
               r"(forbidden|off limits|off-limits|not allowed|prohibited|closed)\b", r"\1 is \2 until then",
               "key 2 must be taken, and before it the door 2 is forbidden.", "key 2 must be taken, and the door 2 is forbidden until then."),
    Rewrite.of("which after bring it", r"\b(which|who|that)(?: robot)? after (?=(?:bring|brings|go|goes|take|takes|carry|carries|must|has to)\b)",
               r"\1 then ", "one of the robots, which after bring it to the cooking room", "one of the robots, which then bring it to the cooking room"),
    Rewrite.of("this same robot after must", rf"\b(?:this|that|the) same {_ROBOT_NOUN}(?: after)?(?= (?:must|should|has to|then|goes|go)\b)", r"that \1",
               "and this same robot after must arrive", "and that robot must arrive"),
    Rewrite.of("after must arrive", r"\bafter (must|should|has to|have to|needs to|need to|will)\b", r"\1 afterwards",
               "that robot after must arrive to the cooking room", "that robot must afterwards arrive to the cooking room"),
    Rewrite.of("remain more than 4 s without calling at", r"\b(?:remain|remains|stay|stays|be|is|go|goes) (?:more|longer) than (\w+ ?(?:seconds?|secs?|s)) "
               r"without (?:calling at|stopping at|visiting|stopping by|a visit to|a stop at) ", r"go more than \1 without visiting ",
               "let no rover remain more than 4 seconds without calling at a charging station", "let no rover go more than 4 seconds without visiting a charging station"),
    Rewrite.of("one robot observes it", rf"(?<!only )(?<!exactly )\bone {_ROBOT_NOUN}\b(?! (?:at a time|and|or)\b)(?= (?:observes?|visits?|reaches?|goes|go|must|should|enters?|picks?|collects?)\b)",
               r"some \1", "for every spot one robot observe it and after", "for every spot some robot observe it and after"),
    Rewrite.of("succeeded later by", r"\bsucceeded\b", "followed", "an entry into room 1, succeeded later by an entry into room 4",
               "an entry into room 1, followed later by an entry into room 4"),
    Rewrite.of("not even in passing", r",?\s*\bnot even (?:in passing|once|one time|for a moment|briefly|for an instant)\b", "",
               "the living room must at no moment be entered, not even in passing.", "the living room must at no moment be entered."),
    Rewrite.of("a stay of no less than five seconds", r"\b(stay|wait|pause|sojourn|residence|dwell) of (?:no less than|not less than|at least|a minimum of) ",
               r"\1 of ", "a stay of no less than five seconds in room 2", "a stay of five seconds in room 2"),
    Rewrite.of("unconstrained in time", r",?\s*\b(?:unconstrained|unrestricted|unlimited) (?:in|by) time\b", "",
               "second leg, unconstrained in time: arrival", "second leg: arrival"),
    Rewrite.of("let the entry into X be postponed until", r"\b(?:let )?(?:the |any )?(?:entry into|entering|visit to) ((?:the )?[a-z0-9 ]+?) "
               r"(?:be|is to be|must be|should be) (?:postponed|deferred|delayed|put off|held off) (?=until\b)", r"do not enter \1 ",
               "let the entry into the living room be postponed until the gym", "do not enter the living room until the gym"),
    Rewrite.of("subject to that prohibition,", r"\bsubject to (?:that|this|the above|the said|said) (?:prohibition|restriction|constraint|rule|condition|ban)\s*,?\s*",
               "", "the kitchen is forbidden; subject to that prohibition, the robot is to", "the kitchen is forbidden; the robot is to"),
    Rewrite.of("the following order be respected:", r"\b(?:that )?(?:the following|this) (?:order|sequence) (?:be|is to be|must be|should be) "
               r"(?:respected|followed|observed|kept|adhered to)\s*:", "in this order:",
               "it is imperative that the following order be respected: first room 6", "it is imperative in this order: first room 6"),
    Rewrite.of("are on the agenda", r"\b(?:are|is) on the (?:agenda|list|itinerary|programme|program)\b", "are to be visited",
               "four rooms are on the agenda, namely", "four rooms are to be visited, namely"),
    Rewrite.of("form no part of the assignment", r"\b(?:form|forms|are|is) no part of the (?:assignment|task|mission|route|tour|plan|itinerary)\b",
               "are not needed", "the bedrooms and restrooms, by contrast, form no part of the assignment.",
               "the bedrooms and restrooms, by contrast, are not needed."),
    Rewrite.of("it must thereafter visit", r"(?<!which )(?<!that )\bit (?=(?:must|may|should|shall|can|will|is to|has to)(?: not| never| then| thereafter| also| afterwards)* "
               r"(?:visit|enter|go|reach|stay|remain|avoid|proceed|head|move|travel|return|make)\b)",
               lambda m: "the robot " if _said_before(m, r"\bthe robot\b", ".") else m.group(0),
               "the robot must be in the restroom; it must thereafter visit the kitchen, and it may never enter the dining room",
               "the robot must be in the restroom; the robot must thereafter visit the kitchen, and the robot may never enter the dining room"),
    Rewrite.of("latest at time 20", r"\b(?:at the )?latest (?:at|by) (?:the )?time (\d+)\b", r"by time \1", "be in yellow toilet latest at time 20",
               "be in yellow toilet by time 20"),
    Rewrite.of("a door whose matching key it has not yet entered",
               r"\b(pass through|enter|go through|use) (?:a|any) (?:red )?door whose (?:matching |corresponding |own )?(?:yellow )?key (?:it|you|the robot) "
               r"(?:has|have) not (?:yet )?(?:entered|collected|visited|picked up|taken)\b", r"\1 any door before its key",
               "under no circumstances should the robot pass through a red door whose matching yellow key it has not yet entered;",
               "under no circumstances should the robot pass through any door before its key;"),
    Rewrite.of("the first two of which lie beside", r",\s*(?:the (?:first|last) (?:two|three) of which|which|both of which) (?:lie|lies|are|is|sit|sits) "
               r"(?:beside|near|next to|close to|by) (?:the )?[a-z' ]+?(?=,)", "",
               "keys 1, 2 and 3, the first two of which lie beside the robot's starting point, are", "keys 1, 2 and 3, are"),
    Rewrite.of("door with number i, don't enter him", r"\b(door|key|goal) with (?:the )?number (i|\d+)\b", r"\1 \2",
               "door with number i, don't enter him before key i", "door i, don't enter him before key i"),
    Rewrite.of("enter him", r"\b(enter|visit|touch|reach|avoid) (?:him|her)\b", r"\1 it", "door i, don't enter him before key i",
               "door i, don't enter it before key i"),
    Rewrite.of("the entry into key 2 precede any entry into door 2", r"\b(?:the )?(?:entry into|visit to) (key ?\d+) (?:precedes?|comes? before) "
               r"(?:any|every|each|the) (?:entry into|passage through) (door ?\d+)", r"\2 only after \1",
               "the entry into key 2 precede any entry into door 2", "door 2 only after key 2"),
    Rewrite.of("the yellow key centred at (3, 3),", r",\s*(?:the )?(?:[a-z]+ )?(?:key|goal|door|region|room|spot) (?:centred|centered|located|situated|placed) "
               r"(?:at|around|near) \(\s*[\d.]+\s*,\s*[\d.]+\s*\)\s*,", ",",
               "enter key 2, the yellow key centred at (3, 3), before", "enter key 2, before"),
    Rewrite.of("the division of labour is entirely open", r"[;,]?\s*\bthe (?:division|allocation|distribution|split) of (?:labour|labor|work|tasks|the work)"
               r"(?: between the (?:two )?(?:robots|agents))? is (?:entirely |completely |wholly )?(?:open|up to you|free|flexible|unconstrained)\b", "",
               "reaches the cooking room; the division of labour between the two robots is entirely open.", "reaches the cooking room."),
    Rewrite.of("such that the robot in question", rf",?\s*such that the {_ROBOT_NOUN} in question\b", r", and that \1",
               "visited by one robot or another, such that the robot in question afterwards reaches", "visited by one robot or another, and that robot afterwards reaches"),
    Rewrite.of("the cooking room must receive each of the four ingredients:",
               r"(^|[.;]\s*)the (?:red )?cooking room(?: [a-z ]+?)? (?:must|should|is to) receive (?:each of |all )?the (?:four )?ingredients\s*:\s*(?:that is,?\s*)?",
               r"\1", "the cooking room in the upper right must receive each of the four ingredients: that is, for every ingredient station",
               "for every ingredient station"),
    Rewrite.of("and the second after", r"\band the (second|third|fourth) (?=(?:after|before|once|then|must|should|to|goes)\b)", r"and the \1 robot ",
               "the first robot must arrive there after X, and the second after having visited Y", "the first robot must arrive there after X, and the second robot after having visited Y"),
    Rewrite.of("robot one takes ingredient one", r"\b(robot|agent|rover|ingredient|goal|key|door|spot) (?:number )?(one|two|three|four|five|six|seven)\b",
               lambda m: f"{m.group(1)} {NUMBER_WORDS[m.group(2)]}", "robot one takes ingredient one, robot two takes ingredient four",
               "robot 1 takes ingredient 1, robot 2 takes ingredient 4"),
    Rewrite.of("only the pickup is subject to the deadline", r"[;,]?\s*\bonly the (?:pick-?up|collection|gathering|first (?:step|leg|visit)|observation) "
               r"(?:is|are) (?:subject to|bound by|under) the (?:deadline|time limit)\b", "",
               "afterwards reaches the cooking room; only the pickup is subject to the deadline.", "afterwards reaches the cooking room."),
    Rewrite.of("on the left and right sides", r"\s+on the (?:left and right|two|opposite|east and west) sides\b"
               r"|\s+on the (?:left|right|east|west) (?:or|and) (?:the )?(?:right|left|west|east) sides?\b", "",
               "one of the two transmitters on the left and right sides. a transmitter on the left or right side.",
               "one of the two transmitters. a transmitter."),
    Rewrite.of("more of 4 seconds", r"\bmore of (?=\w+ ?(?:seconds?|secs?|s)\b)", "more than ", "never is more of 4 seconds without",
               "never is more than 4 seconds without"),
    Rewrite.of("paired to the identically numbered goal", r"\b(?:paired|matched|assigned) (?:to|with) the (?:identically|same|correspondingly|similarly|equally) numbered goal\b"
               r"|\bits (?:paired|matched) goal\b", "its own goal",
               "with each robot paired to the identically numbered goal, every robot reach its paired goal", "with each robot its own goal, every robot reach its own goal"),
    Rewrite.of("the goal with his same number", r"\bwith (?:his|her|its|their) (?:same |own )?number\b", "with its number",
               "each robot must arrive to the goal with his same number", "each robot must arrive to the goal with its number"),
    Rewrite.of("; rather,", r"(?<=[;.])\s*rather,\s*", " ", "no goal left empty at the end; rather, every one of them", "no goal left empty at the end; every one of them"),
    Rewrite.of("do not enter X until Y, at which point said entry", r"\b(do not enter ((?:the )?[a-z0-9 ]+?) until [^,;.]+?),?\s*at which point "
               r"(?:said|the|that|this) (?:entry|visit) (?:shall|should|must|is to|will) (?:indeed )?be (?:carried out|made|performed|undertaken|done)\b",
               r"\1, and then enter \2", "do not enter the living room until the gym, at which point said entry shall indeed be carried out.",
               "do not enter the living room until the gym, and then enter the living room."),
    Rewrite.of(", by contrast,", r",\s*(?:by contrast|in contrast|on the other hand|for their part|for its part|however),\s*(?=(?:are|is|need|needs|may|can|must)\b)", " ",
               "the bedrooms and restrooms, by contrast, are not needed.", "the bedrooms and restrooms are not needed."),
    Rewrite.of("a rover that, no more than two seconds later, reaches", r"\b(which|that|who),\s*((?:no more than|at most|not later than|no later than) "
               r"\w+ ?(?:seconds?|secs?|s) (?:later|afterwards|after)),\s*([^,;.]+)", r"\1 \3 \2",
               "visited by a rover that, no more than two seconds later, reaches a transmitter.",
               "visited by a rover that reaches a transmitter no more than two seconds later."),
    Rewrite.of("X is the destination of both robots: ... there", rf"(^|[.;]\s*)(?P<place>(?:the )?[a-z0-9 ]+?) is the (?:common |shared )?"
               rf"(?:destination|final stop|target) of (?:both|all|the two|all the|all three) {_ROBOT_NOUN}\s*:\s*(?P<rest>[^.;]*?)\bthere\b",
               r"\1\g<rest>to \g<place>", "the cooking room is the destination of both robots: the first robot must arrive there after",
               "the first robot must arrive to the cooking room after"),
    Rewrite.of("robot 1 must arrive at X after A, and robot 2 after B",
               rf"\b((?:the (?:first|second|third) )?{_ROBOT_NOUN}(?: ?\d+)?) (?:must |should |has to |is to )?(?:arrive at|arrive to|arrive in|go to|reach|enter|head to|"
               rf"make its way to) (?P<place>(?:the )?[a-z0-9 ]+?) (after|once) ([^,;.]+),\s*and ((?:the (?:first|second|third) )?{_ROBOT_NOUN}(?: ?\d+)?) "
               r"(after|once) ([^,;.]+)", r"\1 goes to \g<place> \4 \5; \6 goes to \g<place> \8 \9",
               "robot 1 must arrive at the cooking room after visiting ingredient 1, and robot 2 after visiting ingredient 4.",
               "robot 1 goes to the cooking room after visiting ingredient 1; robot 2 goes to the cooking room after visiting ingredient 4."),
    Rewrite.of("once each has made its pickup it must", r"\bonce (?:each|both|they)(?: of them| robot)? (?:has|have) (?:made (?:its|their) pick-?ups?|"
               r"done so|done that|picked (?:it|them) up|collected (?:it|them|its ingredient|their ingredients))\s*,?\s*(?:it |they )?(?=(?:must|should|has to|is to|will)\b)",
               "then each ", "and once each has made its pickup it must make its way to", "and then each must make its way to"),
    Rewrite.of("after observe he go", rf",?\s*(?<!seconds )(?<!second )(?<!secs )(?<! s )\bafter (?:observ(?:e|ing)|the observation|visiting|visit)(?: it)?,?\s*(?:he|she|it|they|the {_ROBOT_NOUN}) "
               r"(?=(?:go|goes|must|should|has to|then|reach|reaches|arrive|arrives)\b)", ", and then that robot ",
               "observed by some rover, after observe he go to a transmitter in 2 seconds", "observed by some rover, and then that robot go to a transmitter in 2 seconds"),
    Rewrite.of("only after you are going to", r"\bonly after (?=(?:you|it|the robot) (?:are going|is going|go|goes|will go|must go|can go|may go) to\b)",
               "only afterwards ", "and only after you are going to master bedroom", "and only afterwards you are going to master bedroom"),
    Rewrite.of("of the two blue rooms, the smaller one", r"(^|[.;:]\s*)of the (two|three|four) ((?:[a-z]+ )?(?:rooms|goals|keys|spots)),\s*"
               r"the (smaller|larger|bigger|greater|lesser|littler|biggest|smallest|largest|first|second|left|right)(?: one)?\b", r"\1the \4 of the \2 \3",
               "of the two blue rooms, the smaller one is to be visited before the larger one", "the smaller of the two blue rooms is to be visited before the larger one"),
    Rewrite.of("5 seconds without to go out", r"\b(seconds?|secs?|s) without (?:to )?(?:go|going|get|getting|come|coming|step|stepping) out(?: of it)?\b", r"\1",
               "you are staying inside it 5 seconds without to go out, and", "you are staying inside it 5 seconds, and"),
    Rewrite.of("it is to be visited", r"\bit is to be (visited|entered|reached|observed|occupied)\b", r"it must be \1",
               "the living room is off-limits; thereafter, it is to be visited.", "the living room is off-limits; thereafter, it must be visited."),
    Rewrite.of(", which you are never to enter", r",?\s*\bwhich (?:you are|you're|the robot is|it is) (?:never|not) to (enter|visit|go into|touch)\b"
               r"(?: (?:at any (?:time|point|moment)|ever|whatsoever))?", r", and never \1 it",
               "steering clear of the living room in the middle, which you are never to enter.",
               "steering clear of the living room in the middle, and never enter it."),
    Rewrite.of(", which remains forbidden for the whole task", r",?\s*\bwhich (?:remains|stays|is) (?:forbidden|off limits|off-limits|out of bounds|prohibited)\b",
               ", and never enter it", "you may not pass through the living room, which remains forbidden for the whole task.",
               "you may not pass through the living room, and never enter it for the whole task."),
    Rewrite.of("for five seconds, without stepping out", r"\b(seconds?|secs?|s)\s*(?:-+|,)?\s*(?:without (?:stepping|going|getting|moving|coming) out(?: of it)?|"
               r"not (?:merely|just|simply|only) (?:pass(?:ing)? through(?: it)?)|neither leaving (?:early|prematurely) nor (?:stepping|going) out"
               r"(?: midway| in between| part way| partway)?)\s*(?:-+|,)?", r"\1,",
               "hold your position within it for five seconds - without stepping out - before", "hold your position within it for five seconds, before"),
    Rewrite.of("never more than 4 seconds away from a charger", r"\b(?:never|not|no) (?:more|longer) than (\w+ ?(?:seconds?|secs?|s)) away from "
               r"(?:a|the|any|its next|their next) (?:charger|charging station|charging pad|recharge|charge)s?\b", r"recharging at least every \1",
               "everybody keeps charging - never more than 4 seconds away from a charger -", "everybody keeps charging - recharging at least every 4 seconds -"),
    Rewrite.of("with a deadline of 5 seconds for each pickup", r"\bwith an? (?:deadline|time limit) of (\w+ ?(?:seconds?|secs?|s)) for (?:each|every|the|all) "
               r"(?:pick-?ups?|collections?|gatherings?)\s*,?(?=\s*(?:get|collect|gather|pick|grab|each|all|every)\b)", r"within \1,",
               "with a deadline of 5 seconds for each pickup, get all four ingredients", "within 5 seconds, get all four ingredients"),
    Rewrite.of("as you tour the house,", r"(^|[.;]\s*)(?:as you tour|touring|while touring|in touring|on your tour of) the (?:house|home|flat|building)\s*,\s*", r"\1",
               "as you tour the house, go into every room", "go into every room"),
    Rewrite.of("once things settle down,", r",?\s*\bonce (?:things|everything|it all) (?:settles?|calms?) down\s*,?", ",",
               "so the idea is, once things settle down, all four goals", "so the idea is, all four goals"),
    Rewrite.of("from that point onward", r"\b(remain|remains|remaining|stay|stays|staying)((?: inside| there| in it| put)?) from (?:that|this) "
               r"(?:point|moment|time) (?:on|onwards?)\b", r"\1\2 forever",
               "some robot must enter it and remain inside from that point onward.", "some robot must enter it and remain inside forever."),
    Rewrite.of(", choosing the order yourself", r",?\s*\b(?:choosing|picking|deciding|setting) the (?:order|sequence)(?: of (?:the )?visits)? "
               r"(?:yourself|freely|as you like|as you wish|at will)\b", ", in any order",
               "go into every room that is neither a bedroom nor a restroom, choosing the order yourself.",
               "go into every room that is neither a bedroom nor a restroom, in any order."),
    Rewrite.of("- four rooms in total -", r"\s*(?:-+|,)\s*(?:two|three|four|five|six|seven|\d) (?:rooms|goals|keys|spots|places|stops) in (?:total|all)\s*(?:-+|,|(?=[.;]))", ",",
               "each room that is neither a bedroom nor a restroom - four rooms in total - with", "each room that is neither a bedroom nor a restroom, with"),
    Rewrite.of("and to relay each observation promptly:", r",?\s*(?:and )?(?:to )?(?:relay|transmit|send) (?:each|every|the|all) observations? "
               r"(?:promptly|quickly|swiftly|at once|fast)\s*:\s*", "; ",
               "leave no observation site unvisited, and to relay each observation promptly: within two seconds",
               "leave no observation site unvisited; within two seconds"),
    Rewrite.of("; within 2 s of observing a spot, the observing rover must reach X",
               r"(^|[.;:]\s*)within (\w+ ?(?:seconds?|secs?|s)) of (?:observing|visiting|entering|the observation|its observation)"
               r"(?: (?:a|the|each|every|that) (?:spot|observation spot|point|site))?,\s*((?:the observing|that|the) (?:rover|robot|agent)|it) "
               r"(?:must|should|has to|is to)(?: have)? (reach(?:ed)?|arrive(?:d)? at|enter(?:ed)?|get to|got to) ([^,;.]+)",
               lambda m: f"{m.group(1)}{m.group(3)} must {_bare(m.group(4))} {m.group(5)} within {m.group(2)} after observing",
               "every spot is observed; within two seconds of observing a spot, the observing rover must have reached a transmitter.",
               "every spot is observed; the observing rover must reach a transmitter within two seconds after observing."),
    Rewrite.of("dwell uninterruptedly within goal 2", r"\s*\b(?:uninterruptedly|without a break|unbrokenly)\b", "",
               "the robot must dwell uninterruptedly within goal 2 for 3 seconds", "the robot must dwell within goal 2 for 3 seconds"),
    Rewrite.of("more than 4 s at a stretch without", r"\s+at a (?:stretch|time|go)(?= without\b)", "",
               "no rover may spend more than four seconds at a stretch without stopping at a charger", "no rover may spend more than four seconds without stopping at a charger"),
    Rewrite.of("its own key (key 1, key 2 and key 3 respectively)", r"(\bits (?:own |matching |corresponding )?(?:key|door))\s*,?\s*\(?\s*(?:keys?|doors?) \d+"
               r"(?:\s*,\s*(?:(?:key|door) )?\d+)*,? and (?:(?:key|door) )?\d+ respectively\s*\)?", r"\1",
               "each stay unentered until its own key (key 1, key 2 and key 3 respectively) has been visited.",
               "each stay unentered until its own key has been visited."),
    Rewrite.of("goal2 >= 3s", r"(^|[;,.]\s*)((?:goal|room|key) ?\d+)\s+at least\s+(\d+ ?(?:seconds?|secs?|s))\b", r"\1stay in \2 for \3",
               "goal2 at least 3s; no door2 until key2", "stay in goal2 for 3s; no door2 until key2"),
    Rewrite.of("just none left unvisited", r",?\s*(?:just |but )?(?:none|no (?:goal|room|spot|key)s?) (?:left|remaining) (?:unvisited|unobserved|uncovered)\b", "",
               "any agent per goal ok, just none left unvisited.", "any agent per goal ok."),
    Rewrite.of("for every o1, o2, o3 and o4:", r"\bfor (?:every|each|all)\s+(?=[a-z]+ ?\d+(?:\s*,\s*[a-z]* ?\d+)*(?:,? and [a-z]* ?\d+)?\s*:)", "",
               "for every o1, o2, o3 and o4: some rover observes", "o1, o2, o3 and o4: some rover observes"),
    Rewrite.of("entry into X is forbidden prior to a visit to Y", r"\b(?:the )?(?:entry into|entering|access to|any visit to) ((?:the )?[a-z0-9 ]+?) "
               r"(?:is|are) (?:forbidden|prohibited|not allowed|off limits|barred|not permitted) (?:prior to|before|until) "
               r"(?:a visit to|visiting|entering|an entry into|reaching|having visited) ", r"do not enter \1 before visiting ",
               "entry into the living room is forbidden prior to a visit to the exercise room.",
               "do not enter the living room before visiting the exercise room."),
    Rewrite.of("as distinguished from the master bedroom", r",?\s*\b(?:as distinguished from|as opposed to|distinct from|not to be confused with) "
               r"(?:the )?[a-z ]+?(?=\s*(?:[,;.)]|$))", "",
               "a later visit to the bedroom coloured pink, as distinguished from the green master bedroom.",
               "a later visit to the bedroom coloured pink."),
    Rewrite.of("no visit to A, B or either restroom is required", r"\bno (?:visit|visits|entry) (?:to|into) ((?:the )?[a-z0-9 ,]+?) (?:is|are) "
               r"(?:required|needed|necessary|demanded|called for)\b", r"\1 need not be visited",
               "no visit to the master bedroom, the pink bedroom or either restroom is required.",
               "the master bedroom, the pink bedroom or either restroom need not be visited."),
    Rewrite.of("delivery to X is expected from both robots: from robot 1 after", rf"\bdelivery to ((?:the )?[a-z ]+?) is (?:expected|required|needed) from "
               rf"(?:both|all|the two|each of the two) {_ROBOT_NOUN}\s*:\s*", r"\1 should be visited by both robots: ",
               "delivery to the cooking room is expected from both robots: from robot 1 after",
               "the cooking room should be visited by both robots: from robot 1 after"),
    Rewrite.of("both robots: from robot 1 after", rf"(?<=robots: )from ({_ROBOT_NOUN} ?\d)|(?<=, and )from ({_ROBOT_NOUN} ?\d)(?= after)",
               lambda m: f"by {m.group(1) or m.group(3)}",
               "visited by both robots: from robot 1 after it has picked up ingredient 1, and from robot 2 after it",
               "visited by both robots: by robot 1 after it has picked up ingredient 1, and by robot 2 after it"),
    Rewrite.of("its matching key (key i for door i)", r"(\bits (?:own |matching |corresponding )?(?:key|door))\s*\(\s*(?:key|door) ([in]) "
               r"(?:for|opens|before|->|to|then) (?:door|key) \2\s*\)", r"\1",
               "each door remains unentered until its matching key (key i for door i) has been entered",
               "each door remains unentered until its matching key has been entered"),
    Rewrite.of("K_i before D_i", r"\b([kdg])_([in])\b", lambda m: f"{ {'k': 'key', 'd': 'door', 'g': 'goal'}[m.group(1)]} {m.group(2)}",
               "k_i before d_i; d_i blocked until k_i", "key i before door i; door i blocked until key i"),
    Rewrite.of("req'd", r"\breq'?d\b", "required", "k2 req'd, d2 forbidden until k2", "k2 required, d2 forbidden until k2"),
    Rewrite.of("don't touch no wall", r"\b(?:don't|do not|dont|never) touch no (walls?)\b", r"do not touch any \1", "don't touch no wall.", "do not touch any wall."),
    Rewrite.of("an uninterrupted dwell of three seconds", r"\ban? (?:uninterrupted|continuous|unbroken) (stay|dwell|wait|pause|sojourn)\b", r"a \1",
               "an uninterrupted dwell of three seconds in goal 2", "a dwell of three seconds in goal 2"),
    Rewrite.of("as a precondition for crossing door 2, key 2 must first be visited",
               r"\bas a (?:pre-?condition|condition|prerequisite) for (?:crossing|entering|passing through|using) ((?:the )?door ?\d+),\s*((?:the )?key ?\d+) "
               r"must (?:first )?be (?:visited|entered|collected|picked up)", r"\1 only after \2",
               "as a precondition for crossing door 2, key 2 must first be visited,", "door 2 only after key 2,"),
    Rewrite.of("let it be understood that", r"\blet it be (?:understood|known|noted|clear) that\s*", "",
               "let it be understood that no door may be crossed", "no door may be crossed"),
    Rewrite.of("crossed ahead of its key", r"\b(crossed|entered|passed|used|visited) ahead of\b", r"\1 before",
               "no door may be crossed ahead of its corresponding key", "no door may be crossed before its corresponding key"),
    Rewrite.of("subject thereto,", r"[;,]?\s*\bsubject (?:thereto|to that|to this|to these|to those|to the above)\s*,\s*", "; ",
               "never to be grazed; subject thereto, the robot shall arrive", "never to be grazed; the robot shall arrive"),
    Rewrite.of("door number i", r"\b(door|key|goal|spot) number ([in]|\d+)\b", r"\1 \2",
               "door number i stays forbidden until key number i", "door i stays forbidden until key i"),
    Rewrite.of("observing throughout the rule that", r",?\s*\b(?:observing|respecting|obeying|following|honouring|honoring)(?: throughout| at all times| always)? "
               r"the (?:rule|condition|constraint) that\b", ", and",
               "enter keys 1, 2 and 3, observing throughout the rule that a door may not be entered", "enter keys 1, 2 and 3, and a door may not be entered"),
    Rewrite.of("every goal, they are five", r",\s*they are (?=(?:two|three|four|five|six|seven|\d)(?= *[.;,]|$))", ", there are ",
               "please go to every goal, they are five.", "please go to every goal, there are five."),
    Rewrite.of("it is a standing requirement that", r"\bit is a (?:standing|permanent|general|constant|blanket) (?:requirement|rule|condition|obligation) that\b", "always,",
               "it is a standing requirement that each rover recharge", "always, each rover recharge"),
    Rewrite.of("after its pick-up, the collecting agent",
               r"\b(?:and )?after (?:its|the) (?:pick-?up|collection|gathering|observation)\s*,?\s*the (?:collecting|observing|gathering) "
               rf"{_ROBOT_NOUN}\b", "and then that robot",
               "and after its pick-up, the collecting agent must travel to", "and then that robot must travel to"),
    Rewrite.of("requires a visit from at least one rover", rf"\brequires? (?:a visit|an observation|a visitor) from (?:at least one|some|a|any|one) {_ROBOT_NOUN}\b",
               r"must be visited by some \1", "each spot requires a visit from at least one rover, who must then",
               "each spot must be visited by some rover, who must then"),
    Rewrite.of("for all three rovers, each one must reach",
               rf"\beach one (?=(?:must|should|has to|needs to|shall|will) (?:always )?(?:reach|go|visit|return|recharge|get|come|head|travel|make)\b)",
               "each robot ", "at every moment each one must reach a charging station", "at every moment each robot must reach a charging station"),
    Rewrite.of("to round things off", r"\bto (?:round|wrap|top) (?:things|it|it all|the tour|everything) (?:off|up)\b", "finally",
               "and, to round things off, the green master bedroom", "and, finally, the green master bedroom"),
    Rewrite.of("taken together,", r",\s*(?:taken together|collectively|as a team|jointly|between them),", ",",
               "provided that, taken together, the robots manage to", "provided that, the robots manage to"),
    Rewrite.of("at any point thereafter",
               r"\bat (?:any|some) (?:point|time|moment)(?: in time)? (?=(?:thereafter|afterwards?|after that|later|subsequently)\b)", "",
               "reach the kitchen within ten seconds, and at any point thereafter pay a visit", "reach the kitchen within ten seconds, and thereafter pay a visit"),
    Rewrite.of("upon doing so", r"\b(?:upon (?:doing so|doing that|having done so|that)|on (?:doing|having done) so)\b", "after doing so",
               "collect ingredient 1 and, upon doing so, head to the cooking room", "collect ingredient 1 and, after doing so, head to the cooking room"),
    Rewrite.of("both are then to", r"\bboth(?: of (?:them|you|the robots|the rovers))? (?:(are|must|should|have to|need to|will|shall|can) )?then\b",
               lambda m: f"then each {_THIRD_PERSON.get(m.group(1), m.group(1) or '')}".rstrip(),
               "the second robot the fourth; both are then to proceed", "the second robot the fourth; then each is to proceed"),
    Rewrite.of("it is within a 5-second window that", r"\bit is ((?:within|inside|in under|in less than|by|before) [^,;.]{1,40}?) that ", r"\1, ",
               "it is within a 5-second window that each of the four ingredients must be gathered",
               "within a 5-second window, each of the four ingredients must be gathered"),
    Rewrite.of("whose observation is relayed by reaching",
               r"\bwhose (?:observation|collection|pick-?up|visit) (?:is|must be|should be|has to be) (?:then |subsequently |promptly |afterwards )?"
               r"(?:relayed|reported|transmitted|sent|delivered|followed(?: up)?|completed|confirmed) (?:by|through|via) (reach|visit|enter)ing\b",
               lambda m: f"who then {m.group(1)}{'es' if m.group(1) == 'reach' else 's'}",
               "observed by some rover, whose observation is subsequently relayed by reaching one of the red transmitters",
               "observed by some rover, who then reaches one of the red transmitters"),
    Rewrite.of("recharge regularly, at least every", r"\b(recharg(?:e|es|ing)) regularly\b(?=[^.;]*\b(?:every|at least once)\b)", r"\1",
               "all rovers recharge regularly, visiting either charging station at least once in every four-second window",
               "all rovers recharge, visiting either charging station at least once in every four-second window"),
    Rewrite.of("it is to the goal ... that each robot must travel",
               r"\bit is ((?:to|in|into|at) (?:the|its|their|your) [^,;.:]{1,60}?) that ((?:you|each [a-z]+|every [a-z]+|the [a-z]+|some [a-z]+|any [a-z]+) "
               r"(?:must|should|has to|have to|is to|are to|needs? to|shall|will|may)(?: first| then| next| also)? [a-z]+(?: (?:up|out|on|over))?)\b",
               r"\2 \1", "it is to the goal bearing its own number that each robot must travel: the first",
               "each robot must travel to the goal bearing its own number: the first"),
    Rewrite.of("send the robots to the goals in numerical correspondence",
               rf"\b(?:send|direct|dispatch|move|take|bring|get|match|pair|assign) (?:the |all |all the |both |each of the )?{_ROBOT_NOUN} to (?:the |their )?goals? "
               r"(?:in numerical correspondence|by number|by index|by matching numbers?|according to (?:their )?numbers?|number for number|one to one by number)\b"
               r"(,? so that\b)?",
               lambda m: f"each {m.group(1)} goes to its own goal{':' if m.group(2) else ''}", "send the robots to the goals in numerical correspondence: the first robot",
               "each robot goes to its own goal: the first robot"),
    Rewrite.of("taking as long as required",
               r",?\s*taking (?:as long|as much time|all the time) as (?:is )?(?:required|needed|necessary|you (?:like|want|need|wish))\s*(?=,)", "",
               "then, taking as long as required, continue to the dining room", "then, continue to the dining room"),
    Rewrite.of("it is in the following order that the rooms must be reached:",
               r"\bit is in (?:the following|this|that|the given|the listed) (?:order|sequence) that (?:the )?(?:rooms|places|regions|areas|stops|locations) "
               r"(?:must|should|are to|have to|need to|shall) be (?:reached|visited|entered|toured)\s*:", "in this order:",
               "it is in the following order that the rooms must be reached: the gym", "in this order: the gym"),
    Rewrite.of("access rule:", r"(^|[.;]\s*)(?:the )?(?:access|door|key|safety|movement|general|main|extra|additional|standing|ordering) "
               r"(?:rules?|constraints?|conditions?|requirements?|restrictions?)\s*:", r"\1",
               "in any order. access rule: door 1 is forbidden until key 1", "in any order.  door 1 is forbidden until key 1"),
    Rewrite.of("key 1 then door 1", r"\bkey ?(\d+) (?:then|->|>|first,? then) door ?\1\b", r"key \1 before door \1",
               "keys before doors pls, key 1 then door 1 etc", "keys before doors pls, key 1 before door 1 etc"),
    Rewrite.of("(all keys)", r"\(\s*(?:all|every|each|incl\.?|including all) (?:the )?keys?(?: (?:too|as well|included|required|needed|collected))?\s*\)", "",
               "key3 before door3 (all keys)", "key3 before door3 "),
    Rewrite.of("ingredient stations - 1, 2, 3 and 4 -",
               r"\b(ingredient|goal|key|door|spot|observation spot)(?: stations?| spots?| areas?| regions?| alcoves?)? -+ ((?:\d+, )*\d+,? and \d+) -+",
               _listed_numbers,
               "all four blue ingredient stations - 1, 2, 3 and 4 - must be visited", "all four blue ingredients 1 and 2 and 3 and 4 must be visited"),
    Rewrite.of("it falls to the first robot to gather", rf"\bit (?:falls|is up|is left) to (the [a-z]+ {_ROBOT_NOUN}|{_ROBOT_NOUN} \d+) to\b",
               r"\1 must", "it falls to the first robot to gather ingredient 1", "the first robot must gather ingredient 1"),
    Rewrite.of("and to the second to gather", rf"\band to (the (?:first|second|third|fourth)(?: {_ROBOT_NOUN})?|{_ROBOT_NOUN} \d+) to (?=[a-z]+ )",
               lambda m: f"and {m.group(1)}{'' if m.group(2) or m.group(3) else ' robot'} must ",
               "the first robot must gather ingredient 1 and to the second to gather ingredient 4",
               "the first robot must gather ingredient 1 and the second robot must gather ingredient 4"),
    Rewrite.of("keeping every rover's time away from the chargers to 4 seconds at most",
               rf"\bkeep(?:ing)? (?:every|each) {_ROBOT_NOUN}(?:'s| s) time away from (?:the |a |its )?(?:chargers?|charging stations?|stations?) "
               r"(?:to|under|below|within) (\w+ ?(?:s|secs?|seconds?)) at most\b", r"every \1 recharges at least every \2",
               "keeping every rover's time away from the chargers to 4 seconds at most, have", "every rover recharges at least every 4 seconds, have"),
    Rewrite.of("never letting more than 4 s pass before their next visit to",
               r"\bnever letting more than (\w+ ?(?:s|secs?|seconds?)) (?:pass|go by|elapse) before (?:their|its|the|a) next (?:visit|stop|trip) (?:to|at) (?:a |an |the )?",
               r"visiting at least every \1 a ", "keep recharging, never letting more than 4 s pass before their next visit to a green station",
               "keep recharging, visiting at least every 4 s a green station"),
    Rewrite.of("at intervals of no more than 4 seconds",
               r"\bat intervals of (?:no more than|at most|not more than|under|less than) (\w+ ?(?:s|secs?|seconds?))\b",
               r"at least every \1", "all three rovers recharge at intervals of no more than 4 seconds", "all three rovers recharge at least every 4 seconds"),
    Rewrite.of("at some pt", r"\bat some (?:pt|pnt)\b\.?", "at some point", "each needs a bot there at some pt.", "each needs a bot there at some point"),
    Rewrite.of("= ur call", r"\s*=\s*(?=(?:ur|your|you r) (?:call|choice|pick)\b)", " is ", "who takes which = ur call", "who takes which is ur call"),
    Rewrite.of("bot1>g1", r"\b((?:bot|robot|rover|agent|a|r) ?\d+)\s*>\s*((?:g|goal) ?\d+)\b", r"\1 to \2", "bot1>g1 / bot2>g2", "bot1 to g1 / bot2 to g2"),
    Rewrite.of("bot1 to g1 / bot2 to g2", r"(?<=[0-9])\s+/\s+(?=(?:bot|robot|rover|agent|a|r) ?\d+ (?:(?:to|->|goes|go)\b|(?:g|goal) ?\d))", ", ",
               "bot1 to g1 / bot2 to g2", "bot1 to g1, bot2 to g2"),
    Rewrite.of("any bot per goal", rf",?\s*(?:any|some) (?:bot|{_ROBOT_NOUN}) per goal\s*(?=[,.;]|$)", "",
               "all 4 blue goals taken, any bot per goal, parked there for good.", "all 4 blue goals taken, parked there for good."),
    Rewrite.of("your next destination is X", r"\b(?:your|the|its|their) (?:next|following|subsequent) (?:destination|stop|port of call|target) "
               r"(?:is|should be|will be|must be|shall be)\b", "then go to",
               "having reached it, your next destination is the bedroom", "having reached it, then go to the bedroom"),
    Rewrite.of("after which X should be your next destination",
               r"\bafter which (the [a-z -]+?) (?:should|must|will|is to|shall) be your (?:next|following|subsequent) (?:destination|stop|port of call|target)\b",
               r"after which \1 should be visited", "after which the master bedroom should be your next destination",
               "after which the master bedroom should be visited"),
    Rewrite.of("pay a five-second visit to X",
               r"\b(?:pay|make) (?:a|an) ((?:\d+|[a-z]+)[- ](?:seconds?|secs?|s))[- ](?:long )?(?:visit|stop|call|stay|halt|pause) (?:to|in|at|inside) ",
               lambda m: f"stay for {m.group(1).replace('-', ' ')} in ", "kindly pay a five-second visit to the red restroom, after which",
               "kindly stay for five second in the red restroom, after which"),
    Rewrite.of("one of those two, A or B", r"\bone of (?:those|these|the following|the) (?:two|2)(?: rooms| places)?\s*[,:]\s*(?=[a-z ]+? or )", "either ",
               "first hit one of those two, kitchen or dining, and then", "first hit either kitchen or dining, and then"),
    Rewrite.of("your itinerary is a strict sequence of three stops:",
               r"\b(?:your |the |this )?(?:itinerary|route|tour|plan|path|trip) is an? (?:strict |fixed |set |ordered )?(?:sequence|succession|series) of "
               r"(?:two|three|four|five|\d) (?:stops|visits|rooms|destinations|legs)\s*:", "in this order:",
               "your itinerary is a strict sequence of three stops: the exercise room", "in this order: the exercise room"),
    Rewrite.of("big one:", r"^(?:ok |so |okay )?(?:big|quick|easy|simple|small|last|final|fun|new|long) one\s*:", "",
               "big one: visit every goal", " visit every goal"),
    Rewrite.of("which robot handles which ingredient is for you to decide",
               r"[,;.]?\s*\bwhich (?:robot|rover|agent|bot) (?:handles|takes|does|gets|collects|reaches|visits|covers|observes|goes to) which "
               r"(?:ingredient|goal|spot|one|station|place)s? (?:is (?:for you to decide|up to you|your call|left (?:entirely |completely )?(?:open|to you)|your choice|"
               r"not important|irrelevant|free|open)|does not matter|doesn't matter|doesn t matter)\b", "",
               "the cooking room. which robot handles which ingredient is for you to decide.", "the cooking room."),
    Rewrite.of("1 gets ingredients 1",
               r"(?<=[,:] )(\d) ((?:gets|takes|grabs|fetches|collects|goes to) [a-z]+ \d+),? and (\d) (?=(?:gets|takes|grabs|fetches|collects|goes to)\b)",
               r"robot \1 \2 and robot \3 ", "hey bots, 1 gets ingredients 1 and 2 gets ingredients 4",
               "hey bots, robot 1 gets ingredients 1 and robot 2 gets ingredients 4"),
    Rewrite.of("after you observe something", r"\b(observ(?:e|es|ed|ing)) (?:something|anything|one|it)\b(?= (?:get|go|reach|head|you|then|,))", r"\1 a spot",
               "after you observe something get to either transmitter", "after you observe a spot get to either transmitter"),
    Rewrite.of("any rover may perform either",
               rf"[;,.]?\s*\bany {_ROBOT_NOUN} (?:may|can|is free to|is allowed to) (?:perform|do|make|handle|take|carry out|fill|occupy|reach|cover) "
               r"(?:either|any|each|them|it|both)(?: (?:of them|one|spot|ingredient|goal|station|observation))?\b", "",
               "o2 and o3; any rover may perform either. meanwhile", "o2 and o3. meanwhile"),
    Rewrite.of("keeping all three rovers on a strict recharging schedule: a charging station",
               rf"\bkeep(?:ing)? ((?:all|the) (?:three |four |two )?{_ROBOT_NOUN}|every {_ROBOT_NOUN}|each {_ROBOT_NOUN}) on a (?:strict |regular |tight |fixed )?"
               r"(?:recharging|charging) (?:schedule|regime|routine|cycle|rota)\s*:\s*(?:a |one )?(?:charging station|charger|station|recharge|charge)",
               r"\1 recharge", "keeping all three rovers on a strict recharging schedule: a charging station at least every 4 seconds",
               "all three rovers recharge at least every 4 seconds"),
    Rewrite.of("no blue goal should go unvisited",
               r"\bno ((?:[a-z]+ )?(?:goal|spot|ingredient|room|key|station|observation spot)(?: [a-z ]+?)?) (?:(?:should|must|may|can|shall|is to) )?"
               r"(?:go|goes|be left|is left|remain|remains|stay|stays) (?:unvisited|unobserved|unreached|uncollected|untouched|unoccupied)\b",
               r"every \1 must be visited", "no blue goal on the top wall should go unvisited.", "every blue goal on the top wall must be visited."),
    Rewrite.of("sm blue rm", r"\b(sm|lg|lrg|sml)\b(?= (?:[a-z]+ )?(?:rm|room)\b)", lambda m: "small" if m.group(1) in {"sm", "sml"} else "large",
               "sm blue rm 1st, then lg blue rm", "small blue rm 1st, then large blue rm"),
    Rewrite.of("the lager blue room", rf"\blager (?=(?:{_COLOUR_WORDS}) )", "larger ", "then the lager blue room", "then the larger blue room"),
    Rewrite.of("that transmits - i.e. enters t1 or t2 -",
               r"\b(transmit(?:s|ting)?|relay(?:s|ing)?|report(?:s|ing)?)\s*[-,]?\s*(?:that is|i\.?e\.?|namely|in other words),?\s*"
               r"(?=(?:enters?|entering|reaches|reaching|visits?|visiting|goes to|going to)\b)", "",
               "some rover that transmits - i.e. enters t1 or t2 - within two seconds", "some rover that enters t1 or t2 - within two seconds"),
    Rewrite.of("that enters X within 2 s of observing", r"\b(?:that|who|which) ((?:[a-z0-9]+ ){1,6}?)[-,]?\s*(within (?:\d+|[a-z]+) ?(?:seconds?|secs?|s)) "
               r"(?:of|after) (?:observing|its observation|the observation|having observed|the visit)(?: it| a spot| the spot| one)?\b",
               r"who then \1\2", "some rover that enters t1 or t2 - within two seconds of observing.", "some rover who then enters t1 or t2 within two seconds."),
    Rewrite.of("some robot that, within the next 2 s, reaches X",
               r"\b(?:that|who|which),\s*within (?:the next |the following )?((?:\d+|[a-z]+) ?(?:seconds?|secs?|s)),\s*([^,.;()]+)",
               r"who then \2 within \1", "each by some robot that, within the next 2 s, reaches a transmitter (t1 or t2).",
               "each by some robot who then reaches a transmitter  within 2 s(t1 or t2)."),
    Rewrite.of("the upper-left and lower-right observation spots (o2 and o3)",
               r"\bthe [a-z -]+? (?:observation spots|spots|goals|keys|doors|ingredients|stations) \(\s*([a-z]+\d+(?:\s*,\s*[a-z]+\d+)*,?\s+and\s+[a-z]+\d+)\s*\)", r"\1",
               "that the upper-left and lower-right observation spots (o2 and o3) each be observed", "that o2 and o3 each be observed"),
    Rewrite.of("both visits are mandatory, and in that order",
               r"[.;,]\s*both (?:visits|stops|of them) are (?:mandatory|required|compulsory|needed|necessary|obligatory)"
               r"(?:,? and (in (?:that|this|the given) order))?(?=\s*(?:[.;]|$))", lambda m: f", {m.group(1)}" if m.group(1) else "",
               "then continue to the dining room. both visits are mandatory, and in that order.", "then continue to the dining room, in that order."),
    Rewrite.of("as for the doors, treat each as impassable until",
               r"\b(?:(?:as for|regarding|concerning|as regards|with regard to) (?:the |all )?(?:[a-z0-9]+ )?doors?,\s*)?(?:you (?:must|should) )?treat "
               r"(?:each|every one|them|each one|it|every door|each door|all doors|the doors|doors \d+ ?(?:-|to|through) ?\d+|doors \d+(?: and \d+)+)"
               r"(?: of them)? as (?:impassable|closed|locked|shut|off[- ]limits|forbidden|out of bounds|blocked)(?= until\b)", "do not enter any door",
               "as for the seven doors, treat each as impassable until you have entered its matching key",
               "do not enter any door until you have entered its matching key"),
    Rewrite.of("in that order please", r"\b(in (?:this |that |the given |the same |the listed |strict |exact |precisely that |precisely this )?order)"
               r"\s*,?\s*(?:please|pls|plz|thanks|thank you|thx|ok|okay)\b", r"\1",
               "kitchen, gym, bedroom in that order please", "kitchen, gym, bedroom in that order"),
    Rewrite.of("X is your eventual destination, but before you get there, Y",
               r"\b(the [a-z ]+?) is your (?:eventual |final |ultimate |last )?destination,? but before (?:you get there|getting there|reaching it|you reach it|that),?\s*"
               r"(?:you must |you need to |you have to |you should |first )*(?:pass through|visit|go to|stop at|call at|enter|go through) ([^.;]+)",
               r"first visit \2, then finally \1", "the bedroom is your eventual destination, but before you get there, you must pass through the kitchen.",
               "first visit the kitchen, then finally the bedroom."),
    Rewrite.of("is visited after that restroom", r"\b((?:is|be|are|gets|get) (?:visited|entered|reached)) after (?:that|this) "
               r"(?=(?:[a-z]+ )?(?:restroom|room|kitchen|bedroom|spot|goal|key|door|station|ingredient|transmitter)s?\b)",
               r"\1 after the ", "the kitchen is visited after that restroom", "the kitchen is visited after the restroom"),
    Rewrite.of("having picked up the key before ever going through the door",
               r",?\s*having (?:first )?(?:picked up|collected|grabbed|gotten|got|obtained|entered|visited) ((?:the [a-z ]*?key|key ?\d+)) before (?:ever )?"
               r"(?:going|passing|walking|moving|stepping|getting) (?:through|into) ((?:the [a-z ]*?door|door ?\d+))",
               r", and do not enter \2 until \1", "hold there for three seconds, having picked up the second key before ever going through the second door.",
               "hold there for three seconds, and do not enter the second door until the second key."),
    Rewrite.of("delivers what it gathered to",
               r"\b(?:deliver|bring|take|carr(?:y|ie))s? (?:what|whatever) (?:it|they|he|she) (?:has |have )?(?:gathered|collected|picked up|fetched|got|grabbed) to\b",
               "goes to", "a robot that subsequently delivers what it gathered to the cooking room", "a robot that subsequently goes to the cooking room"),
    Rewrite.of("every ingredient, once picked up, is brought by its collector to",
               r",?\s*(?:(?:making sure|ensuring|and make sure|so) that )?\b(?:every|each) ingredient,? once (?:picked up|collected|gathered|grabbed|fetched),? "
               r"(?:is|must be|gets|should be) (?:brought|taken|carried|delivered) by (?:its|the|that) (?:collector|gatherer|picker|robot|collecting robot) to\b",
               ", and that robot must then go to",
               "gather ingredients 1 to 4, making sure that every ingredient, once picked up, is brought by its collector to the cooking room.",
               "gather ingredients 1 to 4, and that robot must then go to the cooking room."),
    Rewrite.of("for o1, o2, o3 and o4, some rover should observe the spot and then",
               r"\bfor ((?:[a-z]+\d+, )+[a-z]+\d+,? and [a-z]+\d+),\s*some (rover|robot|agent) (?:should|must|has to|is to|needs to) (?:observe|visit|cover) (?:the|that|each|it|this) "
               r"(?:spot )?and then\b", r"each of \1 must be observed by some \2, who then",
               "for o1, o2, o3 and o4, some rover should observe the spot and then transmit", "each of o1, o2, o3 and o4 must be observed by some rover, who then transmit"),
    Rewrite.of("a transmitter, left or right, inside two seconds",
               r",\s*(?:left or right|either one|either of them|whichever|either)\s*,\s*(?=(?:inside|within|in)\b)", " ",
               "it must enter a transmitter, left or right, inside two seconds.", "it must enter a transmitter inside two seconds."),
    Rewrite.of("by some rover each one", rf"\bby (some|a|any|one) {_ROBOT_NOUN} each(?: one)?\b", r"each by \1 \2",
               "the observation spot 2 and 3 must be observe by some rover each one.", "the observation spot 2 and 3 must be observe each by some rover."),
    Rewrite.of("each observation followed within 2 s by that rover entering X",
               r"(?:,?\s*with |;\s*(?:and )?|,\s*and )?\beach observation (?:must be |is |being |should be )?followed within ((?:\d+|[a-z]+) ?(?:s|secs?|seconds?)) by "
               r"(?:that|the same|the observing|the) (?:rover|robot|agent) (?:entering|arriving at|reaching|visiting|going to) ([^;.]+?)(?=\s*(?:[;.]|,\s*(?:and|while)\b|$))",
               r"; after observing a spot, the observing robot must reach \2 within \1",
               "every spot, with each observation followed within 2 s by the same rover arriving at a transmitter.",
               "every spot; after observing a spot, the observing robot must reach a transmitter within 2 s."),
    Rewrite.of("the first robot collects from station 1, the second from station 4",
               r"\bthe first (?P<noun>robot|rover|agent) (?P<verb>[a-z]+)(?P<prep> from| at| to)? (?P<what>[^,;]+?), the second(?! (?:robot|rover|agent))"
               r"(?P<prep2> from| at| to)? (?=[a-z]+ (?:station |region )?\d)",
               lambda m: (f"the first {m['noun']} {m['verb']}{m['prep'] or ''} {m['what']}, "
                          f"the second {m['noun']} {m['verb']}{m['prep2'] or m['prep'] or ''} "),
               "the first robot collects from ingredient station 1, the second from ingredient station 4, and",
               "the first robot collects from ingredient station 1, the second robot collects from ingredient station 4, and"),
    Rewrite.of("and each, after collecting, must",
               r",?\s*and (?:each|both)(?: of you| of them)?,?\s*(?:after|upon|once) (?:collecting|fetching|grabbing|picking up|getting|gathering)(?: it| theirs| yours| its own)?,\s*",
               ", then each ", "the second from station 4, and each, after collecting, must make its way", "the second from station 4, then each must make its way"),
    Rewrite.of("on a charging schedule that never lets four seconds pass without a recharge",
               rf"\bkeep(?:ing)? (every {_ROBOT_NOUN}|each {_ROBOT_NOUN}|all (?:three |the )?{_ROBOT_NOUN}) on a (?:charging|recharging) (?:schedule|regime|routine|cycle) that never lets "
               r"((?:\d+|[a-z]+) (?:s|secs?|seconds?)) (?:pass|go by|elapse) without a (?:recharge|charge|charging stop|visit to a charger)\b",
               r"\1 recharges at least every \5", "while keeping every rover on a charging schedule that never lets four seconds pass without a recharge",
               "while every rover recharges at least every four seconds"),
    Rewrite.of("recharge interval 4s max",
               r"\brecharg(?:e|ing) interval (?:of )?((?:\d+|[a-z]+) ?(?:s|secs?|seconds?)) (?:max|maximum|at most)\b", r"recharge at least every \1",
               "obs: o2 + o3 (anyone). recharge interval 4s max, all rovers", "obs: o2 + o3 (anyone). recharge at least every 4s, all rovers"),
    Rewrite.of("inside a five-second deadline", r"\b(?:inside|within|under|in|by) (?:an? )?((?:\d+|[a-z]+))[- ]second deadline\b", r"within \1 seconds",
               "each one inside a five-second deadline and by any robot", "each one within five seconds and by any robot"),
    Rewrite.of("without to visit", r"\bwithout to (visit|go|enter|reach|recharge|charge|pass|stop)\b",
               lambda m: f"without {m.group(1).removesuffix('e') if m.group(1).endswith('ge') else m.group(1)}ing",
               "never stays more than 4 seconds without to visit a charging station", "never stays more than 4 seconds without visiting a charging station"),
    Rewrite.of("that it refrain from", r"\bthat it (?=(?:refrain|never|avoid|keep|stay|not|remain)s?\b)", "that the robot ",
               "and equally essential that it refrain at all times from entering the living room",
               "and equally essential that the robot refrain at all times from entering the living room"),
    Rewrite.of("never he enter", r"\b(?:he|she)\b(?= (?:must|should|has to|have to|can|will|may|enters?|goes?|visits?|needs? to)\b)", "the robot",
               "never he enter the dining room. after that he have to go", "never the robot enter the dining room. after that the robot have to go"),
    Rewrite.of("each robot has its own assigned destination, matching its number:",
               rf"\beach {_ROBOT_NOUN} has (?:its own |a |an )?(?:assigned |designated |allotted )?(?:destination|goal|target)(?:,? (?:matching|with|bearing) its (?:own )?number)?\s*:",
               "", "each robot has its own assigned destination, matching its number: a1 must reach g1", " a1 must reach g1"),
    Rewrite.of("every goal region (1, 2, 3 and 4)", r"\b(goal|key|door|ingredient)(?: regions?| areas?| stations?)? \(\s*((?:\d+, )*\d+,? and \d+)\s*\)",
               _listed_numbers,
               "ensure that every goal region (1, 2, 3 and 4) is eventually entered", "ensure that every goals 1 and 2 and 3 and 4 is eventually entered"),
    Rewrite.of("the one that observes",
               r"\bthe one (that|who|which) (?=(?:observes|observed|collects|collected|gathers|gathered|picks|picked|fetches|fetched)\b)",
               r"the robot \1 ", "any rover's fine, but the one that observes has to reach", "any rover's fine, but the robot that observes has to reach"),
    Rewrite.of("within 2 s of observing a spot, X",
               r"\bwithin ((?:\d+|[a-z]+) ?(?:s|secs?|seconds?)) of (observing|collecting|gathering|picking up|visiting|reaching) "
               r"((?:a|each|any|the|its|every) (?:spot|ingredient|place|one|goal|station))\s*,\s*"
               r"((?:the|that) (?:observing|collecting|same|visiting) (?:robot|rover|agent)[^.;]*?)(?=\s*(?:,\s*(?:and|while|but|whereas)\b|[.;]|$))",
               r"after \2 \3, \4 within \1",
               "within 2 s of observing a spot, the observing robot must be at either transmitter.",
               "after observing a spot, the observing robot must be at either transmitter within 2 s."),
)
"""Wordings said again in words the reader knows: 'someone', 'the catch is', 'only after A may you B'."""

CONTRACTIONS: tuple[Rewrite, ...] = (
    Rewrite.of("won't", r"\bwon't\b", "will not", "it won't enter", "it will not enter"),
    Rewrite.of("can't", r"\bcan't\b", "can not", "you can't enter", "you can not enter"),
    Rewrite.of("shan't", r"\bshan't\b", "shall not", "you shan't enter", "you shall not enter"),
    Rewrite.of("n't", r"n't\b", " not", "don't enter", "do not enter"),
    Rewrite.of("'ve", r"'ve\b", " have", "you've visited", "you have visited"),
    Rewrite.of("'re", r"'re\b", " are", "you're done", "you are done"),
    Rewrite.of("'ll", r"'ll\b", " will", "you'll visit", "you will visit"),
    Rewrite.of("'d", r"'d\b", " would", "i'd like", "i would like"),
    Rewrite.of("'m", r"'m\b", " am", "i'm done", "i am done"),
    Rewrite.of("let's", r"\blet's\b", "let us", "let's go", "let us go"),
    Rewrite.of("it's",
               r"\b(it|that|there|what|who|here|this|everything|all|order|whichever|which|one|where)'s\b", r"\1 is",
               "any order's fine", "any order is fine"),
    Rewrite.of("possessive 's", r"(?<=[a-z0-9])'s(?=\s+[a-z])", f" {POSSESSIVE}",
               "a door's key", f"a door {POSSESSIVE} key"),
    Rewrite.of("other 's", r"'s\b", "", "the key is door 1's", "the key is door 1"),
    Rewrite.of("plural possessive", r"s'(\s|$)", r"s\1", "the robots' rooms", "the robots rooms"),
)
"""Contractions and possessives: "won't", "you're", "a door's key"."""


REMARKS: tuple[Rewrite, ...] = (
    Rewrite.of("does not matter which",
               r",?\s*(?:and )?(?:it )?(?:(?:does|do|dose|dosen|doesn|dont|doesnt) not|no) matter (?:which|who|whichever)"
               r"(?: [a-z]+){0,4}?\s*(?=[,;.)]|$)", "",
               "the kitchen or the gym, does not matter which, then the bedroom", "the kitchen or the gym, then the bedroom"),
    Rewrite.of("which robot is no problem", r"\s*,?\s*\b(?:which|what|whichever) (?:robot|rover|agent|one|bot) (?:it is |goes )?(?:(?:is|does it) )?"
               r"(?:no problem|not a problem|not important|of no importance|free|your choice|up to you)\b", "",
               "every goal must have some robot to reach it, which robot is no problem.", "every goal must have some robot to reach it."),
    Rewrite.of("u get the idea", r"\s*,?\s*\b(?:you|u|ya) get the (?:idea|picture|point|gist|drift)\b", "",
               "robot 1 to goal 1, robot 2 to goal 2, you get the idea, same for 3 and 4",
               "robot 1 to goal 1, robot 2 to goal 2, same for 3 and 4"),
    Rewrite.of("only that some agent does and that",
               r"\s*,?\s*\bonly that (?:some|one|an?|any) (?:agent|robot|rover)(?: or another)? does(?: so)?\s*,?\s*(?:and )?that\b",
               ", and", "any agent may fetch it, only that some agent does and that this same agent later reaches the cooking room",
               "any agent may fetch it, and this same agent later reaches the cooking room"),
    Rewrite.of("at your earliest convenience",
               r",?\s*\b(?:at your (?:earliest )?convenience|at (?:your |its |their )?leisure|in (?:its|your|their) own (?:good )?time)\b,?",
               "", "from there, at your earliest convenience, go to the gym", "from there go to the gym"),
    Rewrite.of("door 2 is off until", r"\b(is|are|stays?|remains?) off (?=(?:until|till|before|unless)\b)", r"\1 off limits ",
               "door 2 is off until you get key 2", "door 2 is off limits until you get key 2"),
    Rewrite.of("stay off limits", r"\b(stay|stays|staying|remain|remains|remaining) off[- ]limits\b", r"\1 forbidden",
               "doors stay off-limits till you have hit their keys", "doors stay forbidden till you have hit their keys"),
    Rewrite.of("not only ... but", r"\bnot only ((?:[a-z]+ ){0,4}?)but(?: also)?\b", r"\1and",
               "the living room not only becomes permissible but must be entered", "the living room becomes permissible and must be entered"),
    Rewrite.of("the following must hold",
               r"\b(?:all of )?(?:the following|this|these|each of these)(?: conditions?| requirements?| rules?| assignments?| tasks?| steps?)? "
               r"(?:must|should|shall|has to|have to|needs? to|is to|are to|are) (?:hold|be true|be met|be satisfied|apply|be achieved|"
               r"be accomplished|be carried out|be ensured|be done)(?: true)?(?:,? (?:in any order|in any arrangement you see fit))?"
               r"( for| of)?\b", r"\1",
               "the following must hold for each of the ingredients: some robot", " for each of the ingredients: some robot"),
    Rewrite.of("your mission, should you accept it,",
               r"\b(?:your|the) (?:mission|task|assignment),? should you (?:choose to )?accept it\b,?", "your mission",
               "your mission, should you accept it: collect all five keys", "your mission: collect all five keys"),
    Rewrite.of("the following conditions govern your route:",
               r"(^|[.;]\s*)(?:consider )?the following (?:two |three |four )?(?:conditions|requirements|rules|constraints|stipulations)"
               r"(?: govern (?:your|the) (?:route|task|run|mission))?\s*:", r"\1",
               "the following conditions govern your route: (1) the gym", " (1) the gym"),
    Rewrite.of("without having first entered", r"\bwithout having (?:first |ever |previously |already )?(?:entered|visited|gone into|"
               r"gone through|strayed into|wandered into|set foot in|stepped into|passed through|been in|been to|been inside)\b",
               "without first entering", "reach the gym without having first strayed into the living room",
               "reach the gym without first entering the living room"),
    Rewrite.of("at some moment after this", r"\bat some (?:moment|point|time|stage) (?:after|following) (?:this|that|it)\b"
               r"(?! (?:has|had|have|is|was|did|does|gets|got|reaches|reached|enters|entered)\b)", "after that",
               "second, that at some moment after this, the dining room be reached", "second, that after that, the dining room be reached"),
    Rewrite.of("before it you do not enter", r"\bbefore (?:it|that|this),? (you (?:do not|must not|may not|should not|cannot|can not|never) "
               r"[^,;.]+)", r"\1 beforehand", "you must take key 2, and before it you do not enter door 2.",
               "you must take key 2, and you do not enter door 2 beforehand."),
    Rewrite.of("before you have it", r"\b(before|until|till) you (?:have|have got|hold|possess|got) (?:it|that|them|one)\b|\b(before) you (?:have )?done (?:so|that|it)\b",
               lambda m: "beforehand" if "before" in (m.group(1), m.group(2)) else f"{m.group(1)} then",
               "grab key 2, and do not go through door 2 before you have it, nor door 3 before you have done so",
               "grab key 2, and do not go through door 2 beforehand, nor door 3 beforehand"),
    Rewrite.of("without a break", r"\s*\bwithout (?:a |any )?(?:break|pause|gap)s?\b", "",
               "three seconds spent without break inside goal 2", "three seconds spent inside goal 2"),
    Rewrite.of(", if at all,", r",\s*if at all\s*,", ",", "entering door 2, if at all, only after that key",
               "entering door 2, only after that key"),
    Rewrite.of(": these are the whole of the requirements",
               r"\s*[:;,.]?\s*\b(?:these|that|this|those|such) (?:are|is) (?:the whole of |all of |all |the sum of )?(?:the |your |my )?"
               r"(?:requirements?|rules?|conditions?|constraints?|tasks?|instructions?|obligations?|orders?)\b", "",
               "door 2 untouched until then: these are the whole of the requirements.", "door 2 untouched until then."),
    Rewrite.of("be it known that", r"(^|[.;,]\s*)(?:be it known|let it be (?:known|recorded|noted)|it is imperative|it is essential|"
               r"it is required|note well) that\b", r"\1", "be it known that the kitchen is out of bounds", " the kitchen is out of bounds"),
    Rewrite.of("four in number", r",\s*(\w+) in (?:number|total|all)\s*,", r", there are \1,",
               "every goal, four in number, be visited", "every goal, there are four, be visited"),
    Rewrite.of("your call, just do one", r",\s*(?:your call|your choice|up to you)\s*,\s*(?:just )?(?:do|pick|visit|hit) (?:one|either)\b", "",
               "kitchen or dining room, your call, just do one. then the pink bedroom", "kitchen or dining room. then the pink bedroom"),
    Rewrite.of("two deliveries are expected:", r"(^|[.;]\s*)(?:two|three|four|\d) (?:deliveries|trips|runs|pickups|jobs) (?:are|is) "
               r"(?:expected|required|needed|wanted|to be made)\s*:", r"\1", "two deliveries are expected: robot 1 takes", " robot 1 takes"),
    Rewrite.of("until time 20 you reach", r"(^|[.;]\s*)until (time \d+) (?=you (?:reach|go|get|arrive|enter|visit)\b)", r"\1by \2 ",
               "until time 20 you reach the yellow toilet", "by time 20 you reach the yellow toilet"),
    Rewrite.of("seconds of the run", r"\b(seconds?|secs?) (?:of|into) the (?:run|task|mission|episode)\b", r"\1",
               "within the opening ten seconds of the run", "within the opening ten seconds"),
    Rewrite.of("needless to say", r",?\s*\b(?:needless to say|it goes without saying|of course|naturally|obviously)\b,?", " ",
               "the walls, needless to say, must never be touched", "the walls  must never be touched"),
    Rewrite.of("your tour should include",
               r"\b(?:your|the) (?:tour|itinerary|route|trip|journey|circuit|round)(?:,? if you would(?: be so kind)?,?)? "
               r"(?:should|ought to|must|is to|will|shall|needs to|has to) (?:include|take in|cover|comprise|encompass|"
               r"contain|feature|pass through)\b", "visit",
               "your tour should take in the kitchen", "visit the kitchen"),
    Rewrite.of("it matters not in what order", r"\b(?:it )?matters not (?:in )?(?:what|which) order\b|\bwhich order,? (?:is )?not important\b|"
               r"\b(?:it is |it's )?not important (?:in )?(?:what|which) order\b|"
               r"\bmix (?:'?em|them) up(?: however(?: you like)?)?\b", "in any order",
               "it matters not in what order, but all three be reached", "in any order, but all three be reached"),
    Rewrite.of("which one is not important",
               r",?\s*(?:and )?which (?:one|robot|rover|agent)(?: of them| it is| it)? (?:is not|does not|is of no) "
               r"(?:important|importance|matter|relevant|relevance)\s*(?=[,;.)]|$)", "",
               "each one collected by a robot, which one is not important, then", "each one collected by a robot, then"),
    Rewrite.of("either will do",
               r"(?:,|\s-+)?\s*\(?\s*(?:either|any|either one|any one|either of them|either of the two|any of them|any of the two|"
               r"any robot|any rover|any agent)(?: one)? (?:will do|is fine|is ok|is okay|works|is good|is acceptable)\s*\)?"
               r"\s*(?=[,;.]|-+\s|$)", " ", "reach a transmitter (either will do).", "reach a transmitter ."),
    Rewrite.of("by the end, X has been entered",
               r"\b(?:by|before) the end(?: of the (?:run|task|mission|episode|trip|plan|day))?\s*,?\s*"
               r"(?=(?:[a-z0-9]+ ){1,6}?(?:has|have) been (?:entered|visited|reached|observed|collected|covered)\b)", "",
               "by the end of the run, every goal region has been entered by some robot",
               "every goal region has been entered by some robot"),
    Rewrite.of("regardless of assignment",
               r",?\s*\b(?:regardless|irrespective) of (?:the |which )?(?:assignment|allocation|pairing|robot|rover|agent)s?"
               r"(?: (?:goes|gets|takes|is) (?:where|which(?: one)?))?\s*(?=[,;.)]|$)", "",
               "every goal has been entered by some robot, regardless of assignment.", "every goal has been entered by some robot."),
    Rewrite.of("to each robot its own goal, numbered alike:", r"(^|[.;]\s*)to each (?:robot|agent|rover) its own (?:goal|place)"
               r"(?:,? numbered alike)?\s*:", r"\1", "to each robot its own goal, numbered alike: a1 is to reach g1", " a1 is to reach g1"),
    Rewrite.of("pairing fixed, no swaps:",
               r"(^|[.;]\s*)(?:the )?(?:pairing|assignment|mapping|matching)s? (?:is )?(?:fixed|strict|set)(?:,? no swaps?(?: allowed)?)?\s*:",
               r"\1", "pairing fixed, no swaps: robot 1 to goal 1", " robot 1 to goal 1"),
    Rewrite.of("from the leftmost to the rightmost",
               r",\s*from (?:the )?(?:leftmost|left|first)(?: one)? (?:to|through) (?:the )?(?:rightmost|right|last)(?: one)?\s*,", " ",
               "all four goal areas, from the leftmost to the rightmost, each be visited", "all four goal areas  each be visited"),
    Rewrite.of("no particular assignment",
               r"[,;(]?\s*(?:with )?no (?:particular |specific |fixed )?(?:(?:assignment|mapping|pairing|allocation)"
               r"(?: (?:is )?(?:required|needed|necessary|given))?|(?:agent|robot|rover) (?:being |is )?(?:assigned|allocated|tied) "
               r"to (?:any|each|a) (?:goal|spot|place|region))\s*\)?(?=\s*(?:[,;.]|$))", "",
               "a robot to each goal; no particular assignment required.", "a robot to each goal."),
    Rewrite.of("with no particular hurry", r",?\s*(?:with|in) no (?:particular )?(?:hurry|rush)\s*(?=[,;.]|$)", "",
               "and thereafter, with no particular hurry, go", "and thereafter, go"),
    Rewrite.of("(no time limit on that part)",
               r"[(,;.]\s*(?:with )?no (?:time limit|deadline|time constraint|rush|hurry)(?: applies| is set| is imposed)?(?: (?:on|for|to) "
               r"(?:that|this|it|the latter|(?:this |that |the )?second)(?: part| one| leg| visit| step| trip| delivery)?)?\s*\)?"
               r"(?=\s*(?:[,;.]|$))", "",
               "then the kitchen (no time limit on that part), the gym; no deadline applies to this second leg.",
               "then the kitchen , the gym."),
    Rewrite.of("no ordering constraint whatsoever",
               r"\b(?:with )?no (?:ordering|order|sequencing|sequence) (?:constraints?|requirements?|restrictions?|rules?)"
               r"(?: whatsoever| at all| of any kind| (?:being )?imposed(?: upon| on)(?: them| it)?)?\b|\b(?:with )?(?:their|the|its) "
               r"(?:ordering|order|sequence|sequencing) (?:being |is |left )?(?:unconstrained|unrestricted|arbitrary|free|open)\b",
               "in any order",
               "all three, no ordering constraint whatsoever.", "all three, in any order."),
    Rewrite.of("any ordering will do",
               r"\b(?:any|whatever|whichever) (?:ordering|sequencing) (?:will do|is fine|is ok|is okay|works|you like)\b",
               "in any order", "to the exercise room, and to the living room; any ordering will do.",
               "to the exercise room, and to the living room; in any order."),
    Rewrite.of("no constraint on their ordering",
               r"\b(?:with )?no (?:constraints?|restrictions?|requirements?|rules?) (?:on|regarding|about|as to) "
               r"(?:their|the|its) (?:ordering|order|sequencing|sequence)\b", "in any order",
               "at least once each, with no constraint on their ordering.", "at least once each, in any order."),
    Rewrite.of("order of no consequence",
               r"\b(?:the )?(?:order|sequence)(?: being| is)? of no (?:consequence|importance|significance|relevance)\b",
               "in any order", "the gym and the kitchen, the order being of no consequence",
               "the gym and the kitchen, in any order"),
    Rewrite.of("sequence yours to choose",
               r"\b(?:the )?(?:order|sequence) is (?:yours|up to you|your choice)(?: to (?:choose|decide|pick))?\b",
               "in any order", "the sequence is yours to choose", "in any order"),
    Rewrite.of("whichever order you find convenient",
               r"\bin (?:whichever|whatever|any) (order|sequence)(?: that)? (?:you|suits you)(?: (?:find|deem|think))?"
               r"(?: (?:most |more )?(?:convenient|best|suitable|fit)| like| please| prefer| choose| want| wish| see fit)\b",
               r"in any \1", "in whichever order you find most convenient", "in any order"),
    Rewrite.of("failing that", r"\b(?:or,?\s*)?failing (?:that|this),?\s*", "or ",
               "the kitchen or, failing that, the dining room", "the kitchen or the dining room"),
    Rewrite.of("n uninterrupted seconds",
               r"\b(\w+) (?:uninterrupted|consecutive|continuous|straight|solid|full|whole|entire|complete|successive) "
               r"(seconds?|secs?|s)\b", r"\1 \2", "spend five uninterrupted seconds there", "spend five seconds there"),
    Rewrite.of("for a spell of", r"\bfor (?:a|the) (?:spell|period|stretch|duration|span|space|time) of\b", "for",
               "stay in goal 2 for a spell of 3 seconds", "stay in goal 2 for 3 seconds"),
    Rewrite.of("(there are five)",
               rf"\(\s*(?:there (?:are|is) |in all |all |all of |in total )?{_COUNT}(?: of them| in all| in total| total| pairs?)?"
               r"(?:\s*,\s*all [a-z]+)?\s*\)", "", "every goal (there is five) and all goals (5)", "every goal  and all goals "),
    Rewrite.of(", five in total,", rf"(?:,|\s-+)\s*{_COUNT} (?:in total|in all|altogether|total)\s*(?=[,;.]|\s-|$)", "",
               "every blue goal, five in total, is visited", "every blue goal, is visited"),
    Rewrite.of("each of the three rovers",
               rf"\b(each|every one|all|both|either|any|one|none) of the {_COUNT} (?=(?:[a-z]+ ){{0,2}}[a-z]+s\b)",
               r"\1 of the ", "each of the three rovers must charge", "each of the rovers must charge"),
    Rewrite.of("never once", r"\bnever(?:,? not even (?:once|briefly|for a moment|for a second|for an instant),?| once\b| ever\b)",
               "never", "and never, not even briefly, the gym; never once entering the kitchen",
               "and never the gym; never entering the kitchen"),
    Rewrite.of("without stepping out",
               r"\b(seconds?|secs?|s)\s*(?:,|\s-+)?\s*without (?:(?:stepping|going|moving|coming|getting|wandering) "
               r"(?:out|outside|away)(?: of it| of there)?|leaving(?: it)?)\b(?:\s+-+(?=\s))?", r"\1",
               "remain within it for five seconds without stepping out, and", "remain within it for five seconds, and"),
    Rewrite.of("the rover doing the observing",
               r"\b(?:the|whichever|that) (robot|rover|agent)s? (?:(?:who|that|which) (?:does|did|is doing|has done) |doing )the "
               r"(?:observing|observation|picking(?: up)?|collecting|collection|gathering|visiting|fetching)\b", r"that \1",
               "and the rover doing the observing must then get to", "and that rover must then get to"),
    Rewrite.of("his door", r"\b(?:his|her)(?= (?:own )?(?:door|key|goal|gate|ingredient|spot|charger|room)s?\b)", "its",
               "no door before his key", "no door before its key"),
    Rewrite.of("possibly different ones", r"\s*[,(]?\s*\b(?:possibly|perhaps|maybe|which may be|these may be|they may be|"
               r"it may be|not necessarily)(?: by)?(?: the same (?:robot|rover|agent|one)s?(?: or)?)? (?:by )?(?:different|distinct|other|the same) "
               r"(?:ones?|robots?|rovers?|agents?)\s*\)?(?=\s*(?:[,;.!?]|$))", "",
               "visited by some rover, possibly different ones, while", "visited by some rover, while"),
    Rewrite.of("the ordinary bedroom", r"\b(?:the|a|an) (?:ordinary|regular|normal|standard|plain|usual|common) (?=[a-z]*rooms?\b)", "the ",
               "three seconds in the ordinary bedroom on the east side", "three seconds in the bedroom on the east side"),
    Rewrite.of("X, in the centre, comes second",
               r",\s*((?:in|at|on|along|by) the [a-z ]+?)\s*,\s*(?=(?:comes?|goes|should come|must come)\s+(?:first|second|third|fourth|"
               r"fifth|last)\b)", r" \1 ", "the living room, in the centre, comes second", "the living room in the centre comes second"),
    Rewrite.of("X comes second", r"(?<=[a-z,]) (?:comes?|goes|should come|must come|is to come|will come) (?=(?:first|second|third|fourth|fifth|"
               r"last)(?:\s*(?:[,;.]|and\b|$)))", " ", "the living room, in the centre, comes second; the bedroom comes third.",
               "the living room, in the centre, second; the bedroom third."),
    Rewrite.of("the order matters here", r"\b(?:the )?(?:order|sequence) (?:matters|is important|counts|is strict)(?: here)?\b",
               "in this order", "the order matters here. the gym comes first", "in this order. the gym comes first"),
    Rewrite.of("X your third stop", r"(?<=[a-z]) (?:(?:is|be|as|will be|should be|must be) )?your (first|second|third|fourth|fifth|"
               r"last|final)(?: (?:stop|destination|port of call|call))?(?=\s*(?:[,;.]|and\b|$))", r" \1",
               "the master bedroom be your third stop, the living room your second, and the gym your first.",
               "the master bedroom third, the living room second, and the gym first."),
    Rewrite.of("after you grab yours,", r"\b(?:after|once|when|as soon as) (?:you|each of you|each robot|every robot|they|both of you)"
               r"(?:'ve| ve| have)?(?: each| both)? "
               r"(?:grab|get|collect|fetch|pick up|have|take|got|gotten|grabbed|collected|fetched|picked up)s? (?:yours|your own|theirs|its own|their own|"
               r"your ingredient|their ingredient|it|them)(?:\s*,|(?: just)?(?= (?:head|go|come|return|bring|take|make)))", "afterwards,",
               "a2 you have got ingredient 4. after you grab yours, both of you head to the cooking room",
               "a2 you have got ingredient 4. afterwards, both of you head to the cooking room"),
    Rewrite.of(", within 2 s of observing",
               r",\s*(within \w+ ?(?:seconds?|secs?|s)) of (?:observing|the observation|observation|that|it|the visit|visiting|"
               r"arriving|arrival|doing so|that visit)\b", r" \1",
               "then zip to a transmitter, either one, within 2 secs of observing.", "then zip to a transmitter, either one within 2 secs."),
    Rewrite.of(", the upper left and lower right ones respectively,",
               r",\s*the (?:(?!within|for|seconds?|secs?|minutes?|before|after|until)[a-z-]+ ){1,4}and "
               r"(?:(?!within|for|seconds?|secs?|minutes?|before|after|until)[a-z-]+ ){1,5}respectively\s*,", ",",
               "spots 2 and 3, the upper left and lower right blue squares respectively, must each be visited",
               "spots 2 and 3, must each be visited"),
    Rewrite.of("whoever does it has to",
               r"\b(?:(and) )?(?:then )?(?:whoever|whichever (?:robot|rover|agent|one)) (?:does|did)(?: it| that| so| this)?"
               r"(?= (?:then )?(?:has to|must|should|needs? to|will|is to|goes|heads|gets)\b)", lambda m: f"{m.group(1) or ''} then that robot".lstrip(),
               "o1 and o2, and whoever does it has to reach t1", "o1 and o2, and then that robot has to reach t1"),
    Rewrite.of("whoever does it", r"\s*,?\s*\b(?:whoever|whichever (?:robot|rover|agent|one)) (?:does it|does that|it is|that is|it may be)"
               r"(?=\s*(?:[,;.!?)]|$))", "", "beam it from a transmitter, whoever does it", "beam it from a transmitter"),
    Rewrite.of("later on", r"\blater on\b", "later", "later on, visit the gym", "later, visit the gym"),
    Rewrite.of("then on to", r"\bthen on (?=to\b)", "then ", "then on to the kitchen", "then to the kitchen"),
    Rewrite.of("final:", r"(^|[.;]\s*)final\s*:", r"\1in the final state:", "final: g1, g2 each occupied",
               "in the final state: g1, g2 each occupied"),
    Rewrite.of("robot one to goal one, two to goal two",
               rf"\b((robot|rover|agent) {_COUNT}\b[^,;.]*?\b{_COUNT}),\s*({_COUNT}) (?=(?:(?:goes|heads|moves|travels|gets) )?to\b)",
               r"\1, \2 \3 ", "robot one heads to goal one, two to goal two, and so on",
               "robot one heads to goal one, robot two to goal two, and so on"),
    Rewrite.of("each agent, having gathered its ingredient,",
               r"\b((?:each|every) (?:agent|robot|rover|cook|one)),?\s*having (?:(?:first|already) )?(?:gathered|collected|picked up|"
               r"grabbed|got|gotten|fetched|obtained|retrieved|reached|visited) (?:its|their|his|her) (?:own |respective )?[a-z]+,?\s*"
               r"(?:then |subsequently |next |afterwards |thereafter |later )?",
               r"\1 then ", "that each agent, having gathered its ingredient, subsequently arrives at the cooking room",
               "that each agent then arrives at the cooking room"),
    Rewrite.of("the place where meals are prepared",
               r"\b(?:(?:the|a|that) (?:place|room|area|spot|space|one|part of the house) )?(?:where|in which) "
               r"((?:(?!(?:and|or|but|then|before|after|until|while|so|within|for)\b)[a-z]+\b ?){1,6})", _room_where,
               "head to where meals are prepared, then to the room where meals are eaten",
               "head to the kitchen, then to the dining room"),
    Rewrite.of("those meant for sleeping",
               rf"\b(?:those|the ones|the rooms|rooms|the areas|areas|ones) (?:meant|used|intended|designed|reserved) for "
               r"([a-z]+ing)(?: up| out)?(?: (?:or|and) (?:for )?[a-z]+ing(?: up| out)?)*\b", _rooms_for,
               "each room other than those meant for sleeping or for washing up",
               "each room other than the bedrooms or the restrooms"),
    Rewrite.of("choose freely between A and B", r"\b(?:choose|pick|select|decide)(?: freely| either| one)? (?:between|from|among) |\b(?:choose|pick|select) one of ",
               "visit one of ", "choose freely between room 1 and room 8, and then proceed to room 4",
               "visit one of room 1 and room 8, and then proceed to room 4"),
    Rewrite.of("enter the one you pick", r",?\s*(?:and )?(?:enter|visit|go to|go into) the one (?:you|it) (?:pick|choose|select)s?\b",
               "", "visit either room 1 or room 8, enter the one you pick, and then", "visit either room 1 or room 8, and then"),
    Rewrite.of("each of you", rf"\beach of you\b(?! (?:{_ROBOT_NOUN})\b)", "each robot", "each of you just take your own goal",
               "each robot just take your own goal"),
    Rewrite.of("keep X off your route",
               r"\bkeep(s|ing)? ((?:the |a |any )?[a-z]+(?: (?!strictly|completely|entirely|well|firmly)[a-z]+)?(?: ?\d+)?) "
               r"(?:strictly |completely |entirely |well |firmly )?"
               r"(?:off|out of) (?:your|the|its|their) (?:route|path|way|itinerary|plan|course|tour)\b", r"keep\1 off \2",
               "keep the kitchen strictly off your route at all times", "keep off the kitchen at all times"),
    Rewrite.of("touch the wall", r"\b(touch|touches|touching|hit|hits|hitting|bump into|bumping into|collide with|colliding with"
               r"|crash into|crashing into|brush|brushing|scrape|scraping) the wall\b(?! ?\d)", r"\1 the walls",
               "all five keys must be taken. never touch the wall.", "all five keys must be taken. never touch the walls."),
    Rewrite.of("go to X during 2 s", r"\b(go|goes|going|move|moves|moving|head|heads|heading|travel|travels|get|gets)"
               r"( to(?: (?!stay|stays|wait|waits|remain|remains|linger|lingers|and)[a-z0-9]+){1,4}) during (?=\w+ ?(?:seconds?|secs?|s)\b)",
               r"\1\2 within ", "the same rover go to a transmitter during 2 seconds",
               "the same rover go to a transmitter within 2 seconds"),
    Rewrite.of("after both are going", r",\s*after (both|they|each|all)(?: of them)? (?:are |is )?(?:going|go|goes) to\b",
               r", afterwards \1 go to", "robot 2 the ingredient 4, after both are going to cooking room",
               "robot 2 the ingredient 4, afterwards both go to cooking room"),
    Rewrite.of("goal 1 is assigned to robot 1, goal 2 to robot 2",
               rf"\b[a-z]+ ?\d+ {_ASSIGNED} to {_ROBOT_NOUN} ?\d+"
               rf"(?:(?:,|;|,? and)\s*[a-z]+ ?\d+ (?:to|for) {_ROBOT_NOUN} ?\d+)+\b", _assigned,
               "goal 1 is assigned to robot 1, goal 2 to robot 2 and goal 3 to robot 3; each robot; ingredient 1 falls to robot 1 and "
               "ingredient 4 to robot 2;",
               "robot 1 goes to goal 1; robot 2 goes to goal 2; robot 3 goes to goal 3; each robot; robot 1 goes to ingredient 1; "
               "robot 2 goes to ingredient 4;"),
    Rewrite.of("X should be visited by both robots: by robot 1 after A",
               rf"\b(?P<place>(?:the )?[a-z0-9 ]+?) (?:should|must|is to|has to|needs to) be (?:visited|reached|entered) by (?:both|all|all the|the two|"
               rf"the three|the four|each of the) {_ROBOT_NOUN}\s*(?::|[-\u2013\u2014]+)\s*(?P<items>(?:by {_ROBOT_NOUN} ?\d+ [^,;.]*?(?:after|once) [^,;.]+(?:,|;)\s*(?:and )?)+"
               rf"by {_ROBOT_NOUN} ?\d+ [^,;.]*?(?:after|once) [^,;.]+)", _each_visits_after,
               "the cooking room should be visited by both robots: by robot 1 at some point after it has picked up ingredient 1, and by "
               "robot 2 at some point after it has picked up ingredient 4",
               "robot 1 goes to the cooking room after having picked up ingredient 1; robot 2 goes to the cooking room after "
               "having picked up ingredient 4"),
    Rewrite.of("both go to X: robot 1 after A, robot 2 after B",
               rf"\b(?:both|all|all the|the two|the three|the four|each of the) {_ROBOT_NOUN} (?:need to |must |should |have to |are to )?"
               r"(?:go|head|come|return|move|get) (?:back )?to (?P<place>(?:the )?[a-z0-9 ]+?)\s*:\s*"
               rf"(?P<items>(?:{_ROBOT_NOUN} ?\d+ (?:after|once) [^,;.]+(?:,|;)\s*(?:and )?)+{_ROBOT_NOUN} ?\d+ (?:after|once) [^,;.]+)",
               _each_after, "both robots need to go to the cooking room: robot 1 after picking up ingredient 1, robot 2 after "
               "picking up ingredient 4.", "robot 1 goes to the cooking room after picking up ingredient 1; robot 2 goes to "
               "the cooking room after picking up ingredient 4."),
    Rewrite.of("the rover making the observation",
               rf"\bthe {_ROBOT_NOUN} (?:making|that makes|who makes|that made|who made) (?:the|each|that|an|this|its) observation\b",
               "that robot", "the rover making each observation then reaches t1", "that robot then reaches t1"),
    Rewrite.of("within 2 s of making it",
               r"\b(?:(within|in) (\w+ ?(?:seconds?|secs?|s)) of|(?:no more than|at most|not more than) (\w+ ?(?:seconds?|secs?|s)) after) "
               r"(?:making|taking|completing|doing) (?:it|the observation|its observation|each observation|that observation)\b",
               lambda m: f"within {m.group(2) or m.group(3)}",
               "reaches one of the transmitters within two seconds of making the observation",
               "reaches one of the transmitters within two seconds"),
    Rewrite.of("making its own way to", r"\bmaking (?:its|their|his|her) (?:own )?way (?=to\b)", "heading ",
               "with each of them then making its own way to the cooking room", "with each of them then heading to the cooking room"),
    Rewrite.of("each robot that makes such a visit",
               rf"\b(?:each|every|any|the) {_ROBOT_NOUN} (?:that|who) (?:makes|made|performs) (?:such a|that|this|the) (?:visit|observation)\b",
               "that robot", "each robot that makes such a visit should subsequently proceed",
               "that robot should subsequently proceed"),
    Rewrite.of("in the four corners", r"\s+(?:in|at|on|occupying|across) (?:the|all) (two|three|four|2|3|4) corners\b",
               r" , \1 of them ,", "every observation point in the four corners is visited",
               "every observation point , four of them , is visited"),
    Rewrite.of("four corner observation spots", r"\b(two|three|four|2|3|4) corner (?=[a-z]+ (?:spots|points|sites|goals|stations|areas)\b)",
               r"\1 ", "send rovers to all four corner observation spots", "send rovers to all four observation spots"),
    Rewrite.of("the four spots, bottom-left, top-left, ...",
               rf"(?P<counted>\b(?:(?P<n>two|three|four|2|3|4)|every|each|all the|all) (?:corner )?[a-z]+(?: [a-z]+){{0,2}}?)\s*(?:,|\s-+)\s*"
               rf"(?P<corners>(?:{_CORNER}\s*(?:,\s*(?:and\s+)?|and\s+)){{1,3}}{_CORNER})\s*(?=,|;|\.|-+\s|$)",
               _corners_restated, "cover the four observation spots, bottom-left, top-left, bottom-right and top-right, each",
               "cover the four observation spots , each"),
    Rewrite.of("until 20 seconds you must be in",
               r"\b(?:until|till|untill) (\w+ ?(?:seconds?|secs?|s)),? (?=(?:you |the robot |it )?(?:must|should|have to|has to|need to|needs to) "
               r"(?:be|arrive|get|reach|go)\b)", r"within \1 ",
               "until 20 seconds you must be in the restroom yellow", "within 20 seconds you must be in the restroom yellow"),
    Rewrite.of("or maybe", r"\bor (?:maybe|perhaps|possibly|alternatively)\b", "or",
               "go to the kitchen or maybe the dining room", "go to the kitchen or the dining room"),
    Rewrite.of(", one of them,", r",\s*(?:just )?(?:one|either one|any one) of them(?: is enough| will do)?\s*,", ",",
               "the kitchen or the dining room, one of them, and after go to the bedroom",
               "the kitchen or the dining room, and after go to the bedroom"),
    Rewrite.of("(the pink one beneath the master suite)",
               r"\(\s*(the [a-z]+ one|that is the [a-z]+ one) (?:just |directly |right |immediately )?(?:beneath|below|above|under|next to|"
               r"beside|adjacent to|near|by|left of|right of) [^()]*\)", r"(\1)",
               "the smaller bedroom (the pink one beneath the master suite), and",
               "the smaller bedroom (the pink one), and"),
    Rewrite.of("the purple room just beside it",
               r"\b(the (?:[a-z]+ ){0,3}?(?:room|area|space|bedroom|restroom|bathroom|lavatory|suite|kitchen|one|quarters|chamber))"
               r" (?:that is |which is |which lies |that lies |situated |located |lying |sitting )?(?:just |directly |right |immediately )?"
               r"(?:beside|next to|adjacent to|below|beneath|underneath|under) (?:it|that one|the (?:[a-z]+ ){0,2}[a-z]*(?:room|suite|area|"
               r"kitchen|quarters|chamber))\b",
               r"\1", "the dining room, the purple room just beside it.", "the dining room, the purple room."),
    Rewrite.of("whoever grabbed stuff",
               r"\b(?:whoever|whichever (?:robot|rover|agent|one)) (?:grabbed|picked up|collected|gathered|fetched|got|took) "
               r"(?:stuff|something|things|an ingredient|one|it|them)\b", "that robot",
               "then whoever grabbed stuff heads to the cooking room", "then that robot heads to the cooking room"),
    Rewrite.of("apart from X, visit each remaining room",
               r"(^|[.;:]\s*)(?:apart from|aside from|(?:leaving|leave|setting|set|putting|put) aside|other than|except for|excluding|"
               r"with the exception of|leaving out|not counting|besides) ([^,;.:]+?)\s*(?:,\s*which (?:need|do|must|should) not be visited)?"
               r"\s*,\s*((?:[a-z]+ ){1,8}?)(?:each|every|all|any)(?: one)?(?: of)?(?: the)? (?:remaining|other|leftover) (rooms?|places?|areas?|"
               r"spaces?)\b(?:\s*\(([^()]+)\))?", lambda m: f"{m.group(1)}{m.group(3)}every {m.group(4)} except {m.group(2)}"
               + (f" : {m.group(5)}" if m.group(5) else ""),
               "apart from the bedrooms, visit all remaining rooms, that is, the gym and the kitchen. set aside x, which need not be "
               "visited, and enter each remaining room (a, b)", "visit every rooms except the bedrooms, that is, the gym and the kitchen. "
               "and enter every room except x : a, b"),
    Rewrite.of("every other room", r"\b(every|each|all|all the|any)(?: one)?(?: of the)? (?:other|remaining|leftover) "
               r"((?:[a-z]+ )?(?:room|area|space|place|spot|goal|key|door|station|region|location|alcove)s?)\b",
               rf"\1 \2 {OTHERS}", "the bedrooms need not be visited, but every other room must be",
               f"the bedrooms need not be visited, but every room {OTHERS} must be"),
    Rewrite.of("steering permanently clear of", r"\b(steer|steers|steering|keep|keeps|keeping|stay|stays|staying)"
               r"((?: permanently| always| entirely| completely| strictly| firmly| at all times)+) (clear of|away from|out of)\b",
               r"\1 \3", "steering permanently clear of the purple dining area", "steering clear of the purple dining area"),
    Rewrite.of("(i) (ii) (iii)", r"(^|[:;,.]\s*|\s)\(\s*(?:i|ii|iii|iv|v|vi)\s*\)\s*", r"\1 ",
               "tour the following: (i) the living room; (ii) the gym", "tour the following:  the living room;  the gym"),
    Rewrite.of("before 10 seconds finish", r"\bbefore (\w+ ?(?:seconds?|secs?|s)) (?:finish|finishes|pass|passes|elapse|elapses|are up|run out)\b",
               r"within \1", "kitchen you must enter before 10 seconds finish", "kitchen you must enter within 10 seconds"),
    Rewrite.of("make it into the kitchen", r"\bmake it (?=(?:in)?to\b)", "go ",
               "you have got 10 secs to make it into the kitchen", "you have got 10 secs to go into the kitchen"),
    Rewrite.of("at intervals no greater than 4 s",
               r"\bat intervals (?:of )?(?:no greater than|no longer than|no more than|not exceeding|of at most|under) "
               r"(?=\w+ ?(?:seconds?|secs?|s)\b)", "at least every ",
               "returning to a charger at intervals no greater than four seconds", "returning to a charger at least every four seconds"),
    Rewrite.of("passing through the gap in the wall,",
               r"(^|[.;]\s*)(?:after )?(?:passing|going|moving|heading) (?:up )?through the (?:single |one |only )?(?:gap|opening|passage|door)"
               r" in the (?:dividing |middle |central )?(?:wall|divider|partition),\s*", r"\1",
               "passing through the single gap in the dividing wall, the robots should see to it", "the robots should see to it"),
    Rewrite.of("the collecting robot", rf"\bthe (?:collecting|gathering|fetching|observing|visiting) {_ROBOT_NOUN}\b", "that robot",
               "the collecting robot should then proceed to the cooking room", "that robot should then proceed to the cooking room"),
    Rewrite.of("go there whenever.", r"\s+whenever(?: you (?:like|want|can|are able|wish|please))?(?=\s*(?:[.;!]|$))", "",
               "then go hit the dining room whenever", "then go hit the dining room"),
    Rewrite.of("is forbid", r"\b(is|are) forbid\b", r"\1 forbidden", "living room is forbid until", "living room is forbidden until"),
    Rewrite.of("and go there you must", r"\band (go|visit|enter)( there| it| in| inside)? you (?:must|shall|will|should)\b",
               r"and you must \1\2", "may you go there, and go there you must.", "may you go there, and you must go there."),
    Rewrite.of("carry out two steps in order:",
               r"\b(?:kindly |please )?(?:carry out|perform|complete|follow|execute|observe|respect|obey) (?:these|the following|"
               r"(?:two|three|four|five|\d)) (?:steps|tasks|stages|actions|instructions|rules|conditions|requirements)"
               r"(?: in (?:order|sequence|this order))?\s*:", "",
               "kindly carry out two steps in order: first, occupy the red restroom", " first, occupy the red restroom"),
    Rewrite.of("as a standing rule,", r"(?:,\s*)?\bas (?:a )?(?:standing |general |firm |strict )?rule\s*,\s*", " ",
               "and, as a standing rule, never cross into the living room", "and never cross into the living room"),
    Rewrite.of("each observing rover proceeding to",
               rf"\b(?:with )?each (?:observing|visiting|observer|such) ?(?:{_ROBOT_NOUN})? (?:then )?(?=(?:proceeding|heading|going|moving|travelling|traveling|getting) to\b)",
               "each then ", "o1 and o2 are covered, with each observing rover proceeding to t1 no more than two seconds later",
               "o1 and o2 are covered, each then proceeding to t1 no more than two seconds later"),
    Rewrite.of("transmit within 2 s of each one",
               r"\b(transmit|send|relay|beam|report)( it| them| the data| each)? within (\w+ ?(?:seconds?|secs?|s)) of each(?: one| observation| visit)?\b",
               r"each then within \3 \1\2", "all four spots need observing, transmit within 2 seconds of each one, and",
               "all four spots need observing, each then within 2 seconds transmit, and"),
    Rewrite.of("none ever goes", rf"\bnone(?: of them| of the {_ROBOT_NOUN})? (?=ever (?:goes|go|spends|is|gets)\b)", "no robot ",
               "ensuring that none ever goes more than four seconds without", "ensuring that no robot ever goes more than four seconds without"),
    Rewrite.of("that is to say", r"\bthat is to say\b", "that is", "the restrooms - that is to say, the kitchen", "the restrooms - that is, the kitchen"),
    Rewrite.of("you don't need to bother with X",
               r"\b(?:you )?(?:do not|don't|dont) (?:need to |have to )?bother (?:with|about) (the [a-z ]+?)(?=\s*(?:[,;.]|$))",
               r"\1 are not needed", "the dining room - you do not need to bother with the bedrooms or toilets",
               "the dining room - the bedrooms or toilets are not needed"),
    Rewrite.of("with the exception of", r"\b(?:with the exception of|excepting|save for)\b", "apart from",
               "with the exception of the master bedroom and both restrooms, every room", "apart from the master bedroom and both restrooms, every room"),
    Rewrite.of("dining room? nope, never", r"(^|[.;,]\s*)((?:the )?[a-z ]+?)\s*\?\s*(?:no|nope|nah)\b\s*,?\s*(never|not ever|at no time)\b",
               r"\1\3 enter \2", "kitchen after that. dining room? nope, never", "kitchen after that. never enter dining room"),
    Rewrite.of("your initial task", r"\b(initial|subsequent|ensuing|succeeding) (?=(?:task|objective|aim|job|duty|step|goal)s?\b)",
               lambda m: "first " if m.group(1) == "initial" else "next ", "its subsequent objective is to reach",
               "its next objective is to reach"),
    Rewrite.of("and a subsequent visit to", r"\b(a|the) (?:subsequent|ensuing|succeeding|following|later) "
               r"(?=(?:visit|trip|stop|call|arrival|entry|journey)s?\b)", r"then \1 ",
               "and a subsequent visit, with no deadline attached, to the kitchen",
               "and then a visit, with no deadline attached, to the kitchen"),
    Rewrite.of("for as long as X remains unvisited",
               rf"\b(?:for )?(?:as|so) long as ((?:the )?[a-z0-9 ]+?|it) (?:remains|stays|is still|is|goes) (?:{_UNDONE}|not yet visited)\b",
               r"until \1 has been visited", "the living room barred to you for as long as the exercise room remains unvisited",
               "the living room barred to you until the exercise room has been visited"),
    Rewrite.of("two opening destinations", r"\b((?:two|three|four|\d) )(?:opening|starting|initial|first) (?=(?:destinations|stops|rooms|places)\b)",
               r"\1", "choose one of two opening destinations: the kitchen", "choose one of two destinations: the kitchen"),
    Rewrite.of("having visited your choice", r"\b(having (?:visited|reached|entered|been to) )your (?:choice|pick|selection)\b", r"\1it",
               "having visited your choice, head onward to room 4", "having visited it, head onward to room 4"),
    Rewrite.of("your chosen room", r"\b(?:at |in |to )?(?:your|the) (?:chosen|selected|picked) (?:room|one|place|destination|spot|region)\b",
               "there", "once you have called in at your chosen room, proceed", "once you have called in there, proceed"),
    Rewrite.of("seq, strict:", r"(^|[.;]\s*)(?:strict )?(?:seq|sequence|order)(?:\s*,\s*|\s+)(?:strict|fixed|strictly|as listed)\s*:",
               r"\1in this order:", "seq, strict: (1) exercise rm", "in this order: (1) exercise rm"),
    Rewrite.of("any seq", r"\b(?:any|whatever|free|open) seq\b|\b(?:seq|sequence|order) (?:open|free|any|flexible|optional)\b",
               "in any order", "tick all, any seq.", "tick all, in any order."),
    Rewrite.of("order please:", r"(^|[.;]\s*)(?:the )?order(?:,? please| pls| plz)?\s*:(?!\s*(?:any|free|whatever|none|not|no|does|is))",
               r"\1in this order:", "order pls: exercise rm, liv rm", "in this order: exercise rm, liv rm"),
    Rewrite.of("X, the green room at the top right, is", r"(^|[.;:]\s*)(the [a-z ]+?)\s*(?:,|\s-+)\s*(the (?:[a-z]+ ){0,3}(?:room|one)"
               r"(?: (?:in|at|on|along|by) the [a-z ]+?)?)\s*(?:,|\s-+)\s*(?=(?:is|are|must|should|has to|needs to|will|can|may|remains|stays|comes)\b)",
               r"\1\2 \3 ",
               "the master bedroom, the green room at the top right, is to be the final destination",
               "the master bedroom the green room at the top right is to be the final destination"),
    Rewrite.of(", which must be visited after", r",\s*which (?:in turn |itself |also |in its turn )?(?:(?:must|should|is to|has to|will|can|may)(?: only)? )?"
               r"(?:(?:itself|in turn|also) )?(?:(?:be|have been|only be) )?(?:(?:visited|entered|reached|done|made) )?(after|before|prior to|only after) ",
               r" \1 ", "the living room, which in turn must be visited after the exercise room",
               "the living room after the exercise room"),
    Rewrite.of("eventually, and from then on,", r"\b(?:eventually|ultimately),?\s*(?:and )?from (?:then|that point|that moment) (?:on|onwards?|forward)\b"
               r"(?: without interruption| uninterrupted| continuously)?",
               "eventually and forever", "eventually, and from then on, g1 must contain some robot",
               "eventually and forever, g1 must contain some robot"),
    Rewrite.of(", that it enter", r"((?:^|[,;:])\s*(?:and |but )?)that (?=(?:it|you|they|we|the robot|each robot|every robot) [a-z])", r"\1",
               "required that it visit goal 1, that it enter key 1 prior to door 1",
               "required that it visit goal 1, it enter key 1 prior to door 1"),
    Rewrite.of("which it must then go on to do", r"\b(?:go on|proceed|go ahead|carry on|move on)(?: to| and) do\b", "do",
               "the living room, which it must then go on to do", "the living room, which it must then do"),
    Rewrite.of("and then after visit", r"\bthen after(?= (?:visit|go|enter|reach|head|proceed|move|come)\b)", "then",
               "reach the kitchen inside 10 seconds and then after visit dining room",
               "reach the kitchen inside 10 seconds and then visit dining room"),
    Rewrite.of("the prohibition lifts", r"\s*\b(?:the |this |that )?(?:prohibition|ban|restriction|embargo|exclusion)(?: on (?:it|the [a-z ]+?))? "
               r"(?:lifts|is lifted|ends|expires|no longer applies|is over|ceases)\b", "",
               "after the exercise room has been entered the prohibition lifts, and", "after the exercise room has been entered, and"),
    Rewrite.of("the avoidance of X is mandatory",
               r"\b(?:the |an )?(?:avoidance|exclusion|shunning|prohibition|banning) of ((?:the |a |an )?[a-z0-9 ]+?) (?:is|remains|stays) "
               r"(?:mandatory|required|compulsory|obligatory|in force|in effect|essential|a must|binding)\b|\b(?:the |an )?"
               r"(?:avoidance|exclusion|shunning|prohibition|banning) of ((?:the |a |an )?[a-z0-9 ]+?) (?:holds|applies|must hold)\b",
               lambda m: f"avoid {m.group(1) or m.group(2)}", "the prohibition of the dining room holds throughout",
               "avoid the dining room throughout"),
    Rewrite.of("the avoidance of X", r"\b(?:the |an )?(?:avoidance|exclusion|shunning|prohibition|banning) of\b", "avoid",
               "with the avoidance of the dining room throughout", "with avoid the dining room throughout"),
    Rewrite.of("a total ban on entering X", r"\b(?:a |the |an )?(?:total |complete |strict |absolute |blanket |full )?"
               r"(?:ban|embargo|veto|prohibition|interdiction) on (?:(?:ever )?(?:entering|visiting|going into|entry into|entry to) )?", "avoid ",
               "second, a total ban on entering the kitchen for the whole task", "second, avoid the kitchen for the whole task"),
    Rewrite.of("any entry into X before Y has been reached is prohibited",
               r"\b(?:(?:any|an|each|every) (?:entry|entrance|visit|trip) (?:in)?to|entering|visiting|going into) (the [a-z0-9 ]+?) "
               r"(before [^,;.:]+?) (?:is|are|would be|will be) (?:strictly |absolutely )?(?:prohibited|forbidden|not allowed|banned|"
               r"disallowed|not permitted|off-limits|off limits)\b", r"never enter \1 \2",
               "be aware that any entry into the living room before the exercise room has been reached is prohibited.",
               "be aware that never enter the living room before the exercise room has been reached."),
    Rewrite.of("before you first enter", r"\bbefore (you |it |the robot )?(?:first|initially) (?=enter|visit|reach|go into|set foot in)",
               r"before \1ever ", "visit the gym before you first enter the living room", "visit the gym before you ever enter the living room"),
    Rewrite.of("before the living room is entered for the first time",
               r"\bbefore ((?:entering|visiting|reaching|going into|setting foot in) [a-z0-9 ]+?) for the (?:very )?first time\b"
               r"|\bbefore ([a-z0-9 ]+? )(?:is|has been|gets) (entered|visited|reached) for the (?:very )?first time\b",
               lambda m: f"before ever {m.group(1)}" if m.group(1) else f"before {m.group(2)}is ever {m.group(3)}",
               "visited before the living room is entered for the first time, and",
               "visited before the living room is ever entered, and"),
    Rewrite.of("as the last of the three", r"\b(?:and )?as the (?:last|final) (?:one |stop |leg |step )?of the "
               r"(?:two|three|four|five|\d)\b", "finally", "and, as the last of the three, pay a visit", "and, finally, pay a visit"),
    Rewrite.of("make X your next destination",
               r"\bmake (the [a-z ]+?) (?:your|its|the) (?:next |final |last |first )?(?:destination|stop|port of call)\b", r"go to \1",
               "and afterwards make the living room your next destination", "and afterwards go to the living room"),
    Rewrite.of("stationed within", r"\b(?:stationed|positioned|parked|located|situated) (?=(?:in|within|inside)\b)", "",
               "having spent five seconds stationed within the red bathroom", "having spent five seconds within the red bathroom"),
    Rewrite.of("in which order you are doing it, is not important",
               r"\b(?:in )?(?:which|what) order (?:you (?:are )?(?:do|doing|visit|visiting|take|taking|go|going)(?: it| them| there)?)?,? "
               r"(?:it )?(?:is not important|is not matter|does not matter|is unimportant|is of no importance|is irrelevant)\b",
               "in any order", "the yellow room. in which order you are doing it, is not important.", "the yellow room. in any order."),
    Rewrite.of("apart of", r"\bapart of\b", "apart from", "visit all rooms apart of bedrooms", "visit all rooms apart from bedrooms"),
    Rewrite.of("once either has been reached",
               r"\bonce (?:either|one of them|either one|either of them|the chosen one|that one)(?: of them)? (?:has been|is) "
               r"(?:reached|visited|entered)\b", "after that", "the dining room; once either has been reached, continue",
               "the dining room; after that, continue"),
    Rewrite.of("when you've got it, go to", r"\bwhen (?:you|each of you) (?:have|has) (?:got|gotten|grabbed|picked up|collected) "
               r"(?:it|them|yours|your ingredient|your one)\s*,?\s*(?=(?:go|head|move|return|bring|take)\b)", "then each robot ",
               "a2's on ingredient 4. when you have got it, go to the cooking room.",
               "a2's on ingredient 4. then each robot go to the cooking room."),
    Rewrite.of("whenever a rover observes a spot, it",
               rf"\bwhenever (?:a|any|some) {_ROBOT_NOUN} (?:observes|visits|covers|checks) (?:a|any|an|the) (?:observation )?"
               r"(?:spot|point|site|location)s?,\s*(?:it|that rover|that robot|the rover|the robot)\b", "after each observation, that robot",
               "whenever a rover observes a spot, it is required to reach", "after each observation, that robot is required to reach"),
    Rewrite.of("while respecting the lock system:",
               r"\b(?:while |by )?(?:respecting|abiding by|honouring|honoring|obeying|observing|keeping to|sticking to) (?:the |this )?"
               r"(?:lock system|locking rule|key(?:-| )before(?:-| )door rule|rules?|constraints?|conditions?|pairing between keys and doors)"
               r"(?: that)?\s*:?", " ; ", "visit goal 1 while respecting the lock system: door 1 stays off-limits until key 1",
               "visit goal 1  ;  door 1 stays off-limits until key 1"),
    Rewrite.of("subject to two constraints:", r",?\s*\bsubject to (?:the following|two|three|these|a few) (?:constraints|conditions|rules)\s*:",
               ";", "visit goals 1 through 5, subject to two constraints: door i", "visit goals 1 through 5; door i"),
    Rewrite.of("two requirements hold:", r"(^|[.;]\s*)(?:two|three|four|\d) (?:requirements|conditions|constraints|rules|things) "
               r"(?:hold|must hold|are required)\s*:", r"\1", "two requirements hold: no rover may go", " no rover may go"),
    Rewrite.of("checked off the gym", r"\bcheck(ed|s|ing)? off\b", r"visit\1", "once you have checked off the exercise room",
               "once you have visited the exercise room"),
    Rewrite.of("not later of time 20", r"\bnot later of\b", "not later than", "be in yellow restroom not later of time 20",
               "be in yellow restroom not later than time 20"),
    Rewrite.of("its assigned item", r"\b(its|their) (?:assigned|designated|allotted|own assigned) (?:item|ingredient|one|load)\b",
               r"\1 ingredient", "once each has collected its assigned item", "once each has collected its ingredient"),
    Rewrite.of("first robot ... second robot", rf"(?<!the )(?<!a )\b(first|second|third|fourth) ({_ROBOT_NOUN})\b", r"the \1 \2",
               "first robot must take ingredient 1 and second robot ingredient 4",
               "the first robot must take ingredient 1 and the second robot ingredient 4"),
    Rewrite.of("for the duration of the run", r"\s*,?\s*\b(?:for|during|throughout) the (?:duration|length|course|whole) of the "
               r"(?:run|task|mission|journey|trip)\b|\s*,?\s*\b(?:(?:for|during|throughout) )?(?:the )?(?:entire|whole) run\b",
               " for the whole task",
               "keeping well away from the kitchen for the duration of the run, travel", "keeping well away from the kitchen for the whole task, travel"),
    Rewrite.of("for no less than 3 s", r"\bfor (?:no less than|not less than|a minimum of|at least) (?=\w+ ?(?:seconds?|secs?|s)\b)", "for ",
               "linger there for no less than three seconds", "linger there for three seconds"),
    Rewrite.of("go around to", r"\b(go|goes|going) around to\b", r"\1 to", "go around to the kitchen, living room", "go to the kitchen, living room"),
    Rewrite.of("after you grab one, take it to",
               r"\bafter (?:you|it|they) (?:grab|grabs|pick up|picks up|collect|collects|get|gets|take|takes|observe|observes|visit|visits) "
               r"(?:one|it|an ingredient|a spot|each one)\s*,\s*", "then that robot will ",
               "need picking up by somebody, and after you grab one, take it to the cooking room",
               "need picking up by somebody, and then that robot will take it to the cooking room"),
    Rewrite.of("split up the four ingredients however you want",
               r"\b(?:you two |you all |you )?(?:split|divide|share) up (the (?:[a-z0-9]+ ){0,3}?(?:ingredients|spots|goals|stations|points|alcoves|sites))"
               r"(?: between (?:you|yourselves|them))?(?: however(?: you (?:want|like|see fit|please))?| any way you (?:want|like))?",
               r"every one of \1 must be visited by some robot",
               "you two split up the four ingredients however you want.", "every one of the four ingredients must be visited by some robot."),
    Rewrite.of("dividing the work however it sees fit,",
               r",?\s*\b(?:dividing|dividing up|splitting|sharing) (?:the work|the tasks|the job|the labour|the labor)"
               r"(?: between (?:them|you|themselves))? (?:however|as|any way) (?:it|they|you) (?:sees?|see) fit\b\s*,?", ",",
               "gather all four ingredients, dividing the work however it sees fit, with", "gather all four ingredients, with"),
    Rewrite.of(", cool?", r",?\s*\b(?:cool|ok|okay|got it|capisce|yeah|right|alright)\s*\?\s*$", ".",
               "then they both bring their stuff back over to the cooking room, cool?",
               "then they both bring their stuff back over to the cooking room."),
    Rewrite.of("so that the data can be sent", r",?\s*\bso (?:that )?(?:the|its|their) (?:data|observations?|readings?|results?) "
               r"(?:can|could|may) be (?:sent|transmitted|relayed|uploaded)\b", "",
               "proceeding to t1 no more than two seconds later so that the data can be sent.", "proceeding to t1 no more than two seconds later."),
    Rewrite.of("(keys and doors are numbered 1 to 7)",
               r"\s*\(\s*(?:the )?(?:keys and doors|doors and keys|keys|doors|goals) (?:are )?numbered (?:from )?\w+ (?:to|through|-) \w+\s*\)"
               r"|,\s*numbered (?:from )?\w+ (?:to|through) \w+\s*,", "",
               "never pass through a door before visiting its key (keys and doors are numbered 1 to 7);",
               "never pass through a door before visiting its key;"),
    Rewrite.of("may it, and indeed should it,", r"\bmay (it|you|the robot),\s*and (?:indeed |also )?(?:should|must) \1,\s*", r"must \1 ",
               "only after that may it, and indeed should it, enter the living room", "only after that must it enter the living room"),
    Rewrite.of("treating X as forbidden",
               r"\btreat(?:ing|s)? ((?:the |a )?[a-z]+(?: [a-z]+)?(?: \d+)?(?:,? the [a-z]+(?: [a-z]+)?,?)?) as (?:forbidden|off-limits|off limits|"
               r"out of bounds|a no-go zone|no-go|closed)\b", r"avoiding \1",
               "visit room 6, the exercise room, while treating room 5, the living room, as forbidden.",
               "visit room 6, the exercise room, while avoiding room 5, the living room,."),
    Rewrite.of("first before", r"\bfirst,? before\b", "before", "pick up key 2 first before going into door 2",
               "pick up key 2 before going into door 2"),
    Rewrite.of("after it to", r"\bafter (?:it|this)(?= (?:to|go|goes|head|heads|come|comes|you|proceed)\b)", "after that",
               "the kitchen first and after it to the bedroom", "the kitchen first and after that to the bedroom"),
    Rewrite.of("(pick 1)", r"\s*\(\s*(?:pick|choose|select|take) (?:1|one|either|any)(?: of them)?\s*\)", "",
               "kitchen or dining room (pick 1) -> then pink bedroom", "kitchen or dining room -> then pink bedroom"),
    Rewrite.of("(fixed pairing)", r"\s*\(\s*(?:fixed|strict|set|exact) (?:pairing|pairs|assignment|matching)\s*\)", "",
               "a1->g1, a2->g2 (fixed pairing)", "a1->g1, a2->g2"),
    Rewrite.of("it is not matter", r"\b(?:it )?is not matter\b|\bit not matter\b", "does not matter",
               "which one is first, it is not matter", "which one is first, does not matter"),
    Rewrite.of("which one is first, it does not matter",
               r",?\s*\b(?:and )?which (?:one|room|place|of them) (?:is|comes|goes|you visit) first,? (?:it )?(?:does not|do not) matter\b",
               ", in any order", "the gym and the kitchen, which one is first, it does not matter",
               "the gym and the kitchen, in any order"),
    Rewrite.of("a stay lasting 3 seconds",
               r"\bfor an? (?:stay|wait|visit|dwell|pause|period|spell) (?:lasting|of) (?=\w+ ?(?:seconds?|secs?|s)\b)", "for ",
               "settle into the pink bedroom for a stay lasting three seconds", "settle into the pink bedroom for three seconds"),
    Rewrite.of("give X a wide berth", r"\bgiv(?:e|es|ing) ((?:the |a |any )?[a-z]+(?: [a-z]+)?(?: ?\d+)?) a wide berth\b",
               r"avoiding \1", "all while giving the dining room a wide berth", "all while avoiding the dining room"),
    Rewrite.of("free of any contact with",
               r"\b(?:remain|remaining|stay|staying|keep|keeping|be|being) (?:free|clear) of (?:any |all )?(?:contact|collision|collisions) with\b",
               "never touching", "all while remaining free of any contact with the black walls",
               "all while never touching the black walls"),
    Rewrite.of("the one who picked it up",
               r"\bthe (?:one|robot|rover|agent) (?:who|that) (?:picked|collected|grabbed|fetched|observed|visited|got) (?:it|them)(?: up)?\b",
               "that robot", "then the one who picked it up heads to the cooking room",
               "then that robot heads to the cooking room"),
    Rewrite.of(", between them,", r",\s*between (?:them|themselves)\s*,\s*", " ",
               "the three rovers should, between them, observe o1", "the three rovers should observe o1"),
    Rewrite.of("same deal but with", r",?\s*(?:the )?same (?:deal|thing|idea|story|drill),? but (?:with|for) ", ", ",
               "a2, same deal but with ingredients 4 - pick it up", "a2, ingredients 4 - pick it up"),
    Rewrite.of("no need to bother with X.",
               r"(^|[.;]\s*)(?:there is |there's |you have |you've got )?no need to (?:visit|go to|go into|enter|bother with|"
               r"worry about|stop (?:at|by|in)) ([^.;]+?)(?=\s*(?:[.;]|$))", r"\1\2 do not need to be visited",
               "hit the kitchen. no need to bother with the bedrooms or bathrooms.",
               "hit the kitchen. the bedrooms or bathrooms do not need to be visited."),
    Rewrite.of("then cook", r"\bthen\s+cook(?=\s*(?:[.;,]|$))", "then cooking room", "a1: ingr1 then cook. a2: ingr4 then cook.",
               "a1: ingr1 then cooking room. a2: ingr4 then cooking room."),
    Rewrite.of("ing. 1", r"\b(ing|ingr|ingred|rm|obs|trans)\.\s*(?=\d)", r"\1 ", "r1 gets ing. 1, r2 gets ing. 4",
               "r1 gets ing 1, r2 gets ing 4"),
    Rewrite.of("you two", r"\byou (?:two|three|four|all)\b(?! (?:seconds?|secs?|s|minutes?)\b)", "you",
               "you two need to grab all four ingredients", "you need to grab all four ingredients"),
    Rewrite.of("till end", r"\b(until|till) end\b", "until the end", "every goal occupied, stay till end",
               "every goal occupied, stay until the end"),
    Rewrite.of("is not allow to enter", r"\b(is|are) not (?:allow|allowed|permit|permitted)(?: to (?:enter|go in|visit|be entered|go))?"
               r"(?=\s*(?:[.;]|$))",
               r"\1 off limits", "the dining room is not allow to enter.", "the dining room is off limits."),
    Rewrite.of(", it's off limits", r"(?:[,;]|\s-+)\s*(?:it is|it's|that is|that's|consider it|treat it as) (?:strictly |completely |"
               r"totally |entirely )?(?:off[ -]?limits|forbidden|out of bounds|banned|prohibited)"
               r"(?: (?:for|during|throughout) (?:the|your) (?:whole|entire) (?:run|task|mission|time))?(?=\s*(?:[.;]|$))", "",
               "just don't go through the living room at all, it's off limits.",
               "just don't go through the living room at all."),
    Rewrite.of("the bedroom that isn't the master", r"\b(bedroom),? (?:that|which) (?:is not|isn't) the master(?: one| bedroom)?\b",
               r"\1", "then the bedroom that isn't the master", "then the bedroom"),
    Rewrite.of("walls: never", r"\b(walls?)\s*:\s*(?:never|none|no|avoid|no contact|no touching|untouched)\b", r"never touch the \1",
               "each key before its door | walls: never", "each key before its door | never touch the walls"),
    Rewrite.of("not more late than every", r"\b(?:not|no) (?:more late|later) than (?=(?:once )?every\b)", "at least ",
               "all rovers must charging not more late than every 4 second", "all rovers must charging at least every 4 second"),
    Rewrite.of("(the others are not)", r"\(\s*the others (?:are not|need not be|do not matter|are optional)\s*\)|,?\s*whether you "
               r"(?:enter|visit) the others (?:or not )?is (?:of no concern|up to you|irrelevant|optional)", "",
               "four rooms are required of you (the others are not): the kitchen", "four rooms are required of you : the kitchen"),
    Rewrite.of("the rest", r"\bthe (?:rest|others|remaining ones)\b(?! of)", "the_others", "a1 to g1 within 2 s, the rest later",
               "a1 to g1 within 2 s, the_others later"),
    Rewrite.of("the goal bearing its own number",
               r"\bthe (?:blue )?(goal|key|spot|ingredient)s? (?:bearing|with|that bears|which bears|that has|carrying|having|"
               r"marked with|labell?ed with|whose number (?:matches|is)) (?:its|their|your|his|her) (?:own )?(?:number|index|label|numeral|own)\b(?: on it)?",
               r"its own \1", "each robot goes to the goal bearing its own number, the goal with your number on it", "each robot goes to its own goal, its own goal"),
    Rewrite.of("its matching goal",
               r"\b(?:its|their|your) (?:own )?(?:matching|corresponding|correspondingly numbered|same numbered|same-numbered|"
               r"equally numbered|identically numbered|like-numbered|similarly numbered|designated|assigned) (goal|key)s?\b",
               r"its own \1", "each bot goes to its matching goal", "each bot goes to its own goal"),
    Rewrite.of("its own goal: the first to the first",
               r"\b(its own (?:goal|key)|(?:goal|one) (?:directly |right |straight )?above (?:its starting position|its start|where it starts))"
               r"(?: please| pls| plz)?\s*(?::|\s-+|,)\s*(?:with |from )?(?=(?:the first|robot 1|robot one|agent 1|a1|1 to|one to)\b)"
               r"[^.;]*?(?=\s*(?:[.;]|$))", _restated_pairs,
               "each robot goes to its own goal: the first robot to the first goal, the second to the second, and so on.",
               "each robot goes to its own goal."),
    Rewrite.of("that ingredient's alcove",
               rf"\b(ingredient|observation spot|goal|key)(?:'s| {POSSESSIVE}) (?:alcove|station|area|spot|region|square)\b",
               r"\1", f"some agent should enter that ingredient {POSSESSIVE} alcove and",
               "some agent should enter that ingredient and"),
    Rewrite.of("not a single goal", r"\bnot (?:a )?single\b", "no", "make sure that not a single goal goes unreached",
               "make sure that no goal goes unreached"),
    Rewrite.of("one in each corner", r",?\s*(?:-+\s*)?\b(?:one|1) (?:in|at) each (?:of the (?:four )?)?corners?\b\s*(?:-+\s*)?,?", ",",
               "each of the four observation spots, one in each corner, is visited", "each of the four observation spots, is visited"),
    Rewrite.of("having first X, and not a moment sooner",
               r"\b(?:(having)|after) ((?:first )?[a-z0-9 ]+?)\s*,?\s*(?:and )?not (?:a|one) (?:moment|second|minute|instant) (?:before|sooner|earlier)\b",
               lambda m: f"only after {m.group(1) + ' ' if m.group(1) else ''}{m.group(2)}",
               "having first called at the gym, and not a moment sooner, enter the kitchen; after visiting the kitchen, and not "
               "a second earlier, the dining room", "only after having first called at the gym, enter the kitchen; only after "
               "visiting the kitchen, the dining room"),
    Rewrite.of("and not a moment before", r",?\s*(?:and )?not (?:a|one) (?:moment|second|minute|instant) (?:before|sooner|earlier)\b",
               "", "only then, and not a moment before, should you", "only then, should you"),
    Rewrite.of("begin, if you would, by", r"\b(begin|start),? (?:if you (?:would|will|please)|please|kindly),? by\b", r"\1 by",
               "begin, if you would, by calling at the gym", "begin by calling at the gym"),
    Rewrite.of("required that room 1",
               r"(?<!after )(?<!before )(?<!until )(?<!till )(?<!so )(?<!such )(?<!than )(?<!of )(?<!like )(?<!see )\bthat "
               r"(?=(?:room|goal|key|door|ingredient|spot|transmitter|charger|region|area)s? ?\d)",
               "", "it is requested that room 1 be entered, and that room 2 is avoided",
               "it is requested room 1 be entered, and room 2 is avoided"),
    Rewrite.of("how you sequence them is up to you",
               r"\b(?:how|in what order|which order) you (?:sequence|order|arrange|schedule) (?:them|these|those|it)(?: visits)? "
               r"is (?:up to you|your choice|your call|yours to decide|left to you)\b", "in any order",
               "the two blue rooms. how you sequence them is up to you.", "the two blue rooms. in any order."),
    Rewrite.of("the sequence is left to you",
               r"\b(?:with )?(?:the )?(?:order|sequence) (?:is )?left (?:entirely |wholly |completely )?(?:up )?to you\b",
               "in any order",
               "visiting each at least once; the sequence is left entirely to you", "visiting each at least once; in any order"),
    Rewrite.of("during your run", r"\bduring (?:your|the|its) run\b", "", "both blue rooms during your run, in any order",
               "both blue rooms , in any order"),
    Rewrite.of("at intervals of no more than", r"\bat intervals of (?:no more than|at most|not more than|under|less than|up to) ",
               "at least every ", "recharge at intervals of no more than four seconds", "recharge at least every four seconds"),
    Rewrite.of("get every ingredient picked up", r"\b(?:get|have) ((?:every|each|all|all the|both|the)"
               r"(?: (?!(?:robot|rover|agent|one|that|who|which)\b)[a-z0-9]+){1,4}?) "
               r"(picked up|collected|gathered|observed|visited|grabbed|checked|covered)\b",
               lambda m: f"{_bare(m.group(2))} {m.group(1)}", "get every ingredient picked up within 5 secs",
               "pick up every ingredient within 5 secs"),
    Rewrite.of("more small", r"\bmore (small|big|large|tiny|little)\b",
               lambda m: {"small": "smaller", "big": "bigger", "large": "larger", "tiny": "tinier", "little": "smaller"}[m.group(1)],
               "the blue room which is more small, after the blue room more big", "the blue room which is smaller, after the blue room bigger"),
    Rewrite.of("the kitchen... I mean the cooking room",
               r"\bthe [a-z]+(?: [a-z]+)?\s*(?:\.{2,3}|\u2026|,|\s-+)\s*(?:i mean|sorry|no wait|or rather|i meant),?\s*(?=the\b)", "",
               "then that robot goes to the kitchen... i mean the cooking room.", "then that robot goes to the cooking room."),
    Rewrite.of("follow each observation within 2 s with a visit to",
               r",?\s*(?:and )?follow each (?:such )?observation within (\w+ (?:seconds?|secs?|s)) (?:with|by) a visit"
               r"(?: by (?:the same|that|the observing) (?:rover|robot|agent))? to", _each_observation_then,
               "observe all four spots, and follow each observation within two seconds with a visit by the same rover to t1",
               "observe all four spots, each then within two seconds reach t1"),
    Rewrite.of("never departed", r"\b(?:thereafter |then )?never (?:again )?(?:departed|departs|depart|left|leaves|leave)(?: again)?\b", "stays there forever",
               "each by a robot that arrived and thereafter never departed", "each by a robot that arrived and stays there forever"),
    Rewrite.of("once in place", r"\b(once|when|after) (?:it is |they are )?in place\b", r"\1 there",
               "each of which, once in place, stays there", "each of which, once there, stays there"),
    Rewrite.of("remains in place", r"\b(remains?|stays?|remaining|staying) in place\b", r"\1 there",
               "a robot that has settled there and remains in place", "a robot that has settled there and remains there"),
    Rewrite.of("door of same #", r"\b(door|key|goal) (?:of|with) (?:the )?same (?:#|number|no)(?=[\s.,;]|$)", r"its \1",
               "keys 1-5, each before door of same #.", "keys 1-5, each before its door."),
    Rewrite.of("rule is,", r"(^|[.;]\s*)(?:the )?rule is,?\s*", r"\1", "get all keys. rule is, you can't go through door n",
               "get all keys. you can't go through door n"),
    Rewrite.of("treat each door as locked",
               r"\b(?:treat|think of|consider|regard) ((?:each|every|all|all the|each of the) (?:[a-z]+ ){0,2}?doors?) as "
               r"(?:locked|closed|shut|off[ -]limits|forbidden|barred)\b", r"keep \1 shut",
               "treat each red door as locked until its key has been collected", "keep each red door shut until its key has been collected"),
    Rewrite.of("bdrm", r"\bbe?drm(s?)\b", r"bedroom\1", "then master bdrm (green), no bedrms", "then master bedroom (green), no bedrooms"),
    Rewrite.of("rms 1, 5", r"\brms(?= \d)", "rooms", "rms 1, 5, 6, 8 - any order", "rooms 1, 5, 6, 8 - any order"),
    Rewrite.of("not req'd", r"\bnot req(?:'?d| would|uired)\b", "not required", "skip bedrooms (not req would).",
               "skip bedrooms (not required)."),
    Rewrite.of("each visit follows the one before it",
               r",?\s*(?:ensuring|making sure|so|such) (?:that )?each (?:visit|stop|one) (?:follows|comes after) the one before(?: it)?\b",
               ", in this order", "pay calls on the gym, the kitchen and the bedroom, ensuring that each visit follows the one before it",
               "pay calls on the gym, the kitchen and the bedroom, in this order"),
    Rewrite.of("pair the robots and goals by number", r"\bpair (?:up )?the (robot|rover|agent)s and (?:the )?(goal)s by (?:their )?numbers?\b",
               r"each \1 goes to its own \2", "pair the robots and goals by number, with the first robot",
               "each robot goes to its own goal, with the first robot"),
    Rewrite.of("a > b > c", r"(?<=[a-z0-9])\s*>\s*(?=[a-z])", " then ", "rm6 > rm5 > rm3", "rm6 then rm5 then rm3"),
    Rewrite.of(", each one.", r",\s*each one(?=\s*(?:[.;]|$))", "", "o2 and o3 must be observed by some robot, each one.",
               "o2 and o3 must be observed by some robot."),
    Rewrite.of(", meaning ...", r",\s*meaning (?:that )?[^.;,]*,?", ",",
               "keep every rover within 4 s of a charger, meaning each must reach c1 or c2 often, while",
               "keep every rover within 4 s of a charger, while"),
    Rewrite.of("carry out the following sequence:",
               r"\b(?:please |kindly )?(?:carry out|perform|execute|follow|complete|undertake|make)(?: the following| this| a| the)?"
               r"(?: simple| short| brief)?(?: (?:two|three|four|2|3|4)[ -](?:stage|step|part|leg))?"
               r" (?:sequence|route|plan|tour|itinerary|visit|task|steps?|instructions?|journey)(?: with care| carefully| precisely)?\s*:",
               "", "please carry out the following sequence with care: first, room 1; then room 4.",
               " first, room 1; then room 4."),
    Rewrite.of("comply with these requirements:",
               r"\b(?:please )?(?:comply with|satisfy|meet|fulfil|fulfill|respect|obey|follow|honou?r|adhere to|abide by) "
               r"(?:all |both |each )?(?:of )?(?:these|the following|the|all these|all the following)(?: (?:two|three|four|\d))?"
               r"(?: (?:requirements?|conditions?|constraints?|rules?|points|stipulations?))?\s*:", "",
               "please satisfy both of the following: o1 is observed", " o1 is observed"),
    Rewrite.of("guide the robot through the maze so that",
               r"\b(?:guide|steer|direct|navigate|lead|take|move) (?:the robot|the agent|it)(?:,[^,]*,)? through the "
               r"(?:maze|map|house|world|grid|environment|level|rooms)(?: so that| such that| in such a way that)",
               "", "guide the robot, which begins beside key 1, through the maze so that all goals are visited",
               " all goals are visited"),
    Rewrite.of("coordinate the team so that",
               r"\b(?:coordinate|organi[sz]e|arrange|divide|split|schedule|manage|deploy|plan|distribute|share|allocate)"
               r"(?:\s+[a-z0-9']+){0,10}?\s*,?\s+(?:so that|so long as|such that|in such a way that|provided that)\b", "",
               "kindly coordinate the three rovers so that o1 is observed", "kindly  o1 is observed"),
    Rewrite.of("begin your route at", r"\b(begin|start)(?: off)? (?:your|the|its) (?:route|journey|tour|trip|run|path|mission) "
               r"(?=(?:at|in|with|by)\b)", r"\1 ", "begin your route at the kitchen", "begin at the kitchen"),
    Rewrite.of("a dwell there is required", r"\bthere (?:is|are) (?=(?:required|needed|necessary|mandatory|essential|expected)\b)",
               "there ", "a five second dwell there is required", "a five second dwell there required"),
    Rewrite.of("then, afterwards,", r"\bthen,?\s+(?:only\s+)?(?:afterwards?|after that|subsequently|thereafter)\b,?\s*", "then ",
               "and then, afterwards, at the bedroom", "and then at the bedroom"),
    Rewrite.of("every one", r"\bevery one(?= (?:must|should|has|needs?|is|will|shall|ought|gets?)\b)", "each one", "every one must be reached", "each one must be reached"),
    Rewrite.of("for all five", rf"\bfor all {_COUNT}(?= [a-z]+s\b|\s*(?:[,;.)]|$))", "for all",
               "that goes for all five doors", "that goes for all doors"),
)
"""Remarks that add nothing the reader writes into STL, said plainly or dropped: that a choice is free
('does not matter which', 'either will do'), that the order is ('the sequence is yours to choose'),
a count that restates a set ('every goal (there are five)', 'each of the three rovers'), and the
stress on a stay ('five uninterrupted seconds')."""

NOTATION: tuple[Rewrite, ...] = (
    Rewrite.of("t = n", r"\bt\s*=\s*(\d)", r" time \1", "by t=20", "by  time 20"),
    Rewrite.of("& and +", r"[&+]", " and ", "the gym & the kitchen", "the gym  and  the kitchen"),
    Rewrite.of("|", r"\|", " or ", "(kitchen | dining)", "(kitchen  or  dining)"),
    Rewrite.of("#", r"#", " ", "door #3", "door  3"),
    Rewrite.of("slash between words", r"(?<=[a-z0-9]) ?/ ?(?=[a-z])", " or ", "the gym/kitchen, t1/t2, room1 / room8",
               "the gym or kitchen, t1 or t2, room1 or room8"),
    Rewrite.of("an 'or' list, then each",
               r"(^|[.;:]\s*)((?:[a-z0-9]+ ){0,3}?[a-z0-9]+(?:\s+or\s+(?:[a-z0-9]+ ){0,3}?[a-z0-9]+)+)\s*(?:,|\s-+)\s*"
               r"(?=(?:each|every one|all of them)\b)", _listed_with_or,
               "g1 or g2 or g3 - each needs a visitor", "g1 and g2 and g3, each needs a visitor"),
    Rewrite.of("each +≤2s to", r"\beach\s+and\s+(?:at most|max|within|<=|≤)\s*(?=\w+ ?(?:s|secs?|seconds?)\b)", "each then within ",
               "4 obs spots, each  and  at most 2s to a transmitter", "4 obs spots, each then within 2s to a transmitter"),
    Rewrite.of("x3s", r"\bx\s*(\d+(?:\.\d+)?) ?(?:s|secs?|seconds?)\b", r"for \1 s", "goal 2 x3s, red wc  x  5 s", "goal 2 for 3 s, red wc  for 5 s"),
    Rewrite.of("glued unit", r"\b(\d+(?:\.\d+)?)(s|sec|secs|seconds?|mins?|minutes?)\b", r"\1 \2",
               "stay 5s", "stay 5 s"),
    Rewrite.of("hyphen in a word", r"(?<=\w)-(?=\w)", " ", "the light-pink room", "the light pink room"),
)
"""Notation as words: 't=20', '&', '+', 'a/b', '5s', 'light-pink'."""

PUNCTUATION: tuple[Rewrite, ...] = (
    Rewrite.of("means in brackets", r"\s\(\s*((?:by|via|through) [^-,;.()]{1,60}?)\s*\)\s", r" \1 ",
               "the observer transmitting (by reaching either transmitter) within two seconds",
               "the observer transmitting by reaching either transmitter within two seconds"),
    Rewrite.of("aside between dashes", r"\s-+\s((?:by|via|through|promptly|quickly|immediately|within|at most|no more than|"
               r"that is|namely|i\.?e\.?)\b[^-,;.]{0,60}?)\s-+\s", r" \1 ",
               "the data transmitted - by reaching either transmitter - within two seconds",
               "the data transmitted by reaching either transmitter within two seconds"),
    Rewrite.of("dash between clauses", r"(^|\s)-+(?=\s|$)", " , ", "the gym - then the kitchen",
               "the gym ,  then the kitchen"),
    Rewrite.of("full stop", r"(?<!\d)\.|\.(?!\d)", " . ", "go. then stay 2.5 s", "go .  then stay 2.5 s"),
    Rewrite.of("! and ?", r"[!?]", " . ", "go now!", "go now . "),
    Rewrite.of("aside before its rank", r"(?<=[a-z0-9])\s*\(([^()]{1,40})\)\s*(first|next|last|second|third|fourth|fifth)(?=\s*(?:[,;.]|$))",
               r" \2 (\1)", "small blue (gym) first, big blue next", "small blue first (gym), big blue next"),
    Rewrite.of("(blue, centre)", rf"\(\s*({_COLOUR_WORDS})\s*,\s*(?:in the |at the |on the )?((?:(?:top|bottom|upper|lower|far) )?"
               r"(?:left|right|centre|center|middle|top|bottom)(?: (?:side|corner|part|of the house))?)\s*\)", r"(the \1 one in the \2)",
               "living rm (blue, centre) is a no-go", "living rm (the blue one in the centre) is a no-go"),
    Rewrite.of("(pink bedroom)", rf"\(\s*((?:{_COLOUR_WORDS}) [a-z]+(?: [a-z]+)?)\s*\)", r"(the \1)",
               "the room that is closest to red but not red (pink bedroom) and", "the room that is closest to red but not red (the pink bedroom) and"),
    Rewrite.of("a choice in brackets", r"(^|[,;:.]\s*)[({\[]\s*((?:[a-z0-9]+ ){0,3}?[a-z0-9]+(?:\s+or\s+(?:[a-z0-9]+ ){0,3}?[a-z0-9]+)+)"
               r"\s*[)}\]]", r"\1\2", "{kitchen  or  dining} first", "kitchen  or  dining first"),
    Rewrite.of("emoji", "[\U0001F000-\U0001FAFF\u263a\u2639]+", " ", "your pick \U0001F604 then bedroom", "your pick   then bedroom"),
    Rewrite.of("brackets", r"[()\[\]{}]", " , ", "the gym (10 s)", "the gym  , 10 s , "),
    Rewrite.of("except X, namely A, B", r"(\b(?:except|but|apart from|other than|excluding|save|besides|with the exception of|aside from)\b[^.;:]*?)"
               r"\s*,\s*(?:namely|that is|i\.?e\.?|in other words|that is to say|to wit)\b\s*,?", r"\1 :",
               "every room except the bedrooms , that is , the kitchen and the gym", "every room except the bedrooms : the kitchen and the gym"),
    Rewrite.of("separator", r"[,;:]", r" \g<0> ", "the gym, then", "the gym ,  then"),
    Rewrite.of("quotes and emphasis", r"[\"'`*_~](?![a-z0-9])|(?<![a-z0-9])[\"'`*~]", " ",
               "the *gym* or 'kitchen'", "the  gym  or  kitchen "),
)
"""Punctuation as separate tokens (',', '.'), and the marks that say nothing dropped."""

REWRITES: tuple[Rewrite, ...] = (
    *SHAPES, *TEMPORAL_OPERATORS, *SYMBOLS, *SPELLINGS, *PHRASINGS, *CONTRACTIONS, *REMARKS, *NOTATION, *PUNCTUATION,
)
"""Every rewrite, in the order :func:`apply_rewrites` applies them.

Each rewrite sees the text the rewrites before it have left, so order matters wherever a rewrite
reads what another writes or removes:

- ``w/o`` comes before ``w/`` ('go w/o stopping' would be 'with o stopping'), and
  :data:`SPELLINGS` before :data:`NOTATION`, whose ``slash between words`` would make it 'w or o'.
- :data:`SPELLINGS` come before :data:`PHRASINGS`, which read their output: 'don t enter the gym
  yet, visit the kitchen first' is a ``not yet, first`` once ``don t`` has written 'do not'.
- :data:`PHRASINGS` and :data:`REMARKS` come before :data:`PUNCTUATION`: ``(and so on)``, ``(no
  deadline)`` and ``(there are five)`` read the brackets that ``brackets`` turns into commas.
- :data:`REMARKS` come after :data:`CONTRACTIONS`, whose 'does not' they read ('doesn't matter which').
- In :data:`PHRASINGS`, ``after each`` comes before ``after,``, which reads the 'after ,' it leaves
  ('; after every observation, that rover ...' is '; afterwards, that rover ...').
- In :data:`CONTRACTIONS`, ``won't`` and ``can't`` come before ``n't`` ('wo not', 'ca not'), and
  ``let's`` and ``it's`` before ``possessive 's``, which comes before ``other 's``: each later one
  takes every 's the earlier ones leave.
"""


def apply_rewrites(text: str, rewrites: Sequence[Rewrite] = REWRITES) -> str:
    """``text`` after each of ``rewrites`` (:data:`REWRITES`) in order."""
    for rewrite in rewrites:
        text = rewrite.apply(text)
    return text
