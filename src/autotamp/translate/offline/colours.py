"""Colour words from data: which colour a phrase names, and which of a scene's colours it means.

**Names.** The colour names are matplotlib's tables: the 949 names of the xkcd colour survey
(``XKCD_COLORS``, how people name colours) and the 148 CSS4 names, lower case with ``gray``
spelt ``grey``.  Where both tables have a name the survey's value wins, except for the basic
colour terms (below), which keep their CSS value: that is the colour matplotlib draws for a region
whose colour is that word, so 'red' in an instruction and a red region are one point.  A phrase
may also be

- a name with a modifier, ``light``, ``dark``, ``pale``, ``deep``, ``bright``, ``pastel`` or
  ``true``: the table's value where it has the pair ('light pink', 'true blue'), else the name's
  colour moved by the modifier's mean shift over the pairs the table has ('light saffron');
- a name with a word that keeps its colour: '-ish', '-hued', '-tinted', '-toned', '-coloured'
  ('jade-tinted', 'red-ish'; hyphens are spaces by then);
- a glued name split in two ('sea foam' for 'seafoam', which is how 'sea-foam' reads once the
  hyphen is a space), or a survey word that is a one-word name with '-y' or '-ish' ('rosy',
  'minty': the survey writes 'rosy pink', 'minty green').

**Basic colours.** The eleven basic colour terms of English (Berlin and Kay): red, orange,
yellow, green, blue, purple, pink, brown, grey, black, white.  A colour whose last word is one of
them, or its '-ish'/'-y' form, counts as that one only ('sky blue', 'light pink', 'reddish').  Any
other colour counts as the basic colours of its nearest named neighbours: of the five table names
with a basic last word nearest it in CIELAB, those that at least two of them have, else the
nearest one's.  So saffron is orange and yellow, teal green and blue, jade green, and cyan (not a
basic term) blue.  Classifying each of those 571 names from the others this way puts its own basic
colour first for 87 % of them and among its basic colours for 95 %.

**Resolution in a scene.** A phrase means the scene colours that share one of its basic colours,
and among those the nearest to it (all of them, when several are as near).  Distance is CIEDE2000
with lightness weighted a quarter (kL = 4), calibrated on the same names: with kL from 2 to 8 it
puts 59 to 61 % of them nearest their basic colour's CSS value (kL = 4: 60 %), plain CIEDE2000 and
CIE76 52 %; of those, kL = 4 is the weight that reads the development paraphrases' 'azure rooms'
as houseworld's blue rooms, not its cyan kitchen (kL = 2 takes the kitchen).

**Far colours are refused.** When no scene colour shares a basic colour with the phrase, the
phrase means none of them, and the reader refuses it (naming the colour and the scene's colours)
rather than snap it to the nearest.  The rule is categorical because no distance threshold
separates the cases: in houseworld a person takes 'the saffron-hued lavatory' for the yellow
restroom and refuses 'the orange room', yet saffron is 21 from yellow and orange only 26 from it
(and 29 from red), while 91 % of the table's own basic-named colours lie within 26 of their basic
colour.  What differs is that orange is a basic colour of its own, and saffron a shade between
orange and yellow.

'Closest to red but not red' (:func:`nearest`) is a superlative, not a name: it picks the nearest
of the colours given, whatever their basic colours.

**Names that are also ordinary words** ('sand', 'ice', 'night', 'sky', 'rust', 'wine', 'key lime')
are kept from breaking sentences in three places, none a list of words: the lexer registers only
the phrases none of whose words has another sense in its lexicon (so 'key lime', 'off white',
'windows blue' and 'powder pink' are left out; see ``text.base_lexicon``); a scene's own words
outrank colour names (a region whose function is 'forest'); and a colour alone names a place only
when it is a basic colour or one of the scene's colours ('go to the red', but 'avoid the sand' is
refused: :mod:`~.phrases`).  Multi-word names ('sky blue', 'forest green') are one phrase each, so
their words mean nothing alone.  A modifier alone is no colour (the survey has 'dark' and 'pale').
"""

