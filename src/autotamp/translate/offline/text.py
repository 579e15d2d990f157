"""From raw text to tokens: normalisation, lemmas, phrase lookup and spelling correction.

Normalisation (:func:`normalise`) runs this module's sentence-shape passes (numbered steps, ranges,
parallel lists, ...) and then the declared rewrites of :mod:`~.rewrites` (symbols, informal
spellings, phrasings, contractions, punctuation), in order.

The lexer reads the longest known phrase at each position (the general lexicon overlaid with the
scene's own words), so 'steer clear of', 'charging station' and 'living room' are one token each.
A word it does not know is corrected to a known word one edit away (two for long words) when
exactly one such word exists; otherwise it stays :attr:`Kind.UNKNOWN` and the translator refuses.
"""

from __future__ import annotations

import re
import unicodedata
from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache, cached_property, partial

from lemminflect import getAllLemmas

from autotamp.translate.offline.colours import COLOUR_WORDS, colour_phrases
from autotamp.translate.offline.lexicon import NUMBER_WORDS, ORDINAL_WORDS, Kind, Sense, Verb, phrase_senses
from autotamp.translate.offline.rewrites import POSSESSIVE, apply_rewrites

__all__ = ["POSSESSIVE", "THEN", "Lexicon", "Token", "base_lexicon", "lemma", "normalise", "tokenise"]

_MAX_PHRASE = 9


@dataclass(frozen=True)
class Token:
    """One word or phrase of the instruction, with what it means to the parser."""

    kind: Kind
    text: str
    value: object = None
    plural: bool = False

    def is_(self, kind: Kind, value: object = None) -> bool:
        return self.kind is kind and (value is None or self.value == value)

    @property
    def ends_sentence(self) -> bool:
        """Whether the token ends a sentence: '.' or ';' (normalisation writes '!' and '?' as '.')."""
        return self.kind is Kind.SEP and self.value in {".", ";"}

    @property
    def negates(self) -> bool:
        """Whether the token negates what follows it: 'not', 'never', 'no', 'without'."""
        return self.kind is Kind.NEG or self.is_(Kind.MARK, "without")


THEN = Token(Kind.MARK, "then", "then")
"""The marker 'then', as the token rewrites write it where the words said the next step another way."""

LIST_COMMA = ","
"""The text of the 'and' that glues list items cut at a comma back on (:mod:`~.splitting`): the phrase
reader tells an aside after a comma ('door 2, the red one,') from a second item said with 'and'."""


# -- normalisation ------------------------------------------------------------------------------

def _points_right(char: str) -> bool:
    """'→', '⇢', '▸', '»': an arrow or pointer to the right, by its Unicode name (not a bracket, nor an
    arrow struck through)."""
    name = unicodedata.name(char, "")
    return ("RIGHTWARDS" in name or "RIGHT-POINTING" in name) \
        and not any(word in name for word in ("LEFT", "BRACKET", "STROKE", "NOT"))


_RIGHT_POINTERS = {char: " then " for char in map(chr, (0xbb, *range(0x2190, 0x2c00))) if _points_right(char)}
"""Every arrow or pointer to the right that Unicode names ('→', '⟶', '⇒', '⇢', '▸', '►', '»'): the next step."""

_TYPOGRAPHY = str.maketrans({**_RIGHT_POINTERS, "\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"',
                             "\u2013": "-", "\u2014": " - ",
                             "\u2200": " for every ", "\u2203": " some ", "\u2228": " or ", "\u2227": " and ",
                             "\u00ac": " not ", "\u2208": " in ", "\u00d7": " x ", "\u2022": " ; ", "\u25cf": " ; "})
"""Curly quotes, dashes, arrows and the signs of logic (for all, exists, or, and, not, in) as plain
characters and words, before anything else reads the text."""

_ORDINAL_DIGITS = re.compile(r"^(\d+)(st|nd|rd|th)$")
_NUMBER = re.compile(r"^\d+(?:\.\d+)?$")


_NUMBERED = r"[a-z]+ ?\d+"
_NUMBERED_LIST = re.compile(rf"\b({_NUMBERED}(?:(?:\s*/\s*|,\s*|,?\s+and\s+){_NUMBERED})+)"
                            rf"\s+(before|then|prior to|ahead of|until|->|=>)\s+"
                            r"(?:(?:you |it |the robot )?(?:enter|visit|go to|go into|reach|go through)(?:e?s)?\s+|"
                            r"(?:entering|visiting|going to|going into|reaching|going through)\s+)?"
                            rf"({_NUMBERED}(?:(?:\s*/\s*|,\s*|,?\s+and\s+){_NUMBERED})+)(\s+respectively)?")
_RANGE = re.compile(r"\b(?:(?!(?:from|between|for|to|and|or|of|in|at|by|with|than|is|are|be|[ijkn])\b)([a-z]+) (\d+)|"
                    r"([a-z]+?)(\d+)) ?(?:-|to|through|thru|\.\.\.?|\u2026) ?(?:\3)?(\d+)\b"
                    r"(?! ?(?:seconds?|secs?|s|minutes?|mins?|m)\b)")
"""'goals 1-4', 'ingredient 1-4', 'o1-o4', 'goal1..goal4' (not 'wait 3-5 s', a span of time)."""


