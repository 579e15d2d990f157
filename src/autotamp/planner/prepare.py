"""From a user's formula to the form the encoder plans: agents bound, negation at the atoms.

The steps, each preserving or strengthening the formula (a plan of the result satisfies the
original; the final check is always the exact monitor):

1. ``inf`` bounds become the scenario's horizon;
2. every atom gets its agent and the scenario's spelling of its region; ``any``/``all`` become
   a disjunction/conjunction over the agents (so team tasks are allocated by the solver);
3. negation normal form (:func:`autotamp.stl.transform.nnf`);
4. a negated until, which has no dual in the syntax, becomes a disjunction that implies it
   (:func:`_negated_until`);
5. exact rewrites that make the encoding smaller: ``F`` over ``|`` and ``G`` over ``&``
   distribute, ``F[a,b] F[c,d]`` is ``F[a+c,b+d]`` (same for ``G``), ``F[0,0] p`` and ``G[0,0] p``
   are ``p``; and one strengthening: ``G`` over a disjunction whose operands concern different
   single agents (``G any(p)``) becomes "one of them does it throughout" (``any(G p)``);
6. a conjunct another conjunct implies, and a disjunct that implies another, is dropped
   (:func:`autotamp.stl.transform.drop_implied`: ``F[0,1] p & F[0,2] p`` is ``F[0,1] p``);
   :func:`prepare_parts` does the same for the top-level conjuncts, which are prepared apart.
"""

from __future__ import annotations

from autotamp.stl.ast import (
    All,
    Always,
    And,
    Any,
    Atom,
    Constant,
    Eventually,
    Formula,
    Interval,
    Not,
    Or,
    Until,
    conjunction,
    disjunction,
)
from autotamp.stl.transform import drop_implied, map_bottom_up, nnf, rebuild, resolve_horizon, simplify, strongest
from autotamp.world.model import Scenario

__all__ = ["SpecError", "prepare", "prepare_parts", "conjuncts", "agents_of", "is_state_formula", "is_team_task"]


class SpecError(ValueError):
    """The formula cannot be planned in this scenario; the message says what to change."""


def conjuncts(formula: Formula) -> tuple[Formula, ...]:
    """The top-level conjuncts of ``formula`` (itself when it is not a conjunction)."""
    return formula.args if isinstance(formula, And) else (formula,)


def prepare(formula: Formula, scenario: Scenario) -> Formula:
    """The plannable form of ``formula`` for ``scenario`` (see the module docstring)."""
    bound = _bind(resolve_horizon(formula, scenario.horizon), scenario, agent=None)
    positive = map_bottom_up(nnf(bound), _rewrite_negated_until)
    return drop_implied(simplify(map_bottom_up(simplify(positive), _compact)))


def prepare_parts(formula: Formula, scenario: Scenario) -> tuple[tuple[Formula, Formula], ...]:
    """``(conjunct, prepared form)`` for the top-level conjuncts that planning ``formula`` needs.

    A conjunct whose prepared form another one's implies is left out (its plans are the same).
    """
    parts = conjuncts(formula)
    prepared = [prepare(part, scenario) for part in parts]
    return tuple((parts[i], prepared[i]) for i in strongest(prepared))


# -- agents -----------------------------------------------------------------------------------
def _bind(node: Formula, scenario: Scenario, agent: str | None) -> Formula:
    """Atoms with their agent; any/all expanded over the agents."""
    match node:
        case Atom(region=region, agent=named):
            return type(node)(_region_name(scenario, region), _agent_name(scenario, named, agent, node))
        case Any(child=child) | All(child=child):
            if agent is not None:
                raise SpecError(f"{type(node).__name__.lower()}(...) inside another any/all: quantify over agents once")
            if not scenario.is_multi_agent:
                return _bind(child, scenario, scenario.agents[0].name)
            parts = [_bind(child, scenario, a.name) for a in scenario.agents]
            return disjunction(*parts) if isinstance(node, Any) else conjunction(*parts)
    children = tuple(_bind(child, scenario, agent) for child in node.children)
    return rebuild(node, children) if children else node


