"""Every method of the evaluation by name: the project's own (:mod:`autotamp.methods`) and the baselines.

:func:`method_named` finds one by name; the group name ``autotamp`` stands for the four
ablations, ``baselines`` for the LLM baselines.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import cache

from autotamp.baselines import BASELINES
from autotamp.methods import AutoTAMP, Method, Offline, Oracle, loop_attempt

__all__ = ["GROUPS", "all_methods", "expand_methods", "loop_attempt", "method_named"]


@cache
def all_methods() -> Mapping[str, Method]:
    """Every method by name, in the order of the report's rows."""
    methods: list[Method] = [
        AutoTAMP("none", "autotamp-none", "AutoTAMP (no corrections)"),
        AutoTAMP("syntax", "autotamp-syntax", "AutoTAMP (+syntax)"),
        AutoTAMP(
            "syntax+semantics", "autotamp-semantics", "AutoTAMP (+syntax +semantics)"
        ),
        AutoTAMP(
            "full", "autotamp-full", "AutoTAMP (+syntax +semantics +infeasibility)"
        ),
        Offline(),
        Oracle(),
        *BASELINES,
    ]
    return {m.name: m for m in methods}


GROUPS: Mapping[str, tuple[str, ...]] = {
    "autotamp": (
        "autotamp-none",
        "autotamp-syntax",
        "autotamp-semantics",
        "autotamp-full",
    ),
    "baselines": ("e2e-motion", "task-naive", "saycan", "task-feedback"),
}
"""Names that stand for several methods on the command line."""


def method_named(name: str) -> Method:
    """The method called ``name``; ValueError naming the known ones otherwise."""
    try:
        return all_methods()[name.casefold()]
    except KeyError:
        raise ValueError(
            f"unknown method {name!r}; choose from {', '.join([*all_methods(), *GROUPS])}"
        ) from None


def expand_methods(names: list[str]) -> list[Method]:
    """Methods for names and group names (``autotamp``, ``baselines``), each once, in the given order."""
    chosen: list[Method] = []
    for name in names:
        for member in GROUPS.get(name.casefold(), (name,)):
            method = method_named(member)
            if method not in chosen:
                chosen.append(method)
    return chosen
