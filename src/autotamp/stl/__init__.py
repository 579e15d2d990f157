"""The STL language core: syntax tree, printer, parsers, checker, transforms, monitor and state sequences."""

from autotamp.stl.ast import (
    FALSE,
    HORIZON,
    TRUE,
    UNBOUNDED,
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
    conjunction,
    disjunction,
)
from autotamp.stl.check import CheckResult, check
from autotamp.stl.errors import Diagnostic, STLSyntaxError
from autotamp.stl.explain import explain
from autotamp.stl.monitor import robustness, robustness_signal, satisfies
from autotamp.stl.parser import parse
from autotamp.stl.prefix import parse_prefix, to_prefix
from autotamp.stl.printer import to_text
from autotamp.stl.signal import Signal
from autotamp.stl.states import StateInterval, format_state_sequence, state_sequence
from autotamp.stl.transform import depth, horizon, nnf, resolve_horizon, simplify, size

__all__ = [
    "FALSE", "HORIZON", "TRUE", "UNBOUNDED", "All", "Always", "And", "Any", "Atom", "Constant",
    "Enter", "Eventually", "Formula", "Iff", "Implies", "Interval", "Not", "NotEnter", "Or",
    "Quantifier", "Until", "conjunction", "disjunction", "to_text", "depth", "horizon", "nnf",
    "resolve_horizon", "simplify", "size",
    "parse", "parse_prefix", "to_prefix", "check", "CheckResult", "Diagnostic", "STLSyntaxError",
    "Signal", "robustness", "robustness_signal", "satisfies", "StateInterval", "state_sequence",
    "format_state_sequence", "explain",
]