_WORDS = ("zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_LIST_SEPARATOR = re.compile(r"\s*/\s*|,\s*(?:and\s+)?|\s+and\s+")


_WORD_RANGE = re.compile(r"\b([a-z]+s),? (one|two|three|four|five|six|seven|eight|nine|ten) (to|through|thru|-) "
                         r"(one|two|three|four|five|six|seven|eight|nine|ten)\b,?")


_RANGE_SHAPES = (
    (re.compile(r"\b([a-z]{2,} )([ijkn]) \((?:for )?(?:\2 ?= ?)?(?:from )?(\d+) ?(?:to|-|through|thru|\.\.) ?(\d+)\)"),
     lambda m: m.group(0) if m.string[:m.start()].split()[-1:] in (["each"], ["every"], ["all"], ["any"])
     else f"{m.group(1)}{m.group(2)}, {m.group(2)} = {m.group(3)}..{m.group(4)}" + ("," if re.match(r"\s*[a-z]", m.string[m.end():]) else "")),
    (re.compile(r"\b([a-z]{2,}?)s?\.? \((?:from )?(\d+) ?(?:to|-|through|thru) ?(\d+)\)"), r"\1s \2 to \3"),
    (re.compile(r"\b([a-z]+) (\d+) (?:to|through|thru|-) \1 (\d+)\b"), r"\1s \2 to \3"),
    (re.compile(r"\b([a-z]+s) from (\d+) (to|through|thru) (\d+)\b"), r"\1 \2 \3 \4"),
    (re.compile(r"\b(?:every|each|all|all the) ([a-z]{2,}?)s? from (\d+) (to|through|thru) (\d+)\b"), r"\1s \2 \3 \4"),
    (re.compile(r"\b(goals|keys|doors|spots) numbered (?:one|1) (?:through|to|until|-) (two|three|four|five|six|seven|[2-9])\b"),
     lambda m: f"{m.group(1)} 1 to {NUMBER_WORDS.get(m.group(2), m.group(2))}"),
)
"""Ranges said another way, as 'nouns N to M': 'every ingredient (1 to 4)', 'every ingr. (1-4)', 'goal 1 to goal 5', 'goals
from 1 to 4', 'every key from 1 through 7', 'the goals numbered one through four'; an index letter's
range in brackets ('key i before door i (1-7)') as 'i = 1..7'."""


def _ranges(text: str) -> str:
    """'goals 1-4', 'o1-o4', 'keys 1 through 3', 'ingredients one to four', 'areas, one through four,'
    (and the shapes of :data:`_RANGE_SHAPES`): every number in between, as a list."""
    for pattern, replacement in _RANGE_SHAPES:
        text = pattern.sub(replacement, text)
    text = _WORD_RANGE.sub(lambda m: f"{m.group(1)} {_WORDS.index(m.group(2))} {m.group(3)} {_WORDS.index(m.group(4))}", text)
    def spell(m: re.Match) -> str:
        plural, first, glued, glued_first, last = m.groups()
        low, high = int(first or glued_first), int(last)
        if not low < high <= low + 20:
            return m.group(0)
        names = [f"{glued}{n}" for n in range(low, high + 1)] if glued else [str(n) for n in range(low, high + 1)]
        listed = ", ".join(names[:-1]) + " and " + names[-1]
        return f"{plural} {listed}" if plural else listed
    return _RANGE.sub(spell, text)


_NUMBER_LIST = re.compile(r"\b([a-z]+) (\d+(?:, \d+)+,? (?:and|or) \d+)\b(?! ?(?:seconds?|secs?|s|respectively)\b)")


def _joined_numbers(text: str) -> str:
    """'goals 1, 2 and 3' -> 'goals 1 and 2 and 3', 'door 1, 2 or 3' -> 'door 1 or 2 or 3': a list of
    numbers after a place noun is one phrase, also where it opens a clause (the comma would cut it)."""
    def join(m: re.Match) -> str:
        last = " or " if re.search(r"\bor \d+$", m.group(2)) else " and "
        return f"{m.group(1)} " + last.join(re.findall(r"\d+", m.group(2)))
    return _NUMBER_LIST.sub(join, text)


_NUM = rf"(?:\d+|{'|'.join(_WORDS)})"
_LIKEWISE = re.compile(rf",?\s*(?:and )?(?:the )?(?:same|likewise|similarly)(?: deal| thing| goes| applies| rule)?(?: for| with)\s+"
                       rf"((?:[a-z]+ )*?{_NUM}(?:(?:\s*/\s*|,\s*|,?\s+and\s+|\s+)(?:[a-z]+ )*?{_NUM})*)(?=\s*(?:[.;!?)]|$))")


_LIKEWISE_OTHERS = re.compile(r"\b(?:the )?(?:same|likewise|similarly)(?: deal| thing| goes| applies| rule)?(?: for| with)"
                              r"(?= (?:the |all the |each of the |every )?(?:other|remaining)\b)")
"""'..., likewise for the other doors': the clause before said again for places it does not name; the
marker the reader refuses (read as 'also', the rest would be skipped and those places lost)."""


_LIKEWISE_GLUE = frozenset({"and", "the", "numbered", "number", "numbers", "with"})
"""Words of a 'likewise for' list besides its nouns and numbers ('for the keys and doors numbered 3 and 4')."""


def _as_int(word: str) -> int:
    return int(word) if word.isdigit() else _WORDS.index(word)


def _likewise(text: str) -> str:
    """'key 1 before door 1, and the same for keys and doors 2 to 5', 'robot 1 to goal 1, likewise
    for 3 and 4': the clause before, said again for each number listed.  Only where that clause
    names one number (every number in it the same) and the list names only its nouns and numbers."""
    def repeat(m: re.Match) -> str:
        before = text[:m.start()]
        if re.search(r"\bdo(?:es)?\s*$", before):
            return m.group(0)  # 'robot 2 does the same with ingredient 4': :func:`_same_with`
        clauses = [c.strip() for c in re.split(r"[,:]", re.split(r"[;.]", before)[-1])]
        # the sentence's last clause that names a number ('robot 2 to goal 2, you get the idea, same for 3 and 4')
        clause = next((c for c in reversed(clauses) if re.search(rf"\b{_NUM}\b", c)), clauses[-1])
        numbers = {_as_int(n) for n in re.findall(rf"\b{_NUM}\b", clause)}
        words = set(re.findall(r"[a-z]+", clause))
        listed = [w for w in re.findall(r"[a-z]+", m.group(1)) if w not in _WORDS and w not in _LIKEWISE_GLUE]
        if len(numbers) != 1 or not all(w in words or w.rstrip("s") in words for w in listed):
            return re.sub(r"(?:the )?(?:same|likewise|similarly)\b(?: deal| thing| goes| applies| rule)?(?: for| with)",
                          "likewise_for", m.group(0), count=1)  # nothing to say again: one word the reader refuses
        again = [re.sub(rf"\b{_NUM}\b", str(n), clause) for n in dict.fromkeys(
            _as_int(n) for n in re.findall(rf"\b{_NUM}\b", m.group(1)))]
        return ", " + ", ".join(again[:-1]) + (", and " if len(again) > 1 else "") + again[-1]
    return _LIKEWISE_OTHERS.sub("likewise_for", _LIKEWISE.sub(repeat, text))


_SAME_WITH = re.compile(r"\s*(?:[;,.]\s*)(?:and )?((?:the )?(?:robot|rover|agent) \d+"
                        r"|the (?:first|second|third|fourth) (?:robot|rover|agent)|[ar]\d+)"
                        r"[,:]? (?:(?:does|should do|must do|will do|has to do|is to do|do) )?(?:the )?same(?: thing| deal)?,? "
                        r"(?:but (?:with |for )?|with |for )(?:the )?([a-z]+ \d+)(?=\s*(?:[.;!?]|$|(?:ok|okay|pls|please|thanks)\b))")
_ORDINAL_ROBOT = re.compile(r"\bthe (first|second|third|fourth) (robot|rover|agent)\b")
_ROBOT_LABEL = re.compile(r"((?:robot|rover|agent) \d+|[ar]\d+)\s*:\s*")
"""'r1: fetch ...', 'robot 1: ...': a robot named before a colon, as the subject of what follows."""


def _numbered_robot(text: str) -> str:
    """'the second robot' as 'robot 2', as the reader takes it."""
    return _ORDINAL_ROBOT.sub(lambda m: f"{m.group(2)} {ORDINAL_WORDS[m.group(1)]}", text)


def _same_with(text: str) -> str:
    """'robot 1 fetches ingredient 1 and brings it back; robot 2 does the same with ingredient 4' (or
    'the second robot same but with ingredient 4'): the clause before, said again with the other robot
    and the other place (both must appear in it); 'and
    then does likewise' says again what came after the last 'then', and 'before doing the same' what
    came after the last 'before' (:data:`_SAID_AGAIN`); a 'does the same' or 'does likewise' that
    cannot be said again stays one word the reader refuses."""
    def repeat(m: re.Match) -> str:
        before = text[:m.start()]
        sentence = before[max(before.rfind(sep) for sep in (";", ".")) + 1:].strip()
        labelled = _ROBOT_LABEL.match(sentence)  # 'r1: fetch ingredient 1 ...': the robot the label names
        clause = _numbered_robot(labelled.group(1) + " " + sentence[labelled.end():] if labelled
                                 else sentence[sentence.rfind(":") + 1:].strip())
        robot = _numbered_robot(m.group(1)).removeprefix("the ")  # 'the agent 2' -> 'agent 2'
        agent, place = re.sub(r"^([ar])(\d)", r"\1 \2", robot).split(), m.group(2).split()
        agent_at = re.compile(rf"\b{agent[0]} ?\d+\b")
        place_at = re.compile(rf"\b{place[0]}s? \d+\b")
        if len(agent_at.findall(clause)) != 1 or len(place_at.findall(clause)) != 1:
            return m.group(0)
        return "; " + place_at.sub(m.group(2), agent_at.sub(robot, clause))
    text = _SAME_WITH.sub(repeat, text)
    for likewise, said, mark in _SAID_AGAIN:
        text = likewise.sub(partial(_said_again, said=said, mark=mark), text)
    return _DOES_THE_SAME.sub("does_the_same", text)  # nothing to repeat: refused


_THEN_LIKEWISE = re.compile(r"\bthen (?:do|does) (?:likewise|similarly|the same(?: thing)?|so(?: too| as well)?)\b")
_DOES_THE_SAME = re.compile(r"\b(?:does|do|doing|should do|must do|will do) (?:the same(?: thing)?|(?:likewise|similarly|so too|so as well)"
                            r"(?! (?:with|for|at|in|to)\b))|(?<=[:,] )(?:the )?same (?:thing|deal)\b(?!,? (?:but|with|for)\b)")
"""'does the same', 'does likewise' (not 'does likewise with ingredient 4, then ...', which names its own place), and
'r2: same thing' with no verb (it had been skipped, and the task it repeats lost)."""
_THEN_WHAT = re.compile(r"\bthen ((?!(?:do|does) )[a-z0-9 ]+?)(?=\s*(?:[,;.]|\band\b|$))")


_BEFORE_LIKEWISE = re.compile(r"\bbefore doing (?:likewise|the same(?: thing)?|so too)\b")
_BEFORE_WHAT = re.compile(r"\bbefore ([a-z]+ing\b[a-z0-9 ]*?)(?=\s*(?:[,;.]|\band\b|$))")
_SAID_AGAIN = ((_THEN_LIKEWISE, _THEN_WHAT, "then"), (_BEFORE_LIKEWISE, _BEFORE_WHAT, "before"))
"""'... and then does likewise' / '... before doing the same', what the words after the last 'then' /
'before' (with a verb) say, and the mark they come after."""


def _said_again(m: re.Match, said: re.Pattern[str], mark: str) -> str:
    """'robot 1 fetches X and then goes to the cooking room, and robot 2 fetches Y and then does
    likewise', '... visits Y before doing the same': what came after the last ``mark`` before it, said again."""
    found = said.findall(m.string[:m.start()])
    return f"{mark} {found[-1]}" if found else m.group(0)


_NUMBERS_AFTER_PLURAL = r"[a-z]+s \d+(?:(?:,\s*|,?\s+and\s+)\d+)+"
_PLURAL_LISTS = re.compile(rf"\b({_NUMBERS_AFTER_PLURAL})(\s+(?:before|then|prior to|ahead of|->|=>)\s+)"
                           rf"({_NUMBERS_AFTER_PLURAL})\b")


def _spelt_plural_lists(text: str) -> str:
    """'keys 1, 2 and 3 before doors 1, 2 and 3' -> 'key 1, key 2 and key 3 before door 1, door 2 and
    door 3', for :func:`_parallel_lists` to pair."""
    def spell(items: str) -> str:
        noun, numbers = items.split(" ", 1)[0][:-1], re.findall(r"\d+", items)
        return ", ".join(f"{noun} {n}" for n in numbers[:-1]) + f" and {noun} {numbers[-1]}"
    return _PLURAL_LISTS.sub(lambda m: spell(m.group(1)) + m.group(2) + spell(m.group(3)), text)


def _plural(noun: str, numbers: list[str]) -> str:
    """'door' and 1, 2, 3 -> 'doors 1, 2 and 3' (the reader pairs two such lists by number)."""
    return f"{noun}s " + ", ".join(numbers[:-1]) + f" and {numbers[-1]}"


def _noun_of(name: str) -> str:
    """'door 3', 'key2' -> 'door', 'key': a numbered place's noun."""
    return re.sub(r"[\s\d]+", "", name)


def _plural_of(names: list[str]) -> str:
    """'door 1', 'door 2', 'door 3' -> 'doors 1, 2 and 3'."""
    return _plural(_noun_of(names[0]), [re.sub(r"\D", "", name) for name in names])


_ARROWS = frozenset({"->", "=>"})
"""Arrows as typed ('->', '=>'); the arrow signs ('\u2192') are 'then' by the time the passes read the text
(:data:`_TYPOGRAPHY`)."""


def _parallel_lists(text: str) -> str:
    """'key1/key2/key3 before door1/door2/door3' and 'keys 1, 2 and 3 ... respectively': two lists of
    numbered places the same length, paired in order ('key1 before door1, key2 before door2, ...'); with
    'until', as two plural lists the reader pairs by number."""
    def pair(m: re.Match) -> str:
        left, right = _LIST_SEPARATOR.split(m.group(1)), _LIST_SEPARATOR.split(m.group(3))
        if len(left) != len(right) or len(set(map(_noun_of, left))) != 1 or len(set(map(_noun_of, right))) != 1:
            return m.group(0)
        if m.group(2) == "until":  # the avoidance before the list is said once: 'not doors 1, 2 and 3 until keys 1, 2 and 3'
            return f"{_plural_of(left)} until {_plural_of(right)}"
        link = m.group(2)
        if link in _ARROWS:  # 'keys 1-5 -> doors 1-5': each key before its door ('robot i -> goal i' stays)
            if _noun_of(left[0]) != "key":
                return m.group(0)
            link = "before"
        return "; ".join(f"{a} {link} {b}" for a, b in zip(left, right)) + ";"
    return _NUMBERED_LIST.sub(pair, _spelt_plural_lists(text))


_NUMBERS = r"\d+(?:(?:,\s*|,?\s+(?:and|or)\s+)\d+)+"
_RESPECTIVELY = re.compile(rf"\b([a-z]+?)s? ({_NUMBERS}) ?([a-z ,']{{1,40}}?)\b([a-z]+?)s? ({_NUMBERS}),? respectively\b")
_SAME_NUMBERS = re.compile(r",?\s*(?:so|i\.?e\.?|that is|meaning|namely|:)?,?\s*(\d+) to (?:[a-z]+ )?(\d+)"
                           r"((?:(?:,\s*(?:and\s+)?|\s+and\s+)\d+ to (?:[a-z]+ )?\d+)+)(,?\s*(?:etc\b\.?|and so (?:on|forth)\b))?")


_SPELT_LIST = re.compile(r"\b([a-z]+) (\d+)((?:,\s*\1 \d+)*,?\s+(?:and|or)\s+\1 \d+)\b")


_SPELT_LIST_PAIRED = re.compile(_SPELT_LIST.pattern + r"(?=\s+(?:before|until|prior to|ahead of) (?:its|their)\b)")
"""A spelt list right before its pairing: 'door 1, door 2 or door 3 before its key'."""


def _compact_lists(text: str) -> str:
    """'door 1, door 2 and door 3' -> 'doors 1, 2 and 3' in a sentence that says 'respectively', for
    :data:`_RESPECTIVELY` to pair with the other list, or before 'before its ...', for the reader to pair
    (a comma of the spelt list had cut its first place off)."""
    def compact(m: re.Match) -> str:
        return _plural(m.group(1), [m.group(2), *re.findall(r"\d+", m.group(3))])  # 'respectively' pairs an 'or' list too
    text = _SPELT_LIST_PAIRED.sub(compact, text)
    return re.sub(r"[^.;]*\brespectively\b[^.;]*", lambda m: _SPELT_LIST.sub(compact, m.group(0)), text)


_LEAD = re.compile(r"(?:^|[.;:,]\s*|\b(?:while|whilst|that|and|but|so|then)\s+)"
                   r"((?:(?!(?:while|whilst|that|and|but|so|then)\b)[a-z']+\s+){0,4})$")
"""The words that open the clause of a 'respectively' list ('never enter | doors 1, 2 and 3'): at most
four, after the clause's separator or conjunction."""


def _respectively(text: str) -> str:
    """'robots 1, 2 and 3 reach goals 3, 1 and 2 respectively', 'doors 1 to 3 require keys 1 to 3
    respectively' (and 'door 1, door 2 and door 3 ... keys 1, 2 and 3 respectively'): one clause per
    pair, in order; the words before the first list ('never enter doors 1, 2 or 3 until keys 1, 2 or 3
    respectively') open each clause."""
    text = _compact_lists(text)
    def pair(m: re.Match) -> str:
        robots, goals = re.findall(r"\d+", m.group(2)), re.findall(r"\d+", m.group(5))
        if len(robots) != len(goals):
            return m.group(0)
        agent, verb, noun = m.group(1), m.group(3).strip(), m.group(4)
        parts = [f"{agent} {r} {verb} {noun} {g}" for r, g in zip(robots, goals)]
        if agent in {"robot", "rover", "agent", "drone"}:  # one sentence: 'then ...' after it goes on from each
            return ", ".join(parts[:-1]) + " and " + parts[-1]
        opening = _LEAD.search(m.string[:m.start()])
        if opening is None:
            return m.group(0)  # the clause opens too far back to say its words again: left to be refused
        return "; ".join([parts[0], *(f"{opening.group(1)}{part}" for part in parts[1:])]) + ";"
    return _RESPECTIVELY.sub(pair, text)


_FIRST_PAIR = re.compile(r"\b([a-z]+)( ?)(\d+) ((?:[a-z]+ )*?)(?:to )?((?:[a-z]+ )?[a-z]+?)( ?)(\d+)\s*$")
"""'robot 1 to goal 1' (or 'robot 1 goes to goal 1', 'robot 2 goal 2', 'r2 to g2') right before a list of
number pairs; the pairs after it are said the same way, names glued to their numbers or not."""


def _same_numbers(text: str) -> str:
    """'robot 1 to goal 1, 2 to 2, 3 to 3': each pair said with the words of the first ('robot 2 to
    goal 2, ...'); else '..., so 1 to 1, 2 to 2, 3 to 3' is a restatement that each goes to its own
    number (dropped only when every pair is the same number; any other list is left to be refused)."""
    def said_out(m: re.Match) -> str:
        etc = m.group(4) or ""
        said = m.group(0)[:len(m.group(0)) - len(etc)]
        pairs = re.findall(r"(\d+) to ((?:[a-z]+ )?)(\d+)", said)
        before = text[:m.start()]
        agent = _PAIR_AGENT.search(before)
        if agent is not None and pairs[0][1]:  # 'robot | 1 to goal 1, 2 to 2': the first pair is in the match
            noun = pairs[0][1].strip()
            lead = said[:said.index(pairs[0][0])]
            return lead + ", ".join(f"{agent.group(1) + ' ' if k else ''}{a} to {noun} {b}" for k, (a, _, b) in enumerate(pairs)) + etc
        first = _FIRST_PAIR.search(before)
        if first is not None and first.group(3) not in {a for a, _, _ in pairs}:  # 'robot 1 goes to goal 1 | , 2 to 2'
            name, gap, verbs, noun, noun_gap = first.group(1, 2, 4, 5, 6)
            return "".join(f", {name}{gap}{a} {verbs}to {noun}{noun_gap}{b}" for a, _, b in pairs) + etc
        return "" if all(a == b for a, _, b in pairs) else m.group(0)  # a restatement goes with its 'etc'.
    return _SAME_NUMBERS.sub(said_out, text)


_PAIR_AGENT = re.compile(r"\b(robot|rover|agent|drone)\s*$")


_LABEL = re.compile(r"(^|[.;,]\s*)(?:the )?(?:(?:task|objective|aim|mission|constraints?|rules?|requirements?|conditions?|"
                    r"notes?|assignments?|plan|instructions?|restrictions?|limitations?)(?: (?:\d+|one|two|three|four|five))?"
                    r"|goal)\s*:\s*")
_STEPS = (re.compile(r"(^|[.;,]\s*|\s)(?:step|stage|phase|stop) ?(\d+|one|two|three|four|five)\s*[:.)-]\s*"),
          re.compile(r"(^|[,;:.]\s*)(?:stage|step|phase|part|leg) (one|1|two|2|three|3|four|4|five|5)\s*[,:]\s*"))
"""Step labels, each 'first' or 'then': 'Step 1: A', 'stop 2) B'; and, right after a separator, 'stage one, A;
stage two, B', 'leg 2: B'."""


_LISTED_RULES = re.compile(r"(^|[.;,]\s*)(?:[a-z]+ ){0,5}?(?:constraints?|rules?|requirements?|conditions?|"
                           r"restrictions?|of the following)\s*:\s*\(?1\s*[.)]")
"""A numbered list under 'Requirements:' / 'Two rules:': its items are separate conditions, not steps."""
_ORDER_FREE = re.compile(r"\b(?:in )?(?:any|no particular|whatever|whichever) (?:order|sequence)\b|"
                         r"\b(?:the )?(?:order|sequence) (?:is (?:flexible|free|open|up to you|your call|your choice|"
                         r"not important|irrelevant)|does ?n[o']t matter|does not matter)\b")
"""A remark that the order is free: numbered places are then visited in any order."""
_BARE_NUMBER = (r"\s+(?!(?:s|secs?|seconds?|min|minutes?|robots?|rovers?|agents?|times?"
                r"|to|in|into|at|on|with|for|by|of|and|or|is|are|goes|go|gets|then)\b)")
"""The space after a bare item number ('1 gym, 2 living room'), not before a unit, a count's noun or a pairing
('1 s', '2 robots', '1 to 1, 2 with 2')."""
_SUBJECT_ITEM = re.compile(r"(?:^|\s)\d\s*[.)]\s+(?:some|every|each|no|any|all|one|the) (?:robot|rover|agent|drone)s?\b")
"""A numbered item with its own subject ('2) some robot reaches goal 2') states a condition, not a step."""


def _item_mark(text: str) -> str | None:
    """What follows each item number of a numbered list that starts ``text`` ('1) A 2) B', '1. A', or bare:
    '1 gym, 2 living room'), or None where no such list starts it."""
    if re.match(r"(?:[^.;:0-9]*:)?\s*1\s*[.)]\s+[a-z]", text):
        return r"\s*[.)]\s+"
    if re.match(rf"(?:[^.;:0-9]*:)?\s*1{_BARE_NUMBER}[a-z]", text) and re.search(rf"[\s,;]2{_BARE_NUMBER}[a-z]", text):
        return _BARE_NUMBER
    return None


def _enumerated(text: str) -> str:
    """'Step 1: A. Step 2: B', '1) A 2) B', '1. A 2. B': numbered steps are a sequence, unless they
    are listed as rules ('Requirements: 1) ... 2) ...'), have subjects of their own ('1) some robot
    ... 2) some robot ...') or the order is said to be free ('(order is flexible)'): then they are
    separate conditions; labels such as 'Task:', 'Rule 2:', 'Constraint:'
    add nothing; 'Final condition:' is 'at the end'; 'The route:', 'The visiting order is fixed:' are 'in this order:',
    and 'order: any' is 'in any order'."""
    separate = _LISTED_RULES.search(text) is not None or _ORDER_FREE.search(text) is not None or \
        len(_SUBJECT_ITEM.findall(text)) >= 2
    text = re.sub(r"(^|[.;,]\s*)(?:the )?(?:final|end) (?:condition|state|configuration|position|situation)\s*:", r"\1at the end,", text)
    text = re.sub(r"\b(?:the )?(?:order|sequence)\s*:\s*(?:any|free|flexible|open|whatever|your choice|up to you|unconstrained|"
                  r"arbitrary|irrelevant|unimportant)\b",
                  "in any order", text)
    text = re.sub(r"(^|[.;]\s*)(?:the |your |its |the robot's )?(?:visiting |visit )?(?:route|itinerary|tour|sequence|seq|order)(?: of (?:the )?visits)?"
                  r"(?: is)?(?: fixed| strict| set| as follows)?\s*:", r"\1in this order:", text)
    text = re.sub(r"(^|[.;]\s*)seq(?:uence)?\s*\(([^()]*)\)", r"\1in this order: \2", text)
    text = _LABEL.sub(r"\1", text)
    for step in _STEPS:
        text = step.sub(lambda m: m.group(1) + ("first " if m.group(2) in {"1", "one"} else "then "), text)
    if (mark := _item_mark(text)) is not None:  # after a heading too: 'follow this itinerary: 1) ...'
        k = 1
        while (found := re.search(rf"(^|[\s,;]){k}{mark}(?=[a-z])", text)) is not None:
            joint = ("" if k == 1 else "; ") if separate else ("first " if k == 1 else ", then ")
            text = text[:found.start()] + found.group(1) + joint + text[found.end():]
            k += 1
    return text


_NUMERAL = r"(\d+|one|two|three|four|five|six|seven|eight|nine|ten)"
_INDEX_RANGE = re.compile(rf",?\s*(?:for (?:each |every |all |any )?)?\b([ijkn])\s*(?:=|from|in|between|goes from|runs from)\s*"
                          rf"{_NUMERAL}\s*(?:to|-|and|\.\.\.?|through|thru)\s*{_NUMERAL}(?=\s*[,;:.!?()]|$)\s*[,:]?"
                          rf"|,?\s*for (?:each |every |all |any )?\b([ijkn]) (?:from|between) {_NUMERAL} (?:to|and|through) {_NUMERAL}\b,?")
"""'n = 1..5' before a separator or a bracket; 'for every i from 1 to 5' anywhere."""
_INDEX_FOR = re.compile(r",?\s*for (?:each |every |all )?([ijkn])(?=\s*[,;.!?]|$)")


_INDEX_SUBSCRIPT = re.compile(r"\b([a-z]+)_([ijkn])\b|\b([agotckd])([ij])\b")
"""'key_i', and a one-letter name glued to its index ('ai reaches gi'): the name and the index apart."""
_INDEX_HEAD = re.compile(r"\s*(?:for )?(?:(?:each|every|all|any) )?(?:[a-z]+)?\s*")
"""What may stand before an index range as its heading ('keys i = 1..3:', 'for each ingredient i = 1..4,'):
the kind the index counts, which the indexed names say again."""
_SEQUENCE_WORDS = re.compile(r"->|=>|\bthen\b|\bafter\b|\bbefore\b|\buntil\b")
"""Marks of a sequence in a clause with one indexed name: said once per number, not as one list."""
_INDEX_LIST = re.compile(r"\b([ijkn])\s*=\s*(\d+(?:\s*,\s*\d+)*\s*,?\s*(?:and|or)\s*\d+|\d+(?:\s*,\s*\d+)+)(?=\s*[,;:.!?()]|$)")
"""'i = 1, 2, 3' / 'i = 1, 2 and 3' before a separator."""
_INDEX_ELLIPSIS = re.compile(r"\b([ijkn])\s*=\s*(\d+)\s*,\s*\.\.\.\s*,\s*(\d+)\b")
"""'i = 1, ..., 7' (NFKC writes '…' as '...')."""


def _said_for_dropped(found: re.Match[str]) -> str:
    """'for every i from 1 to 5' dropped (the reader pairs 'key i'); a comma it ended with stays, so
    that the clause after it stays apart ('key i before door i for i = 1..3, and never ...')."""
    if not found.group(0).lstrip(", ").startswith("for"):
        return found.group(0)
    return " , " if found.group(0).rstrip().endswith(",") else " "


def _as_range(found: re.Match[str]) -> str:
    """'i = 1, 2, 3' as 'i = 1..3' where the numbers are in a row, else as it was."""
    numbers = [int(n) for n in re.findall(r"\d+", found.group(2))]
    in_a_row = numbers == list(range(numbers[0], numbers[0] + len(numbers)))
    return f"{found.group(1)} = {numbers[0]}..{numbers[-1]}" if in_a_row else found.group(0)


def _numbered_name(noun: str, n: int) -> str:
    """'key 3', and a one-letter name glued to its number as the scene writes it ('g3', 'a3')."""
    return f"{noun}{n}" if len(noun) == 1 else f"{noun} {n}"


def _each_index(text: str, indexed: re.Pattern[str], low: int, high: int, least: int = 2) -> str | None:
    """'robot i reaches goal i' / 'door i blocked until key i' (the range said apart): the clause that
    names ``least`` places or robots by the index (up to the comma after it), said once for each number
    ('robot 1 reaches goal 1; robot 2 reaches goal 2; ...'); None where no clause names that many.  With
    one name (``least`` 1, a sequence), the whole sentence is said again ('some robot enters ingredient i,
    then that robot goes to the cooking room')."""
    parts = re.split(r"(\s*[.;:]\s*)", text)
    for k, part in enumerate(parts):
        if len({found.group(1) for found in indexed.finditer(part)}) >= least:
            pieces = re.split(r"(\s*,\s*)", part) if least > 1 else [part]  # the comma-cut span that names the index
            named = [j for j, piece in enumerate(pieces) if indexed.search(piece)]
            span = "".join(pieces[named[0]:named[-1] + 1])
            said = "; ".join(indexed.sub(lambda found: _numbered_name(found.group(1), n), span).strip()
                             for n in range(low, high + 1))
            after = "".join(pieces[named[-1] + 1:])
            parts[k] = "".join(pieces[:named[0]]) + said + (f"; {after.lstrip(' ,')}" if after.strip(" ,") else "")
            return "".join(parts)
    return None


_FOR_EVERY_NUMBER = re.compile(rf"\bfor (?:every|each|all|any) number (?=(?:from )?{_NUMERAL} (?:to|through|-) {_NUMERAL}\b)")
_OF_THAT_NUMBER = re.compile(r"\b(?:the )?(?:[a-z]+ )?(door|key|goal|spot|ingredient)s? (?:of|with|bearing|carrying|having) (?:that|the same|this) number\b")
"""'for every number from 1 to 7, the door of that number ... the key bearing the same number': the
number is an index letter ('for every n from 1 to 7, door n ... key n')."""


def _number_as_index(text: str) -> str:
    """'for every number from 1 to 7, the door of that number ... the key of that number' -> 'for every n
    from 1 to 7, door n ... key n': the index letter the range passes read (before they read the range)."""
    if _FOR_EVERY_NUMBER.search(text) is None or _OF_THAT_NUMBER.search(text) is None:
        return text
    return _OF_THAT_NUMBER.sub(r"\1 n", _FOR_EVERY_NUMBER.sub("for every n ", text))


_INDEX_FOR_ALL = re.compile(rf"\b([a-z]+ ([ijkn])\b[^.;:]*?\b[a-z]+ \2)\b,? for (?:all|all the|each of the|every one of the) {_NUMERAL}\b")
"""'key n before door n for all 5': the index letter's range is 1 to the count."""


def _index_ranges(text: str) -> str:
    """'key n before door n, n = 1..5', 'for every k from one to three, key k ...': each place noun
    with the index letter becomes the list of the numbers in the range ('key 1, key 2 and key 3'),
    which the parallel lists then pair; 'for each i' without a range adds nothing.  'key_i' is 'key i'
    where a range is given, 'i = 1, 2, 3' (numbers in a row) is 'i = 1..3', and 'for all 5' after the
    letter's places is 'n = 1..5'."""
    text = _INDEX_FOR_ALL.sub(lambda m: f"{m.group(1)}, {m.group(2)} = 1..{_as_int(m.group(3))}", text)
    text = _INDEX_LIST.sub(_as_range, _INDEX_ELLIPSIS.sub(r"\1 = \2..\3", text))
    apart = _INDEX_SUBSCRIPT.sub(lambda m: " ".join(m.group(1, 2) if m.group(1) else m.group(3, 4)), text)
    if _INDEX_RANGE.search(apart) is not None:
        text = apart  # 'key_i', 'gi' only where a range says what i is
    if (m := _INDEX_RANGE.search(text)) is not None:
        letter, low, high = (m.group(1), m.group(2), m.group(3)) if m.group(1) else (m.group(4), m.group(5), m.group(6))
        low, high = _as_int(low), _as_int(high)
        before = text[:m.start()]
        head = re.split(r"[.;:,]", before)[-1]
        if _INDEX_HEAD.fullmatch(head):  # 'keys i = 1..3: key i before door i', 'for each ingredient i = 1..4, ...'
            before = before[:len(before) - len(head)] + " "
        rest = before + " " + text[m.end():]
        said_for = m.group(0).lstrip(", ").startswith("for")  # 'for every i from 1 to 5': the reader pairs 'key i'
        indexed = re.compile(rf"\b(?!for\b|every\b|each\b|all\b)([a-z]+) {letter}\b")
        if low < high <= low + 20 and indexed.search(rest):
            def spell(found: re.Match) -> str:
                names = [_numbered_name(found.group(1), n) for n in range(low, high + 1)]
                return ", ".join(names[:-1]) + " and " + names[-1]
            spelt = indexed.sub(spell, rest)
            if _parallel_lists(spelt) != spelt:
                return spelt
            if not said_for and (said := _each_index(rest, indexed, low, high)) is not None:
                return said
            if not said_for and len({found.group(1) for found in indexed.finditer(rest)}) == 1:
                # 'some agent -> ingredient i -> cooking room, i = 1..4': each number its own sequence;
                # 'visit goal i, i = 1..4': one list of the goals
                if _SEQUENCE_WORDS.search(rest) is None:
                    return spelt
                return _each_index(rest, indexed, low, high, least=1) or spelt
        if not said_for:
            return text  # 'key n, n = 1..3' that no list pairs and no clause names twice: left for the reader
    ranged = _INDEX_RANGE.sub(_said_for_dropped, text)
    return _INDEX_FOR.sub(lambda m: " " if re.search(rf"\b[a-z]+ {m.group(1)}\b", ranged) else m.group(0), ranged)


_FOLLOWED_BY = re.compile(
    r"(?:\s*[,;]\s*|\s+and\s+|\s+)(with\s+)?each (?:observation|visit|pick ?up|collection)(?: is| must be| should be| has to be)? "
    r"followed (?:(within \w+ (?:seconds?|secs?|s)) )?by (?:a visit to |a trip to )?((?:a|an|the|one of the) \w+)(?: visit| trip)?"
    r"(?: (within \w+ (?:seconds?|secs?|s)))?(?: by the same (?:rover|robot|agent))?(?=\s*(?:[,;.]|and\b|$))")


def _followed_by(text: str) -> str:
    """'observe every spot, each observation followed within 2 s by a transmitter (visit) (by the
    same rover)': the same robot then reaches that place within the time ('..., then within 2 s
    reach a transmitter')."""
    def then(m: re.Match) -> str:
        fronted, early, place, late = m.groups()
        deadline = early or late
        if fronted or deadline is None:
            return m.group(0)  # 'with each observation followed by ..., have ...': read as it stands
        return f", then {deadline} reach {place}"
    return _FOLLOWED_BY.sub(then, text)


_GAPPED_OUT_OF = re.compile(r"\b(stay(?:ing|s)?|keep(?:ing|s)?|remain(?:ing|s)?) out of\b([^.;]*?)(,|,? and)\s+out of\b")


def _gapped_out_of(text: str) -> str:
    """'staying out of door 1 until key 1, out of door 2 until key 2 and out of door 3 ...': the verb
    said once goes with each 'out of'."""
    while (m := _GAPPED_OUT_OF.search(text)) is not None:
        text = text[:m.start()] + f"{m.group(1)} out of{m.group(2)}{m.group(3)} {m.group(1)} out of" + text[m.end():]
    return text


_FRONTED_FOLLOW_UP = re.compile(
    r"^(reaching|visiting|going to|getting to|entering) ([^,]+?) ((?:with)?in|no more than|at most|no later than) (\w+) "
    r"(seconds?|secs?|s) (?:after|of) (?:each|every|an?|the) (observation|visit|pick ?up|collection)\s*,\s*(.+)$")
_EVENT_VERBS = {"observation": "observing", "visit": "visiting", "pickup": "picking up", "pick up": "picking up",
                "collection": "collecting"}


def _fronted_follow_up(text: str) -> str:
    """'Reaching a transmitter within 2 s after each observation, the robots observe every spot': the
    fronted visit follows each event of the main clause ('within 2 s of observing, reach ...; ...')."""
    m = _FRONTED_FOLLOW_UP.match(text)
    if m is None:
        return text
    verb, place, marker, amount, unit, event, main = m.groups()
    marker = "within" if marker in {"in", "within"} else marker
    return f"{marker} {amount} {unit} of {_EVENT_VERBS[event]}, reach {place}; {main}"


_SIGNED_NAME = r"[a-z]+(?:_[a-z]+)?[ _]?[a-z]?\d*"
_UNTIL_SIGN = re.compile(rf"(?:\b(not|never) |(?<![a-z0-9])[!~]\s*)({_SIGNED_NAME}) u (?={_SIGNED_NAME}\b)")
"""STL's 'U' between a negated place and a place ('¬door_i U key_i', which NFKC and lower case make
'not door_i u key_i'; '!door2 U key2'; '¬living_room U exercise_room'): 'until', before the index passes
read 'door_i' (elsewhere 'u' is 'you')."""


_NUMBER_WORD = "|".join(word for word, value in NUMBER_WORDS.items() if 0 < value <= 10)
_NUMBER_WORD_LIST = re.compile(rf"\b(?:goals|keys|doors|ingredients|spots|rooms|robots|rovers|agents) "
                               rf"(?:{_NUMBER_WORD})(?:\s*,\s*(?:{_NUMBER_WORD}))*\s*,?\s+(?:and|or) (?:{_NUMBER_WORD})\b")
"""'goals one, two and three': a plural kind of place and a list of number words ('one' .. 'ten')."""


def _spelt_numbers(text: str) -> str:
    """'goals one, two and three' -> 'goals 1, 2 and 3', for the passes that read lists of numbers."""
    def digits(m: re.Match[str]) -> str:
        return re.sub(rf"\b(?:{_NUMBER_WORD})\b", lambda n: str(NUMBER_WORDS[n.group(0)]), m.group(0))
    return _NUMBER_WORD_LIST.sub(digits, text)


def normalise(text: str) -> str:
    """Lower case, plain punctuation, contractions expanded, arrows and symbols as words: the
    sentence-shape passes above, then each rewrite of :data:`~.rewrites.REWRITES` in order."""
    text = unicodedata.normalize("NFKC", text).lower().translate(_TYPOGRAPHY)
    text = _UNTIL_SIGN.sub(lambda m: f"{m.group(1) or 'not'} {m.group(2)} until ", text)
    text = _ranges(_enumerated(_spelt_numbers(_number_as_index(text))))
    text = _followed_by(_fronted_follow_up(_gapped_out_of(_same_with(_likewise(text)))))
    text = _joined_numbers(_parallel_lists(_index_ranges(_respectively(_same_numbers(text)))))
    return " ".join(apply_rewrites(text).split())


@cache
def lemma(word: str) -> str:
    """A crude singular: enough to match 'rooms', 'keys', 'bathrooms', 'supplies' to their entries."""
    if len(word) <= 3 or not word.isalpha() or word.endswith(("ss", "us", "is", "ous")):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("sses", "shes", "ches", "xes", "zes")):
        return word[:-2]
    if word.endswith("s"):
        return word[:-1]
    return word


