"""Accounting: what the instruction names, the reading must show.

A reading that skips or misplaces a word can still come out as a well-formed, plannable formula
that means something else.  Some of those losses are visible by comparing the formula with the
tokens it was read from; each such comparison is one row of :data:`CHECKS`, tested on its own:

- every robot the instruction names ("agent a1", "robot 2") is given a part of the task, or the
  task is for every robot; a robot named and then forgotten means a clause went to the wrong robot
  (or to "some robot");
- no sequence visits the same place twice in a row ("kitchen, then the kitchen", or "the kitchen or the
  dining room, then the dining room"): people do not ask for that, and a reading that writes it has
  lost the place in between or read one place twice;
- every kind of place the instruction names ("the observation spots", "transmitter t1") has a
  region in the formula, unless the instruction makes exceptions ("every room but the bedrooms")
  or says a place is optional, or the places are obstacles (always avoided anyway): a place named and then lost means a clause
  was dropped or read as something else;
- every time the instruction says ("within 2 seconds", "5 s") is a bound of some window of the
  formula: a time said and then lost means a deadline or a duration was dropped or given to the
  wrong clause's neighbour;
- every other number the instruction says ("robot 1 to goal 1, 2 to 2", "room 6, then 5") is the
  number or the position of a place the formula names, the number of a robot it names, or a
  count of places or robots it names: a number said and then lost means a clause was;
- a stay in a place (a G over an ``enter``) is asked for by some word: a stay or end verb, a mark
  such as "permanently" or "at the end", or a word such as "for", "spend", "occupied": a stay no
  word asks for means a time went to the wrong clause ("in the time of 10 s you go to the kitchen").

A failed check refuses the reading with a question, as a guard does; it never changes a formula.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import math

from autotamp.stl.ast import All, Always, And, Enter, Eventually, Formula, Interval, Or, Temporal, Until
from autotamp.stl.ast import Any as AnyOf
from autotamp.translate.offline.lexicon import Kind
from autotamp.translate.offline.scene import NO_MATCH, Scene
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


def _entered(node: Formula) -> set[Enter]:
    """The places a step visits when it is ``enter(R)`` or a choice of them (``enter(A) | enter(B)``)."""
    if isinstance(node, Enter):
        return {node}
    if isinstance(node, Or) and all(isinstance(arg, Enter) for arg in node.args):
        return {arg for arg in node.args if isinstance(arg, Enter)}
    return set()


def _visits_of(node: Formula) -> set[Enter]:
    """The places a sequence step visits first: the step itself, or the first part of a conjunction."""
    match node:
        case And(args=(first, *_)):
            return _entered(first)
    return _entered(node)


def _twice_in_a_row(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    for node in formula.walk():
        if not isinstance(node, And):
            continue
        here = set().union(*(_entered(arg) for arg in node.args))
        for arg in node.args:
            if isinstance(arg, Eventually) and (again := _visits_of(arg.child) & here):
                region = min(step.region for step in again)
                return (f"read a visit of {region} right after a visit of {region}: "
                        "which place comes in between, or is it one visit?")
    return None


def _follow_up(node: Formula) -> tuple[Formula, ...] | None:
    """For ``F (enter(A) & rest...)`` (inside any/all or not), the rest; else None."""
    if isinstance(node, All | AnyOf):
        node = node.child
    if isinstance(node, Eventually) and isinstance(node.child, And) and isinstance(node.child.args[0], Enter):
        return node.child.args[1:]
    return None


def _repeated_follow_up(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    parts = formula.args if isinstance(formula, And) else (formula,)
    seen: dict[tuple[Formula, ...], int] = {}
    for part in parts:
        rest = _follow_up(part)
        if rest is not None and sum(isinstance(r, Eventually) for r in rest) >= 2:
            seen[rest] = seen.get(rest, 0) + 1
            if seen[rest] > 1:
                return ("read every visit after the first one as following each of several places "
                        "('all goals, then all keys' after each goal): which visits come after which?")
    return None


def _denoted(token: Token, scene: Scene) -> set[str]:
    """The regions a place word may stand for: its region (a name) or every region of its concept."""
    if token.kind is Kind.NAME:
        return {str(token.value)}
    return {p.name for p in scene.places if scene.match(p, str(token.value)) != NO_MATCH}


_SETS_ASIDE = frozenset({Kind.EXCEPT, Kind.BUT, Kind.NEG})
"""After one of these, up to the next verb or the end of the sentence, a place may be named to be
left out ('every room but the bedrooms, the restrooms', 'a room that is neither a bedroom nor ...')."""


def _asserted_places(tokens: Sequence[Token]) -> Iterator[Token]:
    """The place words not set aside by an exception or a negation before them in the same part of a sentence."""
    aside = False
    for token in tokens:
        ends_part = token.kind is Kind.VERB or (token.kind is Kind.SEP and token.text in {".", ";"})
        aside = (aside or token.kind in _SETS_ASIDE) and not ends_part
        if token.kind in {Kind.NAME, Kind.NOUN} and not aside:
            yield token


def _place_forgotten(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    if any(t.is_(Kind.FILLER, "optional") for t in tokens):
        return None  # 'the bedroom does not need to be visited': named to ask for nothing
    mentioned = {atom.region for atom in formula.atoms()}
    obstacles = {p.name for p in scene.places if p.region.obstacle}
    for token in _asserted_places(tokens):
        denoted = _denoted(token, scene) - obstacles
        if denoted and not denoted & mentioned:
            return f"'{token.text}' is named but no part of the task was read as about it: what should happen there?"
    return None


def _said_times(tokens: Sequence[Token]) -> list[tuple[str, float]]:
    """Each time said as a number and a unit ('2 seconds', 'half a minute'): its words and seconds."""
    return [(f"{a.text} {b.text}", float(a.value) * float(b.value))  # type: ignore[arg-type]
            for a, b in zip(tokens, tokens[1:]) if a.kind is Kind.NUM and b.kind is Kind.UNIT]


def _bounds(formula: Formula) -> set[float]:
    windows: list[Interval] = [node.interval for node in formula.walk() if isinstance(node, Temporal | Until)]
    return {bound for window in windows for bound in (window.lo, window.hi) if math.isfinite(bound)}


def _time_forgotten(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    bounds = _bounds(formula)
    for words, seconds in _said_times(tokens):
        if not any(math.isclose(seconds, bound, abs_tol=1e-9) for bound in bounds):
            return f"'{words}' is said but no deadline or duration of the task was read from it: which part does it bound?"
    return None


def _bare_numbers(tokens: Sequence[Token]) -> list[Token]:
    """The whole numbers said that are not times ('robot 2', 'rooms 1, 5 and 6', 'all four goals')."""
    return [a for a, b in zip(tokens, [*tokens[1:], None]) if a.kind is Kind.NUM
            and (b is None or b.kind is not Kind.UNIT) and float(str(a.value)).is_integer()]


def _accounted_numbers(formula: Formula, scene: Scene) -> set[int]:
    """The numbers a formula can stand for: its places' and robots' numbers and positions ('room 5' is the
    fifth region), counts of them, and its windows' bounds ('by time 20', 'the 10 second mark')."""
    regions = {atom.region for atom in formula.atoms()}
    agents = {atom.agent for atom in formula.atoms() if atom.agent is not None}
    places = scene.places_named(regions)
    robots = [r for r in scene.robots if r.name in agents] or (scene.robots if any(
        isinstance(node, (All, AnyOf)) for node in formula.walk()) else [])
    return ({p.number for p in places if p.number is not None} | {p.order + 1 for p in places}
            | {r.number for r in robots} | set(range(1, max(len(places), len(robots)) + 1))
            | {int(bound) for bound in _bounds(formula) if bound.is_integer()})


