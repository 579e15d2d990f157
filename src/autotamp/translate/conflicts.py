"""The conflict check: refuse an STL two of whose parts cannot both hold, naming them.

A reading can keep every part of a task and add one that contradicts another: "go to the exercise
room without going into the living room, then into the living room" read as *never enter the living
room* next to *enter the living room*.  Planned as written it is infeasible, and the planner can only
say so after a search; this check names the clash at once, with a question.

The check is sound, not complete: a conflict it reports is real (no trajectory meets both parts), and
most conflicts are left to the planner.  It reads two facts per robot off the formula, each an
under-approximation of what every satisfying trajectory does:

- **must visit**: regions the robot is inside at some time (``enter`` under ``F``, ``G``, ``&``, the
  right side of ``U``; an ``|`` keeps what all its sides share);
- **never**: regions it never enters (``G[0,inf] not_enter(R)`` as a top-level part);
- **at the end**: regions it is inside at the horizon (``G[a,inf] enter(R)`` reached at any time).

First, a formula that cannot hold once every ``enter`` of an obstacle is false (no plan touches one)
asks for the impossible.  Then three kinds of conflict: a region to visit that is too small to hold
the robot (``enter`` means its whole box is inside, and a door is often thinner than the robot), a
region both visited and never entered, and two regions to be in at the end that do not overlap once
shrunk by the robot's half-size.  ``all(...)`` speaks for every robot, ``any(...)`` for one robot the
planner picks, which must then keep to what every robot must.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from dataclasses import dataclass, field

from autotamp.stl.ast import FALSE, All, Always, And, Any, Enter, Eventually, Formula, NotEnter, Or, Until
from autotamp.stl.transform import map_bottom_up, simplify
from autotamp.world.model import Scenario

__all__ = ["Facts", "conflict_reason", "facts_of", "too_small"]

_SOME = "?"
"""The robot an ``any(...)`` is about: one the planner picks."""


@dataclass(frozen=True)
class Facts:
    """What every trajectory meeting a formula does, per robot (None: the only robot, or the one of a quantifier)."""

    visits: frozenset[tuple[str, str | None]] = field(default_factory=frozenset)
    never: frozenset[tuple[str, str | None]] = field(default_factory=frozenset)
    at_end: frozenset[tuple[str, str | None]] = field(default_factory=frozenset)

    def __or__(self, other: Facts) -> Facts:
        return Facts(self.visits | other.visits, self.never | other.never, self.at_end | other.at_end)

    def __and__(self, other: Facts) -> Facts:
        return Facts(self.visits & other.visits, self.never & other.never, self.at_end & other.at_end)

    def for_agent(self, agent: str) -> Facts:
        """These facts with the quantifier's robot (None) made ``agent``."""
        def named(pairs: frozenset[tuple[str, str | None]]) -> frozenset[tuple[str, str | None]]:
            return frozenset((region, agent if who is None else who) for region, who in pairs)
        return Facts(named(self.visits), named(self.never), named(self.at_end))


_NONE = Facts()


def _union(parts: Iterable[Facts]) -> Facts:
    out = _NONE
    for part in parts:
        out = out | part
    return out


def _shared(parts: Iterable[Facts]) -> Facts:
    parts = list(parts)
    out = parts[0] if parts else _NONE
    for part in parts[1:]:
        out = out & part
    return out


def _holds_now(node: Formula) -> frozenset[tuple[str, str | None]]:
    """Regions ``node`` puts the robot in at the time it is evaluated."""
    match node:
        case Enter(region=region, agent=agent):
            return frozenset({(region, agent)})
        case And(args=args):
            return frozenset().union(*(_holds_now(a) for a in args))
        case Or(args=args):
            return frozenset.intersection(*(_holds_now(a) for a in args))
    return frozenset()


def _is_never(node: Formula) -> frozenset[tuple[str, str | None]]:
    """Regions a top-level ``G[0,inf] (not_enter(R) & ...)`` keeps the robot out of for the whole run."""
    match node:
        case NotEnter(region=region, agent=agent):
            return frozenset({(region, agent)})
        case And(args=args):
            return frozenset().union(*(_is_never(a) for a in args))
    return frozenset()


def _inner(node: Formula) -> Facts:
    """The facts of ``node`` evaluated at some time of the run (no 'never' is known there)."""
    match node:
        case Enter():
            return Facts(visits=_holds_now(node))
        case And(args=args):
            return _union(_inner(a) for a in args)
        case Or(args=args):
            return _shared(_inner(a) for a in args)
        case Eventually(child=child):
            return Facts(_inner(child).visits, at_end=_inner(child).at_end)
        case Always(interval=interval, child=child):
            inner = _inner(child)
            end = _holds_now(child) if not interval.is_bounded else frozenset()
            return Facts(inner.visits | _holds_now(child), at_end=inner.at_end | end)
        case Until(right=right):
            inner = _inner(right)
            return Facts(inner.visits, at_end=inner.at_end)
    return _NONE