# -- verb inflections -----------------------------------------------------------------------------

_IRREGULAR = {
    "go": ("goes", "went", "gone", "going"), "come": ("comes", "came", "coming"),
    "get": ("gets", "got", "gotten", "getting"), "find": ("finds", "found", "finding"),
    "hold": ("holds", "held", "holding"), "sit": ("sits", "sat", "sitting"),
    "dwell": ("dwells", "dwelt", "dwelled", "dwelling"),
    "take": ("takes", "took", "taken", "taking"), "bring": ("brings", "brought", "bringing"),
    "be": ("is", "are", "was", "were", "been", "being"), "run": ("runs", "ran", "running"),
    "spend": ("spends", "spent", "spending"), "make": ("makes", "made", "making"),
    "keep": ("keeps", "kept", "keeping"), "fly": ("flies", "flew", "flown", "flying"),
    "drive": ("drives", "drove", "driven", "driving"), "shut": ("shuts", "shutting"),
    "hit": ("hits", "hitting"), "stop": ("stops", "stopped", "stopping"), "drop": ("drops", "dropped", "dropping"),
    "begin": ("begins", "began", "begun", "beginning"), "pay": ("pays", "paid", "paying"),
    "swing": ("swings", "swung", "swinging"), "pop": ("pops", "popped", "popping"),
    "wind": ("winds", "wound", "winding"), "step": ("steps", "stepped", "stepping"),
    "use": ("uses", "used", "using"), "leave": ("leaves", "left", "leaving"),
}