def _region_name(scenario: Scenario, name: str) -> str:
    try:
        return scenario.region(name).name
    except KeyError:
        known = ", ".join(scenario.region_names)
        raise SpecError(f"unknown region {name!r} in scenario {scenario.name!r}; known regions: {known}") from None


def _agent_name(scenario: Scenario, named: str | None, bound: str | None, atom: Atom) -> str:
    if named is not None:
        try:
            return scenario.agent(named).name
        except KeyError:
            known = ", ".join(scenario.agent_names)
            raise SpecError(f"unknown agent {named!r} in {atom}; known agents: {known}") from None
    if bound is not None:
        return bound
    if not scenario.is_multi_agent:
        return scenario.agents[0].name
    raise SpecError(
        f"{atom} names no agent in a multi-agent scenario; write e.g. {type(atom).__name__.lower()}"
        f"({atom.region}, {scenario.agents[0].name}) or wrap it in any(...)/all(...)"
    )


def agents_of(node: Formula) -> tuple[str, ...]:
    """The agents a (bound) formula talks about, in order of first mention."""
    return tuple(dict.fromkeys(atom.agent for atom in node.atoms() if atom.agent is not None))


def is_state_formula(node: Formula) -> bool:
    """Whether ``node`` has no temporal operator (its truth depends on the present state only)."""
    return not any(isinstance(n, (Eventually, Always, Until)) for n in node.walk())


# -- negated until ----------------------------------------------------------------------------
def _negated_until(left: Formula, interval: Interval, right: Formula) -> Formula:
    """A positive formula that implies ``!(left U[a,b] right)``.

    ``!(p U[a,b] q)`` says: at every ``t'`` in the window, q fails or p failed somewhere in
    ``[t, t']``.  It holds when p fails before the window opens (``F[0,a] !p``), or q fails
    throughout it (``G[a,b] !q``), or, from ``t + a`` on, q keeps failing until a moment in the
    window where both fail (``G[a,a] (!q U[0,b-a] (!p & !q))``).
    """
    a, b = interval.lo, interval.hi
    not_left, not_right = nnf(Not(left)), nnf(Not(right))
    fail_then = Until(not_right, Interval(0.0, b - a), conjunction(not_left, not_right))
    return disjunction(
        Eventually(Interval(0.0, a), not_left),
        Always(Interval(a, b), not_right),
        Always(Interval(a, a), fail_then),
    )


def _rewrite_negated_until(node: Formula) -> Formula:
    if isinstance(node, Not) and isinstance(node.child, Until):
        until = node.child
        return map_bottom_up(_negated_until(until.left, until.interval, until.right), _rewrite_negated_until)
    return node


# -- compaction -------------------------------------------------------------------------------
def _compact(node: Formula) -> Formula:
    match node:
        case Eventually(interval=Interval(lo=0.0, hi=0.0), child=child) | Always(
            interval=Interval(lo=0.0, hi=0.0), child=child
        ):
            return child
        case Eventually(interval=outer, child=Eventually(interval=inner, child=child)):
            return Eventually(Interval(outer.lo + inner.lo, outer.hi + inner.hi), child)
        case Always(interval=outer, child=Always(interval=inner, child=child)):
            return Always(Interval(outer.lo + inner.lo, outer.hi + inner.hi), child)
        case Eventually(interval=interval, child=Or(args=args)):
            return disjunction(*(_compact(Eventually(interval, arg)) for arg in args))
        case Always(interval=interval, child=And(args=args)):
            return conjunction(*(_compact(Always(interval, arg)) for arg in args))
        case Always(interval=interval, child=Or(args=args)) if _one_agent_each(args):
            return disjunction(*(_compact(Always(interval, arg)) for arg in args))
        case Constant():
            return node
    return node


def _one_agent_each(args: tuple[Formula, ...]) -> bool:
    """Whether each operand concerns exactly one agent and no two the same one."""
    owners = [agents_of(arg) for arg in args]
    return all(len(o) == 1 for o in owners) and len({o[0] for o in owners}) == len(owners)


def is_team_task(node: Formula) -> bool:
    """Whether ``node`` is a disjunction over agents (what ``any(...)`` prepares into): the solver picks who."""
    return isinstance(node, Or) and _one_agent_each(node.args)
