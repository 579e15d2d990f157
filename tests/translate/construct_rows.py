"""What the offline translator's construct tables share: scenario shorthands, a conjunction
builder, and the check every row gets.

A row is ``(scenario, instruction, expected)``: the exact STL the instruction must become (the
translator is deterministic, so the canonical text is the contract), which must also check
against the scenario; or ``refuse:`` and text the :class:`TranslationError` must contain.  Rows
pin the reading (:func:`read`), so that a construct said alone ("avoid the kitchen") is tested
even where :func:`translate` then refuses it for giving the planner nothing to do.
"""

from __future__ import annotations

import pytest
from scenes import scenario

from autotamp.stl.check import check
from autotamp.translate.offline import TranslationError, read

H, C, O, R, W = "houseworld", "chip-env1", "overcooked", "rover", "wall"
TX = "(enter(t1) | enter(t2))"

Rows = dict[str, list[tuple[str, str, str]]]
"""Construct name -> its rows."""


def each(template: str, start: int, stop: int) -> str:
    """The conjunction of ``template`` (an f-string body with ``{i}``) for i in range(start, stop)."""
    return " & ".join(template.format(i=i) for i in range(start, stop))


def parametrized(constructs: Rows):
    """``pytest.mark.parametrize`` over every row of ``constructs``, as (construct, name, instruction, expected)."""
    rows = [(construct, *row) for construct, table in constructs.items() for row in table]
    return pytest.mark.parametrize(
        ("construct", "name", "instruction", "expected"), rows, ids=[f"{c}:{n}:{i[:40]}" for c, n, i, _ in rows]
    )


def check_row(name: str, instruction: str, expected: str) -> None:
    """The row's instruction in scenario ``name`` becomes ``expected`` (or is refused as it says)."""
    world = scenario(name)
    if expected.startswith("refuse:"):
        with pytest.raises(TranslationError, match=expected.removeprefix("refuse:")):
            read(instruction, world)
        return
    result = read(instruction, world)
    assert result.text == expected
    checked = check(result.text, world.region_names, world.agent_names)
    assert checked.valid, checked.errors
