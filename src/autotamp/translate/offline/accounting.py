"""Accounting: what the instruction names, the reading must show.

A reading that skips or misplaces a word can still come out as a well-formed, plannable formula
that means something else.  Some of those losses are visible by comparing the formula with the
tokens it was read from; each such comparison is one row of :data:`CHECKS`, tested on its own:

- every robot the instruction names ("agent a1", "robot 2") is given a part of the task, or the
  task is for every robot; a robot named and then forgotten means a clause went to the wrong robot
  (or to "some robot");
- no sequence visits the same place twice in a row ("kitchen, then the kitchen", or "the kitchen or the
  dining room, then the dining room"): people do not ask for that, and a reading that writes it has
  lost the place in between or read one place twice.

A failed check refuses the reading with a question, as a guard does; it never changes a formula.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from autotamp.stl.ast import All, And, Atom, Enter, Eventually, Formula, Or
from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import Scene
from autotamp.translate.offline.text import Token

__all__ = ["CHECKS", "Check", "account"]


@dataclass(frozen=True)
class Check:
    """One comparison of a reading with its tokens: ``fails`` returns the question to ask, or None."""

    name: str
    fails: Callable[[Sequence[Token], Formula, Scene], str | None]


def _named_robots(tokens: Sequence[Token], scene: Scene) -> list[str]:
    """The robots the tokens name: an agent name, or a robot noun with its number ('robot 2')."""
    names: list[str] = []
    for i, token in enumerate(tokens):
        robot = None
        if token.kind is Kind.AGENT_NAME:
            robot = scene.robot_named(str(token.value))
        elif token.kind is Kind.AGENT and i + 1 < len(tokens) and tokens[i + 1].kind is Kind.NUM:
            robot = scene.robot(int(float(tokens[i + 1].value)))  # type: ignore[arg-type]
        if robot is not None and robot.name not in names:
            names.append(robot.name)
    return names


def _robot_forgotten(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    if any(isinstance(node, All) for node in formula.walk()):
        return None
    given = {atom.agent for atom in formula.atoms()}
    missing = [name for name in _named_robots(tokens, scene) if name not in given]
    if not missing:
        return None
    who = ", ".join(missing)
    return f"the instruction names {who} but no part of the task was read as theirs: what should {who} do?"


def _visit_of(node: Formula) -> Atom | None:
    """The place a sequence step visits first: ``enter(R)`` itself or the first ``enter`` of a conjunction."""
    match node:
        case Enter():
            return node
        case And(args=(Enter() as first, *_)):
            return first
    return None


def _twice_in_a_row(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    for node in formula.walk():
        if not isinstance(node, And):
            continue
        here = {arg for arg in node.args if isinstance(arg, Enter)}
        here |= {atom for arg in node.args if isinstance(arg, Or) for atom in arg.args if isinstance(atom, Enter)}
        for arg in node.args:
            if isinstance(arg, Eventually) and (step := _visit_of(arg.child)) is not None and step in here:
                return (f"read a visit of {step.region} right after a visit of {step.region}: "
                        "which place comes in between, or is it one visit?")
    return None


CHECKS: tuple[Check, ...] = (
    Check("every robot named has a part", _robot_forgotten),
    Check("no place twice in a row", _twice_in_a_row),
)
"""The comparisons a reading must pass, in the order they are tried."""


def account(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    """The first failed check's question, or None when the reading shows what the tokens name."""
    return next((question for check in CHECKS if (question := check.fails(tokens, formula, scene))), None)
