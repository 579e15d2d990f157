"""Enumerations: 'and so on' said in full, counting on from the items before it, or refused."""

from __future__ import annotations

import pytest
from scenes import scenario

from autotamp.stl.ast import And, Formula
from autotamp.stl.parser import parse
from autotamp.stl.printer import to_text
from autotamp.translate.offline import TranslationError, translate

KEYS_1_TO_3 = " & ".join(f"not_enter(door{i}) U[0,inf] enter(key{i})" for i in (1, 2, 3))
GOALS = " & ".join(f"F[0,inf] enter(g{i}, a{i})" for i in (1, 2, 3, 4))

ROWS = [
    # open: the items go on while the scene has what they name (chip-env2 has three doors)
    ("chip-env2", "Visit goal 1. Do not enter door 1 before key 1, door 2 before key 2, and so on.",
     f"F[0,inf] enter(goal1) & {KEYS_1_TO_3}"),
    ("chip-env2", "visit goal 1, goal 2 and so on",
     " & ".join(f"F[0,inf] enter(goal{i})" for i in (1, 2, 3, 4))),
    # closed: up to the largest number said after it
    ("wall", "ok robot 1 to goal 1, robot 2 goal 2, and so on for 3 and 4", GOALS),
    ("wall", "robot 1 to goal 1 and so forth up to robot 4 and goal 4.", GOALS),
    ("wall", "a1 to g1, a2 to g2, etc.", GOALS),
    ("chip-env2", "visit goal 1, and so on up to goal 3.",
     " & ".join(f"F[0,inf] enter(goal{i})" for i in (1, 2, 3))),
    # the step is what the items before it count by
    ("chip-env2", "visit goal 1, goal 3 and so on", "F[0,inf] enter(goal1) & F[0,inf] enter(goal3)"),
]


def _parts(formula: Formula) -> set[str]:
    """The top-level conjuncts, as text: the same task whatever their order."""
    return {to_text(part) for part in (formula.args if isinstance(formula, And) else (formula,))}


@pytest.mark.parametrize(("world", "instruction", "stl"), ROWS, ids=[r[1][:40] for r in ROWS])
def test_and_so_on_is_said_in_full(world: str, instruction: str, stl: str) -> None:
    assert _parts(translate(instruction, scenario(world)).formula) == _parts(parse(stl))


@pytest.mark.parametrize(("world", "instruction"), [
    ("wall", "go to the goals and so on"),
    ("houseworld", "visit the kitchen, the bedroom, etc."),
])
def test_and_so_on_with_nothing_to_count_is_refused(world: str, instruction: str) -> None:
    with pytest.raises(TranslationError, match="and so on"):
        translate(instruction, scenario(world))