def facts_of(formula: Formula, scenario: Scenario) -> Facts:
    """The facts of ``formula`` at time 0, with quantifiers spelt out per robot (``any`` as :data:`_SOME`).

    An ``any(...)`` adds its facts under a robot of its own, ``?1``, ``?2``, ... in the order met.
    """
    parts = formula.args if isinstance(formula, And) else (formula,)
    out = _NONE
    for index, part in enumerate(parts):
        match part:
            case All(child=child):
                out = out | _union(_top(child).for_agent(agent) for agent in scenario.agent_names)
            case Any(child=child):
                out = out | _top(child).for_agent(f"{_SOME}{index}")
            case _:
                out = out | _top(part)
    return out


def _top(node: Formula) -> Facts:
    """The facts of one top-level part: what it says inside the run, and a whole-run 'never'."""
    facts = _inner(node)
    match node:
        case Always(interval=interval, child=child) if interval.lo == 0 and not interval.is_bounded:
            return facts | Facts(never=_is_never(child))
        case And(args=args):
            return _union(_top(a) for a in args)
    return facts


def _name(region: str, agent: str | None) -> str:
    return region if agent is None or agent.startswith(_SOME) else f"{region} (robot {agent})"


def _never_for(facts: Facts, agent: str | None, scenario: Scenario) -> frozenset[str]:
    """Regions ``agent`` may never enter; the robot of an ``any`` must keep to what every robot must."""
    if agent is not None and agent.startswith(_SOME):
        names = scenario.agent_names or (None,)
        return frozenset.intersection(*(_never_for(facts, name, scenario) for name in names))
    return frozenset(region for region, who in facts.never if who == agent)


def _disjoint(scenario: Scenario, first: str, second: str, agent: str | None) -> bool:
    """Whether the robot's box cannot lie inside both regions at once, for whichever robot ``agent`` may be.

    Compared by bounding boxes, so a 'disjoint' is always right; a quantifier's robot may be any robot.
    """
    robots = (agent,) if agent in scenario.agent_names else scenario.agent_names
    return all(_apart(scenario, first, second, robot) for robot in robots)


def too_small(scenario: Scenario, region: str, agent: str | None) -> bool:
    """Whether no robot ``agent`` may be fits inside ``region`` (``enter`` means the whole box is inside)."""
    robots = (agent,) if agent in scenario.agent_names else scenario.agent_names
    return all(scenario.inside(region, robot).is_empty for robot in robots)


def _apart(scenario: Scenario, first: str, second: str, robot: str) -> bool:
    a, b = (scenario.inside(name, robot) for name in (first, second))
    if a.is_empty or b.is_empty:
        return False
    return bool(any(max(x, y) > min(u, v) + 1e-9 for x, y, u, v in zip(a.lower, b.lower, a.upper, b.upper)))


def _obstacles_entered(formula: Formula, scenario: Scenario) -> list[str]:
    """The obstacles ``formula`` must enter: with every ``enter`` of an obstacle false (no plan touches
    one), the formula folds to false."""
    walls = {region.name for region in scenario.obstacles}
    entered = sorted({atom.region for atom in formula.atoms() if isinstance(atom, Enter) and atom.region in walls})
    if not entered:
        return []
    cleared = map_bottom_up(formula, lambda n: FALSE if isinstance(n, Enter) and n.region in walls else n)
    return entered if simplify(cleared) == FALSE else []


def conflict_reason(formula: Formula, scenario: Scenario) -> str | None:
    """Why two parts of ``formula`` cannot both hold in ``scenario``, ending in a question; None if none found.

    ``formula`` must pass the syntax check for ``scenario`` (known regions and agents).
    """
    obstacles = _obstacles_entered(formula, scenario)
    if obstacles:
        return (f"the STL asks to enter {' or '.join(obstacles)}, obstacles no robot may touch: "
                "which place is meant?")
    facts = facts_of(formula, scenario)
    for region, agent in sorted(facts.visits, key=lambda pair: (pair[1] or "", pair[0])):
        if too_small(scenario, region, agent):
            return (f"the STL asks to be inside {_name(region, agent)}, which is too small to hold the robot: "
                    "did you mean to go through it, or to another place?")
        if region in _never_for(facts, agent, scenario):
            place = _name(region, agent)
            return f"the STL asks both to visit {place} and never to enter it: which one is meant?"
    ends: dict[str | None, list[str]] = {}
    for region, agent in sorted(facts.at_end, key=lambda pair: (pair[1] or "", pair[0])):
        ends.setdefault(agent, []).append(region)
    for agent, regions in ends.items():
        for first, second in itertools.combinations(regions, 2):
            if _disjoint(scenario, first, second, agent):
                who = "" if agent is None or agent.startswith(_SOME) else f" robot {agent}"
                return (f"the STL asks{who} to stay in both {first} and {second} until the end, and they do "
                        "not overlap: which one is meant?")
    return None

