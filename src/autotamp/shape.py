"""Checking the shape of data read from a file before walking it.

Each check takes a value, says where it sits (``agents[0].start``) and returns the value with its
type narrowed, or raises :class:`ShapeError` whose one-line message names the field and what is
wrong.  A loader turns that into its own error, adding the file's name and the fix::

    try:
        timeout = optional(number)(table.get("timeout_s"), "[llm] timeout_s", above=0)
    except ShapeError as problem:
        raise LLMError(f"{path}: {problem}; fix the file") from None

Nothing here imports the rest of autotamp, so every layer may use it.
"""

from __future__ import annotations

import difflib
import json
import math
from collections.abc import Callable, Collection, Mapping
from pathlib import Path
from typing import Any, TypeVar

__all__ = [
    "MAGNITUDE",
    "MissingField",
    "ShapeError",
    "entries",
    "flag",
    "known_keys",
    "mapping",
    "number",
    "optional",
    "parsed_json",
    "read_json",
    "required",
    "shown",
    "text",
    "whole",
]

_T = TypeVar("_T")

MAGNITUDE = 1e12
"""Default bound on any number: no time, distance, count or cost in our files comes near it."""


class ShapeError(ValueError):
    """A value of the wrong shape; ``str()`` is one line: ``field: problem``."""

    def __init__(self, where: str, problem: str) -> None:
        self.where, self.problem = where, problem
        super().__init__(f"{where}: {problem}" if where else problem)


class MissingField(ShapeError):
    """A required key that is not there; ``where`` names it."""


def shown(value: object, limit: int = 40) -> str:
    """A value for a one-line message: short, lists and mappings by their kind and size."""
    if isinstance(value, Mapping):
        return "a mapping" if value else "an empty mapping"
    if isinstance(value, list | tuple):
        return f"a list of {len(value)}"
    text_ = " ".join(repr(value).split())
    return text_ if len(text_) <= limit else text_[: limit - 3] + "..."


def mapping(value: object, where: str, what: str = "a mapping of keys") -> Mapping[str, Any]:
    """``value`` when it is a mapping whose keys are all strings."""
    if not isinstance(value, Mapping):
        raise ShapeError(where, f"must be {what}, got {shown(value)}")
    for key in value:
        if not isinstance(key, str):
            raise ShapeError(where, f"key {shown(key)} is not a name; keys are strings")
    return value


def known_keys(data: Mapping[str, Any], known: Collection[str], where: str = "") -> None:
    """Every key of ``data`` is one of ``known``; else a "did you mean" for the first stranger."""
    for key in data:
        if key not in known:
            close = difflib.get_close_matches(str(key), sorted(known), n=1)
            hint = f"did you mean {close[0]!r}?" if close else f"use only {', '.join(sorted(known))}"
            raise ShapeError(where, f"unknown key {shown(key)}; {hint}")


def required(data: Mapping[str, Any], key: str, where: str = "") -> Any:
    """``data[key]``; a ShapeError naming the key when it is missing."""
    if key not in data:
        raise MissingField(_join(where, key), "required but missing; add it")
    return data[key]


def text(value: object, where: str, *, empty: bool = True, limit: int | None = None) -> str:
    """``value`` when it is a string (non-empty unless ``empty``, at most ``limit`` characters)."""
    if not isinstance(value, str):
        raise ShapeError(where, f"must be a string, got {shown(value)}")
    if not empty and not value.strip():
        raise ShapeError(where, "must not be empty")
    if limit is not None and len(value) > limit:
        raise ShapeError(where, f"has {len(value)} characters, more than {limit}")
    return value


def flag(value: object, where: str) -> bool:
    """``value`` when it is true or false (not 0, 1 or a string)."""
    if not isinstance(value, bool):
        raise ShapeError(where, f"must be true or false, got {shown(value)}")
    return value


def number(value: object, where: str, *, low: float = -MAGNITUDE, high: float = MAGNITUDE,
           above: float | None = None) -> float:
    """``value`` as a float, when it is a finite number in ``[low, high]`` (and ``> above``)."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ShapeError(where, f"must be a number, got {shown(value)}")
    if isinstance(value, int) and abs(value) > MAGNITUDE:
        raise ShapeError(where, f"{shown(value)} is out of range [{low:g}, {high:g}]")
    number_ = float(value)
    if not math.isfinite(number_):
        raise ShapeError(where, f"{shown(value)} is not a finite number")
    if not low <= number_ <= high or (above is not None and number_ <= above):
        bound = f"above {above:g} and at most {high:g}" if above is not None else f"in [{low:g}, {high:g}]"
        raise ShapeError(where, f"{shown(value)} is out of range; give a number {bound}")
    return number_


def whole(value: object, where: str, *, low: int = 0, high: int = 2**53) -> int:
    """``value`` when it is a whole number in ``[low, high]`` (not a bool, not 2.0)."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise ShapeError(where, f"must be a whole number, got {shown(value)}")
    if not low <= value <= high:
        raise ShapeError(where, f"{shown(value)} is out of range; give a whole number in [{low}, {high}]")
    return value


def entries(value: object, where: str, check: Callable[[Any, str], _T] | None = None,
            *, limit: int | None = None) -> list[_T]:
    """``value`` when it is a list, each entry passed through ``check(entry, "where[i]")``."""
    if not isinstance(value, list | tuple):
        raise ShapeError(where, f"must be a list, got {shown(value)}")
    if limit is not None and len(value) > limit:
        raise ShapeError(where, f"has {len(value)} entries, more than {limit}")
    if check is None:
        return list(value)
    return [check(item, f"{where}[{index}]") for index, item in enumerate(value)]


def optional(check: Callable[..., _T]) -> Callable[..., _T | None]:
    """``check`` that lets None through: ``optional(number)(value, where, low=0)``."""

    def checked(value: object, where: str, *args: Any, **kwargs: Any) -> _T | None:
        return None if value is None else check(value, where, *args, **kwargs)

    return checked


def parsed_json(content: str) -> Any:
    """The JSON value of ``content``; a ShapeError (no field) when it is not JSON or nested too deeply."""
    try:
        return json.loads(content)
    except RecursionError:
        raise ShapeError("", "not valid JSON (nested too deeply)") from None
    except json.JSONDecodeError as error:
        raise ShapeError("", f"not valid JSON ({error.msg} at line {error.lineno}, column {error.colno})") from None
    except ValueError as error:  # an integer of more than 4,300 digits
        raise ShapeError("", f"not valid JSON ({' '.join(str(error).split())[:100]})") from None


def read_json(path: str | Path) -> Any:
    """The JSON value in the file at ``path``: a ShapeError when it is not UTF-8 JSON; OSError is the caller's."""
    try:
        content = Path(path).read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ShapeError("", "not UTF-8 text") from None
    return parsed_json(content)


def _join(where: str, key: str) -> str:
    return f"{where}.{key}" if where else key
