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

from collections.abc import Sequence
from dataclasses import dataclass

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
    NotEnter,
    Or,
    Until,
    conjunction,
    disjunction,
)
from autotamp.stl.transform import drop_implied, map_bottom_up, nnf, rebuild, resolve_horizon, simplify, strongest
from autotamp.world.model import Scenario

__all__ = [
    "MAX_BINARIES",
    "MAX_ROWS",
    "MAX_SPEC_ATOMS",
    "MAX_SPEC_NODES",
    "ModelSize",
    "ModelTooLarge",
    "SpecError",
    "agents_of",
    "check_model_size",
    "check_spec_size",
    "conjuncts",
    "estimate_size",
    "is_state_formula",
    "is_team_task",
    "prepare",
    "prepare_parts",
]


class SpecError(ValueError):
    """The formula cannot be planned in this scenario; the message says what to change."""


class ModelTooLarge(SpecError):
    """The spec, or the model it would need, is above the planner's stated size; the message says
    the size and how to shrink it."""


def conjuncts(formula: Formula) -> tuple[Formula, ...]:
    """The top-level conjuncts of ``formula`` (itself when it is not a conjunction)."""
    return formula.args if isinstance(formula, And) else (formula,)


def prepare(formula: Formula, scenario: Scenario) -> Formula:
    """The plannable form of ``formula`` for ``scenario`` (see the module docstring)."""
    bound = _bind(resolve_horizon(formula, scenario.horizon), scenario, agent=None)
    positive = map_bottom_up(nnf(bound), _rewrite_negated_until)
    return drop_implied(simplify(map_bottom_up(simplify(positive), _compact)))


def prepare_parts(formula: Formula, scenario: Scenario, sized: bool = True) -> tuple[tuple[Formula, Formula], ...]:
    """``(conjunct, prepared form)`` for the top-level conjuncts that planning ``formula`` needs.

    A conjunct whose prepared form another one's implies is left out (its plans are the same).
    A spec above :data:`MAX_SPEC_ATOMS` is refused before it is prepared, and (``sized``) one
    whose model at the scenario's segment cap would be above :data:`MAX_BINARIES` or
    :data:`MAX_ROWS` after (:class:`ModelTooLarge`, a SpecError).
    """
    check_spec_size(formula)
    parts = conjuncts(formula)
    prepared = [prepare(part, scenario) for part in parts]
    chosen = tuple((parts[i], prepared[i]) for i in strongest(prepared))
    if sized:
        check_model_size(scenario, [ready for _, ready in chosen], scenario.settings.segments)
    return chosen


# -- size bounds ------------------------------------------------------------------------------
MAX_SPEC_ATOMS = 200
"""Most atoms a spec may have: about five times the largest built-in task (rover, 42).  The exact
check of a plan grows faster than the atoms (200: about 0.3 s and 0.3 GB; 1,000: minutes, 20 GB)."""
MAX_SPEC_NODES = 1_000
"""Most operators and atoms a spec may have in all."""
MAX_BINARIES = 50_000
"""Largest model built, in estimated binaries: thirteen times the largest built-in task's estimate
(rover: 3,883 estimated, 1,574 built).  Building one takes seconds; solving one rarely ends in time."""
MAX_ROWS = 250_000
"""Largest model built, in estimated rows."""


def check_spec_size(formula: Formula) -> None:
    """ModelTooLarge when ``formula`` has more than :data:`MAX_SPEC_ATOMS` atoms or
    :data:`MAX_SPEC_NODES` nodes (counted without recursion, before anything else walks it)."""
    atoms = nodes = 0
    for node in formula.walk():
        nodes += 1
        atoms += isinstance(node, Atom)
        if atoms > MAX_SPEC_ATOMS or nodes > MAX_SPEC_NODES:
            every = list(formula.walk())
            atoms = sum(isinstance(node, Atom) for node in every)
            raise ModelTooLarge(
                f"the spec is too large to plan: {atoms:,} atoms and {len(every):,} nodes, above the limit of "
                f"{MAX_SPEC_ATOMS} atoms and {MAX_SPEC_NODES:,} nodes; split the task into smaller ones or "
                "drop repeated parts"
            )


