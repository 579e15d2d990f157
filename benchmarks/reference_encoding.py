"""A re-encoding of the reference planner's MILP (Sun et al., RA-L 2022), for the benchmark only.

Written from the paper's description, on this project's model layer and waypoint variables, so
both encodings meet the same solver on the same machine.  What makes it the reference:

- one binary ``z[phi, j]`` per sub-formula and segment ("phi holds on segment j"), for
  conjunctions as well as disjunctions;
- one constant big-M of 1000 for every implication;
- ``F``/``G``/``U`` by interval tests between every pair of segments, each test a binary;
- all inter-agent clearance disjunctions up front, for every pair of segments, with separation
  in the L1 norm (``|dx| + |dy| >= d``, one binary per sign pattern) or by time order;
- segments only: the robot's rest after its last waypoint is not modelled.

It is not used by the planner; plans it returns are still checked by the verifier.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

import numpy as np

from autotamp.planner.backends import SolverOptions, backend
from autotamp.planner.build import SPEED_FACTOR, time_cap
from autotamp.planner.model import Expr, ModelBuilder, total
from autotamp.planner.paths import PathVars, build_path, dot, extract_trajectory
from autotamp.planner.prepare import conjuncts, prepare
from autotamp.stl.ast import Always, And, Constant, Enter, Eventually, Formula, Not, NotEnter, Or, Until
from autotamp.stl.parser import parse
from autotamp.trajectory import Plan
from autotamp.verify import verify_plan
from autotamp.world.geometry import Polytope
from autotamp.world.model import Scenario

__all__ = ["ReferenceResult", "solve_reference"]

BIG_M = 1000.0
STRICT = 1e-3
"""How far outside a window a segment must end (or start) to count as outside it."""


@dataclass(frozen=True)
class ReferenceResult:
    status: str
    build_s: float
    solve_s: float
    binaries: int
    rows: int
    verified: bool
    objective: float | None


class _Reference:
    def __init__(self, scenario: Scenario, segments: int, margin: float) -> None:
        self.scenario = scenario
        self.b = ModelBuilder()
        self.margin = margin
        cap = time_cap(scenario)
        self.paths: dict[str, PathVars] = {
            a.name: build_path(self.b, scenario, a, segments, cap, SPEED_FACTOR, margin) for a in scenario.agents
        }
        self.cache: dict[tuple[Formula, str, int], Expr] = {}
        self.n = segments

    # -- rows with the constant big-M -------------------------------------------------------------
    def implies(self, z: Expr, expr: Expr, rhs: float) -> None:
        """z = 1 => expr <= rhs, written with M = 1000."""
        self.b.at_most(expr + z * BIG_M, rhs + BIG_M)

    def inside(self, z: Expr, point: tuple[Expr, ...], shape: Polytope) -> None:
        for normal, offset in zip(shape.A, shape.b):
            self.implies(z, dot(normal, point), float(offset) - self.margin)

    def outside(self, z: Expr, points: list[tuple[Expr, ...]], shape: Polytope) -> None:
        picks = []
        for normal, offset in zip(shape.A, shape.b):
            w = self.b.binary()
            picks.append(w)
            for point in points:
                self.implies(w, -dot(normal, point), -float(offset) - self.margin)
        self.b.at_least(total(picks) - z, 0.0)

    # -- formulas ---------------------------------------------------------------------------------
    def z(self, node: Formula, agent: str, j: int) -> Expr:
        key = (node, agent, j)
        if key not in self.cache:
            self.cache[key] = self._encode(node, agent, j)
        return self.cache[key]

    def _agent(self, node: Formula, agent: str) -> str:
        atoms = list(node.atoms())
        return atoms[0].agent if atoms else agent

    def _encode(self, node: Formula, agent: str, j: int) -> Expr:
        b = self.b
        z = b.binary()
        match node:
            case Constant(value=value):
                b.at_most(z, 1.0 if value else 0.0)
            case Enter(region=r, agent=a) | Not(child=NotEnter(region=r, agent=a)):
                path = self.paths[a]
                extent = self.scenario.extent(a)
                region = self.scenario.region(r).shape
                shape = region.shrunk(extent) if isinstance(node, Enter) else region.grown(extent, self.scenario.bloat)
                for k in (j, j + 1):
                    self.inside(z, path.p[k], shape)
            case NotEnter(region=r, agent=a) | Not(child=Enter(region=r, agent=a)):
                path = self.paths[a]
                extent = self.scenario.extent(a)
                region = self.scenario.region(r).shape
                shape = region.grown(extent, self.scenario.bloat) if isinstance(node, NotEnter) else region.shrunk(extent)
                self.outside(z, [path.p[j], path.p[j + 1]], shape)
            case And(args=args):
                for arg in args:
                    b.at_most(z - self.z(arg, self._agent(arg, agent), j), 0.0)
            case Or(args=args):
                b.at_most(z - total(self.z(arg, self._agent(arg, agent), j) for arg in args), 0.0)
            case Eventually(interval=interval, child=child):
                self._eventually(z, agent, j, interval.lo, interval.hi, child)
            case Always(interval=interval, child=child):
                self._always(z, agent, j, interval.lo, interval.hi, child)
            case Until(left=left, interval=interval, right=right):
                self._until(z, agent, j, interval.lo, interval.hi, left, right)
            case _:
                raise TypeError(f"reference encoding cannot encode {node!r}")
        return z

    def _eventually(self, z: Expr, agent: str, j: int, lo: float, hi: float, child: Formula) -> None:
        self._until(z, agent, j, lo, hi, None, child)

    def _always(self, z: Expr, agent: str, j: int, lo: float, hi: float, child: Formula) -> None:
        t = self.paths[agent].t
        who = self._agent(child, agent)
        tc = self.paths[who].t
        for i in range(self.n):
            before, after = self.b.binary(), self.b.binary()
            self.implies(before, tc[i + 1] - t[j], lo - STRICT)  # segment i ends before the window opens
            self.implies(after, t[j + 1] - tc[i], -hi - STRICT)  # segment i starts after the window closes
            self.b.at_least(self.z(child, who, i) - z + before + after, 0.0)

    def _until(self, z: Expr, agent: str, j: int, lo: float, hi: float, left: Formula | None, right: Formula) -> None:
        """``right`` on a segment ``i`` picked within the window (and ``left`` on segments ``j..i``; none for ``F``)."""
        t = self.paths[agent].t
        who_r = self._agent(right, agent)
        who_l = None if left is None else self._agent(left, agent)
        tr = self.paths[who_r].t
        picks = []
        for i in range(self.n):
            y = self.b.binary()
            picks.append(y)
            self.b.at_most(y - self.z(right, who_r, i), 0.0)
            self.implies(y, tr[i] - t[j], hi)
            self.implies(y, t[j + 1] - tr[i + 1], -lo)
            if left is not None:
                for k in range(j, i + 1):
                    self.b.at_most(y - self.z(left, who_l, k), 0.0)
        self.b.at_most(z - total(picks), 0.0)

    # -- agents -----------------------------------------------------------------------------------
    def clearance(self) -> None:
        names = list(self.paths)
        for x, first in enumerate(names):
            for second in names[x + 1 :]:
                a, c = self.paths[first], self.paths[second]
                d = float(np.max(a.agent.extent) + np.max(c.agent.extent) + 2 * self.scenario.bloat)
                for i in range(self.n):
                    for j in range(self.n):
                        picks = [self.b.binary(), self.b.binary()]
                        self.implies(picks[0], a.t[i + 1] - c.t[j], 0.0)
                        self.implies(picks[1], c.t[j + 1] - a.t[i], 0.0)
                        for signs in itertools.product((1.0, -1.0), repeat=a.agent.dim):
                            w = self.b.binary()
                            picks.append(w)
                            for ka in (i, i + 1):
                                for kc in (j, j + 1):
                                    gap = total(s * (c.p[kc][d_] - a.p[ka][d_]) for d_, s in enumerate(signs))
                                    self.implies(w, gap, -d)
                        self.b.at_least(total(picks), 1.0)

    def obstacles(self) -> None:
        for path in self.paths.values():
            extent = np.asarray(path.agent.extent, dtype=float)
            for region in self.scenario.obstacles:
                shape = region.shape.grown(extent, self.scenario.bloat)
                for k in range(self.n):
                    self.outside(Expr(const=1.0), [path.p[k], path.p[k + 1]], shape)


def solve_reference(scenario: Scenario, spec: str, segments: int, time_limit: float, solver: str = "highs") -> ReferenceResult:
    """Build and solve the reference MILP; the plan, if any, is checked by the verifier."""
    started = time.perf_counter()
    formula = parse(spec)
    ref = _Reference(scenario, segments, margin=1e-3)
    ref.obstacles()
    first = next(iter(ref.paths))
    for part in conjuncts(formula):
        prepared = prepare(part, scenario)
        ref.b.at_least(ref.z(prepared, ref._agent(prepared, first), 0), 1.0)
    ref.clearance()
    ref.b.minimise(total(path.finish for path in ref.paths.values()))
    model = ref.b.build()
    build_s = time.perf_counter() - started
    result = backend(solver).solve(model, SolverOptions(time_limit=time_limit))
    verified = False
    if result.x is not None:
        plan = Plan(tuple(extract_trajectory(path, result.x) for path in ref.paths.values()))
        verified = verify_plan(plan, scenario, formula).ok
    return ReferenceResult(result.status, build_s, result.time_s, model.num_binaries, model.num_rows, verified, result.objective)