_INFLECTED = frozenset(form for forms in _IRREGULAR.values() for form in forms)


def is_base_form(word: str) -> bool:
    """Whether a verb word is its bare form ('go', 'visit'), not 'going', 'visited', 'went'."""
    return word not in _INFLECTED and not word.endswith(("ing", "ed")) and not (word.endswith("s") and len(word) > 4)


_DOUBLES_LAST = re.compile(r".*[^aeiou][aeiou][bdgklmnprt]")
"""A verb that doubles its last letter before '-ed' and '-ing' ('admit', 'stop')."""


def _inflections(verb: str) -> tuple[str, ...]:
    if verb in _IRREGULAR:
        return (verb, *_IRREGULAR[verb])
    forms = [verb, verb + "s", verb + "ed", verb + "ing"]
    if _DOUBLES_LAST.fullmatch(verb):  # admit -> admitted (doubling does no harm elsewhere)
        forms += [verb + verb[-1] + "ed", verb + verb[-1] + "ing"]
    if verb.endswith("e"):
        forms += [verb + "d", verb[:-1] + "ing"]
    if verb.endswith(("s", "sh", "ch", "x", "z")):
        forms.append(verb + "es")
    if verb.endswith("y") and verb[-2:-1] not in "aeiou":
        forms += [verb[:-1] + "ies", verb[:-1] + "ied"]
    return tuple(forms)


