"""Polytope operations against shapely and hand-computed cases."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from shapely.affinity import translate
from shapely.geometry import LineString, MultiPoint, Point
from shapely.geometry import Polygon as ShapelyPolygon

from autotamp.world.geometry import Polytope

coordinate = st.floats(-5, 5, allow_nan=False).map(lambda v: round(v, 3))
point2 = st.tuples(coordinate, coordinate)


@st.composite
def convex_polygons(draw: st.DrawFn) -> tuple[Polytope, ShapelyPolygon]:
    """A random convex polygon (the hull of random points), as a Polytope and as shapely's."""
    points = draw(st.lists(point2, min_size=3, max_size=8, unique=True))
    hull = MultiPoint(points).convex_hull
    assume(isinstance(hull, ShapelyPolygon) and hull.area > 0.5)
    hull = shapely.simplify(hull, 0)  # drop collinear vertices
    vertices = list(hull.exterior.coords)[:-1]
    return Polytope.polygon(vertices), hull


@st.composite
def boxes(draw: st.DrawFn) -> tuple[Polytope, ShapelyPolygon]:
    x0, x1 = sorted(draw(st.lists(coordinate, min_size=2, max_size=2, unique=True)))
    y0, y1 = sorted(draw(st.lists(coordinate, min_size=2, max_size=2, unique=True)))
    assume(x1 - x0 > 0.05 and y1 - y0 > 0.05)
    return Polytope.from_bounds([x0, x1, y0, y1]), shapely.box(x0, y0, x1, y1)


regions = convex_polygons() | boxes()
extents = st.tuples(st.floats(0, 1), st.floats(0, 1)).map(lambda h: (round(h[0], 3), round(h[1], 3)))


def _as_shapely(polytope: Polytope) -> ShapelyPolygon:
    return ShapelyPolygon(polytope.vertices)


def _robot_corners(extent: tuple[float, float]) -> list[tuple[float, float]]:
    hx, hy = extent
    return [(sx * hx, sy * hy) for sx in (-1, 1) for sy in (-1, 1)]


@settings(max_examples=150, deadline=None)
@given(regions, st.lists(point2, min_size=1, max_size=20))
def test_point_in_region_matches_shapely(
    region: tuple[Polytope, ShapelyPolygon], points: list[tuple[float, float]]
) -> None:
    polytope, shape = region
    for p in points:
        if shape.exterior.distance(Point(p)) < 1e-6:
            continue  # on the boundary: both say inside within tolerance, not worth comparing
        assert bool(polytope.contains(p)) == shape.contains(Point(p))


@settings(max_examples=150, deadline=None)
@given(regions, st.lists(point2, min_size=1, max_size=20))
def test_depth_is_the_distance_to_the_boundary_inside(
    region: tuple[Polytope, ShapelyPolygon], points: list[tuple[float, float]]
) -> None:
    polytope, shape = region
    for p in points:
        depth = float(polytope.depth(p))
        if shape.contains(Point(p)):
            assert depth == pytest.approx(shape.exterior.distance(Point(p)), abs=1e-9)
        elif shape.exterior.distance(Point(p)) > 1e-6:
            assert depth < 0


@settings(max_examples=200, deadline=None)
@given(regions, point2, point2)
def test_segment_overlap_matches_shapely_intersection(
    region: tuple[Polytope, ShapelyPolygon], start: tuple[float, float], end: tuple[float, float]
) -> None:
    polytope, shape = region
    assume(start != end)
    overlap = polytope.segment_overlap(start, end)
    clipped = shape.intersection(LineString([start, end]))
    if clipped.is_empty:
        assert overlap is None
        return
    if clipped.length < 1e-9:
        return  # touches at one point: either answer is exact enough
    assert isinstance(clipped, LineString)
    assert overlap is not None
    p0, p1 = np.asarray(start), np.asarray(end)
    ours = sorted([tuple(p0 + s * (p1 - p0)) for s in overlap])
    theirs = sorted(clipped.coords)
    np.testing.assert_allclose(ours, theirs, atol=1e-7)


@settings(max_examples=100, deadline=None)
@given(regions, extents, st.floats(0, 0.5))
def test_grown_is_the_minkowski_sum_with_the_robot_box(
    region: tuple[Polytope, ShapelyPolygon], extent: tuple[float, float], margin: float
) -> None:
    polytope, shape = region
    minkowski = shapely.union_all([translate(shape, dx, dy) for dx, dy in _robot_corners(extent)]).convex_hull
    grown = polytope.grown(extent)
    assert _as_shapely(grown).symmetric_difference(minkowski).area < 1e-8 * (1 + minkowski.area)
    # A margin moves every facet outward by that distance.
    wider = polytope.grown(extent, margin)
    np.testing.assert_allclose(wider.b, grown.b + margin)