from __future__ import annotations

import heapq
import math
from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from types import MappingProxyType

from matplotlib.colors import CSS4_COLORS, XKCD_COLORS

__all__ = ["BASIC", "COLOUR_WORDS", "MODIFIERS", "Shade", "category", "colour_phrases", "difference", "lab",
           "matching", "nearest", "shade"]

RGB = tuple[int, int, int]
Lab = tuple[float, float, float]

BASIC = ("red", "orange", "yellow", "green", "blue", "purple", "pink", "brown", "grey", "black", "white")
"""The basic colour terms of English."""

MODIFIERS = ("light", "dark", "pale", "deep", "bright", "pastel", "true")
"""Words before a colour name that move it ('light pink', 'deep saffron')."""

_KEEPING = ("ish", "hued", "tinted", "toned", "shaded", "coloured", "colored")
"""Words after a colour name that keep its colour ('jade-tinted', 'red-ish')."""

COLOUR_WORDS = (*_KEEPING, "washed", "color", "colors")
"""Words the lexer reads as saying 'colour' besides the lexicon's own ('a room washed in vermilion')."""

_NEIGHBOURS, _QUORUM = 5, 2
"""A colour without a basic last word counts as the basic colours that at least ``_QUORUM`` of its
``_NEIGHBOURS`` nearest survey names with one have."""

_LIGHTNESS_WEIGHT = 4.0
"""CIEDE2000's kL: lightness counts a quarter, as naming a colour depends less on it than on hue."""


@dataclass(frozen=True)
class Shade:
    """A colour as a phrase or a region names it."""

    name: str
    lab: Lab
    basics: tuple[str, ...]
    """The basic colours it counts as, most likely first."""
    basic: bool
    """Whether its last word is a basic colour term ('light pink', 'reddish'), not a name like 'sand'."""


def _spelt(text: str) -> str:
    """A colour name as the table keys it: lower case, words split at spaces, hyphens and underscores, 'grey'."""
    return " ".join(text.casefold().replace("gray", "grey").replace("-", " ").replace("_", " ").split())


def _hex(code: str) -> RGB | None:
    digits = code.strip().removeprefix("#")
    try:
        value = int(digits, 16) if len(digits) == 6 and digits.isalnum() else -1
    except ValueError:
        return None
    return (value >> 16, (value >> 8) & 255, value & 255) if value >= 0 else None


@cache
def _table() -> Mapping[str, RGB]:
    """Colour name -> sRGB: the survey's names over CSS4's, the basic terms at their CSS value; no
    modifier alone (the survey has 'dark' and 'pale': a modifier says how light, not which colour)."""
    css = {name.replace("gray", "grey"): _hex(code) for name, code in CSS4_COLORS.items()}
    survey = {name.removeprefix("xkcd:").replace("gray", "grey"): _hex(code) for name, code in XKCD_COLORS.items()}
    named = {**css, **survey, **{term: css[term] for term in BASIC}}
    return MappingProxyType({name: value for name, value in named.items() if value is not None
                             and name.replace(" ", "").isalpha() and name not in MODIFIERS})


@cache
def _survey_names() -> frozenset[str]:
    """The xkcd survey's names, as the table spells them."""
    return frozenset(name.removeprefix("xkcd:").replace("gray", "grey") for name in XKCD_COLORS)


def _forms(word: str) -> tuple[str, ...]:
    """The '-ish' and '-y' adjectives a one-word colour may have: reddish, reddy, bluish, bluey, rosy."""
    stems = dict.fromkeys((word, word.removesuffix("e"), word + word[-1]))
    return tuple(stem + ending for stem in stems for ending in ("ish", "y"))


_BASIC_FORMS: Mapping[str, str] = MappingProxyType(
    {form: term for term in BASIC for form in (*_forms(term), term)})
"""A basic term or its adjective -> the term: 'reddish' -> red, 'purply' -> purple."""


