"""Plain-English readings of formulas, for a user to check what a formula asks before it is planned.

:func:`explain` writes one sentence: the top-level conjuncts as requirements joined by ``"; "``.
Each requirement is said idiomatically where a common pattern fits (visit chains, stays, "never
enter", "do not enter B until you have visited A", recurring visits, visits in any order) and
literally otherwise, so that every formula gets a correct reading.

How it reads:

- regions by colour and function ("the cyan kitchen"); where several regions share both, by
  function and the number in the name ("key 2"); otherwise by name ("living room");
- the reader is told what to do ("visit ..."); an atom naming an agent is about that robot
  ("robot a2 visits ..."); ``any``/``all`` are "some robot"/"every robot";
- windows count from the start at the top and from the time just mentioned inside a temporal
  operator ("within 5 s after that"); ``[0, inf]`` is unsaid, and so is any window reaching the
  scenario's horizon (a plan ends by the horizon and holds still after it, so they mean the same);
- a literal reading puts compound operands in parentheses, so that nesting stays unambiguous.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import Enum
from functools import cached_property
from typing import NamedTuple

from autotamp.stl.ast import (
    TRUE,
    All,
    Always,
    And,
    Any,
    Atom,
    Constant,
    Enter,
    Eventually,
    Formula,
    Iff,
    Implies,
    Interval,
    Not,
    NotEnter,
    Or,
    Quantifier,
    Until,
)
from autotamp.stl.printer import format_number
from autotamp.world.model import Region, Scenario

__all__ = ["explain"]

_NOTHING = "nothing is required (obstacles are always avoided)"
_IMPOSSIBLE = "this can never be satisfied (false)"


def explain(formula: Formula, scenario: Scenario) -> str:
    """``formula`` as one plain-English sentence about ``scenario``'s regions and robots.

    Total over the syntax tree and deterministic; names the scenario does not know are said as
    written (underscores as spaces).
    """
    context = _Context(scenario)
    nodes = [node for node in _conjuncts(formula) if node != TRUE]
    requirements = [_requirement(unit, context) for unit in _units(nodes, context, _YOU)]
    return _sentence(requirements or [_NOTHING])


# -- words and subjects ---------------------------------------------------------------------------


class _Word(NamedTuple):
    """A verb (or pronoun) as said to the reader and as said of a robot."""

    you: str
    it: str


_VISIT = _Word("visit", "visits")
_STAY = _Word("stay", "stays")
_END = _Word("end", "ends")
_REACH = _Word("reach", "reaches")
_START = _Word("start", "starts")
_NEVER_ENTER = _Word("never enter", "never enters")
_DO_NOT = _Word("do not", "does not")
_HAVE = _Word("have", "has")
_BE = _Word("are", "is")


@dataclass(frozen=True)
class _Who:
    """Whom a clause is about: the reader (``noun`` None, told in the imperative) or a robot."""

    noun: str | None = None

    def say(self, word: _Word) -> str:
        return word.you if self.noun is None else word.it

    @property
    def name(self) -> str:
        return "you" if self.noun is None else self.noun

    @property
    def pronoun(self) -> str:
        return "you" if self.noun is None else "it"

    def clause(self, predicate: str) -> str:
        """A requirement: an order to the reader, a statement about a robot."""
        return predicate if self.noun is None else self.state(predicate)

    def state(self, predicate: str) -> str:
        """A statement with the subject said ("you visit ...", "robot a2 visits ...")."""
        return f"{self.name} {predicate}"


_YOU = _Who()
_IT = _Who("it")
_TEAM: Mapping[type[Quantifier], _Who] = {Any: _Who("some robot"), All: _Who("every robot")}


# -- time windows ---------------------------------------------------------------------------------


class _Span(Enum):
    """The shape of a window, which decides how it is said."""

    OPEN = "[0, horizon or more]"
    FIRST = "[0, b]"
    BETWEEN = "[a, b], 0 < a < b"
    LATER = "[a, horizon or more], a > 0"
    INSTANT = "[a, a], a > 0"
    NOW = "[0, 0]"


_Phrases = Mapping[_Span, tuple[str, str]]
"""For each span: the phrase at the top (from the start) and inside (from the time before)."""

_MOMENT: _Phrases = {
    _Span.INSTANT: ("at {a} s", "{a} s after that"),
    _Span.NOW: ("at the start", "at that moment"),
}
_MOMENTS = frozenset(_MOMENT)

_DEADLINE: _Phrases = {
    _Span.OPEN: ("", "afterwards"),
    _Span.FIRST: ("within {b} s", "within {b} s after that"),
    _Span.BETWEEN: ("between {a} and {b} s", "between {a} and {b} s after that"),
    _Span.LATER: ("after {a} s", "at least {a} s after that"),
    **_MOMENT,
}
"""When something must happen ("visit A within 10 s"); unsaid after "then" when it has no bound."""

_DURING: _Phrases = {
    _Span.OPEN: ("", "from then on"),
    _Span.FIRST: ("during the first {b} s", "for {b} s after that"),
    _Span.BETWEEN: ("between {a} and {b} s", "between {a} and {b} s after that"),
    _Span.LATER: ("from {a} s on", "from {a} s after that on"),
    **_MOMENT,
}
"""Over which something must hold throughout ("do not enter B during the first 10 s")."""

_SOME_TIME: _Phrases = {
    _Span.OPEN: ("at some time", "at some time after that"),
    _Span.FIRST: ("at some time within {b} s", "at some time within {b} s after that"),
    _Span.BETWEEN: ("at some time between {a} and {b} s", "at some time between {a} and {b} s after that"),
    _Span.LATER: ("at some time after {a} s", "at some time at least {a} s after that"),
    **_MOMENT,
}
"""The literal reading of ``F``."""

_ALL_TIMES: _Phrases = {
    _Span.OPEN: ("at all times", "from then on"),
    _Span.FIRST: ("at all times during the first {b} s", "at all times for {b} s after that"),
    _Span.BETWEEN: ("at all times between {a} and {b} s", "at all times between {a} and {b} s after that"),
    _Span.LATER: ("at all times from {a} s on", "at all times from {a} s after that on"),
    **_MOMENT,
}
"""The literal reading of ``G``."""


# -- names ----------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Context:
    """What one explanation knows about its scenario: how to name regions, robots and windows."""

    scenario: Scenario

    @cached_property
    def _names(self) -> Mapping[str, str]:
        return _region_names(self.scenario.regions)

    @cached_property
    def _agents(self) -> Mapping[str, str]:
        return {name.casefold(): name for name in self.scenario.agent_names}

    def place(self, region: str) -> str:
        return self._names.get(region.casefold(), _spaced(region))

    def places(self, regions: Sequence[str], word: str) -> str:
        return _join([self.place(region) for region in regions], word)

    def robot(self, agent: str) -> _Who:
        name = self._agents.get(agent.casefold(), agent)
        return _Who("the robot" if name.casefold() == "robot" else f"robot {name}")

    def subject(self, node: Formula, base: _Who) -> _Who | None:
        """Whom every atom of ``node`` is about (``base`` for atoms naming no agent); None if mixed."""
        agents = {None if atom.agent is None else atom.agent.casefold() for atom in node.atoms()}
        if len(agents) > 1:
            return None
        agent = next(iter(agents), None)
        return base if agent is None else self.robot(agent)

    def span(self, interval: Interval) -> _Span:
        lo, hi = interval.lo, interval.hi
        if lo == hi:
            return _Span.NOW if lo == 0 else _Span.INSTANT
        if hi >= self.scenario.horizon:
            return _Span.OPEN if lo == 0 else _Span.LATER
        return _Span.FIRST if lo == 0 else _Span.BETWEEN

    def when(self, phrases: _Phrases, interval: Interval, nested: bool) -> str:
        top, inside = phrases[self.span(interval)]
        return (inside if nested else top).format(a=format_number(interval.lo), b=format_number(interval.hi))

    def deadline(self, interval: Interval, nested: bool, follows: bool = False) -> str:
        """When something must happen; nothing when it ``follows`` a "then" or "until" unbounded."""
        return "" if follows and self.span(interval) is _Span.OPEN else self.when(_DEADLINE, interval, nested)


def _region_names(regions: Sequence[Region]) -> dict[str, str]:
    """How to call each region (by casefolded name): colour and function where that is unique."""
    labels = Counter(_label(region) for region in regions)
    return {region.name.casefold(): _region_name(region, labels[_label(region)] == 1) for region in regions}


def _label(region: Region) -> tuple[str, str]:
    return region.colour, _noun(region)


def _region_name(region: Region, unique: bool) -> str:
    number = re.search(r"\d+$", region.name)
    if unique:
        return " ".join(word for word in ("the", region.colour, _noun(region)) if word)
    if number and region.function:
        return f"{region.function} {number.group()}"
    return _spaced(region.name)


def _noun(region: Region) -> str:
    return region.function or _spaced(region.name)


def _spaced(name: str) -> str:
    return name.replace("_", " ")


# -- plans: the shapes of eventually-chains -------------------------------------------------------


@dataclass(frozen=True)
class _Visit:
    """Go to one of ``regions`` within ``window``; then, from there, carry out ``then``."""

    regions: tuple[str, ...]
    window: Interval
    then: _Plan | None = None


@dataclass(frozen=True)
class _Stay:
    """Reach ``region`` within ``window`` and stay ``duration`` seconds (None: to the end)."""

    region: str
    window: Interval
    duration: float | None


@dataclass(frozen=True)
class _Together:
    """Every one of ``visits`` (each to one region, with nothing after it), in any order."""

    visits: tuple[_Visit, ...]


_Plan = _Visit | _Stay | _Together


def _plan(node: Formula, context: _Context) -> _Plan | None:
    """``node`` read as a plan, or None where it is not an eventually-chain of visits."""
    match node:
        case Eventually(interval=window, child=Always(interval=hold, child=Enter(region=region))):
            return _stay(region, window, hold, context)
        case Eventually(interval=window, child=body):
            return _visit(body, window, context)
    return None


def _stay(region: str, window: Interval, hold: Interval, context: _Context) -> _Stay | None:
    """``F[window] G[hold] enter(region)`` as a stay, where ``hold`` starts at once."""
    match context.span(hold):
        case _Span.OPEN:
            return _Stay(region, window, None)
        case _Span.FIRST:
            return _Stay(region, window, hold.hi)
    return None


def _visit(body: Formula, window: Interval, context: _Context) -> _Visit | None:
    """``F[window] body`` as a visit: ``body`` is the place, or the place and what follows it."""
    if regions := _alternatives(body):
        return _Visit(regions, window)
    if not isinstance(body, And):
        return None
    here = [index for index, arg in enumerate(body.args) if _alternatives(arg)]
    if len(here) != 1:
        return None
    rest = body.args[: here[0]] + body.args[here[0] + 1 :]
    then = _after(rest, context)
    return None if then is None else _Visit(_alternatives(body.args[here[0]]), window, then)


def _after(nodes: Sequence[Formula], context: _Context) -> _Plan | None:
    """What follows a visit: one plan, or several lone visits in any order."""
    plans = [_plan(node, context) for node in nodes]
    if len(plans) == 1:
        return plans[0]
    lone = [visit for plan in plans if (visit := _lone(plan))]
    return _Together(tuple(lone)) if len(lone) == len(plans) else None


def _lone(plan: _Plan | None) -> _Visit | None:
    """``plan`` if it visits one region with nothing after it (so it can join others in any order)."""
    if isinstance(plan, _Visit) and len(plan.regions) == 1 and plan.then is None:
        return plan
    return None


def _alternatives(node: Formula) -> tuple[str, ...]:
    """The regions of ``enter(A)`` or ``enter(A) | enter(B) | ...``; empty for anything else."""
    match node:
        case Enter(region=region):
            return (region,)
        case Or(args=args) if all(isinstance(arg, Enter) for arg in args):
            return tuple(arg.region for arg in args if isinstance(arg, Enter))
    return ()


def _avoided(node: Formula) -> tuple[str, ...]:
    """The regions of ``not_enter(A)`` or ``not_enter(A) & not_enter(B) & ...``; empty otherwise."""
    match node:
        case NotEnter(region=region):
            return (region,)
        case And(args=args) if all(isinstance(arg, NotEnter) for arg in args):
            return tuple(arg.region for arg in args if isinstance(arg, NotEnter))
    return ()


def _say(plan: _Plan, context: _Context, who: _Who, nested: bool, follows: bool = False, elide: bool = False) -> str:
    """``plan`` as a predicate of ``who``.

    ``follows``: it comes after a "then"; ``elide``: leave out "visit" (after "visit A, then").
    """
    verb = "" if elide else who.say(_VISIT) + " "
    match plan:
        case _Visit(regions=regions, window=window, then=then):
            deadline = context.deadline(window, nested, follows)
            return f"{verb}{context.places(regions, 'or')}{_space(deadline)}{_then(then, context, who, True)}"
        case _Stay(region=region, window=window, duration=duration):
            return _say_stay(context.place(region), context.deadline(window, nested, follows), duration, who)
        case _Together(visits=visits):
            deadlines = {context.deadline(visit.window, nested, follows) for visit in visits}
            if len(deadlines) == 1:
                places = context.places([visit.regions[0] for visit in visits], "and")
                return f"{verb}{places} (in any order){_space(deadlines.pop())}"
            timed = [_say(visit, context, who, nested, follows, elide=True) for visit in visits]
            return f"{verb}{_join(timed, 'and')} (in any order)"
    raise TypeError(f"not a plan: {plan!r}")


def _say_stay(place: str, deadline: str, duration: float | None, who: _Who) -> str:
    stay = who.say(_STAY)
    if deadline:
        length = "until the end" if duration is None else f"for {format_number(duration)} s"
        return f"{who.say(_REACH)} {place} {deadline} and {stay} there {length}"
    if duration is None:
        return f"{who.say(_END)} in {place} and {stay} there"
    return f"{stay} in {place} for {format_number(duration)} s"


def _then(plan: _Plan | None, context: _Context, who: _Who, after_visit: bool) -> str:
    """``", then ..."`` for what follows (nothing when nothing does)."""
    if plan is None:
        return ""
    elide = after_visit and not isinstance(plan, _Stay)
    return f", then {_say(plan, context, who, nested=True, follows=True, elide=elide)}"


# -- idiomatic readings ---------------------------------------------------------------------------


def _task(node: Formula, context: _Context, who: _Who, nested: bool) -> str | None:
    """An idiomatic predicate of ``who`` (no subject) for ``node``, or None where no pattern fits.

    ``nested``: ``node`` is evaluated at a time mentioned before, not at the start.
    """
    match node:
        case Enter(region=region) if not nested:
            return f"{who.say(_START)} in {context.place(region)}"
        case NotEnter(region=region) if not nested:
            return f"{who.say(_START)} outside {context.place(region)}"
        case Eventually():
            plan = _plan(node, context)
            return None if plan is None else _say(plan, context, who, nested)
        case Always(interval=window, child=child):
            return _always(window, child, context, who, nested)
        case Until(left=left, interval=window, right=right):
            return _until(left, window, right, context, who, nested)
        case Or(args=args):
            return _either(args, context, who, nested)
        case And(args=args):
            predicates = _predicates(_conjuncts(node), context, who, nested)
            return None if predicates is None else _also(predicates)
    return None


def _always(window: Interval, child: Formula, context: _Context, who: _Who, nested: bool) -> str | None:
    """``G[window] child``: never enter, stay in, or visit at least every so often."""
    during = context.when(_DURING, window, nested)
    if avoided := _avoided(child):
        places = context.places(avoided, "or")
        if context.span(window) is _Span.OPEN:
            return f"{who.say(_NEVER_ENTER)} {places}{_space(during)}"
        return f"{who.say(_DO_NOT)} enter {places} {during}"
    if context.span(window) in _MOMENTS:
        return None
    match child:
        case Enter(region=region):
            return f"{who.say(_STAY)} in {context.place(region)} {during or 'the whole time'}"
        case Eventually(interval=gap, child=body) if context.span(gap) is _Span.FIRST and _alternatives(body):
            places = context.places(_alternatives(body), "or")
            return f"{who.say(_VISIT)} {places} at least every {format_number(gap.hi)} s{_space(during)}"
    return None


def _until(left: Formula, window: Interval, right: Formula, context: _Context, who: _Who, nested: bool) -> str | None:
    """``left U right``: keep out of (or stay in) somewhere until a visit, and what follows it."""
    goal = _visit(right, window, context)
    if goal is None:
        return None
    places = context.places(goal.regions, "or") + _space(context.deadline(window, nested, follows=True))
    if avoided := _avoided(left):
        head = f"{who.say(_DO_NOT)} enter {context.places(avoided, 'or')} until {who.pronoun} {who.say(_HAVE)} visited"
    elif isinstance(left, Enter):
        head = f"{who.say(_STAY)} in {context.place(left.region)} until {who.pronoun} {who.say(_REACH)}"
    else:
        return None
    return f"{head} {places}{_then(goal.then, context, who, after_visit=False)}"


def _either(args: Sequence[Formula], context: _Context, who: _Who, nested: bool) -> str | None:
    """A disjunction: one visit to any of several places, or "either ..., or ..."."""
    visits = [visit for arg in args if (visit := _lone(_plan(arg, context)))]
    if len(visits) == len(args) and len({context.deadline(v.window, nested) for v in visits}) == 1:
        merged = _Visit(tuple(visit.regions[0] for visit in visits), visits[0].window)
        return _say(merged, context, who, nested)
    options = [_task(arg, context, who, nested) for arg in args]
    if any(option is None for option in options):
        return None
    return "either " + ", or ".join(option for option in options if option is not None)


# -- requirements ---------------------------------------------------------------------------------

_Unit = tuple[_Who | None, Formula | _Together]
"""A conjunct (or merged lone visits) with whom it is about (None: atoms about several robots)."""


def _conjuncts(node: Formula) -> tuple[Formula, ...]:
    if isinstance(node, And):
        return tuple(part for arg in node.args for part in _conjuncts(arg))
    return (node,)


def _units(nodes: Sequence[Formula], context: _Context, base: _Who) -> list[_Unit]:
    """Each node with its subject; lone visits of one subject merged into one, in any order."""
    subjects = [context.subject(node, base) for node in nodes]
    lone = [None if who is None else _lone(_plan(node, context)) for node, who in zip(nodes, subjects)]
    groups: dict[_Who, list[_Visit]] = {}
    for who, visit in zip(subjects, lone):
        if who is not None and visit is not None:
            groups.setdefault(who, []).append(visit)
    units: list[_Unit] = []
    for node, who, visit in zip(nodes, subjects, lone):
        group = groups[who] if who is not None and visit is not None else []
        if len(group) < 2:
            units.append((who, node))
        elif visit is group[0]:
            units.append((who, _Together(tuple(group))))
    return units


def _predicate(item: Formula | _Together, context: _Context, who: _Who, nested: bool) -> str | None:
    if isinstance(item, _Together):
        return _say(item, context, who, nested)
    return _task(item, context, who, nested)


def _predicates(nodes: Sequence[Formula], context: _Context, who: _Who, nested: bool) -> list[str] | None:
    """Idiomatic predicates of ``who`` for all of ``nodes``, or None if one has none."""
    said: list[str] = []
    for subject, item in _units(nodes, context, who):
        predicate = _predicate(item, context, who, nested) if subject == who else None
        if predicate is None:
            return None
        said.append(predicate)
    return said


def _requirement(unit: _Unit, context: _Context) -> str:
    """One top-level conjunct as a requirement: idiomatic where a pattern fits, literal otherwise."""
    match unit:
        case (_, Constant(value=False)):
            return _IMPOSSIBLE
        case (_Who() as who, _Together() as visits):
            return who.clause(_say(visits, context, who, nested=False))
        case (_Who() as who, Formula() as node) if (predicate := _task(node, context, who, False)) is not None:
            return who.clause(predicate)
        case (_, Formula() as node):
            return _literal(node, context, _YOU, nested=False)
    raise TypeError(f"not a requirement: {unit!r}")


def _team(node: Quantifier, context: _Context, nested: bool) -> str:
    """``any``/``all``: "some robot visits ...", or a literal reading about "it"."""
    who = _TEAM[type(node)]
    predicates = _predicates(_conjuncts(node.child), context, who, nested)
    if predicates is not None:
        return who.state(_also(predicates))
    return f"for {who.name}, {_claim(node.child, context, _IT, nested)}"


# -- literal readings -----------------------------------------------------------------------------


def _claim(node: Formula, context: _Context, who: _Who, nested: bool) -> str:
    """A statement of ``node`` (atoms naming no agent are about ``who``): idiomatic if possible."""
    subject = context.subject(node, who)
    predicate = None if subject is None else _task(node, context, subject, nested)
    if subject is not None and predicate is not None:
        return subject.state(predicate)
    return _literal(node, context, who, nested)


def _literal(node: Formula, context: _Context, who: _Who, nested: bool) -> str:
    """The literal reading of ``node``'s operator, its operands read by :func:`_claim`."""

    def part(child: Formula, inside: bool = nested) -> str:
        return _operand(_claim(child, context, who, inside))

    match node:
        case Constant(value=value):
            return "nothing is required" if value else "the impossible happens"
        case Atom():
            return _state(node, False, context, who, nested)
        case Not(child=Atom() as atom):
            return _state(atom, True, context, who, nested)
        case Not(child=child):
            return f"it is not the case that {part(child)}"
        case And(args=args):
            return " and ".join(part(arg) for arg in args)
        case Or(args=args):
            return " or ".join(part(arg) for arg in args)
        case Implies(left=left, right=right):
            return f"if {part(left)}, then {part(right)}"
        case Iff(left=left, right=right):
            return f"{part(left)} if and only if {part(right)}"
        case Eventually(interval=window, child=child):
            return f"{context.when(_SOME_TIME, window, nested)}, {_claim(child, context, who, True)}"
        case Always(interval=window, child=child):
            return f"{context.when(_ALL_TIMES, window, nested)}, {_claim(child, context, who, True)}"
        case Until(left=left, interval=window, right=right):
            deadline = context.deadline(window, nested, follows=True) or "eventually"
            return f"{part(left, True)} until {part(right, True)}, which must happen {deadline}"
        case Quantifier():
            return _team(node, context, nested)
    raise TypeError(f"not an STL formula node: {node!r}")


