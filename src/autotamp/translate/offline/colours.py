"""Colour words: which basic colour a word names, and which scene colour is nearest another.

Colour words map to a basic colour category first ('crimson' -> red, 'azure' -> blue), as a person
would name them; the category is what a region's colour is compared with.  "Closest to red but not
red" picks, among the scene's other colours, the one nearest red in CIELAB (CIE76 distance), the
space in which equal distances look about equally different.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from types import MappingProxyType

__all__ = ["CATEGORY", "category", "colour_phrases", "lab", "nearest", "rgb"]

_BASIC_RGB: Mapping[str, tuple[int, int, int]] = MappingProxyType({
    "red": (255, 0, 0), "green": (0, 128, 0), "blue": (0, 0, 255), "yellow": (255, 255, 0),
    "cyan": (0, 255, 255), "pink": (255, 192, 203), "purple": (128, 0, 128), "orange": (255, 165, 0),
    "brown": (165, 42, 42), "black": (0, 0, 0), "white": (255, 255, 255), "grey": (128, 128, 128),
})
"""The basic colours (CSS values)."""

CATEGORY: Mapping[str, str] = MappingProxyType({
    **{name: name for name in _BASIC_RGB},
    "gray": "grey", "magenta": "pink", "fuchsia": "pink",
    "crimson": "red", "scarlet": "red", "ruby": "red", "cherry": "red", "maroon": "red", "burgundy": "red",
    "vermilion": "red", "carmine": "red", "blood red": "red", "brick red": "red", "reddish": "red",
    "emerald": "green", "lime": "green", "olive": "green", "jade": "green", "forest green": "green",
    "lime green": "green", "dark green": "green", "light green": "green", "sea green": "green", "greenish": "green",
    "mint": "green", "mint green": "green",
    "mustard": "yellow", "gold": "yellow", "golden": "yellow", "lemon": "yellow", "canary": "yellow",
    "canary yellow": "yellow", "amber": "yellow", "yellowish": "yellow", "lemon yellow": "yellow",
    "rosy": "pink", "rose": "pink", "light pink": "pink", "hot pink": "pink", "salmon": "pink", "blush": "pink",
    "pinkish": "pink", "baby pink": "pink", "pale pink": "pink",
    "azure": "blue", "true blue": "blue", "navy": "blue", "navy blue": "blue", "cobalt": "blue",
    "royal blue": "blue", "sapphire": "blue", "dark blue": "blue", "light blue": "blue", "sky blue": "blue",
    "baby blue": "blue", "bluish": "blue", "indigo": "blue", "cerulean": "blue",
    "lavender": "purple", "violet": "purple", "lilac": "purple", "plum": "purple", "mauve": "purple",
    "purplish": "purple", "amethyst": "purple", "grape": "purple",
    "teal": "cyan", "aqua": "cyan", "turquoise": "cyan", "aquamarine": "cyan", "light cyan": "cyan",
    "tangerine": "orange", "peach": "orange", "apricot": "orange",
    "chocolate": "brown", "tan": "brown", "beige": "brown",
    "ebony": "black", "jet black": "black", "silver": "grey", "charcoal": "grey", "ivory": "white",
})
"""Colour word -> basic colour."""


def colour_phrases() -> tuple[str, ...]:
    """Every colour word or phrase the lexer should know."""
    return tuple(CATEGORY)


def category(colour: str) -> str:
    """The basic colour of a colour name (a region's colour or an instruction's word); itself if unknown."""
    key = " ".join(colour.casefold().replace("-", " ").replace("_", " ").split()).replace("gray", "grey")
    return CATEGORY.get(key, key)


def rgb(colour: str) -> tuple[int, int, int] | None:
    """sRGB of a basic colour or of ``#rrggbb``; None when the name is not one we know."""
    text = colour.strip()
    if text.startswith("#") and len(text) == 7:
        try:
            return int(text[1:3], 16), int(text[3:5], 16), int(text[5:7], 16)
        except ValueError:
            return None
    return _BASIC_RGB.get(category(text))


def lab(colour: tuple[int, int, int]) -> tuple[float, float, float]:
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


def nearest(reference: str, candidates: Iterable[str]) -> str | None:
    """The candidate colour nearest ``reference`` in CIELAB; None when no candidate has a known value."""
    target = rgb(reference)
    if target is None:
        return None
    ref = lab(target)
    scored = [(math.dist(ref, lab(value)), name) for name in candidates if (value := rgb(name)) is not None]
    return min(scored)[1] if scored else None