@settings(max_examples=100, deadline=None)
@given(regions, extents)
def test_shrunk_is_where_the_whole_robot_box_fits(
    region: tuple[Polytope, ShapelyPolygon], extent: tuple[float, float]
) -> None:
    polytope, shape = region
    erosion = shapely.intersection_all([translate(shape, -dx, -dy) for dx, dy in _robot_corners(extent)])
    shrunk = polytope.shrunk(extent)
    if erosion.is_empty or erosion.area < 1e-9:
        assert shrunk.is_empty or _as_shapely(shrunk).area < 1e-6
        return
    assert not shrunk.is_empty
    assert _as_shapely(shrunk).symmetric_difference(erosion).area < 1e-8 * (1 + erosion.area)


def test_box_depth_contains_and_grown_by_hand() -> None:
    room = Polytope.from_bounds([0, 2, 0, 1])
    assert room.depth((1, 0.5)) == pytest.approx(0.5)
    assert room.depth((3, 0.5)) == pytest.approx(-1.0)
    assert room.contains((2, 1)) and not room.contains((2.01, 1))
    assert room.grown((0.1, 0.2), 0.05).bounds == pytest.approx((-0.15, 2.15, -0.25, 1.25))
    assert room.shrunk((0.1, 0.2), 0.05).bounds == pytest.approx((0.15, 1.85, 0.25, 0.75))
    assert room.shrunk(0.6).is_empty


def test_boxes_in_3d_grow_and_shrink_on_every_axis() -> None:
    window = Polytope.from_bounds([4.8, 5.2, 2.6, 3.4, 1.6, 2.4])
    assert window.dim == 3
    assert window.shrunk(0.1).bounds == pytest.approx((4.9, 5.1, 2.7, 3.3, 1.7, 2.3))
    assert window.grown(0.1, 0.05).bounds == pytest.approx((4.65, 5.35, 2.45, 3.55, 1.45, 2.55))
    assert window.contains((5, 3, 2)) and not window.contains((5, 3, 2.5))


def test_wall_segments_thicken_across_only() -> None:
    assert Polytope.wall([2, 2, 1, 4], 0.1).bounds == pytest.approx((1.9, 2.1, 1, 4))
    assert Polytope.wall([4, 2, 4, 4], 0.1).bounds == pytest.approx((2, 4, 3.9, 4.1))
    assert Polytope.wall([-1.5, -1.5, -1.5, 1.5], 0.05).bounds == (-1.55, -1.45, -1.5, 1.5)


@pytest.mark.parametrize(
    ("segment", "message"),
    [
        ((0, 1, 2, 3), "is not axis-aligned; make x0 == x1 (vertical) or y0 == y1 (horizontal)"),
        ((1, 1, 2, 2), "has zero length"),
    ],
)
def test_bad_wall_segments_say_why(segment: tuple[float, ...], message: str) -> None:
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        Polytope.wall(segment, 0.1)


@pytest.mark.parametrize(
    ("bounds", "message"),
    [
        ([1.2, 0.8, 0, 1], "xmin 1.2 >= xmax 0.8; swap or correct them"),
        ([0, 1, 3, 3], "ymin 3 >= ymax 3; swap or correct them"),
        ([0, 1, 0, 1, 2, 1], "zmin 2 >= zmax 1; swap or correct them"),
        ([0, 1, 0], "a box needs 4 numbers"),
    ],
)
def test_bad_bounds_name_the_axis(bounds: list[float], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        Polytope.from_bounds(bounds)


def test_bounds_round_trip_and_within() -> None:
    box = Polytope.from_bounds([-1.2, -0.8, -1.4, -0.7])
    assert box.bounds == (-1.2, -0.8, -1.4, -0.7)
    assert Polytope.from_bounds(box.bounds) == box
    workspace = Polytope.from_bounds([-1.5, 1.5, -1.5, 1.5])
    assert box.within(workspace) and not workspace.within(box)
    triangle = Polytope.polygon([(0, 0), (2, 0), (0, 2)])
    assert triangle.bounds == (0, 2, 0, 2)
    assert not triangle.is_box


def test_polygons_reject_non_convex_and_degenerate_shapes() -> None:
    with pytest.raises(ValueError, match="not convex"):
        Polytope.polygon([(0, 0), (2, 0), (1, 0.5), (2, 2), (0, 2)])
    with pytest.raises(ValueError, match="degenerate"):
        Polytope.polygon([(0, 0), (1, 1), (2, 2)])
