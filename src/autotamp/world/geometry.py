"""Convex regions in 2D and 3D, and the exact operations the monitor and planner need.

A :class:`Polytope` is kept in half-space form ``A p <= b`` with unit-length rows of ``A``, so
that ``b - A p`` measures distance to each facet, plus its vertices (for drawing and for exact
Minkowski sums).  Regions are axis-aligned boxes (2D or 3D) or convex polygons (2D).

Robot extent is an axis-aligned box of half-sizes ``h`` centred on the robot.  Its support in
direction ``a`` is ``sum_j |a_j| h_j``, which gives exact erosion and dilation:

- ``P (-) B = {p : a_i.p <= b_i - h_B(a_i)}`` for every facet ``i`` (the robot fits inside);
- ``P (+) B``: the facet normals of a Minkowski sum of two convex polygons are the union of
  both normal sets, so ``P (+) B = {p : n.p <= h_P(n) + h_B(n)}`` over the facet normals of P and
  the axis directions ``+-e_j``; exact in 2D and for boxes in 3D.

A scalar ``margin`` moves every facet outward (or inward) by that distance along its normal.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["Polytope", "Extent", "as_extent", "AXES"]

Extent = tuple[float, ...]
"""Half-sizes of the robot's axis-aligned bounding box, one per dimension."""

_TOL = 1e-9

AXES = ("x", "y", "z")
"""Axis names, in order, as bounds and messages spell them."""


def as_extent(extent: float | ArrayLike, dim: int) -> NDArray[np.float64]:
    """A half-size vector of length ``dim`` from a scalar or a sequence."""
    h = np.broadcast_to(np.asarray(extent, dtype=float), (dim,)).copy()
    if np.any(h < 0) or not np.all(np.isfinite(h)):
        raise ValueError(f"robot extent must be finite and non-negative, got {h.tolist()}")
    return h


def _box_vertices(lo: NDArray[np.float64], hi: NDArray[np.float64]) -> NDArray[np.float64]:
    if lo.size == 2:
        return np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
    corners = np.array(np.meshgrid(*zip(lo, hi), indexing="ij")).reshape(lo.size, -1).T
    return corners