@cache
def _adjectives() -> Mapping[str, str]:
    """Survey words that are a one-word name with '-y' or '-ish' and no name themselves: 'rosy' -> rose."""
    table = _table()
    words = frozenset().union(*(name.split() for name in _survey_names()))
    return MappingProxyType({form: name for name in table if " " not in name
                             for form in _forms(name) if form in words and form not in table})


@cache
def _splits() -> Mapping[str, str]:
    """Glued names in two words of the table's names: 'sea foam' -> seafoam, 'blue green' -> bluegreen."""
    table = _table()
    words = {w for name in table for w in name.split()}
    return MappingProxyType({f"{name[:i]} {name[i:]}": name for name in table if " " not in name
                             for i in range(3, len(name) - 2) if name[:i] in words and name[i:] in words
                             and f"{name[:i]} {name[i:]}" not in table})


@cache
def _samples() -> tuple[tuple[Lab, str], ...]:
    """The names whose last word is a basic term ('forest green', 'reddish'), as (CIELAB, that term)."""
    table = _table()
    return tuple((lab(table[name]), term) for name in table
                 if (term := _BASIC_FORMS.get(name.split()[-1])) is not None)


def _neighbour_basics(point: Lab) -> tuple[str, ...]:
    """The basic colours at least ``_QUORUM`` of the ``_NEIGHBOURS`` nearest basic-named colours have."""
    near = heapq.nsmallest(_NEIGHBOURS, _samples(), key=lambda sample: math.dist(point, sample[0]))
    votes = Counter(term for _, term in near)  # ties keep the nearer first
    return tuple(term for term, n in votes.most_common() if n >= _QUORUM) or (near[0][1],)


def _shade(name: str, point: Lab, spelling: str) -> Shade:
    term = _BASIC_FORMS.get(spelling.split()[-1])
    return Shade(name, point, (term,) if term else _neighbour_basics(point), term is not None)


@cache
def _shift(modifier: str) -> Lab:
    """How ``modifier`` moves a colour: the mean of ('light X' - 'X') over the names the table has both ways."""
    table = _table()
    pairs = [(lab(table[name]), lab(table[base])) for name in table
             if name.startswith(modifier + " ") and (base := name.removeprefix(modifier + " ")) in table]
    dl, da, db = (sum(moved[i] - plain[i] for moved, plain in pairs) / max(1, len(pairs)) for i in range(3))
    return dl, da, db


def _named(name: str) -> Shade | None:
    table = _table()
    for spelling in (name, _splits().get(name), _adjectives().get(name)):
        if spelling in table:
            return _shade(name, lab(table[spelling]), spelling)
    modifier, _, rest = name.partition(" ")
    base = _named(rest) if modifier in MODIFIERS and rest else None
    if base is None:
        return None
    (l, a, b), (dl, da, db) = base.lab, _shift(modifier)
    point = (l + dl, a + da, b + db)
    return Shade(name, point, base.basics if base.basic else _neighbour_basics(point), base.basic)


@cache
def shade(phrase: str) -> Shade | None:
    """The colour ``phrase`` names ('jade-tinted', 'light pink', 'Gray', 'sea-foam', '#ff8800'), or None."""
    if phrase.strip().startswith("#"):
        value = _hex(phrase)
        return None if value is None else _shade(phrase.strip(), lab(value), phrase)
    words = [w for w in _spelt(phrase).split() if w not in _KEEPING]
    return _named(" ".join(words)) if words else None


@cache
def colour_phrases() -> tuple[str, ...]:
    """Every colour phrase the lexer should know: the names, glued names split in two, 'gray'
    spellings, the survey's '-y' adjectives, and a modifier before each one-word survey name."""
    table = _table()
    names = [*table, *_splits(), *_adjectives()]
    survey = _survey_names()
    modified = [f"{m} {name}" for name in table if " " not in name and name in survey for m in MODIFIERS]
    grey = [name.replace("grey", "gray") for name in table if "grey" in name]
    return tuple(dict.fromkeys([*names, *grey, *modified]))


def category(colour: str) -> str | None:
    """The basic colour a colour counts as first ('crimson' -> red, 'teal' -> green); None if not a colour."""
    found = shade(colour)
    return found.basics[0] if found else None