# -- the lexicon: a phrase table keyed by lemma tuples --------------------------------------------

Key = tuple[str, ...]


@dataclass(frozen=True)
class Lexicon:
    """Phrases (as lemma tuples) and their senses; ``words`` is the spelling vocabulary."""

    phrases: Mapping[Key, Sense]
    words: frozenset[str]
    written: Mapping[Key, str]
    """Each phrase as the lexicon writes it: a noun whose entry is plural ('quarters') is not a plural use."""
    places: frozenset[str] = frozenset()
    """The words of the scene's place names ('wall', 'door', 'kitchen'): what a misspelling more
    likely means where several words are as close, and the only words a three-letter one may be."""

    def overlaid(self, extra: Mapping[str, Sense], places: frozenset[str] = frozenset()) -> Lexicon:
        """This lexicon with ``extra`` phrases added (an existing phrase keeps its sense), and ``places``."""
        table, written = dict(self.phrases), dict(self.written)
        for phrase, sense in extra.items():
            table.setdefault(_key(phrase), sense)
            written.setdefault(_key(phrase), phrase)
        return Lexicon(table, self.words | {w for phrase in extra for w in phrase.split()}, written, self.places | places)

    @cached_property
    def by_initial_and_length(self) -> Mapping[tuple[str, int], tuple[str, ...]]:
        """The spelling vocabulary grouped by first letter and length (a correction keeps the first letter)."""
        groups: dict[tuple[str, int], list[str]] = {}
        for word in self.words:
            if word:
                groups.setdefault((word[0], len(word)), []).append(word)
        return {key: tuple(sorted(ws)) for key, ws in groups.items()}

    @cached_property
    def second_words(self) -> Mapping[str, tuple[str, ...]]:
        """For each first word of a two-word phrase, the words that complete it."""
        groups: dict[str, list[str]] = {}
        for key in self.phrases:
            if len(key) == 2:
                groups.setdefault(key[0], []).append(key[1])
        return {first: tuple(seconds) for first, seconds in groups.items()}

    def lookup(self, lemmas: list[str], start: int) -> tuple[Key, Sense] | None:
        """The longest phrase starting at ``start``: its key and sense."""
        for length in range(min(_MAX_PHRASE, len(lemmas) - start), 0, -1):
            key = tuple(lemmas[start:start + length])
            sense = self.phrases.get(key)
            if sense is not None:
                return key, sense
        return None


