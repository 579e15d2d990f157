"""Rewrites and measures of formulas: negation normal form, simplification, horizon, size.

Every rewrite here preserves robustness exactly (``true`` is +inf and ``false`` is -inf).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace

from autotamp.stl.ast import (
    FALSE,
    TRUE,
    All,
    Always,
    And,
    Any,
    Atom,
    Chain,
    Connective,
    Constant,
    Eventually,
    Formula,
    Iff,
    Implies,
    Interval,
    Not,
    Or,
    Quantifier,
    Temporal,
    Until,
    conjunction,
    disjunction,
)

__all__ = [
    "rebuild",
    "map_bottom_up",
    "nnf",
    "simplify",
    "entails",
    "strongest",
    "drop_implied",
    "resolve_horizon",
    "horizon",
    "size",
    "depth",
]


def rebuild(node: Formula, children: tuple[Formula, ...]) -> Formula:
    """A node of the same kind and interval as ``node`` with new children."""
    match node:
        case Chain():
            return type(node)(children)
        case Connective():
            return type(node)(*children)
        case Temporal(interval=interval):
            return type(node)(interval, children[0])
        case Until(interval=interval):
            return Until(children[0], interval, children[1])
        case Not() | Quantifier():
            return type(node)(children[0])
    if children:
        raise TypeError(f"{type(node).__name__} takes no children")
    return node


def map_bottom_up(node: Formula, rewrite: Callable[[Formula], Formula]) -> Formula:
    """Apply ``rewrite`` to every node, children first."""
    children = tuple(map_bottom_up(child, rewrite) for child in node.children)
    return rewrite(rebuild(node, children) if children else node)


def nnf(node: Formula) -> Formula:
    """Negation normal form: ``->`` and ``<->`` expanded, negation pushed to the atoms.

    Negation stays in front of an atom (``!enter(r)``, robustness ``-rho``) and in front of an
    until, which has no dual (release) in the syntax.  Constants absorb negation.
    """
    return _nnf(node, negate=False)


def _nnf(node: Formula, negate: bool) -> Formula:
    match node:
        case Constant(value=value):
            return Constant(value != negate)
        case Atom():
            return Not(node) if negate else node
        case Not(child=child):
            return _nnf(child, not negate)
        case And(args=args):
            parts = [_nnf(arg, negate) for arg in args]
            return disjunction(*parts) if negate else conjunction(*parts)
        case Or(args=args):
            parts = [_nnf(arg, negate) for arg in args]
            return conjunction(*parts) if negate else disjunction(*parts)
        case Implies(left=left, right=right):
            # a -> b  ==  !a | b
            return _nnf(Or((Not(left), right)), negate)
        case Iff(left=left, right=right):
            # a <-> b  ==  (a -> b) & (b -> a)
            return _nnf(And((Implies(left, right), Implies(right, left))), negate)
        case Eventually(interval=interval, child=child):
            inner = _nnf(child, negate)
            return Always(interval, inner) if negate else Eventually(interval, inner)
        case Always(interval=interval, child=child):
            inner = _nnf(child, negate)
            return Eventually(interval, inner) if negate else Always(interval, inner)
        case Until(left=left, interval=interval, right=right):
            until = Until(_nnf(left, False), interval, _nnf(right, False))
            return Not(until) if negate else until
        case Any(child=child):
            inner = _nnf(child, negate)
            return All(inner) if negate else Any(inner)
        case All(child=child):
            inner = _nnf(child, negate)
            return Any(inner) if negate else All(inner)
    raise TypeError(f"not an STL formula node: {node!r}")


def _flatten(kind: type[Chain], args: tuple[Formula, ...]) -> list[Formula]:
    """Operands of a chain of ``kind`` nodes, nested chains spliced in."""
    flat: list[Formula] = []
    for arg in args:
        flat.extend(_flatten(kind, arg.args) if isinstance(arg, kind) else (arg,))
    return flat


def _dedupe(args: Iterable[Formula]) -> list[Formula]:
    """Operands without repeats, first occurrence kept (and/or are idempotent)."""
    return list(dict.fromkeys(args))


def _simplify_node(node: Formula) -> Formula:
    """One simplification step on a node whose children are already simplified."""
    match node:
        case Not(child=Constant(value=value)):
            return Constant(not value)
        case Not(child=Not(child=inner)):
            return inner
        case And(args=args):
            flat = _flatten(And, args)
            if FALSE in flat:
                return FALSE
            kept = _dedupe(a for a in flat if a != TRUE)
            return conjunction(*kept) if kept else TRUE
        case Or(args=args):
            flat = _flatten(Or, args)
            if TRUE in flat:
                return TRUE
            kept = _dedupe(a for a in flat if a != FALSE)
            return disjunction(*kept) if kept else FALSE
        case Implies(left=left, right=right):
            if left == FALSE or right == TRUE:
                return TRUE
            if left == TRUE:
                return right
            if right == FALSE:
                return _simplify_node(Not(left))
        case Iff(left=left, right=right):
            for a, b in ((left, right), (right, left)):
                if a == TRUE:
                    return b
                if a == FALSE:
                    return _simplify_node(Not(b))
        case Eventually(child=Constant() as constant) | Always(child=Constant() as constant):
            return constant
        case Until(left=left, interval=interval, right=right):
            if isinstance(right, Constant):
                if not right.value:
                    return right
                # left U[a,b] true needs left on the closed window [t, t+a]: G[0,a] left,
                # which at a = 0 is left itself (not true: left must hold at t).
                return left if interval.lo == 0 else _simplify_node(Always(Interval(0.0, interval.lo), left))
            if left == TRUE:
                return Eventually(interval, right)
            if left == FALSE:
                return FALSE
        case Quantifier(child=Constant() as constant):
            return constant
    return node


def simplify(node: Formula) -> Formula:
    """Flatten nested and/or, drop ``true``/``false`` operands and duplicates, fold constants."""
    return map_bottom_up(node, _simplify_node)


# -- implied operands -------------------------------------------------------------------------
def entails(first: Formula, second: Formula) -> bool:
    """Whether ``first``'s robustness is at most ``second``'s on every signal, at every time.

    Syntactic and sound, not complete: equal formulas; ``F`` and ``U`` over a window inside the
    other's (``p U q`` also under ``F q``), ``G`` over a window around the other's, each child
    entailing the other's child;
    ``!`` the other way round; ``&``/``|`` by their operands.  So ``first`` implies ``second``.
    """
    if first == second or first == FALSE or second == TRUE:
        return True
    if isinstance(second, And):
        return all(entails(first, arg) for arg in second.args)
    if isinstance(first, Or):
        return all(entails(arg, second) for arg in first.args)
    if isinstance(first, And) and any(entails(arg, second) for arg in first.args):
        return True
    if isinstance(second, Or) and any(entails(first, arg) for arg in second.args):
        return True
    return _entails_same_kind(first, second)


def _entails_same_kind(first: Formula, second: Formula) -> bool:
    """:func:`entails` for two nodes of one temporal kind (or two negations, or quantifiers)."""
    match first, second:
        case Eventually(interval=inner, child=p), Eventually(interval=outer, child=q):
            return _within(inner, outer) and entails(p, q)
        case Always(interval=outer, child=p), Always(interval=inner, child=q):
            return _within(inner, outer) and entails(p, q)
        case Until(left=p1, interval=inner, right=q1), Until(left=p2, interval=outer, right=q2):
            return _within(inner, outer) and entails(p1, p2) and entails(q1, q2)
        case Until(interval=inner, right=q1), Eventually(interval=outer, child=q2):
            return _within(inner, outer) and entails(q1, q2)  # p U q is at most F q, pointwise
        case Not(child=p), Not(child=q):
            return entails(q, p)
        case (Any(child=p), Any(child=q)) | (All(child=p), All(child=q)):
            return entails(p, q)
    return False


def _within(inner: Interval, outer: Interval) -> bool:
    """Whether ``inner`` lies inside ``outer`` whatever the horizon (an ``inf`` bound only matches itself)."""
    if inner.is_bounded and outer.is_bounded:
        return outer.lo <= inner.lo and inner.hi <= outer.hi
    return inner == outer


def strongest(formulas: Sequence[Formula]) -> tuple[int, ...]:
    """Indices (ascending) of formulas whose conjunction has the robustness of all of them.

    Every formula left out is entailed, directly or through others left out, by one kept (of
    equivalent ones, the first is kept); so it never sets the minimum.
    """
    kept: list[int] = []
    for i, formula in enumerate(formulas):
        if any(entails(formulas[k], formula) for k in kept):
            continue
        kept = [k for k in kept if not entails(formula, formulas[k])]
        kept.append(i)
    return tuple(kept)


def _drop_implied_node(node: Formula) -> Formula:
    match node:
        case And(args=args):
            return conjunction(*(args[i] for i in strongest(args)))
        case Or(args=args):
            negated = [Not(arg) for arg in args]  # the weakest disjuncts: the strongest negations
            return disjunction(*(args[i] for i in strongest(negated)))
    return node


def drop_implied(node: Formula) -> Formula:
    """Drop every conjunct another conjunct entails, and every disjunct that entails another.

    ``F[0,1] p & F[0,2] p`` is ``F[0,1] p``, ``G[0,2] p | G[0,1] p`` is ``G[0,1] p``; the
    robustness is unchanged (:func:`entails`).
    """
    return map_bottom_up(node, _drop_implied_node)


def resolve_horizon(node: Formula, horizon_s: float) -> Formula:
    """The formula with every ``inf`` upper bound replaced by ``horizon_s``."""

    def resolve(n: Formula) -> Formula:
        interval = getattr(n, "interval", None)
        if interval is None or interval.is_bounded:
            return n
        return replace(n, interval=Interval(*interval.resolve(horizon_s)))

    return map_bottom_up(node, resolve)


def horizon(node: Formula, horizon_s: float = math.inf) -> float:
    """Time span of trajectory that the truth of ``node`` at time 0 depends on.

    ``inf`` bounds count as ``horizon_s``; with the default they make the result ``inf``.
    """
    children = max((horizon(child, horizon_s) for child in node.children), default=0.0)
    interval = getattr(node, "interval", None)
    if interval is None:
        return children
    return interval.resolve(horizon_s)[1] + children


def size(node: Formula) -> int:
    """Number of nodes in the tree."""
    return sum(1 for _ in node.walk())


def depth(node: Formula) -> int:
    """Length of the longest root-to-leaf path (an atom has depth 1)."""
    return 1 + max((depth(child) for child in node.children), default=0)