def lab(colour: RGB) -> Lab:
    """CIELAB (D65 white) of an sRGB colour."""

    def linear(channel: int) -> float:
        c = channel / 255.0
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (linear(c) for c in colour)
    x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047
    y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b
    z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883

    def f(t: float) -> float:
        return t ** (1 / 3) if t > (6 / 29) ** 3 else t / (3 * (6 / 29) ** 2) + 4 / 29

    fx, fy, fz = f(x), f(y), f(z)
    return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)


def difference(first: Lab, second: Lab, lightness_weight: float = _LIGHTNESS_WEIGHT) -> float:
    """CIEDE2000 colour difference (Sharma, Wu and Dalal's formulation), lightness divided by ``lightness_weight``."""
    (l1, a1, b1), (l2, a2, b2) = first, second
    mean_chroma = (math.hypot(a1, b1) + math.hypot(a2, b2)) / 2
    g = 0.5 * (1 - math.sqrt(mean_chroma ** 7 / (mean_chroma ** 7 + 25 ** 7)))
    c1, c2 = math.hypot((1 + g) * a1, b1), math.hypot((1 + g) * a2, b2)
    h1, h2 = (math.degrees(math.atan2(b, (1 + g) * a)) % 360 for a, b in ((a1, b1), (a2, b2)))
    turn = 0.0 if c1 * c2 == 0 else (h2 - h1 + 180) % 360 - 180
    d_hue = 2 * math.sqrt(c1 * c2) * math.sin(math.radians(turn / 2))
    mean_l, mean_c = (l1 + l2) / 2, (c1 + c2) / 2
    mean_h = h1 + h2 if c1 * c2 == 0 else (h1 + turn / 2) % 360
    t = (1 - 0.17 * math.cos(math.radians(mean_h - 30)) + 0.24 * math.cos(math.radians(2 * mean_h))
         + 0.32 * math.cos(math.radians(3 * mean_h + 6)) - 0.20 * math.cos(math.radians(4 * mean_h - 63)))
    s_l = 1 + 0.015 * (mean_l - 50) ** 2 / math.sqrt(20 + (mean_l - 50) ** 2)
    s_c, s_h = 1 + 0.045 * mean_c, 1 + 0.015 * mean_c * t
    rotation = -math.sin(math.radians(60 * math.exp(-(((mean_h - 275) / 25) ** 2)))) \
        * 2 * math.sqrt(mean_c ** 7 / (mean_c ** 7 + 25 ** 7))
    dl, dc, dh = (l2 - l1) / (lightness_weight * s_l), (c2 - c1) / s_c, d_hue / s_h
    return math.sqrt(dl * dl + dc * dc + dh * dh + rotation * dc * dh)


def _distances(reference: Shade, candidates: Iterable[str]) -> dict[str, float]:
    """Each candidate that is a colour -> its difference from ``reference``."""
    return {name: difference(reference.lab, found.lab) for name in dict.fromkeys(candidates)
            if (found := shade(name)) is not None}


def nearest(reference: str, candidates: Iterable[str]) -> str | None:
    """The candidate colour nearest ``reference``; None when neither it nor any candidate is a colour."""
    target = shade(reference)
    distances = _distances(target, candidates) if target else {}
    return min(distances, key=lambda name: (distances[name], name)) if distances else None


def matching(phrase: str, palette: Iterable[str]) -> tuple[str, ...]:
    """The palette colours ``phrase`` means: of those sharing a basic colour with it, the nearest
    (all as near, as 'grey' and 'gray' are); none when none shares one (see the module docstring)."""
    wanted = shade(phrase)
    colours = tuple(dict.fromkeys(palette))
    if wanted is None:
        return tuple(c for c in colours if _spelt(c) == _spelt(phrase))
    related = [c for c in colours if (found := shade(c)) is not None and set(found.basics) & set(wanted.basics)]
    distances = _distances(wanted, related)
    best = min(distances.values(), default=0.0)
    return tuple(name for name, d in distances.items() if d <= best + 1e-9)