@dataclass(frozen=True)
class ModelSize:
    """An estimate of a planning model's size (upper-ish: the encoder prunes what bounds decide)."""

    binaries: int
    rows: int
    obstacle_binaries: int = 0
    spec_binaries: int = 0
    clearance_binaries: int = 0

    def text(self) -> str:
        return (
            f"about {self.binaries:,} binaries ({self.obstacle_binaries:,} for obstacles, "
            f"{self.spec_binaries:,} for the spec, {self.clearance_binaries:,} for clearance) and {self.rows:,} rows"
        )


def estimate_size(scenario: Scenario, formulas: Sequence[Formula], segments: int, lazy: bool = True) -> ModelSize:
    """The size of the model :class:`~autotamp.planner.build.PlanModel` would build, without building it.

    Obstacles: one binary per facet but one, per agent, obstacle and segment; the spec: per atom
    ``segments + 1`` sites times its facets, per temporal operator two per site, each multiplied
    by the sites of an enclosing ``G`` or ``U`` over a temporal child; clearance: per agent pair
    and segment pair, one per way out (all of them only when clearance is not lazy).
    """
    n, agents, dim = segments, len(scenario.agents), scenario.dim
    facets = [len(region.shape.offsets) for region in scenario.obstacles]
    obstacle_binaries = agents * n * sum(f - 1 for f in facets)
    rows = agents * n * sum(2 * f + 1 for f in facets) + agents * (n + 1) * (4 * dim + 4)
    spec_binaries = 0
    stack = [(formula, 1) for formula in formulas]
    while stack:
        node, scale = stack.pop()
        sites = scale * (n + 1)
        if isinstance(node, Atom):
            width = _facets(scenario, node.region, dim)
            spec_binaries += sites * (width - 1) if isinstance(node, NotEnter) else 0
            rows += sites * 2 * width
        elif isinstance(node, Eventually | Always | Until | Or):
            spec_binaries += sites * (2 if not isinstance(node, Or) else len(node.args) - 1)
            rows += sites * 4
        for child in node.children:
            grows = isinstance(node, Always | Until) and not is_state_formula(child)
            stack.append((child, scale * (n + 1) if grows else scale))
    pairs = agents * (agents - 1) // 2
    clearance = 0 if lazy else pairs * (n + 1) ** 2 * (2 * dim + 1)
    rows += 0 if lazy else clearance * 2
    total = obstacle_binaries + spec_binaries + clearance
    return ModelSize(total, rows, obstacle_binaries, spec_binaries, clearance)


def _count(number: int, what: str) -> str:
    return f"{number:,} {what}{'' if number == 1 else 's'}"


def _facets(scenario: Scenario, region: str, dim: int) -> int:
    try:
        return len(scenario.region(region).shape.offsets)
    except KeyError:
        return 2 * dim


def check_model_size(scenario: Scenario, formulas: Sequence[Formula], segments: int, lazy: bool = True) -> ModelSize:
    """The estimate; ModelTooLarge, saying the size and how to shrink it, when it is above the bounds."""
    size = estimate_size(scenario, formulas, segments, lazy)
    if size.binaries <= MAX_BINARIES and size.rows <= MAX_ROWS:
        return size
    biggest = max(
        ("obstacles (fewer obstacle regions, or fewer agents)", size.obstacle_binaries),
        ("the spec (fewer atoms and nested G/U)", size.spec_binaries),
        ("clearance (lazy clearance, or fewer agents)", size.clearance_binaries),
        key=lambda pair: pair[1],
    )[0]
    raise ModelTooLarge(
        f"the planning model would be too large: {size.text()} with {_count(len(scenario.agents), 'agent')} and "
        f"{_count(segments, 'segment')}, above the limit of {MAX_BINARIES:,} binaries and {MAX_ROWS:,} rows; shrink it: "
        f"fewer segments (planner.segments or --segments), or cut the largest part, {biggest}"
    )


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
