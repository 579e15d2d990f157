"""Cross-check against rtamt, an independent STL monitor, on random formulas and random PWL plans.

How the comparison is made, and why the results may differ by a stated amount:

- rtamt's dense-time monitor reads each signal as piecewise constant between samples.  We give it
  each atom's exact robustness signal sampled every ``STEP`` seconds.  The sampled step signal is
  within ``L * STEP`` of the exact signal in the sup norm, where ``L`` is the steepest slope of
  any atom's signal (at most the robot's top speed: facet normals have unit length).  Every
  robust STL operator (min, max, negation, sup/inf over a window, until) is non-expansive in the
  sup norm, and a window end may pick the neighbouring step, so the robustness at t=0 may differ
  by up to ``2 * L * STEP``: that is the tolerance.
- rtamt truncates windows at the end of the trace, so the trace runs past the formula's horizon
  (the plan holds its last position, exactly as our monitor assumes).  Only t=0 is compared.
- rtamt scores ``a iff b`` as ``-|a - b|``, a different quantitative semantics from ours
  (``min(max(-a, b), max(a, -b))``); we hand it the expansion ``(a -> b) and (b -> a)``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from strategies import REGIONS, formulas
from test_monitor import PROPERTY_WORLD, trajectories

from autotamp.stl.ast import (
    Always,
    And,
    Atom,
    Enter,
    Eventually,
    Formula,
    Iff,
    Implies,
    Interval,
    Not,
    NotEnter,
    Or,
    Until,
)
from autotamp.stl.monitor import robustness, robustness_signal
from autotamp.stl.printer import format_number
from autotamp.stl.signal import Signal
from autotamp.stl.transform import horizon
from autotamp.trajectory import Plan, Trajectory

rtamt = pytest.importorskip("rtamt")

STEP = 1 / 64


def rtamt_text(node: Formula, names: dict[Atom, str], horizon_s: float) -> str:
    """The formula in rtamt's syntax, each atom replaced by its signal's variable."""

    def text(n: Formula) -> str:
        return rtamt_text(n, names, horizon_s)

    def window(interval: Interval) -> str:
        lo, hi = interval.resolve(horizon_s)
        return f"[{format_number(lo)},{format_number(hi)}]"

    match node:
        case Atom():
            return names[node]
        case Not(child=child):
            return f"(not {text(child)})"
        case And(args=args):
            return "(" + " and ".join(text(a) for a in args) + ")"
        case Or(args=args):
            return "(" + " or ".join(text(a) for a in args) + ")"
        case Implies(left=left, right=right):
            return f"({text(left)} implies {text(right)})"
        case Iff(left=left, right=right):
            return text(And((Implies(left, right), Implies(right, left))))
        case Eventually(interval=interval, child=child):
            return f"(eventually{window(interval)} {text(child)})"
        case Always(interval=interval, child=child):
            return f"(always{window(interval)} {text(child)})"
        case Until(left=left, interval=interval, right=right):
            return f"({text(left)} until{window(interval)} {text(right)})"
    raise TypeError(f"no rtamt form for {node!r}")


def rtamt_robustness(formula: Formula, atoms: dict[Atom, Signal], end: float) -> float:
    """rtamt's robustness at t=0, from the atom signals sampled every STEP up to ``end``."""
    names = {atom: f"s{i}" for i, atom in enumerate(atoms)}
    times = np.arange(0, end + STEP, STEP)
    spec = rtamt.StlDenseTimeSpecification()
    for name in names.values():
        spec.declare_var(name, "float")
    spec.spec = rtamt_text(formula, names, PROPERTY_WORLD.horizon)
    spec.parse()
    traces = [
        [names[atom], [[float(t), float(v)] for t, v in zip(times, signal.at(times))]] for atom, signal in atoms.items()
    ]
    return float(spec.evaluate(*traces)[0][1])


def steepest_slope(signals: list[Signal]) -> float:
    return max(
        (float(np.max(np.abs(np.diff(s.values) / np.diff(s.times)))) for s in signals if not s.is_constant), default=0.0
    )


@settings(max_examples=60, deadline=None)
@given(formulas(REGIONS, max_leaves=5, max_bound=6.0, constants=False), trajectories())
def test_robustness_agrees_with_rtamt(formula, trajectory):
    plan = Plan.single(trajectory)
    atoms = {atom: robustness_signal(atom, plan, PROPERTY_WORLD) for atom in dict.fromkeys(formula.atoms())}
    end = horizon(formula, PROPERTY_WORLD.horizon) + plan.end_time + 1  # past every window: no truncation
    exact = robustness(formula, plan, PROPERTY_WORLD)
    theirs = rtamt_robustness(formula, atoms, end)
    tolerance = 2 * steepest_slope(list(atoms.values())) * STEP + 1e-9
    assert math.isclose(exact, theirs, abs_tol=tolerance), (str(formula), exact, theirs, tolerance)


PATROL = Plan.single(Trajectory.from_waypoints("robot", [(0, 1, 1), (3, 4, 1), (5, 4, 4), (8, 0.5, 4), (9, 1, 1)]))
KITCHEN, BEDROOM, LIVING, RESTROOM = (Enter(name) for name in REGIONS)


@pytest.mark.parametrize(
    "formula",
    [
        Eventually(Interval(0, 6), And((KITCHEN, Eventually(Interval(1, 4), BEDROOM)))),
        Until(NotEnter("bedroom"), Interval(0, 8), RESTROOM),
        Until(Always(Interval(0, 3), Or((KITCHEN, BEDROOM))), Interval(1, 7), LIVING),
        Implies(
            Always(Interval(1, 5), Eventually(Interval(0, 2), Not(KITCHEN))),
            Until(NotEnter("living_room"), Interval(2, 9), KITCHEN),
        ),
    ],
    ids=str,
)
def test_hand_picked_formulas_agree_with_rtamt(formula):
    atoms = {atom: robustness_signal(atom, PATROL, PROPERTY_WORLD) for atom in dict.fromkeys(formula.atoms())}
    exact = robustness(formula, PATROL, PROPERTY_WORLD)
    theirs = rtamt_robustness(formula, atoms, horizon(formula, PROPERTY_WORLD.horizon) + PATROL.end_time + 1)
    assert math.isclose(exact, theirs, abs_tol=2 * steepest_slope(list(atoms.values())) * STEP + 1e-9), (exact, theirs)
