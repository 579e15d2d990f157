"""The canonical text form of a formula.

Canonical means: minimal parentheses for the grammar's precedence and associativity, every
temporal operator with its interval written out, one space around binary operators, numbers in
their shortest exact form (``5`` rather than ``5.0``), and the horizon written ``inf``.
"""

from __future__ import annotations

import math

from autotamp.stl.ast import (
    All,
    Always,
    And,
    Any,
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
    Until,
)

__all__ = ["to_text", "format_number", "format_interval"]

# Binding strength, loosest first; every unary form (atoms included) binds tightest.
_IFF, _IMPLIES, _OR, _AND, _UNTIL, _UNARY = range(6)


def format_number(value: float) -> str:
    """Shortest text that parses back to ``value``: integers without a decimal point."""
    if math.isinf(value):
        return "inf"
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return repr(float(value))


def format_interval(interval: Interval) -> str:
    return f"[{format_number(interval.lo)},{format_number(interval.hi)}]"


def _precedence(node: Formula) -> int:
    match node:
        case Iff():
            return _IFF
        case Implies():
            return _IMPLIES
        case Or():
            return _OR
        case And():
            return _AND
        case Until():
            return _UNTIL
    return _UNARY


def _wrap(node: Formula, minimum: int) -> str:
    """The text of ``node``, parenthesised when it binds looser than ``minimum``."""
    text = to_text(node)
    return text if _precedence(node) >= minimum else f"({text})"


def _atom_text(keyword: str, region: str, agent: str | None) -> str:
    return f"{keyword}({region})" if agent is None else f"{keyword}({region}, {agent})"


def to_text(node: Formula) -> str:
    """The canonical text of ``node``; ``parse(to_text(f)) == f``."""
    match node:
        case Constant(value=value):
            return "true" if value else "false"
        case Enter(region=region, agent=agent):
            return _atom_text("enter", region, agent)
        case NotEnter(region=region, agent=agent):
            return _atom_text("not_enter", region, agent)
        case Not(child=child):
            return "!" + _wrap(child, _UNARY)
        case Eventually(interval=interval, child=child):
            return f"F{format_interval(interval)} {_wrap(child, _UNARY)}"
        case Always(interval=interval, child=child):
            return f"G{format_interval(interval)} {_wrap(child, _UNARY)}"
        case Any(child=child):
            return f"any({to_text(child)})"
        case All(child=child):
            return f"all({to_text(child)})"
        case Until(left=left, interval=interval, right=right):
            # Right-associative: a U b U c is a U (b U c).
            return f"{_wrap(left, _UNARY)} U{format_interval(interval)} {_wrap(right, _UNTIL)}"
        case And(args=args):
            # An And nested directly in an And is a different tree: keep its parentheses.
            return " & ".join(_wrap(arg, _UNTIL) if isinstance(arg, And) else _wrap(arg, _AND) for arg in args)
        case Or(args=args):
            return " | ".join(_wrap(arg, _AND) if isinstance(arg, Or) else _wrap(arg, _OR) for arg in args)
        case Implies(left=left, right=right):
            # Right-associative: a -> b -> c is a -> (b -> c).
            return f"{_wrap(left, _OR)} -> {_wrap(right, _IMPLIES)}"
        case Iff(left=left, right=right):
            # Left-associative chain: a <-> b <-> c is (a <-> b) <-> c.
            return f"{_wrap(left, _IFF)} <-> {_wrap(right, _IMPLIES)}"
    raise TypeError(f"not an STL formula node: {node!r}")
