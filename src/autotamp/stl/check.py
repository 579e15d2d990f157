"""The rules-based syntax checker of the paper's correction loop.

:func:`check` reads a formula (text syntax, or the prefix token list when the text starts
with ``[``) against a scenario's region and agent names and returns every problem it finds,
each with a message, a position and a hint written for an LLM to act on.  On top of the
grammar it enforces the scenario's rules:

- region and agent names exist (matched case-insensitively; the closest known ones are listed);
- in a multi-agent scenario every atom outside ``any``/``all`` names its agent;
- inside ``any``/``all`` atoms name no agent, and quantifiers do not nest.

It never raises on bad text: problems are the result.
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence
from dataclasses import dataclass

from autotamp.stl.ast import Enter, Formula, NotEnter
from autotamp.stl.errors import Diagnostic, Reporter, STLSyntaxError
from autotamp.stl.lexer import Kind, Token, source_text
from autotamp.stl.parser import AtomSite, read
from autotamp.stl.prefix import read_prefix
from autotamp.stl.printer import to_text

__all__ = ["CheckResult", "ScenarioNames", "check", "closest_first", "is_prefix_form"]

_LISTED = 8
"""Known names listed in full up to this many; beyond it the closest ones and a count."""


def closest_first(name: str, known: Sequence[str]) -> list[str]:
    """``known`` ordered by similarity to ``name`` (case-insensitive), listing order on ties."""
    key = name.casefold()
    return sorted(known, key=lambda candidate: -difflib.SequenceMatcher(None, key, candidate.casefold()).ratio())


def _listing(names: Sequence[str]) -> str:
    shown = ", ".join(names[:_LISTED])
    return shown if len(names) <= _LISTED else f"{shown} and {len(names) - _LISTED} more"


@dataclass(frozen=True)
class ScenarioNames:
    """The scope of a scenario: its region and agent names, and where agents must be named."""

    regions: tuple[str, ...]
    agents: tuple[str, ...] = ()

    @property
    def is_multi_agent(self) -> bool:
        return len(self.agents) > 1

    def region(self, name: Token, report: Reporter) -> str:
        return self._lookup(name, self.regions, "region", report)

    def agent(self, name: Token, report: Reporter) -> str:
        if not self.agents:
            report.error(name.pos, "unknown agent '{name}' {at}; this scenario has a single unnamed agent",
                         "drop the agent: write the atom as enter(REGION)", name=name.text)
            return name.text
        return self._lookup(name, self.agents, "agent", report)

    def _lookup(self, name: Token, known: tuple[str, ...], what: str, report: Reporter) -> str:
        """The scenario's spelling of ``name``; reported (and kept as written) when unknown."""
        key = name.text.casefold()
        match = next((candidate for candidate in known if candidate.casefold() == key), None)
        if match is not None:
            return match
        if not known:
            report.error(name.pos, "unknown {what} '{name}' {at}; the scenario has no {what}s",
                         "give the scenario's {what} names to the checker", what=what, name=name.text)
            return name.text
        ranked = closest_first(name.text, known)
        report.error(
            name.pos, "unknown {what} '{name}' {at}; known: {known}",
            "use one of the scenario's {what} names instead of '{name}'; the closest is '{best}'",
            what=what, name=name.text, known=_listing(ranked), best=ranked[0],
        )
        return name.text

    def atom(self, site: AtomSite, report: Reporter) -> None:
        kind = Enter if site.keyword.kind is Kind.ENTER else NotEnter
        written = to_text(kind(site.region, site.agent))
        if site.inside is not None and site.agent is not None:
            report.error(
                site.keyword.pos, "atom {atom} {at} names an agent inside {quantifier}(...)",
                "inside any/all an atom is about each agent in turn: write {bare}, "
                "or move the atom out of {quantifier}(...)",
                atom=written, quantifier=site.inside, bare=to_text(kind(site.region)),
            )
        elif site.inside is None and site.agent is None and self.is_multi_agent:
            report.error(
                site.keyword.pos, "atom {atom} {at} has no agent in a multi-agent scenario (agents: {agents})",
                "name the agent, e.g. {example}, or put the task inside any(...) or all(...)",
                atom=written, agents=", ".join(self.agents), example=to_text(kind(site.region, self.agents[0])),
            )

    def quantifier(self, keyword: Token, inside: str | None, report: Reporter) -> None:
        if inside is not None:
            report.error(
                keyword.pos, "{quantifier}(...) {at} is nested inside {outer}(...)",
                "any and all do not nest: quantify once, outermost, or name the agents in the atoms",
                quantifier=keyword.kind.value, outer=inside,
            )


@dataclass(frozen=True)
class CheckResult:
    """The verdict on one formula: the formula when it is valid, every problem otherwise."""

    formula: Formula | None
    errors: tuple[Diagnostic, ...] = ()

    @property
    def valid(self) -> bool:
        return self.formula is not None and not self.errors

    @property
    def text(self) -> str | None:
        """The canonical text of a valid formula."""
        return None if self.formula is None else to_text(self.formula)

    def to_dict(self) -> dict[str, object]:
        """``{"valid", "formula", "errors": [{"message", "position", "hint"}]}``."""
        return {"valid": self.valid, "formula": self.text, "errors": [error.to_dict() for error in self.errors]}


def is_prefix_form(text: str) -> bool:
    """Whether ``text`` is a prefix token list rather than the text syntax (it starts with '[')."""
    return text.lstrip().startswith("[")


def check(text: str | bytes, regions: Sequence[str], agents: Sequence[str] = ()) -> CheckResult:
    """Every problem of ``text`` as a formula over these region and agent names.

    A valid formula comes back with names in the scenario's spelling.  For the prefix form
    (text starting with ``[``) positions are token indices, and messages say "at token N";
    ``roomN`` there names the N-th of ``regions``, from 1.
    """
    try:
        source = source_text(text)
    except STLSyntaxError as error:
        return CheckResult(None, error.diagnostics)
    names = ScenarioNames(tuple(regions), tuple(agents))
    report = Reporter()
    if is_prefix_form(source):
        formula = read_prefix(source, report, names.regions, names)
    else:
        formula = read(source, report, names)
    errors = report.diagnostics
    return CheckResult(None if errors else formula, errors)