def _key(phrase: str) -> Key:
    return tuple(map(lemma, phrase.split()))


@cache
def base_lexicon() -> Lexicon:
    """The general lexicon with every verb phrase inflected ('goes to', 'visited', 'lingering'), and
    the colour phrases none of whose words means anything else in it ('key lime', 'off white' and
    'windows blue' stay out: their words are a key, a marker and a window)."""
    table: dict[Key, Sense] = {}
    written: dict[Key, str] = {}
    for phrase, sense in phrase_senses().items():
        forms = [phrase]
        if isinstance(sense.value, Verb):
            first, _, rest = phrase.partition(" ")
            forms = [f"{form} {rest}".strip() for form in _inflections(first)]
        for form in forms:
            key = _key(form)
            table.setdefault(key, sense)
            written.setdefault(key, form)
    taken = frozenset().union(*table)
    colours = {key: Sense(Kind.COLOUR, colour) for colour in colour_phrases()
               if taken.isdisjoint(key := tuple(map(lemma, colour.split())))}
    table.update(colours)
    for word in COLOUR_WORDS:
        table.setdefault(_key(word), Sense(Kind.COLOURWORD))
    words = frozenset(word for key in table for word in key) | {word for p in written.values() for word in p.split()}
    return Lexicon(table, words, written)


