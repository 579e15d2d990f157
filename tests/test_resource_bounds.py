"""Resource bounds: huge inputs end within their limit with a plan, a proof of none, a time-out or a refusal.

The heavy cases (``resource_cases.CASES``) each run in a fresh process, timed, with their peak
memory read; the refusals of the size guards are checked directly, fast.
"""

from __future__ import annotations

import pytest

from autotamp.planner import SolveOptions, plan
from autotamp.planner.build import EncodingSettings, PlanModel
from autotamp.planner.prepare import (
    MAX_BINARIES,
    MAX_SPEC_ATOMS,
    ModelTooLarge,
    check_spec_size,
    estimate_size,
    prepare_parts,
)
from autotamp.stl.check import check
from autotamp.stl.parser import MAX_DEPTH, parse
from autotamp.translate.offline import MAX_INSTRUCTION_CHARS, TranslationError, translate
from autotamp.world.files import list_scenarios, load_scenario
from resource_cases import CASES, MEMORY_MB, measure


@pytest.mark.slow
@pytest.mark.parametrize("name", list(CASES))
def test_a_huge_input_ends_in_time_and_memory_with_a_plan_a_timeout_or_a_refusal(name: str) -> None:
    case = measure(name)
    assert case.kind in ("plan", "infeasible", "timeout", "refused"), case
    assert case.seconds <= case.limit_s, case
    assert case.peak_mb < MEMORY_MB, case
    assert case.detail and "\n" not in case.detail and "Traceback" not in case.detail


@pytest.mark.parametrize(
    "text",
    [
        "(" * 500 + "enter(kitchen)" + ")" * 500,
        "!" * 500 + "enter(kitchen)",
        "F[0,1] " * 500 + "enter(kitchen)",
        " U[0,1] ".join(["enter(kitchen)"] * 500),
        " -> ".join(["enter(kitchen)"] * 500),
        "".join("(enter(kitchen) & " for _ in range(500)) + "enter(bedroom)" + ")" * 500,
    ],
)
def test_a_spec_nested_500_deep_is_one_line_error_not_a_recursion_error(text: str) -> None:
    house = load_scenario("houseworld")
    result = check(text, house.region_names, house.agent_names)
    assert not result.valid and f"more than {MAX_DEPTH} levels" in result.errors[0].message
    answer = plan(house, text, SolveOptions(time_limit=5))
    assert answer.status == "error" and "nested too deeply" in answer.message and "\n" not in answer.message


def test_a_spec_at_the_depth_limit_still_parses() -> None:
    parse("!" * (MAX_DEPTH - 1) + "enter(kitchen)")


def test_a_spec_above_the_atom_bound_is_refused_before_it_is_prepared() -> None:
    house = load_scenario("houseworld")
    spec = parse(" & ".join(["F[0,50] enter(kitchen)"] * (MAX_SPEC_ATOMS + 1)))
    with pytest.raises(ModelTooLarge, match=f"{MAX_SPEC_ATOMS + 1} atoms .* above the limit of {MAX_SPEC_ATOMS} atoms"):
        check_spec_size(spec)
    answer = plan(house, spec, SolveOptions(time_limit=5))
    assert answer.status == "error" and "split the task" in answer.message


def test_every_built_in_task_is_far_inside_the_model_bound() -> None:
    for name in list_scenarios():
        world = load_scenario(name)
        if world.reference_spec:
            formula = check(world.reference_spec, world.region_names, world.agent_names).formula
            assert formula is not None
            parts = [ready for _, ready in prepare_parts(formula, world)]
            assert estimate_size(world, parts, world.settings.segments).binaries < MAX_BINARIES / 10, name


def test_the_estimate_bounds_the_built_model() -> None:
    rover = load_scenario("rover")
    formula = check(rover.reference_spec, rover.region_names, rover.agent_names).formula
    assert formula is not None
    parts = [ready for _, ready in prepare_parts(formula, rover)]
    built = PlanModel(rover, parts, EncodingSettings(segments=10)).size
    estimate = estimate_size(rover, parts, 10)
    assert built["binaries"] <= estimate.binaries <= 4 * built["binaries"]
    assert built["rows"] <= estimate.rows <= 4 * built["rows"]


def test_a_model_above_the_bound_is_refused_before_it_is_built_saying_how_to_shrink_it() -> None:
    house = load_scenario("houseworld")
    formula = check("F[0,50] enter(kitchen)", house.region_names, house.agent_names).formula
    assert formula is not None
    parts = [ready for _, ready in prepare_parts(formula, house)]
    with pytest.raises(ModelTooLarge, match=r"would be too large: about [\d,]+ binaries .* fewer segments"):
        PlanModel(house, parts, EncodingSettings(segments=20_000))


def test_an_instruction_above_the_length_bound_is_refused_at_once() -> None:
    with pytest.raises(TranslationError, match=f"more than {MAX_INSTRUCTION_CHARS:,}"):
        translate("go to the kitchen " * 1000, load_scenario("houseworld"))