@dataclass(frozen=True)
class Polytope:
    """A bounded convex region ``{p : A p <= b}`` with unit-norm rows, and its vertices.

    Build one with :meth:`box` or :meth:`polygon`; both check that the region has an interior.
    """

    normals: tuple[tuple[float, ...], ...]
    offsets: tuple[float, ...]
    corners: tuple[tuple[float, ...], ...]
    is_box: bool = False

    # -- construction ---------------------------------------------------------------------------
    @classmethod
    def box(cls, lo: ArrayLike, hi: ArrayLike) -> Polytope:
        """The axis-aligned box ``lo <= p <= hi`` (2D or 3D)."""
        lo_a, hi_a = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        if lo_a.shape != hi_a.shape or lo_a.ndim != 1 or lo_a.size not in (2, 3):
            raise ValueError(f"a box needs two corners of equal dimension 2 or 3, got {lo!r}, {hi!r}")
        if not (np.all(np.isfinite(lo_a)) and np.all(np.isfinite(hi_a))):
            raise ValueError("box corners must be finite")
        if np.any(hi_a - lo_a <= _TOL):
            raise ValueError(f"box {lo_a.tolist()}..{hi_a.tolist()} is degenerate: every max must exceed its min")
        eye = np.eye(lo_a.size)
        normals = np.vstack([eye, -eye])
        offsets = np.concatenate([hi_a, -lo_a])
        return cls(_rows(normals), tuple(offsets.tolist()), _rows(_box_vertices(lo_a, hi_a)), is_box=True)

    @classmethod
    def from_bounds(cls, bounds: ArrayLike) -> Polytope:
        """The box written ``(xmin, xmax, ymin, ymax(, zmin, zmax))``, as scenario files write it.

        A ValueError names the first axis whose bounds are out of order.
        """
        values = np.asarray(bounds, dtype=float)
        if values.ndim != 1 or values.size not in (4, 6):
            raise ValueError(
                f"a box needs 4 numbers (xmin, xmax, ymin, ymax) or 6 (with zmin, zmax), got {values.size}"
            )
        lo, hi = values[0::2], values[1::2]
        for axis, a, b in zip(AXES, lo, hi):
            if not (np.isfinite(a) and np.isfinite(b)):
                raise ValueError(f"{axis} bounds must be finite numbers")
            if a >= b:
                raise ValueError(f"{axis}min {a:g} >= {axis}max {b:g}; swap or correct them")
        return cls.box(lo, hi)

    @classmethod
    def wall(cls, segment: ArrayLike, half_width: float) -> Polytope:
        """An axis-aligned wall segment ``(x0, x1, y0, y1)`` thickened by ``half_width`` across it.

        One pair of coordinates must be equal: ``x0 == x1`` is a vertical wall (thickened in x),
        ``y0 == y1`` a horizontal one (thickened in y).  The wall is not extended along its length.
        """
        x0, x1, y0, y1 = (float(v) for v in np.asarray(segment, dtype=float).reshape(4))
        if not half_width > 0:
            raise ValueError(f"wall half_width must be positive, got {half_width:g}")
        text = f"({x0:g}, {x1:g}, {y0:g}, {y1:g})"
        if x0 == x1 and y0 == y1:
            raise ValueError(f"wall segment {text} has zero length; give two different end points")
        if x0 == x1:
            lo, hi = (x0 - half_width, min(y0, y1)), (x0 + half_width, max(y0, y1))
        elif y0 == y1:
            lo, hi = (min(x0, x1), y0 - half_width), (max(x0, x1), y0 + half_width)
        else:
            raise ValueError(
                f"wall segment {text} is not axis-aligned; make x0 == x1 (vertical) or y0 == y1 (horizontal)"
            )
        # Round away the binary noise of x +- half_width (1.9 rather than 1.9000000000000001).
        return cls.box(np.round(lo, 12), np.round(hi, 12))

    @classmethod
    def polygon(cls, vertices: ArrayLike) -> Polytope:
        """The convex polygon through ``vertices`` (2D, either orientation, no repeats)."""
        v = np.asarray(vertices, dtype=float)
        if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
            raise ValueError("a polygon needs at least three 2D vertices")
        if not np.all(np.isfinite(v)):
            raise ValueError("polygon vertices must be finite")
        area2 = float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))
        if abs(area2) <= _TOL:
            raise ValueError("polygon is degenerate: its vertices enclose no area")
        if area2 < 0:  # make it counter-clockwise
            v = v[::-1].copy()
        edges = np.roll(v, -1, axis=0) - v
        lengths = np.linalg.norm(edges, axis=1)
        if np.any(lengths <= _TOL):
            raise ValueError("polygon has a repeated vertex")
        following = np.roll(edges, -1, axis=0)
        turns = edges[:, 0] * following[:, 1] - edges[:, 1] * following[:, 0]
        if np.any(turns < -_TOL * lengths * np.roll(lengths, -1)):
            raise ValueError("polygon is not convex: list the vertices of a convex shape in order")
        normals = np.column_stack([edges[:, 1], -edges[:, 0]]) / lengths[:, None]
        offsets = np.einsum("ij,ij->i", normals, v)
        return cls(_rows(normals), tuple(offsets.tolist()), _rows(v))

    # -- arrays ---------------------------------------------------------------------------------
    @cached_property
    def A(self) -> NDArray[np.float64]:
        return np.array(self.normals, dtype=float)

    @cached_property
    def b(self) -> NDArray[np.float64]:
        return np.array(self.offsets, dtype=float)

    @cached_property
    def vertices(self) -> NDArray[np.float64]:
        return np.array(self.corners, dtype=float)

    @property
    def dim(self) -> int:
        return len(self.normals[0])

    @cached_property
    def lower(self) -> NDArray[np.float64]:
        """Lower corner of the bounding box."""
        return self.vertices.min(axis=0)

    @cached_property
    def upper(self) -> NDArray[np.float64]:
        """Upper corner of the bounding box."""
        return self.vertices.max(axis=0)

    @property
    def bounds(self) -> tuple[float, ...]:
        """Bounding box ``(xmin, xmax, ymin, ymax(, zmin, zmax))``: the box itself for a box."""
        return tuple(float(v) for pair in zip(self.lower, self.upper) for v in pair)

    def within(self, other: Polytope, tol: float = _TOL) -> bool:
        """Whether this convex region lies inside ``other`` (every vertex does)."""
        return bool(np.all(other.contains(self.vertices, tol)))

    @property
    def center(self) -> NDArray[np.float64]:
        return self.vertices.mean(axis=0)

    # -- measures -------------------------------------------------------------------------------
    def support(self, direction: ArrayLike) -> float:
        """``max_{p in P} direction . p``."""
        return float(np.max(self.vertices @ np.asarray(direction, dtype=float)))

    def depth(self, points: ArrayLike) -> NDArray[np.float64] | float:
        """Signed depth ``min_i (b_i - a_i . p)``: positive inside, zero on the boundary."""
        p = np.asarray(points, dtype=float)
        values = self.b - p @ self.A.T
        return values.min(axis=-1)

    def beyond(self, point: ArrayLike, tol: float = 0.0) -> NDArray[np.bool_]:
        """Which facets ``point`` lies on or beyond (within ``tol``); any one: it is not inside."""
        return self.b - self.A @ np.asarray(point, dtype=float) <= tol

    def contains(self, points: ArrayLike, tol: float = _TOL) -> NDArray[np.bool_] | bool:
        """Whether each point lies in the closed region (within ``tol``)."""
        return np.asarray(self.depth(points)) >= -tol

    # -- Minkowski operations with the robot's box --------------------------------------------
    def shrunk(self, extent: float | ArrayLike = 0.0, margin: float = 0.0) -> Polytope:
        """Where the robot's centre may be for its whole box (eroded by ``margin`` more) to fit inside.

        The result may be empty (check :attr:`is_empty`); its corners are then meaningless.
        """
        h = as_extent(extent, self.dim)
        offsets = self.b - np.abs(self.A) @ h - margin
        if self.is_box:
            lo, hi = self.lower + h + margin, self.upper - h - margin
            corners = _box_vertices(lo, np.maximum(hi, lo))
        else:
            corners = _polygon_from_halfspaces(self.A, offsets)
        return Polytope(self.normals, tuple(offsets.tolist()), _rows(corners), self.is_box)

    def grown(self, extent: float | ArrayLike = 0.0, margin: float = 0.0) -> Polytope:
        """Where the robot's centre is when its box, grown by ``margin``, touches the region."""
        h = as_extent(extent, self.dim)
        if self.is_box:  # the box's own facets are the only ones
            return Polytope.box(self.lower - h - margin, self.upper + h + margin)
        eye = np.eye(self.dim)
        normals = np.vstack([self.A, eye, -eye])
        # Keep each direction once (boxes already have the axis normals).
        _, first = np.unique(np.round(normals, 12), axis=0, return_index=True)
        normals = normals[np.sort(first)]
        offsets = self.vertices @ normals.T
        offsets = offsets.max(axis=0) + np.abs(normals) @ h + margin
        corners = _polygon_from_halfspaces(normals, offsets)
        return Polytope(_rows(normals), tuple(offsets.tolist()), _rows(corners))

    @cached_property
    def is_empty(self) -> bool:
        """Whether no point satisfies every half-space (after a shrink)."""
        if self.is_box:
            return bool(np.any(self.upper - self.lower <= 0) or np.any(self.depth(self.center) < -_TOL))
        return len(self.corners) < 3 or bool(np.any(self.depth(self.vertices) < -1e-7))

    # -- segments -------------------------------------------------------------------------------
    def segment_overlap(self, start: ArrayLike, end: ArrayLike) -> tuple[float, float] | None:
        """Parameter range ``[s0, s1]`` within ``[0, 1]`` where ``start + s (end - start)`` lies in P.

        Exact clipping of a segment by each half-space (Liang-Barsky); None when they miss.
        """
        p0, p1 = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
        d = p1 - p0
        num = self.b - self.A @ p0  # need  (A d) s <= num
        den = self.A @ d
        s0, s1 = 0.0, 1.0
        for n_i, d_i in zip(num, den):
            if abs(d_i) <= 1e-15:
                if n_i < -_TOL:
                    return None
                continue
            s = n_i / d_i
            if d_i > 0:
                s1 = min(s1, s)
            else:
                s0 = max(s0, s)
            if s0 > s1 + 1e-12:
                return None
        return float(s0), float(max(s0, s1))

    def intersects_segment(self, start: ArrayLike, end: ArrayLike) -> bool:
        return self.segment_overlap(start, end) is not None

    def __repr__(self) -> str:
        if self.is_box:
            return f"Polytope.box({self.lower.tolist()}, {self.upper.tolist()})"
        return f"Polytope.polygon({self.vertices.tolist()})"


def _rows(array: NDArray[np.float64]) -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(float(x) for x in row) for row in array)


def _polygon_from_halfspaces(A: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Vertices (counter-clockwise) of the 2D polygon ``A p <= b``; fewer than 3 when empty."""
    points = []
    for i in range(len(b)):
        for j in range(i + 1, len(b)):
            det = A[i, 0] * A[j, 1] - A[i, 1] * A[j, 0]
            if abs(det) < 1e-12:
                continue
            p = np.linalg.solve(A[[i, j]], b[[i, j]])
            if np.all(A @ p <= b + 1e-9):
                points.append(p)
    if len(points) < 3:
        return np.array(points).reshape(-1, 2)
    pts = np.unique(np.round(np.array(points), 12), axis=0)
    centre = pts.mean(axis=0)
    order = np.argsort(np.arctan2(pts[:, 1] - centre[1], pts[:, 0] - centre[0]))
    return pts[order]
