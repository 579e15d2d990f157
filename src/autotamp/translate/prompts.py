"""The prompts of the AutoTAMP loop: translation, syntax correction, triviality, semantic check, infeasibility.

Each function returns the messages to send; the loop keeps one conversation per instruction, so a
correction prompt is read with the translation it corrects (as in the paper, section III-C).
"""

from __future__ import annotations

from collections.abc import Sequence

from autotamp.llm import JsonSchema, Message
from autotamp.stl.errors import Diagnostic
from autotamp.translate.examples import EXAMPLES, Example

__all__ = [
    "SYNTAX_GUIDE",
    "SEMANTIC_VERDICT_SCHEMA",
    "translation_messages",
    "syntax_feedback",
    "trivial_feedback",
    "semantic_check_message",
    "infeasible_feedback",
]

SYNTAX_GUIDE = """\
Write the task in Signal Temporal Logic (STL) with exactly this syntax:
- Atoms: enter(NAME) holds while the robot is inside region NAME; not_enter(NAME) holds while it keeps
  clear of region NAME. NAME is a region name from the scene, written exactly as listed. With several
  robots write enter(NAME, ROBOT) for one robot, any(phi) when some robot must satisfy phi and
  all(phi) when every robot must (inside any/all the atoms carry no robot name). Also: true, false.
- Temporal operators with a time window in seconds, relative to the time they are evaluated:
  F[a,b] phi (phi holds at some time in the window), G[a,b] phi (phi holds throughout the window),
  phi U[a,b] psi (psi holds at some time in the window and phi holds until then).
  Write `inf` for "until the end of the horizon", e.g. G[0,inf] not_enter(kitchen).
- Boolean operators: ! (not), & (and), | (or), -> (implies), <-> (if and only if); parentheses group.
- Common patterns: a visit is F[0,T] enter(R); "A then B" is F[0,T] (enter(A) & F[0,T] enter(B));
  "stay in R for d seconds" is F[0,T] G[0,d] enter(R); "avoid R" is G[0,T] not_enter(R);
  "not R until S" is not_enter(R) U[0,T] enter(S); "end in R" is F[0,T] G[0,inf] enter(R).
Answer with the STL formula alone on one line."""

SEMANTIC_VERDICT_SCHEMA = JsonSchema(
    "semantic_check",
    {
        "type": "object",
        "properties": {
            "matches": {"type": "boolean"},
            "reason": {"type": "string"},
            "stl": {"type": "string"},
        },
        "required": ["matches", "reason", "stl"],
        "additionalProperties": False,
    },
)


def _example_text(example: Example) -> str:
    return f"Scene:\n{example.scene}\nInstruction: {example.instruction}\nSTL: {example.stl}"


def translation_messages(instruction: str, scene: str, examples: Sequence[Example] = EXAMPLES) -> tuple[Message, ...]:
    """The first prompt: task explanation, syntax, examples, the scene and the instruction."""
    system = (
        "You translate natural-language instructions for mobile robots into Signal Temporal Logic "
        "specifications that a motion planner executes exactly as written.\n\n"
        f"{SYNTAX_GUIDE}\n\nExamples:\n\n" + "\n\n".join(_example_text(e) for e in examples)
    )
    user = f"Scene:\n{scene}\nInstruction: {instruction}\nSTL:"
    return (Message("system", system), Message("user", user))


def syntax_feedback(errors: Sequence[Diagnostic]) -> Message:
    """Re-prompt after the checker rejected the last answer: every error with its hint."""
    lines = []
    for error in errors:
        where = f" (at character {error.position})" if error.position is not None else ""
        hint = f" Fix: {error.hint}" if error.hint else ""
        lines.append(f"- {error.message}{where}.{hint}")
    return Message(
        "user",
        "The STL has syntax errors:\n" + "\n".join(lines) + "\nAnswer with the corrected STL formula alone on one line.",
    )


def trivial_feedback(stl: str, reason: str) -> Message:
    """Re-prompt when the STL gives the planner nothing to do (:mod:`autotamp.translate.trivial`)."""
    return Message(
        "user",
        f"The STL `{stl}` gives the planner nothing to do: {reason}\n"
        "Correct the STL so that it asks for everything the instruction asks. "
        "Answer with the corrected STL formula alone on one line.",
    )


def semantic_check_message(instruction: str, stl: str, understood_as: str, states: str) -> Message:
    """Ask whether the plan's state sequence does what the instruction asks (paper, Fig. 4), with the
    STL written out in plain English next to it."""
    return Message(
        "user",
        f"The planner executed the STL `{stl}`, which reads: {understood_as} For each robot, the regions "
        f"it was in and from what time (seconds) were:\n{states}\n\nInstruction: {instruction}\n"
        "Does this behaviour satisfy every part of the instruction, in the right order and timing? "
        'Answer in JSON: {"matches": true or false, "reason": "...", "stl": "..."}, where "stl" is the '
        "corrected STL formula when the behaviour is wrong, or the same STL when it is right.",
    )


def infeasible_feedback(stl: str, diagnosis: str) -> Message:
    """Re-prompt when the planner proved the specification cannot be satisfied."""
    return Message(
        "user",
        f"The planner found no trajectory that satisfies `{stl}`: {diagnosis}\n"
        "If the instruction was translated too strictly or wrongly, correct the STL; otherwise repeat it. "
        "Answer with the STL formula alone on one line.",
    )