# -- spelling -------------------------------------------------------------------------------------


def _distance(a: str, b: str, limit: int) -> int:
    """Optimal-string-alignment edit distance (adjacent swaps count once), capped at ``limit + 1``."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    if limit == 1:
        return _within_one(a, b)
    previous2: list[int] = []
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i] + [0] * len(b)
        for j, cb in enumerate(b, 1):
            cost = ca != cb
            current[j] = min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost)
            if i > 1 and j > 1 and ca == b[j - 2] and a[i - 2] == cb:
                current[j] = min(current[j], previous2[j - 2] + 1)
        if min(current) > limit:
            return limit + 1
        previous2, previous = previous, current
    return previous[-1]


def _within_one(a: str, b: str) -> int:
    """:func:`_distance` with ``limit`` 1, without the table: 0 if equal, 1 for one substitution, insertion,
    deletion or swap of neighbours, else 2."""
    if a == b:
        return 0
    short, long = (a, b) if len(a) <= len(b) else (b, a)
    i = next((k for k, (x, y) in enumerate(zip(short, long)) if x != y), len(short))
    if len(short) != len(long):
        return 1 if short[i:] == long[i + 1:] else 2
    if a[i + 1:] == b[i + 1:]:
        return 1
    swapped = i + 1 < len(a) and a[i] == b[i + 1] and a[i + 1] == b[i]
    return 1 if swapped and a[i + 2:] == b[i + 2:] else 2


def _undoubled(word: str) -> str:
    return re.sub(r"(.)\1+", r"\1", word)


def _slip(word: str, candidate: str) -> bool:
    """Whether ``word`` is ``candidate`` with a letter doubled or undoubled, or two letters swapped:
    the commonest slips, preferred when several known words are as close."""
    return _undoubled(word) == _undoubled(candidate) or (len(word) == len(candidate) and sorted(word) == sorted(candidate))


_NUMBER_SPELLINGS = frozenset(NUMBER_WORDS) | frozenset(ORDINAL_WORDS)


def _plausible(word: str, candidate: str) -> bool:
    """A correction keeps the first letter (slips there are rare and a wrong guess is worse than a
    refusal), and one into a number word only drops, doubles or swaps letters: 'nice' is not 'nine'."""
    if word[0] != candidate[0]:
        return False
    if candidate in _NUMBER_SPELLINGS:
        return not Counter(word) - Counter(candidate)
    return True


def correct(word: str, vocabulary: Mapping[tuple[str, int], Iterable[str]], places: frozenset[str] = frozenset()) -> str | None:
    """The one word of ``vocabulary`` (:attr:`Lexicon.by_initial_and_length`) closest to a misspelt
    ``word`` (one edit, two for 8+ letters), if unique;
    among equally close words a word rather than a number (a wrong count is worse than a wrong
    filler), then a word of the scene's places (``places``: 'wal' by a wall is 'wall', not 'was'),
    then the one a common slip explains (see :func:`_slip`), if unique; an English word (lemminflect's
    lemma table knows it) only by a slip or into a place word ('vermilion', 'dinning', not 'sent' to
    'spent').  A three-letter word is
    corrected only into a place word, where that is the one place word one edit away, or else by
    swapping its last two letters into a word that is not itself English ('edn' is 'end')."""
    if len(word) == 3 and word.isalpha():
        near = [p for p in places if len(p) in {3, 4} and p[0] == word[0] and _distance(word, p, 1) <= 1]
        if len(near) == 1:
            return near[0]
        swapped = word[0] + word[2] + word[1]
        known = not near and swapped in vocabulary.get((word[0], 3), ()) and not getAllLemmas(word)
        return swapped if known else None
    if len(word) < 4 or not word.isalpha():
        return None
    limit = 2 if len(word) >= 8 else 1
    best: list[str] = []
    best_distance = limit + 1
    lengths = range(max(3, len(word) - limit), len(word) + limit + 1)
    for candidate in (c for n in lengths for c in vocabulary.get((word[0], n), ()) if _plausible(word, c)):
        d = _distance(word, candidate, limit)
        if d > limit:
            continue
        if d < best_distance:
            best, best_distance = [candidate], d
        elif d == best_distance:
            best.append(candidate)
    if len(best) > 1:
        best = [c for c in best if c not in _NUMBER_SPELLINGS] or best  # 'thre' is 'there' rather than a count
        best = [c for c in best if c in places] or best
        slips = [c for c in best if _slip(word, c)]
        best = slips or [c for c in best if _omits(word, c)]
    if len(best) == 1 and best[0] not in places and not _slip(word, best[0]) and getAllLemmas(word):
        return None  # an English word ('sent', 'apply') is not a slip for another ('spent', 'apple')
    return best[0] if len(best) == 1 else None


def _omits(word: str, candidate: str) -> bool:
    """Whether ``word`` is ``candidate`` with letters left out ('nevr' for 'never'), the next commonest slip."""
    letters = iter(candidate)
    return len(word) < len(candidate) and all(c in letters for c in word)


def _complete_phrase(before: str, word: str, lexicon: Lexicon) -> str | None:
    """'cooking rom' -> 'cooking room': a word too short for :func:`correct` (three letters), one
    edit from the only word that makes a known two-word phrase with the word before it."""
    if len(word) != 3 or not word.isalpha() or not before:
        return None
    found = {second for second in lexicon.second_words.get(lemma(before), ())
             if abs(len(second) - 3) <= 1 and _distance(word, second, 1) <= 1}
    return found.pop() if len(found) == 1 else None


def _abbreviation(word: str, lexicon: Lexicon) -> str | None:
    """'ing' -> 'ingredient', 'liv' -> 'living', 'kitch' -> 'kitchen', 'mstr' -> 'master': a word that is
    not English (lemminflect does not know it), the first three or more letters of exactly one word of
    the scene's places, at least two letters longer, or else its skeleton ('lvg', 'bedrm': the letters of
    exactly one such word in order; :func:`_place_skeleton`).  An English word the lexicon does not know
    abbreviates only with three letters ('kit', 'bed'); a longer one is a word of its own ('rest', 'master')."""
    if len(word) < 3 or not word.isalpha():
        return None
    if getAllLemmas(word):
        return _place_starting(word, lexicon, 2) if len(word) == 3 else None
    return _place_starting(word, lexicon, 2) or _place_skeleton(word, lexicon)


def _place_skeleton(word: str, lexicon: Lexicon) -> str | None:
    """'mstr' -> 'master', 'lvg' -> 'living', 'bedrm' -> 'bedroom': the one place word that starts as ``word``
    does and holds its letters in order, where ``word`` is at least two letters shorter and has three
    letters and no vowel after its first, or more letters and at most one ('rom' is a slip of 'room', not
    'restroom')."""
    if len(word) < 3 or sum(letter in "aeiou" for letter in word[1:]) > (0 if len(word) == 3 else 1):
        return None
    found = {place for place in lexicon.places
             if place[0] == word[0] and len(place) >= len(word) + 2 and _omits(word, place)}
    return found.pop() if len(found) == 1 else None


def _place_starting(letters: str, lexicon: Lexicon, longer: int) -> str | None:
    """The one word of the scene's places that starts with ``letters`` and is at least ``longer`` letters longer."""
    found = {place for place in lexicon.places if place.startswith(letters) and len(place) >= len(letters) + longer}
    return found.pop() if len(found) == 1 else None


