"""Positions on the map (:mod:`autotamp.translate.offline.positions`): which words become a position,
and which places a position picks, on boxes placed by hypothesis."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from autotamp.translate.offline.lexicon import Kind, Position
from autotamp.translate.offline.positions import PositionError, mark_positions, placed
from autotamp.translate.offline.scene import Place, scene_of
from autotamp.translate.offline.text import tokenise
from autotamp.world.files import load_scenario
from autotamp.world.geometry import Polytope
from autotamp.world.model import Region

WORKSPACE = Polytope.box([0, 0], [10, 10])


def _marked(text: str, scenario: str = "chip-env1") -> list[tuple[Kind, str]]:
    tokens = mark_positions(tokenise(text, scene_of(load_scenario(scenario)).lexicon))
    return [(t.kind, t.text) for t in tokens if t.kind is not Kind.SEP]


@pytest.mark.parametrize(("text", "position"), [
    ("the upper left goal", "upper left"),
    ("the goal on the right hand side", "on the right hand side"),
    ("every goal along the top wall", "along the top wall"),
    ("the top wall", "top"),
    ("goal 2 at the bottom", "at the bottom"),
])
def test_a_position_describing_a_place_is_one_comparative(text: str, position: str) -> None:
    assert (Kind.COMPARE, position) in _marked(text)


@pytest.mark.parametrize("text", ["you have left it", "reach goal 1 within 10 s tops", "turn right"])
def test_a_position_word_elsewhere_is_not_a_position(text: str) -> None:
    assert all(kind is not Kind.COMPARE for kind, _ in _marked(text))


def _place(name: str, x: float, y: float) -> Place:
    region = Region(name=name, shape=Polytope.box([x - 0.1, y - 0.1], [x + 0.1, y + 0.1]), kind="goal")
    return Place(region, 0, None, frozenset({"goal"}), "blue", 0.04)


coordinate = st.floats(0.5, 9.5)


@given(st.lists(st.tuples(coordinate, coordinate), min_size=1, max_size=6, unique=True))
def test_many_keeps_exactly_the_places_in_that_half(points: list[tuple[float, float]]) -> None:
    places = [_place(f"g{k}", x, y) for k, (x, y) in enumerate(points)]
    left = [p.name for p, (x, _) in zip(places, points) if x < 5]
    if not left:
        with pytest.raises(PositionError):
            placed(places, Position(frozenset({"left"})), True, WORKSPACE, "the left goals")
    else:
        assert [p.name for p in placed(places, Position(frozenset({"left"})), True, WORKSPACE, "x")] == left


@given(st.lists(st.tuples(coordinate, coordinate), min_size=2, max_size=6, unique=True))
def test_one_is_the_farthest_that_way_or_a_question(points: list[tuple[float, float]]) -> None:
    places = [_place(f"g{k}", x, y) for k, (x, y) in enumerate(points)]
    position = Position(frozenset({"top", "right"}))
    try:
        [chosen] = placed(places, position, False, WORKSPACE, "the upper right goal")
    except PositionError:
        return
    x, y = points[int(chosen.name[1:])]
    assert x > 5 and y > 5  # in the upper right quarter, and ahead of every other place there by a tenth of
    assert all((x + y) - (px + py) >= 0.5 - 1e-9  # the half-width (5 m): 0.5 m in x + y
               for px, py in points if (px, py) != (x, y) and px > 5 and py > 5)
