"""Reading STL and verdicts out of realistic LLM answers."""

import pytest

from autotamp.translate.extract import extract_stl, parse_semantic_verdict

FORMULA = "F[0,50] enter(kitchen) & G[0,50] not_enter(living_room)"


@pytest.mark.parametrize(
    "answer",
    [
        FORMULA,
        f"STL: {FORMULA}",
        f"Sure! Here is the specification:\n\n```stl\n{FORMULA}\n```\nIt visits the kitchen.",
        f"```\n{FORMULA}\n```",
        f'{{"stl": "{FORMULA}"}}',
        f"The robot must visit the kitchen and avoid the living room.\n**STL:** `{FORMULA}`.",
        f"Let me think. The kitchen is cyan.\nFinal STL: {FORMULA}",
        f"`{FORMULA}`",
    ],
)
def test_the_formula_is_found_in_prose_fences_and_json(answer: str) -> None:
    assert extract_stl(answer) == FORMULA


def test_prefix_lists_are_recognised() -> None:
    answer = "Here you go:\n['and', 'finally', 'enter(room1)', 'globally', 'not_enter(room2)']"
    assert extract_stl(answer).startswith("['and'")


def test_the_last_fenced_block_wins() -> None:
    answer = "```\nF enter(a)\n```\nOops, corrected:\n```\nF enter(b)\n```"
    assert extract_stl(answer) == "F enter(b)"


def test_verdict_from_json() -> None:
    verdict = parse_semantic_verdict('{"matches": false, "reason": "order", "stl": "F enter(b)"}', "F enter(a)")
    assert (verdict.matches, verdict.stl, verdict.reason) == (False, "F enter(b)", "order")


def test_verdict_json_without_stl_keeps_current() -> None:
    verdict = parse_semantic_verdict('{"matches": true, "reason": "fine", "stl": ""}', "F enter(a)")
    assert verdict.matches and verdict.stl == "F enter(a)"


def test_verdict_from_prose_yes() -> None:
    verdict = parse_semantic_verdict("Yes, the plan does what was asked.", "F enter(a)")
    assert verdict.matches and verdict.stl == "F enter(a)"


def test_verdict_from_prose_with_correction() -> None:
    verdict = parse_semantic_verdict("No: it skips the bedroom.\nSTL: F enter(bedroom)", "F enter(a)")
    assert not verdict.matches and verdict.stl == "F enter(bedroom)"
