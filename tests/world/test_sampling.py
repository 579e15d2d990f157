"""Case draws: seeded, inside their boxes, and never where an agent may not stand."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from autotamp.world.files import list_scenarios, load_scenario
from autotamp.world.geometry import Polytope
from autotamp.world.model import DrawRule
from autotamp.world.sampling import DRAW_CLEARANCE, SamplingError, draw, draws, is_clear, sample_case

SCENARIOS = {name: load_scenario(name) for name in list_scenarios()}


@pytest.mark.parametrize("name", sorted(SCENARIOS))
@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_draws_are_clear_inside_their_boxes_and_apart(name: str, seed: int) -> None:
    scenario = SCENARIOS[name]
    case = draw(scenario, seed)
    rule = next(r for r in scenario.sampling if r.name == case.rule)
    drawn = case.apply(scenario)
    avoided = [r for r in scenario.regions if r.obstacle or r.kind in rule.clear_of]
    for goal in (False, True):
        points = [(a.name, a.goal if goal else a.start) for a in drawn.agents]
        for (agent_name, point), nominal in zip(points, scenario.agents):
            if point is None:
                continue
            assert scenario.fits(agent_name, point)
            assert scenario.touched(agent_name, point, avoided) is None
            # keeps more than any planner margin from touching, so the draw itself can be planned
            assert all(scenario.inflated(r, agent_name).depth(point) < -DRAW_CLEARANCE for r in avoided)
            area = rule.area(nominal, goal)
            expected = nominal.goal if goal else nominal.start
            assert bool(area.contains(point)) if area is not None else point == expected
        for i, (a, p) in enumerate(points):
            for b, q in points[:i]:
                if p is not None and q is not None:
                    assert np.any(np.abs(np.subtract(p, q)) >= scenario.separation(a, b) + DRAW_CLEARANCE)


def test_draws_are_reproducible_and_differ_by_seed() -> None:
    house = SCENARIOS["houseworld"]
    assert draw(house, 7) == draw(house, 7)
    assert draw(house, 7, "A").starts != draw(house, 8, "A").starts
    assert sample_case(house, 7, "B") == draw(house, 7, "B").apply(house)


def test_draws_take_the_rules_in_turn() -> None:
    cases = draws(SCENARIOS["houseworld"], 5, seed=3)
    assert [c.rule for c in cases] == ["A", "B", "A", "B", "A"]
    assert [c.seed for c in cases] == [(3, k) for k in range(5)]
    assert len({c.starts for c in cases}) == 5


def test_the_published_houseworld_boxes_reach_into_the_inflated_walls() -> None:
    """The reference drew starts up to 1.41; the walls grown by extent and bloat start at 1.345."""
    house = SCENARIOS["houseworld"]
    rule = house.sampling[0]
    rng = np.random.default_rng(0)
    area = rule.start_area("robot")
    raw = area.lower + rng.random((500, 2)) * (area.upper - area.lower)
    blocked = [p for p in raw if not is_clear(house, "robot", p, rule)]
    assert len(blocked) > 50  # a sizeable share of published draws would start touching a wall
    for case in draws(house, 200, seed=1):
        x, y = case.starts[0]
        assert x < 1.345 or case.rule == "B"
        assert house.touched("robot", (x, y)) is None


def test_an_impossible_box_fails_after_bounded_attempts() -> None:
    house = SCENARIOS["houseworld"]
    inside_wall = DrawRule("W", starts=(("robot", Polytope.from_bounds([1.4, 1.5, 0, 0.5])),))
    stuck = replace(house, sampling=(inside_wall,))
    with pytest.raises(
        SamplingError,
        match=(
            r"^houseworld: rule 'W': no clear start for robot in 50 draws within x: \[1.4, 1.5\], y: \[0, 0.5\]; "
            r"enlarge the box or move it away from obstacles$"
        ),
    ):
        draw(stuck, 0, attempts=50)


def test_rules_are_found_by_name_or_index_and_missing_ones_are_reported() -> None:
    house = SCENARIOS["houseworld"]
    assert draw(house, 1, "b").rule == "B" and draw(house, 1, 0).rule == "A"
    with pytest.raises(SamplingError, match="no sampling rule 'C'; known: A, B"):
        draw(house, 1, "C")
    with pytest.raises(SamplingError, match="has no sampling rules"):
        draw(replace(house, sampling=()), 1)
