"""The mixed-integer encoding of STL over piecewise-linear timed waypoints.

Every prepared formula (:mod:`autotamp.planner.prepare`) is encoded at a :class:`Site` with the
invariant "site active => the formula holds at every time of the site", so anything the model
accepts satisfies the exact monitor (sound), and binaries appear only where there is a choice:

- ``enter(R)``: every waypoint of the site lies in ``R`` shrunk by the robot's box (a convex
  set, so the straight moves between them do too): rows, no binaries;
- outside a convex polytope (``not_enter``, ``!enter``, obstacles): both ends of a segment lie
  beyond one common facet, which is exact for the segment (no corner cutting); one binary per
  facet but one, facets the variable bounds rule out pruned, none when only one is left;
- ``&``: the operands at the same site; ``|``: n - 1 binaries choose the operand;
- ``F[a,b] p``: the solver picks where p holds (a waypoint, the tail, or a segment when the site
  is longer than an instant) with n - 1 binaries, within the window by two time rows;
- ``G[a,b] p``: the segments meeting the window form a run whose first and last segments are
  found by monotone 0/1 sequences (prefix sums of the site's selection where the structure
  fixes them, so ``G[0,b]`` costs binaries only at the far end);
- ``p U[a,b] q``: q at a visit as for ``F``, p over a run from the site's start to that visit.

Big-M values come per row from the variables' bounds; rows the bounds decide are dropped.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from autotamp.planner.allocate import Allocation, TeamTask
from autotamp.planner.cell_rows import CellPicks, keep_out
from autotamp.planner.collisions import separation
from autotamp.planner.model import Expr, ModelBuilder, total
from autotamp.planner.paths import PathVars, dot
from autotamp.planner.prepare import agents_of, is_state_formula, is_team_task
from autotamp.planner.sites import Option, Site, fixed_site, root_site
from autotamp.stl.ast import (
    Always,
    And,
    Constant,
    Enter,
    Eventually,
    Formula,
    Interval,
    Not,
    NotEnter,
    Or,
    Until,
)
from autotamp.world.geometry import Polytope
from autotamp.world.model import TOUCH_TOL, Scenario

__all__ = ["Encoder", "Cover"]


@dataclass(frozen=True)
class Cover:
    """A run of segments of one path, from the first with ``u = 1`` to the last with ``v = 1``.

    ``u_j``/``v_j`` equal ``active`` for segments at or after the first (at or before the last)
    covered one, else 0; a segment is covered when both hold.
    """

    path: PathVars
    active: Expr
    u: tuple[Expr, ...]
    v: tuple[Expr, ...]

    def segment(self, j: int) -> Expr:
        """1 when segment ``j`` (``N``: the tail) is covered."""
        return self.u[j] + self.v[j] - self.active

    def waypoint(self, k: int) -> Expr:
        """1 when waypoint ``k`` belongs to a covered segment."""
        return self.u[k] + self.v[max(k - 1, 0)] - self.active


@dataclass(frozen=True)
class _Shape:
    """A convex set the robot's centre must be inside (``inside``) or outside of."""

    polytope: Polytope
    inside: bool
    label: str