def _state(atom: Atom, negated: bool, context: _Context, who: _Who, nested: bool) -> str:
    """An atom, or a negated one, as a statement ("you are in ...", "robot a2 is not outside ...")."""
    subject = who if atom.agent is None else context.robot(atom.agent)
    where = "in" if isinstance(atom, Enter) else "outside"
    when = "" if nested else " at the start"
    return f"{subject.name} {subject.say(_BE)}{' not' if negated else ''} {where} {context.place(atom.region)}{when}"


_COMPOUND = re.compile(r",|\b(and|or|if|then|until)\b")
"""What makes a clause compound: a comma or a connective of its own."""


def _operand(text: str) -> str:
    """A clause as an operand of a connective: in parentheses when it is compound itself."""
    return f"({text})" if _COMPOUND.search(text) else text


# -- text -----------------------------------------------------------------------------------------


def _join(items: Sequence[str], word: str) -> str:
    """``a``, ``a and b``, ``a, b and c`` (``word`` instead of "and")."""
    if len(items) <= 2:
        return f" {word} ".join(items)
    return f"{', '.join(items[:-1])} {word} {items[-1]}"


def _also(predicates: Sequence[str]) -> str:
    """Several predicates of one subject, each a requirement of its own."""
    return ", and also ".join(predicates)


def _space(text: str) -> str:
    return f" {text}" if text else ""


def _sentence(clauses: Sequence[str]) -> str:
    """The clauses joined by "; ", the first letter capitalised, ending with a full stop."""
    text = "; ".join(clauses)
    first = next((index for index, char in enumerate(text) if char.isalpha()), 0)
    return text[:first] + text[first : first + 1].upper() + text[first + 1 :] + "."