def _correct_plural(word: str, lexicon: Lexicon) -> str | None:
    """'secnds' -> 'seconds': the singular corrected (only for a dropped, doubled or swapped letter,
    'plates' is not 'places', or into a word of the scene's places: 'ingrediants'), the plural kept."""
    singular = lemma(word)
    fixed = correct(singular, lexicon.by_initial_and_length, lexicon.places) if singular != word else None
    if fixed is None or not (_slip(singular, fixed) or _omits(singular, fixed) or fixed in lexicon.places):
        return None
    return fixed + word[len(singular):]


# -- the lexer ------------------------------------------------------------------------------------


def _single(word: str) -> Sense | None:
    if _NUMBER.match(word):
        return Sense(Kind.NUM, float(word))
    match = _ORDINAL_DIGITS.match(word)
    if match:
        return Sense(Kind.ORD, int(match.group(1)))
    if word in {",", ";", ":", "."}:
        return Sense(Kind.SEP, word)
    return None


_GLUED_NUMBER = re.compile(r"^([a-z]+)(\d+)$")


def _unglue(words: list[str], lexicon: Lexicon) -> list[str]:
    """'robot1' -> 'robot 1' where the glued form is not a word of the scene (as 'key1' may be); 'r1' is
    robot 1, and 'k1', 'ing1' are key 1, ingredient 1 where the letters start one word of the scene's places."""
    out: list[str] = []
    for word in words:
        match = _GLUED_NUMBER.match(word)
        if match and word not in lexicon.words and match.group(1) in {"r", "rob", "rb"} and "robot" in lexicon.words:
            out.extend(("robot", match.group(2)))  # 'r1': robot 1
        elif match and word not in lexicon.words and (place := _place_starting(match.group(1), lexicon, 1)) is not None:
            out.extend((place, match.group(2)))  # 'k2': key 2
        elif match and word not in lexicon.words and lemma(match.group(1)) in lexicon.words:
            out.extend(match.groups())
        else:
            out.append(word)
    return out


_INDEX_LETTERS = frozenset({"i", "j", "k", "n"})


def _letter_sense(words: list[str], i: int, after_noun: bool, sense: Sense) -> Sense:
    """What the index letter ``words[i]`` is.  Said twice, an index: after a place noun, 'door n' is each door,
    paired with 'key n' (:attr:`Kind.PAIR`).  Said once, it pairs nothing: 'the bedroom k?' is 'ok?', and 'living
    room n gym' is 'and' (the lexicon's 'n'), but not at the end of a sentence ('visit room n.')."""
    twice = words.count(words[i]) > 1
    if twice and after_noun:
        return Sense(Kind.PAIR)
    if sense.kind is Kind.AND and (twice or i + 1 == len(words) or not words[i + 1].isalpha()):
        return Sense(Kind.UNKNOWN)
    return sense


_OBJECT_PRONOUNS = frozenset({"it", "them", "one"})


def _join_particles(words: list[str], lexicon: Lexicon) -> list[str]:
    """'picked it up' -> 'picked up it': a particle verb's object pronoun moves after the particle."""
    words = list(words)
    for i in range(len(words) - 2):
        if words[i + 1] in _OBJECT_PRONOUNS:
            sense = lexicon.phrases.get((lemma(words[i]), lemma(words[i + 2])))
            if sense is not None and sense.kind is Kind.VERB:
                words[i + 1], words[i + 2] = words[i + 2], words[i + 1]
    return words


def tokenise(text: str, lexicon: Lexicon) -> list[Token]:
    """Tokens of the normalised ``text``; unknown words become :attr:`Kind.UNKNOWN` tokens."""
    written = _join_particles(_unglue(normalise(text).split(), lexicon), lexicon)
    words = [w if w in lexicon.words or lemma(w) in lexicon.words or _single(w) or not w.isalpha()
             else (_abbreviation(w, lexicon) or correct(w, lexicon.by_initial_and_length, lexicon.places)
                   or _correct_plural(w, lexicon) or _complete_phrase(written[k - 1] if k else "", w, lexicon) or w)
             for k, w in enumerate(written)]
    lemmas = [lemma(w) for w in words]
    tokens: list[Token] = []
    i = 0
    while i < len(words):
        sense, length, plural = _single(words[i]), 1, False
        if sense is None:
            found = lexicon.lookup(lemmas, i)
            if found is None:
                sense, words[i] = Sense(Kind.UNKNOWN), written[i]  # report the word as written
            else:
                key, sense = found
                if sense.kind is Kind.PRONOUN and len(key) > 1 and key[-1] != words[i + len(key) - 1] \
                        and lexicon.phrases.get(key[:1]) is not None:
                    key, sense = key[:1], lexicon.phrases[key[:1]]  # 'that spots 2 and 3': not 'that spot'
                length = len(key)
                entry = lexicon.written.get(key, "").split()
                plural = words[i + length - 1] != lemmas[i + length - 1] and entry[-1:] != words[i + length - 1:i + length]
        if words[i] in _INDEX_LETTERS and length == 1:
            sense = _letter_sense(words, i, bool(tokens) and tokens[-1].kind in {Kind.NOUN, Kind.AGENT}, sense)
        if sense.kind is Kind.PRONOUN and sense.value == "done":  # 'done so': did it, i.e. visited it
            tokens.append(Token(Kind.VERB, words[i], Verb("visit")))
            tokens.append(Token(Kind.PRONOUN, " ".join(words[i + 1:i + length]) or "it"))
        else:
            tokens.append(Token(sense.kind, " ".join(words[i:i + length]), sense.value, plural))
        i += length
    return _combine_numbers(tokens)


_ELAPSED = frozenset({"passed", "elapsed", "gone", "expired", "pass", "elapse", "go", "expire", "are up", "run out"})
_AUXILIARIES = frozenset({"have", "has", "had"})


def _elapse_length(tokens: list[Token], i: int) -> int:
    """How many tokens from ``i`` say that a time passes ('have passed', 'has gone by'): 0 if none."""
    j = i + (i < len(tokens) and tokens[i].text in _AUXILIARIES)
    if j >= len(tokens) or tokens[j].text not in _ELAPSED:
        return 0
    return j + 1 - i + (j + 1 < len(tokens) and tokens[j + 1].text == "by")


def _combine_numbers(tokens: list[Token]) -> list[Token]:
    """'twenty five' -> 25; 'second(s)' after a number is the unit, not the ordinal; 'before 20 seconds
    have passed' is 'before 20 seconds'."""
    out: list[Token] = []
    skip = 0
    for i, token in enumerate(tokens):
        if skip:
            skip -= 1
            continue
        last = out[-1] if out else None
        if last is not None and last.kind is Kind.UNIT and (skip := _elapse_length(tokens, i)):
            skip -= 1
            continue
        if last is not None and last.kind is Kind.NUM:
            if token.kind is Kind.ORD and token.value == 2 and token.text.startswith("second"):
                out.append(Token(Kind.UNIT, token.text, 1.0))
                continue
            tens, units = last.value, token.value
            if (token.kind is Kind.NUM and isinstance(tens, float) and isinstance(units, float)
                    and tens >= 20 and tens % 10 == 0 and tens < 100 and 0 < units < 10 and last.text.isalpha()):
                out[-1] = Token(Kind.NUM, f"{last.text} {token.text}", tens + units)
                continue
        out.append(token)
    return out