class Encoder:
    """Builds the rows and binaries of a plan for one scenario, spec and segment count."""

    def __init__(
        self,
        builder: ModelBuilder,
        scenario: Scenario,
        paths: Mapping[str, PathVars],
        spec_margin: Expr,
        safety_margin: float,
        order_cuts: bool = True,
    ) -> None:
        self.builder = builder
        self.scenario = scenario
        self.paths = dict(paths)
        self.spec_margin = spec_margin
        self.safety_margin = safety_margin
        self.order_cuts = order_cuts
        self.allocations: list[Allocation] = []
        """Top-level disjunctions that choose an agent (team tasks), in encoding order."""
        self.cells: dict[str, CellPicks] = {}
        """Agents whose obstacles are cells (:mod:`autotamp.planner.cell_rows`): ``not_enter`` of a
        labelled region on covered segments is then a choice of cell, not of facet."""

    # -- entry points ---------------------------------------------------------------------------
    def require(self, formula: Formula) -> None:
        """The (prepared) formula holds at time 0."""
        self.encode(formula, root_site())

    def avoid_obstacle(self, agent: str, obstacle: str) -> None:
        """``agent`` keeps its box, grown by the bloat, clear of ``obstacle`` on every segment, always.

        Both ends of a segment lie beyond one common facet: planned ends by the safety margin,
        given ends (the start, a hard goal) at least on it, the rule of :meth:`Scenario.touched`.
        """
        path = self.paths[agent]
        shape = self.scenario.inflated(obstacle, agent)
        for k in range(path.segments):
            branches = self._beyond_facets(shape, path, path.segment_ends(k))
            self._disjunction(Expr(const=1.0), branches, why=f"obstacle {obstacle}")

    def _beyond_facets(self, shape: Polytope, path: PathVars, ends: tuple[int, ...]) -> list[list[tuple[Expr, float]]]:
        """Per facet that every given end is on or beyond: the rows that put the planned ends past it."""
        allowed = np.ones(len(shape.offsets), dtype=bool)
        planned = []
        for k in ends:
            given = path.given(k)
            if given is None:
                planned.append(path.p[k])
            else:
                allowed &= shape.beyond(given, TOUCH_TOL)
        return [
            [(self.safety_margin - dot(normal, point), -float(offset)) for point in planned]
            for normal, offset, ok in zip(shape.A, shape.b, allowed)
            if ok
        ]

    def separate(self, first: str, i: int, second: str, j: int) -> None:
        """Segment ``i`` of ``first`` and segment ``j`` of ``second`` never bring the agents too close.

        Either one segment ends before the other starts, or both ends of one lie beyond both ends
        of the other, along one axis, by the separation (each box grown by the bloat).
        """
        a, b = self.paths[first], self.paths[second]
        gap = separation(a.agent, b.agent, self.scenario.bloat) + self.safety_margin
        branches: list[list[tuple[Expr, float]]] = []  # each branch: rows "expr <= rhs"
        if i < a.segments:
            branches.append([(a.t[i + 1] - b.t[j], 0.0)])
        if j < b.segments:
            branches.append([(b.t[j + 1] - a.t[i], 0.0)])
        for axis in range(a.agent.dim):
            for sign in (1.0, -1.0):
                branches.append([
                    ((b.p[kb][axis] - a.p[ka][axis]) * sign, -float(gap[axis]))
                    for ka in a.segment_ends(i)
                    for kb in b.segment_ends(j)
                ])
        self._disjunction(Expr(const=1.0), branches, why=f"clearance of {first} and {second}")

    # -- formulas -------------------------------------------------------------------------------
    def encode(self, node: Formula, site: Site) -> None:
        """Site active => ``node`` holds throughout the site."""
        b = self.builder
        match node:
            case Constant(value=value):
                if not value:
                    b.forbid(site.active, why="false")
            case Enter() | NotEnter() | Not(child=Enter() | NotEnter()):
                self._atom(node, site)
            case And(args=args):
                for arg in args:
                    self.encode(arg, site)
            case Or(args=args):
                branches = b.choice(site.active, len(args), why=f"choice in {node}")
                if site.is_root and is_team_task(node):
                    task = TeamTask.of(node)
                    self.allocations.append(Allocation(task.operands, task.agents, tuple(branches)))
                for branch, arg in zip(branches, args):
                    self.encode(arg, site.restricted(b, branch))
            case Eventually(interval=interval, child=child):
                self.encode(child, self._visit(site, interval, self._home(child, site), child))
            case Always(interval=interval, child=child):
                _, end = site.times(b)
                path = self.paths[self._home(child, site)]
                self._over(self._cover(site, path, interval.lo, [end + interval.hi], interval.hi > 0), child)
            case Until(left=left, interval=interval, right=right):
                self._until(site, interval, left, right)
            case _:
                raise TypeError(f"cannot encode {node!r}: prepare the formula first")

    def _home(self, node: Formula, site: Site) -> str:
        """Whose waypoints a sub-formula's site should use: the site's agent when it is involved."""
        agents = agents_of(node)
        if site.agent is not None and (site.agent in agents or not agents):
            return site.agent
        return agents[0] if agents else next(iter(self.paths))

    def _until(self, site: Site, interval: Interval, left: Formula, right: Formula) -> None:
        """``right`` at a visit in the window, ``left`` from the site's start up to that visit."""
        b = self.builder
        target = self._visit(site, interval, self._home(right, site), right)
        self.encode(right, target)
        _, end = site.times(b)
        path = self.paths[self._home(left, site)]
        ends = [end + interval.lo]
        floors: list[Callable[[int], Expr]] = []
        if target.agent == path.name:
            # Segments that end by the visit's first waypoint: covered, and the visit's start
            # time needs no row of its own (times do not decrease along the path).
            floors.append(lambda j: total(s for o, s in zip(target.options, target.select) if j < o.first))
        else:
            ends.append(target.times(b)[0])
        self._over(self._cover(site, path, 0.0, ends, interval.lo > 0, floors), left)

    # -- visits ---------------------------------------------------------------------------------
    def _visit(self, site: Site, interval: Interval, agent: str, child: Formula) -> Site:
        """A site on ``agent``'s path where ``child`` must hold, for every t of ``site`` within ``[t+a, t+b]``."""
        b = self.builder
        path = self.paths[agent]
        n = path.segments
        lo, hi = interval.lo, interval.hi
        start, end = site.times(b)
        tail = site.tail
        on_tail = tail.is_constant and tail.const > 0.5
        candidates = [Option("tail", n)]
        if not on_tail:
            candidates += [Option("point", k) for k in range(n)]
            if site.has_segments:
                candidates += [Option("segment", k) for k in range(n)]
        if site.agent == agent and len(site.options) == 1:
            # The visit ends no earlier than the site does (t is non-decreasing).
            floor = site.options[0].order
            candidates = [o for o in candidates if o.order >= floor]
        kept = []
        for option in candidates:
            if b.decided(path.t[option.first] - start, hi) is False:
                continue
            if option.kind != "tail" and b.decided(end - path.t[option.last], -lo) is False:
                continue
            kept.append(option)
        kept.sort(key=lambda o: (o.first, o.order))
        select = b.choice(site.active, len(kept), why=f"visit window {interval}")
        for option, s in zip(kept, select):
            b.implies(s, path.t[option.first] - start, hi, why="visit window")
            if option.kind != "tail":
                b.implies(s, end - path.t[option.last], -lo, why="visit window")
                if not tail.is_constant:
                    b.at_most(s + tail, 1.0, why="visit after a tail")
        visit = Site(path, site.active, tuple(kept), tuple(select))
        if self.order_cuts and site.agent == agent and len(site.options) > 1:
            self._order_cut(site, visit)
        self._travel_bound(site, visit, child)
        return visit

    def _travel_bound(self, site: Site, visit: Site, child: Formula) -> None:
        """A valid inequality: the agent cannot finish before it could reach the visit, and the goal after it.

        The visit lies in every region ``child`` requires at its start; the straight-line
        distance in the speed norm from the start (or from the site's own region, for a chain of
        visits on one path) bounds the visit's time from below.  Not needed for correctness; it
        makes the LP relaxation see travel times.
        """
        path = visit.path
        shapes = self._entry_shapes(child, path.name)
        if not shapes:
            return
        agent = path.agent
        norm = self.scenario.settings.speed_norm
        chained = site.agent == path.name and site.anchor is not None and not visit.has_segments
        origin, lead = (site.anchor, site.lead) if chained else (_point_box(agent.start), 0.0)
        reach = max(lead + box_distance(origin, shape, norm) / agent.vmax for shape in shapes)
        to_goal = 0.0 if agent.goal is None else max(box_distance(shape, _point_box(agent.goal), norm) for shape in shapes)
        visit.anchor, visit.lead = shapes[0], reach
        bound = reach + to_goal / agent.vmax
        if bound > 1e-9:
            self.builder.at_least(path.finish - visit.active * bound, 0.0, why="travel time bound")

    def _entry_shapes(self, node: Formula, agent: str) -> list[Polytope]:
        """Regions that must contain the agent at the first instant where ``node`` is required."""
        match node:
            case And(args=args):
                return [shape for arg in args for shape in self._entry_shapes(arg, agent)]
            case Always(interval=interval, child=child) if interval.lo == 0.0:
                return self._entry_shapes(child, agent)
            case Until(left=left):
                return self._entry_shapes(left, agent)
        shape = self._shape(node, agent)
        return [shape.polytope] if shape is not None and shape.inside and not shape.polytope.is_empty else []

    def _order_cut(self, site: Site, visit: Site) -> None:
        """The visit's option ends no earlier along the path than the site's (prefix sums)."""
        thresholds = sorted({o.order for o in visit.options} | {o.order for o in site.options})
        for limit in thresholds[1:]:
            early_visit = total(s for o, s in zip(visit.options, visit.select) if o.order < limit)
            early_site = total(s for o, s in zip(site.options, site.select) if o.order < limit)
            if early_visit.terms:
                self.builder.at_most(early_visit - early_site, 0.0, why="visit order")

    # -- covers ---------------------------------------------------------------------------------
    def _cover(
        self,
        site: Site,
        path: PathVars,
        lo: float,
        ends: list[Expr],
        reaches_past_end: bool,
        floors: Iterable[Callable[[int], Expr]] = (),
    ) -> Cover:
        """The segments of ``path`` that meet the window ``[start + lo, max(ends)]`` of the site.

        ``ends`` hold where the site is not on its tail (a window from a tail never ends).
        ``reaches_past_end``: the window ends strictly after the site does.  ``floors`` give 0/1
        expressions per segment that are known to be at most ``v`` (segments surely in the window).
        """
        b = self.builder
        n = path.segments
        active = site.active
        start, _ = site.times(b)
        tail = site.tail
        own = site.is_root or site.agent == path.name
        # u_j: segment j ends after the window opens.
        u: list[Expr] = []
        for j in range(n + 1):
            prefix = site.prefix(j) if own else active
            if j == n or (own and lo == 0.0):
                u.append(prefix if j < n else active)
                continue
            decided = b.decided(path.t[j + 1] - start, lo)  # segment j ends before the window opens
            if decided is False:
                u.append(prefix)
            elif decided is True and not own:
                u.append(Expr())
            else:
                var = b.binary()
                b.at_most(var - prefix, 0.0, why="cover start")
                b.implies(active - var, path.t[j + 1] - start, lo, why="cover start")
                u.append(var)
        for j in range(n):
            if _differs(u[j], u[j + 1]):
                b.at_most(u[j] - u[j + 1], 0.0, why="cover start order")
        # v_j: segment j starts before the window closes.
        lower = [*floors, *([lambda j: site.suffix(j, reaches_past_end)] if own and not site.is_root else [])]
        on_tail = tail.is_constant and tail.const > 0.5
        v: list[Expr] = []
        for j in range(n + 1):
            bounds = [f for f in (floor(j) for floor in lower) if f.terms or f.const]
            decisions = [b.decided(end - path.t[j], 0.0) for end in ends]  # segment j starts after it
            if on_tail or any(d is False for d in decisions):
                v.append(active)
                continue
            if all(d is True for d in decisions) and tail.is_constant and len(bounds) <= 1:
                v.append(bounds[0] if bounds else Expr())
                continue
            var = b.binary()
            b.at_most(var - active, 0.0, why="cover end")
            for f in bounds:
                b.at_least(var - f, 0.0, why="cover end")
            if not tail.is_constant:
                b.at_least(var - tail, 0.0, why="cover end on a tail")
            for end, d in zip(ends, decisions):
                if d is None:
                    b.implies(active - var, end - path.t[j], 0.0, why="cover end")
            v.append(var)
        for j in range(n):
            if _differs(v[j], v[j + 1]):
                b.at_least(v[j] - v[j + 1], 0.0, why="cover end order")
        cover = Cover(path, active, tuple(u), tuple(v))
        # When u is the site's prefix (and, off the root, v at least its suffix) the run has no
        # gaps, and it is non-empty when the window reaches past the site's end or every option
        # is a segment: the site's own segments are then covered.
        structured = own and lo == 0.0
        if not structured:
            for j in range(n + 1):
                b.at_least(u[j] + v[j] - active, 0.0, why="cover without gaps")
        all_segments = bool(site.options) and all(o.kind != "point" for o in site.options)
        if not (structured and (reaches_past_end or all_segments)):
            b.at_least(total(cover.segment(j) for j in range(n + 1)) - active, 0.0, why="cover not empty")
        return cover

    def _over(self, cover: Cover, node: Formula) -> None:
        """``node`` holds on every covered segment."""
        match node:
            case And(args=args):
                for arg in args:
                    self._over(cover, arg)
                return
        shape = self._shape(node, cover.path.name)
        n = cover.path.segments
        picks = self.cells.get(cover.path.name)
        if picks is not None and isinstance(node, NotEnter) and node.agent == cover.path.name and node.region in picks.labelled:
            keep_out(self.builder, picks, [cover.segment(j) for j in range(n + 1)], node.region)
            return
        if shape is not None and shape.inside:
            for k in range(n + 1):
                self._inside_rows(cover.waypoint(k), cover.path.p[k], shape, self.spec_margin)
            return
        state = is_state_formula(node) and agents_of(node) == (cover.path.name,)
        for j in range(n + 1):
            active = cover.segment(j)
            if self.builder.bounds(active)[1] <= 0.5:
                continue
            if j == n and state and n > 0 and self.builder.bounds(cover.segment(n - 1))[0] >= 0.5:
                continue  # the tail is p_N, already an end of the covered last segment
            option = Option("tail", n) if j == n else Option("segment", j)
            self.encode(node, fixed_site(cover.path, option, active))

    # -- atoms ----------------------------------------------------------------------------------
    def _shape(self, node: Formula, agent: str) -> _Shape | None:
        """The convex set of an atom (or negated atom) about ``agent``; None for anything else."""
        match node:
            case Enter(region=name, agent=who) if who == agent:
                return _Shape(self._shrunk(name, who), True, str(node))
            case Not(child=Enter(region=name, agent=who)) if who == agent:
                return _Shape(self._shrunk(name, who), False, str(node))
            case NotEnter(region=name, agent=who) if who == agent:
                return _Shape(self._grown(name, who), False, str(node))
            case Not(child=NotEnter(region=name, agent=who)) if who == agent:
                return _Shape(self._grown(name, who), True, str(node))
        return None

    def _shrunk(self, region: str, agent: str) -> Polytope:
        return self.scenario.inside(region, agent)

    def _grown(self, region: str, agent: str) -> Polytope:
        return self.scenario.region(region).shape.grown(self.scenario.extent(agent), self.scenario.bloat)

    def _atom(self, node: Formula, site: Site) -> None:
        agent = next(node.atoms()).agent
        shape = self._shape(node, agent)
        assert shape is not None
        if site.is_root:
            self._at_start(site, shape, self.paths[agent])
        elif site.agent != agent:
            # Another agent's site: the atom over that site's interval, on this agent's segments.
            path = self.paths[agent]
            _, end = site.times(self.builder)
            self._over(self._cover(site, path, 0.0, [end], False), node)
        elif shape.inside:
            for k in site.touched():
                self._inside_rows(site.need(k), site.path.p[k], shape, self.spec_margin)
        else:
            self._outside(site, shape, self.spec_margin)

    def _at_start(self, site: Site, shape: _Shape, path: PathVars) -> None:
        """An atom at time 0 is decided by the start position."""
        p0 = np.array([e.const for e in path.p[0]])
        margin = self.builder.bounds(self.spec_margin)[0]
        if shape.polytope.is_empty:
            holds = not shape.inside
        else:
            slack = shape.polytope.b - shape.polytope.A @ p0
            holds = bool(np.min(slack) >= margin) if shape.inside else bool(np.max(-slack) >= margin)
        if not holds:
            self.builder.forbid(site.active, why=f"{shape.label} at the start")

    def _inside_rows(self, active: Expr, point: tuple[Expr, ...], shape: _Shape, margin: Expr | float) -> None:
        if shape.polytope.is_empty:
            self.builder.forbid(active, why=f"{shape.label}: the robot does not fit")
            return
        for normal, offset in zip(shape.polytope.A, shape.polytope.b):
            self.builder.implies(active, dot(normal, point) + margin, float(offset), why=shape.label)

    def _outside(self, site: Site, shape: _Shape, margin: Expr | float) -> None:
        """Every waypoint of the selected option beyond one common facet (chosen for the site)."""
        if shape.polytope.is_empty:
            return
        path = site.path
        assert path is not None
        waypoints = site.touched()
        branches = []
        for normal, offset in zip(shape.polytope.A, shape.polytope.b):
            # beyond the facet: offset + margin - normal . p <= 0
            branches.append([(margin - dot(normal, path.p[k]), -float(offset), site.need(k)) for k in waypoints])
        self._guarded_disjunction(site.active, branches, why=shape.label)

    # -- disjunctions ---------------------------------------------------------------------------
    def _disjunction(self, active: Expr, branches: list[list[tuple[Expr, float]]], why: str) -> None:
        """``active`` => some branch has all its rows ``expr <= rhs``."""
        one = Expr(const=1.0)
        self._guarded_disjunction(active, [[(e, r, one) for e, r in rows] for rows in branches], why)

    def _guarded_disjunction(self, active: Expr, branches: list[list[tuple[Expr, float, Expr]]], why: str) -> None:
        """``active`` => some branch has every row ``expr <= rhs`` whose guard is 1.

        Branches the bounds rule out are dropped; a branch the bounds make true makes the whole
        disjunction true.  The rest share ``n - 1`` binaries.
        """
        b = self.builder
        possible = []
        for rows in branches:
            verdicts = [b.decided(e, r) for e, r, _ in rows]
            if all(v is True for v in verdicts):
                return
            if any(v is False and _is_one(g) for v, (_, _, g) in zip(verdicts, rows)):
                continue
            possible.append(rows)
        for pick, rows in zip(b.choice(active, len(possible), why=why), possible):
            for e, r, guard in rows:
                b.implies(pick if _is_one(guard) else pick + guard - 1.0, e, r, why=why)


def _point_box(point: tuple[float, ...]) -> Polytope:
    """A tiny box around a point (for distances)."""
    p = np.asarray(point, dtype=float)
    return Polytope.box(p - 1e-9, p + 1e-9)


def box_distance(first: Polytope, second: Polytope, norm: str) -> float:
    """A lower bound on the distance between two regions: that of their bounding boxes."""
    gap = np.maximum(0.0, np.maximum(second.lower - first.upper, first.lower - second.upper))
    return float({"l1": np.sum(gap), "linf": np.max(gap), "l2": np.linalg.norm(gap)}[norm])


def _is_one(expr: Expr) -> bool:
    return expr.is_constant and expr.const > 0.5


def _differs(a: Expr, b: Expr) -> bool:
    """Whether two expressions may take different values (not the same expression)."""
    return a.terms != b.terms or a.const != b.const
