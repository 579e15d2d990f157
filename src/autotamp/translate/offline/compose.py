"""From the assembled task to STL, with the words each part came from.

A chain of visits nests: ``A then B`` is ``F(enter(A) & F enter(B))``; a visit that stays is
``F G[0,d] enter(R)``, one that ends there ``F G[0,inf] enter(R)``; a guarded chain starts with
``not_enter(X) U ...``.  Team tasks wrap each chain in ``any(...)`` (some robot), once per region
when the first visit is to every region of a set ("each ingredient by some robot"), or ``all(...)``.
Regions that are obstacles are never entered anyway, so avoiding them adds nothing.
"""

from __future__ import annotations

from itertools import combinations

from autotamp.stl.ast import (
    HORIZON,
    UNBOUNDED,
    All,
    Always,
    Any,
    Enter,
    Eventually,
    Formula,
    Interval,
    NotEnter,
    Until,
    conjunction,
    disjunction,
)
from autotamp.stl.printer import to_text
from autotamp.translate.offline.assemble import AssemblyError, Avoid, Chain, Item, Recur, Step
from autotamp.translate.offline.clauses import Crew
from autotamp.translate.offline.phrases import Target
from autotamp.translate.offline.scene import Scene

__all__ = ["compose"]

Provenance = tuple[tuple[str, str], ...]


def _hold(state: Formula, dwell: float) -> Formula:
    if dwell <= 0:
        return state
    return Always(Interval(0.0, dwell if dwell != float("inf") else HORIZON), state)


def _visit(target: Target | str, step: Step, rest: Formula | None, agent: str | None,
           guard: Formula | None) -> Formula:
    """Reach ``target`` (staying ``step.dwell``) within the step's window, then ``rest``."""

    def finish(body: Formula) -> Formula:
        body = body if rest is None else conjunction(body, rest)
        return Until(guard, step.window, body) if guard is not None else Eventually(step.window, body)

    if isinstance(target, str):
        return finish(_hold(Enter(target, agent), step.dwell))
    parts = target.parts
    if target.mode == "any" and all(isinstance(p, str) for p in parts):
        return finish(disjunction(*(_hold(Enter(p, agent), step.dwell) for p in parts)))  # type: ignore[arg-type]
    if len(parts) == 1:
        return _visit(parts[0], step, rest, agent, guard)
    if target.mode == "any":
        return disjunction(*(_visit(p, step, rest, agent, guard) for p in parts))
    if target.mode == "k":
        return disjunction(*(conjunction(*(_visit(p, step, rest, agent, guard) for p in combo))
                             for combo in combinations(parts, target.k)))
    return conjunction(*(_visit(p, step, rest, agent, guard) for p in parts))


def _not_entering(target: Target, agent: str | None) -> Formula:
    return conjunction(*(NotEnter(name, agent) for name in target.regions))


def _chain(chain: Chain, scene: Scene) -> list[Formula]:
    """The chain's formula, split per region of a team task's first visit; an :class:`AssemblyError`
    for a stay to the end that another visit follows ('hold in the kitchen. Bedroom next.')."""
    endless = next((step for step in chain.steps[:-1] if step.dwell == float("inf")), None)
    if endless is not None:
        raise AssemblyError(f"'{' '.join(chain.words)}': it stays in {endless.target.words} to the end and must "
                            "then go on; say how long to stay ('stay there for 5 s')")
    crew = chain.crew
    if crew is not None and crew.kind == "every" and chain.steps[0].target.paired:
        target = chain.steps[0].target
        own = [(robot.name, _above(target, robot.name, scene) if target.pairing == "above" else
                _numbered(target, robot.number, scene)) for robot in scene.robots]
        return [_chain(_for_robot(chain, robot, region), scene)[0] for robot, region in own if region is not None]
    if crew is not None and crew.kind == "some" and chain.steps[0].target.paired and len(chain.steps[0].target.regions) > 1:
        raise AssemblyError(f"'{' '.join(chain.words)}': say 'each robot' for each robot's own numbered place")
    agent = crew.name if crew is not None and crew.kind == "named" else None

    def build(first: Target) -> Formula:
        rest: Formula | None = None
        steps = [Step(first, chain.steps[0].window, chain.steps[0].dwell), *chain.steps[1:]]
        for k in range(len(steps) - 1, -1, -1):
            guard = _not_entering(chain.guard, agent) if k == 0 and chain.guard is not None else None
            rest = _visit(steps[k].target, steps[k], rest, agent, guard)
        assert rest is not None
        return rest

    first = chain.steps[0].target
    if crew is None or crew.kind == "named":
        return [build(first)]
    wrap = Any if crew.kind == "some" else All
    if crew.kind == "some" and first.mode == "all" and len(first.parts) > 1 and chain.guard is None:
        return [wrap(build(part if isinstance(part, Target) else Target.of([part], "all", part)))
                for part in first.parts]
    return [wrap(build(first))]


