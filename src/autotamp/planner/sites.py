"""Sites: where in time the encoder requires a sub-formula to hold.

A formula is encoded *at a site*: "if the site is active, the formula holds at every time of
the site's interval".  The root site is the instant ``t = 0``.  Every other site belongs to one
agent's waypoints and is one of its :class:`Option` s (a waypoint, a segment, or the tail),
chosen by 0/1 selection expressions that sum to the site's activation:

- a visit (``F``, the right side of ``U``) creates a site whose option the solver picks;
- a cover (``G``, the left side of ``U``) is a contiguous run of segments, each its own site
  with one option.

Selections are one-hot, so prefix and suffix sums over them order sites along a path without
extra binaries (:meth:`Site.prefix`, :meth:`Site.suffix`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from autotamp.planner.model import Expr, ModelBuilder, total
from autotamp.planner.paths import PathVars
from autotamp.world.geometry import Polytope

__all__ = ["Option", "Site", "root_site", "fixed_site"]

OptionKind = Literal["point", "segment", "tail"]


@dataclass(frozen=True)
class Option:
    """A waypoint (``point k``), a segment (``segment k``: ``[t_k, t_k+1]``) or the tail."""

    kind: OptionKind
    index: int

    @property
    def first(self) -> int:
        """First waypoint of the option."""
        return self.index

    @property
    def last(self) -> int:
        """Last waypoint of the option (its end time is ``t_last``; the tail's is infinite)."""
        return self.index + 1 if self.kind == "segment" else self.index

    @property
    def waypoints(self) -> tuple[int, ...]:
        return (self.index, self.index + 1) if self.kind == "segment" else (self.index,)

    @property
    def order(self) -> float:
        """Position of the option's end along the path (the tail's end comes after every other)."""
        return float("inf") if self.kind == "tail" else float(self.last)


@dataclass(eq=False)
class Site:
    """Options of one agent's path (none for the root instant), selected one-hot under ``active``."""

    path: PathVars | None
    active: Expr
    options: tuple[Option, ...]
    select: tuple[Expr, ...]
    anchor: Polytope | None = None
    """Where the agent is at the site's start, when known (for travel-time bounds)."""
    lead: float = 0.0
    """A lower bound on the site's start time."""
    _times: tuple[Expr, Expr] | None = field(default=None, repr=False)
    _times_of: Site | None = field(default=None, repr=False)

    @property
    def agent(self) -> str | None:
        return None if self.path is None else self.path.name

    @property
    def is_root(self) -> bool:
        return self.path is None

    @property
    def has_segments(self) -> bool:
        """Whether the site may be a segment (an interval that ends at a later waypoint)."""
        return any(o.kind == "segment" for o in self.options)

    @property
    def tail(self) -> Expr:
        """1 when the selected option is the tail (so the site never ends)."""
        return total(s for o, s in zip(self.options, self.select) if o.kind == "tail")

    def need(self, waypoint: int) -> Expr:
        """1 when the selected option contains ``waypoint``."""
        return total(s for o, s in zip(self.options, self.select) if waypoint in o.waypoints)

    def touched(self) -> list[int]:
        """Waypoints that some option contains, in order."""
        return sorted({k for o in self.options for k in o.waypoints})

    def prefix(self, segment: int) -> Expr:
        """1 when the selected option starts at or before ``segment``'s start waypoint.

        Segments before the selected option end before the site starts.
        """
        if self.is_root:
            return self.active
        return total(s for o, s in zip(self.options, self.select) if o.first <= segment)

    def suffix(self, segment: int, reaches_past_end: bool) -> Expr:
        """1 when ``segment`` starts before a window that ends at the site's end (plus more).

        With ``reaches_past_end`` the window ends strictly after the site does, so the segment
        starting at the site's last waypoint counts too.
        """
        if self.is_root:
            return Expr()
        terms = []
        for o, s in zip(self.options, self.select):
            last = self.path.segments if o.kind == "tail" else (o.last if reaches_past_end else o.last - 1)
            if segment <= last:
                terms.append(s)
        return total(terms)

    def times(self, builder: ModelBuilder) -> tuple[Expr, Expr]:
        """Start and end time of the selected option (end meaningless on the tail).

        Direct expressions for a single option; otherwise two continuous variables linked to the
        selected option's waypoint times with big-M rows (created once, on first use).
        """
        if self._times_of is not None:
            return self._times_of.times(builder)
        if self._times is None:
            self._times = self._make_times(builder)
        return self._times

    def _make_times(self, builder: ModelBuilder) -> tuple[Expr, Expr]:
        if self.path is None:
            return Expr(), Expr()
        t = self.path.t
        if len(self.options) == 1:
            option = self.options[0]
            return t[option.first], t[option.last]
        start = builder.continuous(0.0, self.path.horizon)
        only_points = all(o.kind != "segment" for o in self.options)
        end = start if only_points else builder.continuous(0.0, self.path.horizon)
        for option, s in zip(self.options, self.select):
            _link(builder, s, start, t[option.first])
            if not only_points and option.kind != "tail":
                _link(builder, s, end, t[option.last])
        return start, end

    def restricted(self, builder: ModelBuilder, branch: Expr) -> Site:
        """This site, active only where ``branch`` (a 0/1 expression at most ``active``) is 1.

        With several options the selections become products ``select * branch``, written exactly
        as three rows on a continuous variable each.
        """
        if len(self.options) <= 1:
            return Site(
                self.path, branch, self.options, (branch,) if self.options else (), self.anchor, self.lead, _times_of=self
            )
        products = []
        for s in self.select:
            z = builder.continuous(0.0, 1.0)
            builder.at_most(z - s, 0.0, why="branch of a visit")
            builder.at_most(z - branch, 0.0, why="branch of a visit")
            builder.at_least(z - s - branch, -1.0, why="branch of a visit")
            products.append(z)
        return Site(self.path, branch, self.options, tuple(products), self.anchor, self.lead, _times_of=self)


def _link(builder: ModelBuilder, active: Expr, var: Expr, value: Expr) -> None:
    """``active = 1`` forces ``var == value``."""
    builder.implies(active, var - value, 0.0, why="time of a visit")
    builder.implies(active, value - var, 0.0, why="time of a visit")


def root_site() -> Site:
    """The instant ``t = 0``, always active."""
    return Site(None, Expr(const=1.0), (), ())


def fixed_site(path: PathVars, option: Option, active: Expr) -> Site:
    """One option of ``path``, required when ``active`` is 1."""
    return Site(path, active, (option,), (active,))
