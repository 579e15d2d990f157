"""Reading the STL and the verdicts out of free-form LLM answers.

Models wrap answers in prose, code fences or JSON. The answer is data: it is searched and parsed
here, never evaluated. What comes out is a candidate text for the syntax checker, which has the
last word on whether it is a formula.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

__all__ = ["extract_stl", "SemanticVerdict", "parse_semantic_verdict"]

_FENCE = re.compile(r"```[ \t]*[\w+-]*[ \t]*\n?(.*?)```", re.DOTALL)
_LABEL = re.compile(
    r"^\s*\**\s*(?:final\s+)?(?:stl|formula|answer|specification)(?:\s+formula)?\s*\**\s*[:=]\s*\**\s*", re.I
)
_STL_HINT = re.compile(r"\b(?:not_enter|enter)\s*\(|^\s*\[\s*['\"]")
_TRUTHY = re.compile(r"^\W*(yes|correct|true|matches|it matches|the plan (?:is correct|matches))\b", re.I)


def _json_object(text: str) -> dict[str, object] | None:
    """The first JSON object in ``text`` (or None)."""
    start = text.find("{")
    while start != -1:
        depth = 0
        for end in range(start, len(text)):
            if text[end] == "{":
                depth += 1
            elif text[end] == "}":
                depth -= 1
                if depth == 0:
                    try:
                        value = json.loads(text[start : end + 1])
                    except ValueError:
                        break
                    return value if isinstance(value, dict) else None
        start = text.find("{", start + 1)
    return None


def _clean(line: str) -> str:
    line = _LABEL.sub("", line.strip())
    previous = None
    while line != previous:  # peel quotes, backticks and a closing full stop, in any nesting
        previous = line
        line = line.strip().rstrip(".;").strip("`").strip()
        if len(line) > 1 and line[0] in "'\"" and line.endswith(line[0]):
            line = line[1:-1]
    return line


def extract_stl(answer: str) -> str:
    """The STL candidate in an answer: a JSON "stl" field, a fenced block, a labelled or formula-like line."""
    found = _json_object(answer)
    if found is not None and isinstance(found.get("stl"), str):
        return _clean(str(found["stl"]))
    fences = _FENCE.findall(answer)
    body = fences[-1] if fences else answer
    lines = [line for line in body.splitlines() if line.strip()]
    labelled = [line for line in lines if _LABEL.match(line)]
    if labelled:
        return _clean(labelled[-1])
    formula_like = [line for line in lines if _STL_HINT.search(line)]
    if formula_like:
        return _clean(formula_like[-1])
    return _clean(lines[-1]) if lines else ""


@dataclass(frozen=True)
class SemanticVerdict:
    """The checker's answer: whether the plan does what was asked, why, and the STL to use next."""

    matches: bool
    reason: str
    stl: str


def parse_semantic_verdict(answer: str, current_stl: str) -> SemanticVerdict:
    """Read a verdict from JSON, or from prose ("Yes ..." / a corrected formula)."""
    found = _json_object(answer)
    if found is not None and isinstance(found.get("matches"), bool):
        stl = found.get("stl")
        return SemanticVerdict(
            bool(found["matches"]),
            str(found.get("reason", "")),
            _clean(stl) if isinstance(stl, str) and stl.strip() else current_stl,
        )
    if _TRUTHY.match(answer):
        return SemanticVerdict(True, answer.strip(), current_stl)
    candidate = extract_stl(answer)
    return SemanticVerdict(False, answer.strip(), candidate or current_stl)