def _numbered(target: Target, number: int, scene: Scene) -> str | None:
    numbers = {p.name: p.number for p in scene.places}
    return next((name for name in target.regions if numbers[name] == number), None)


def _above(target: Target, robot: str, scene: Scene) -> str:
    """The region of ``target`` straight above ``robot``'s start: its extent along x holds the start,
    and it lies above it; an :class:`AssemblyError` unless exactly one does."""
    start = scene.scenario.agent(robot).start
    places = [p for p in scene.places_named(target.regions)
              if p.region.shape.lower[0] <= start[0] <= p.region.shape.upper[0] and p.region.shape.lower[1] > start[1]]
    if len(places) != 1:
        lies = "no region" if not places else " and ".join(p.name for p in places)
        raise AssemblyError(f"'{target.words}': {lies} of {', '.join(target.regions)} lies straight above where {robot} "
                            "starts; say which place each robot goes to")
    return places[0].name


def _for_robot(chain: Chain, robot: str, region: str) -> Chain:
    """'Each robot to the goal with its own number': robot n's copy of the chain, to goal n."""
    first = Step(Target.of([region], "all", region), chain.steps[0].window, chain.steps[0].dwell)
    return Chain([first, *chain.steps[1:]], Crew("named", robot), chain.guard, chain.words)


def _team(formula: Formula, crew: Crew | None) -> Formula:
    if crew is None or crew.kind == "named":
        return formula
    return Any(formula) if crew.kind == "some" else All(formula)


def _avoid(avoid: Avoid, scene: Scene) -> Formula | None:
    obstacles = {r.name for r in scene.scenario.obstacles}
    agent = avoid.crew.name if avoid.crew is not None and avoid.crew.kind == "named" else None
    kept = [name for name in avoid.target.regions if name not in obstacles]
    if not kept:
        return None
    return _team(conjunction(*(Always(avoid.window, NotEnter(name, agent)) for name in kept)), avoid.crew)


def _recur(recur: Recur) -> Formula:
    agent = recur.crew.name if recur.crew is not None and recur.crew.kind == "named" else None
    places = disjunction(*(Enter(name, agent) for name in recur.target.regions))
    return _team(Always(UNBOUNDED, Eventually(Interval(0.0, recur.period), places)), recur.crew)


def compose(items: list[Item], scene: Scene) -> tuple[list[Formula], Provenance]:
    """The conjuncts of the task's formula and, for each part, the words it came from."""
    conjuncts: list[Formula] = []
    provenance: list[tuple[str, str]] = []
    for item in items:
        if isinstance(item, Chain):
            if not item.steps:
                continue
            parts = _chain(item, scene)
            words = "; ".join(dict.fromkeys(item.words))
        elif isinstance(item, Avoid):
            formula = _avoid(item, scene)
            words = item.words
            if formula is None:
                provenance.append((words, "true (obstacles are always avoided)"))
                continue
            parts = [formula]
        else:
            parts, words = [_recur(item)], item.words
        parts = [part for part in parts if part not in conjuncts]  # said twice, asked once
        conjuncts.extend(parts)
        provenance.extend((words, to_text(part)) for part in parts)
    return conjuncts, tuple(provenance)