def _number_forgotten(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    accounted = _accounted_numbers(formula, scene)
    for token in _bare_numbers(tokens):
        if int(float(str(token.value))) not in accounted:
            return f"'{token.text}' is said but no place, robot or count of the task was read from it: what is it?"
    return None


_STAY_MARKS = frozenset({"for_good", "at_end", "always", "until_end"})
_STAY_WORDS = frozenset({"for", "during", "spend", "spends", "spent", "spending", "occupy", "occupied", "occupies",
                         "fill", "filled", "settle", "settles", "settled", "held", "hold", "holds", "finish", "end",
                         "conclude", "final", "finally"})
"""Words that ask for a stay although they are not stay verbs ('for 5 s', 'spend 5 s', 'occupied')."""


def _held(node: Formula) -> bool:
    """Whether ``node`` holds a robot inside a region right now (an enter, not under an F or U)."""
    if isinstance(node, Enter):
        return True
    return not isinstance(node, Eventually | Until) and any(_held(child) for child in node.children)


def _stays(formula: Formula) -> bool:
    """Whether some G of the formula holds a robot inside a region (a stay, not a recurring visit)."""
    return any(isinstance(node, Always) and _held(node.child) for node in formula.walk())


def _bare_time(tokens: Sequence[Token], i: int) -> bool:
    """'pink room, 3 s': a time with no word before it that makes it a deadline or a period."""
    return tokens[i].kind is Kind.NUM and i + 1 < len(tokens) and tokens[i + 1].kind is Kind.UNIT and not (
        i > 0 and (tokens[i - 1].kind in {Kind.MARK, Kind.PREP, Kind.TIME}))


def _stay_unasked(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    asked = any((t.kind is Kind.VERB and getattr(t.value, "action", None) in {"stay", "end"})
                or (t.kind is Kind.MARK and t.value in _STAY_MARKS)
                or any(word in _STAY_WORDS for word in t.text.split()) or _bare_time(tokens, i)
                for i, t in enumerate(tokens))
    if _stays(formula) and not asked:
        return "the STL asks to stay in a place, which no word asks for: visit it, or stay how long (for N s)?"
    return None


CHECKS: tuple[Check, ...] = (
    Check("every robot named has a part", _robot_forgotten),
    Check("no place twice in a row", _twice_in_a_row),
    Check("several visits do not follow each of several places", _repeated_follow_up),
    Check("every place named is in the task", _place_forgotten),
    Check("every time said bounds a window", _time_forgotten),
    Check("every number said is in the task", _number_forgotten),
    Check("every stay is asked for", _stay_unasked),
)
"""The comparisons a reading must pass, in the order they are tried."""


def account(tokens: Sequence[Token], formula: Formula, scene: Scene) -> str | None:
    """The first failed check's question, or None when the reading shows what the tokens name."""
    return next((question for check in CHECKS if (question := check.fails(tokens, formula, scene))), None)
