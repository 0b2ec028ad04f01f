"""Planar geometry: regions and obstacles, containment, distances, signed distance, crossings.

One module serves planning (cell labels, free space), control (obstacle
distances and the paper's virtual robot), verification (the word of a
continuous trajectory) and robustness (signed distances).

Regions are *closed* sets: a point on the boundary is inside.  Circles are
handled analytically, so they are exact (shapely would approximate them by
polygons).  Rectangles and polygons with few edges get their crossings and
boundary distances from numpy, edge by edge, with exact orientation signs
(the same answers as GEOS, which tests/test_geometry.py checks; where a
segment runs within a few ulps of an edge along its length, or a sample lies
within a few ulps of a vertex, GEOS's overlay, which snaps, can still count
differently); large
polygons, grown regions and polygon containment go through shapely 2
(vectorised GEOS).

Examples
--------
>>> from ltlkit.geometry import Region
>>> room = Region("room", rect=[[0, 2], [0, 1]])
>>> room.contains([[1, 0.5], [2, 1], [3, 0]]).tolist()
[True, True, False]
>>> room.signed_distance([[1, 0.5], [3, 0]]).tolist()
[0.5, -1.0]
>>> seg, t = room.crossings([[-1, 0.5], [1, 0.5], [3, 0.5]])
>>> seg.tolist(), t.tolist()
([0, 1], [0.5, 0.5])
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from .errors import GeometryError

__all__ = ["Region", "as_points", "refine_at_crossings"]


def as_points(points, *, what: str = "points") -> np.ndarray:
    """Points as a finite ``(n, 2)`` float array (one point may be given as a pair).

    Raises
    ------
    GeometryError
        If the input is not a list of finite ``(x, y)`` pairs.
    """
    try:
        arr = np.asarray(points, dtype=float)
    except (TypeError, ValueError) as err:
        raise GeometryError(f"{what} must be (x, y) pairs of numbers") from err
    if arr.ndim == 1 and arr.shape == (2,):
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise GeometryError(f"{what} must be (x, y) pairs, got an array of shape {arr.shape}")
    if not np.isfinite(arr).all():
        raise GeometryError(f"{what} must be finite, got {arr[~np.isfinite(arr).all(axis=1)][0].tolist()}")
    return arr


def _finite(value, where: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError) as err:
        raise GeometryError(f"{where} must be a number, got {value!r}") from err
    if not math.isfinite(v):
        raise GeometryError(f"{where} must be finite, got {v}")
    return v


@dataclass(frozen=True)
class Region:
    """A closed named area: a rectangle, a simple polygon or a disc.

    Parameters
    ----------
    name : str or None
        The atomic proposition that holds inside the region (None for an obstacle).
    rect : ((xmin, xmax), (ymin, ymax)), optional
    polygon : sequence of (x, y), optional
        A simple polygon (no self-intersection), at least three vertices.
    circle : ((cx, cy), radius), optional
        Exactly one of ``rect``, ``polygon`` and ``circle`` is given.

    Raises
    ------
    GeometryError
        If the shape is missing, doubly given, degenerate, not finite or self-intersecting.

    Examples
    --------
    >>> disc = Region("pad", circle=((0, 0), 1))
    >>> disc.distance([[3, 0]]).tolist(), disc.closest([[3, 0]]).tolist()
    ([2.0], [[1.0, 0.0]])
    >>> Region(polygon=[(0, 0), (1, 1), (1, 0), (0, 1)])
    Traceback (most recent call last):
    ...
    ltlkit.errors.GeometryError: region None: the polygon is not simple (Self-intersection[0.5 0.5])
    """

    name: str | None = None
    rect: tuple | None = None
    polygon: tuple | None = None
    circle: tuple | None = None
    _grown: Any = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        given = [k for k in ("rect", "polygon", "circle") if getattr(self, k) is not None]
        if len(given) != 1 and self._grown is None:
            raise GeometryError(f"region {self.name!r} needs exactly one of rect, polygon or circle")
        where = f"region {self.name!r}"
        if self.rect is not None:
            try:
                (x0, x1), (y0, y1) = self.rect
            except (TypeError, ValueError) as err:
                raise GeometryError(f"{where}: rect must be [[xmin, xmax], [ymin, ymax]]") from err
            x0, x1, y0, y1 = (_finite(v, f"{where}: rect") for v in (x0, x1, y0, y1))
            if not (x0 < x1 and y0 < y1):
                raise GeometryError(f"{where}: rect must be [[xmin, xmax], [ymin, ymax]] with min < max")
            object.__setattr__(self, "rect", ((x0, x1), (y0, y1)))
        if self.polygon is not None:
            try:
                pts = tuple((_finite(a, f"{where}: polygon"), _finite(b, f"{where}: polygon"))
                            for a, b in self.polygon)
            except (TypeError, ValueError) as err:
                raise GeometryError(f"{where}: a polygon is a list of [x, y] vertices") from err
            if len(pts) < 3:
                raise GeometryError(f"{where}: a polygon needs at least 3 vertices")
            object.__setattr__(self, "polygon", pts)
            import shapely
            if not self.shape.is_valid or self.shape.area <= 0:
                raise GeometryError(f"{where}: the polygon is not simple ({shapely.is_valid_reason(self.shape)})")
        if self.circle is not None:
            try:
                (cx, cy), r = self.circle
            except (TypeError, ValueError) as err:
                raise GeometryError(f"{where}: circle must be [[cx, cy], radius]") from err
            cx, cy, r = (_finite(v, f"{where}: circle") for v in (cx, cy, r))
            if not r > 0:
                raise GeometryError(f"{where}: a circle needs a positive radius")
            object.__setattr__(self, "circle", ((cx, cy), r))

    # -- shape -------------------------------------------------------------------------------

    @cached_property
    def shape(self):
        """The region as a shapely geometry (a disc is approximated by a 64-gon, for drawing only)."""
        import shapely
        if self._grown is not None:
            return self._grown
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            return shapely.box(x0, y0, x1, y1)
        if self.polygon is not None:
            return shapely.Polygon(self.polygon)
        (cx, cy), r = self.circle
        return shapely.Point(cx, cy).buffer(r, quad_segs=16)

    @cached_property
    def _prepared(self):
        import shapely
        shape, boundary = self.shape, self.shape.boundary
        shapely.prepare(shape)
        shapely.prepare(boundary)
        return shape, boundary

    @cached_property
    def _edges(self) -> np.ndarray | None:
        """The boundary's edges as a ``(k, 2, 2)`` array of (start, end), zero-length ones left out;
        None for a disc or a grown region (those go analytically or through shapely)."""
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            ring = np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        elif self.polygon is not None:
            ring = np.array(self.polygon)
        else:
            return None
        edges = np.stack([ring, np.roll(ring, -1, axis=0)], axis=1)
        return edges[(edges[:, 0] != edges[:, 1]).any(axis=1)]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """``(xmin, ymin, xmax, ymax)``."""
        if self.circle is not None:
            (cx, cy), r = self.circle
            return (cx - r, cy - r, cx + r, cy + r)
        return tuple(float(v) for v in self.shape.bounds)

    @property
    def center(self) -> tuple[float, float]:
        """A point well inside the region: the centre of a disc or rectangle, else a polygon's
        representative point (inside even when the polygon is not convex)."""
        if self.circle is not None:
            return self.circle[0]
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            return ((x0 + x1) / 2, (y0 + y1) / 2)
        c = self.shape.centroid if self.shape.contains(self.shape.centroid) else self.shape.representative_point()
        return (float(c.x), float(c.y))

    def grown(self, d: float) -> "Region":
        """The region grown by ``d >= 0`` (its Minkowski sum with a disc of radius ``d``).

        A disc grows exactly; a polygon's rounded corners are approximated by
        chords with 16 segments a quarter circle (at most 0.2 % of ``d`` inside
        the exact set).
        """
        d = _finite(d, "grow distance")
        if d < 0:
            raise GeometryError(f"grow distance must be >= 0, got {d}")
        if d == 0:
            return self
        if self.circle is not None:
            (cx, cy), r = self.circle
            return Region(self.name, circle=((cx, cy), r + d))
        return Region(self.name, _grown=self.shape.buffer(d, quad_segs=16))

    # -- point queries (vectorised) ------------------------------------------------------------

    def contains(self, points) -> np.ndarray:
        """Which points lie in the closed region (boundary included)."""
        pts = as_points(points)
        if self.circle is not None:
            (cx, cy), r = self.circle
            return np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) <= r
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            return (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
        import shapely
        return shapely.intersects_xy(self._prepared[0], pts[:, 0], pts[:, 1])

    def boundary_distance(self, points) -> np.ndarray:
        """The distance from each point to the region's boundary."""
        pts = as_points(points)
        if self.circle is not None:
            (cx, cy), r = self.circle
            return np.abs(np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) - r)
        if self.rect is not None:
            return np.abs(self._rect_signed(pts))
        edges = self._edges
        if edges is not None and len(edges) <= _NUMPY_DISTANCE_EDGES:
            return _boundary_distance(pts, edges)
        import shapely
        return shapely.distance(self._prepared[1], shapely.points(pts))

    def _rect_signed(self, pts: np.ndarray) -> np.ndarray:
        """Exact signed distance to a rectangle (analytic: no GEOS call for the commonest shape)."""
        (x0, x1), (y0, y1) = self.rect
        dx = np.maximum(x0 - pts[:, 0], pts[:, 0] - x1)
        dy = np.maximum(y0 - pts[:, 1], pts[:, 1] - y1)
        outside = np.hypot(np.maximum(dx, 0.0), np.maximum(dy, 0.0))
        return np.where((dx <= 0) & (dy <= 0), -np.maximum(dx, dy), -outside)

    def signed_distance(self, points) -> np.ndarray:
        """Distance to the boundary, positive inside, negative outside, 0 on the boundary.

        It is 1-Lipschitz in the point, which bounds its change along a segment.
        """
        pts = as_points(points)
        if self.circle is not None:
            (cx, cy), r = self.circle
            return r - np.hypot(pts[:, 0] - cx, pts[:, 1] - cy)
        if self.rect is not None:
            return self._rect_signed(pts)
        d = self.boundary_distance(pts)
        return np.where(self.contains(pts), d, -d)

    def distance(self, points) -> np.ndarray:
        """The Euclidean distance from each point to the region (0 inside)."""
        return np.maximum(-self.signed_distance(points), 0.0)

    def point_distance(self, x: float, y: float) -> float:
        """The distance from one point to the region (0 inside), as a float.

        The scalar form of :meth:`distance` for per-step queries (a controller's
        obstacles): plain arithmetic for rectangles and discs, one GEOS call
        for polygons.

        Examples
        --------
        >>> Region(rect=[[0, 1], [0, 1]]).point_distance(4.0, 5.0)
        5.0
        """
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            return math.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1))
        if self.circle is not None:
            (cx, cy), r = self.circle
            return max(math.hypot(x - cx, y - cy) - r, 0.0)
        import shapely
        return float(shapely.distance(self._prepared[0], shapely.Point(float(x), float(y))))

    def closest(self, points) -> np.ndarray:
        """The point of the region nearest each point (the point itself when inside)."""
        pts = as_points(points)
        if self.circle is not None:
            (cx, cy), r = self.circle
            v = pts - (cx, cy)
            n = np.hypot(v[:, 0], v[:, 1])
            scale = np.where(n > r, r / np.maximum(n, 1e-300), 1.0)
            return np.array([cx, cy]) + v * scale[:, None]
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            return np.column_stack([np.clip(pts[:, 0], x0, x1), np.clip(pts[:, 1], y0, y1)])
        import shapely
        out = pts.copy()
        outside = ~self.contains(pts)
        if outside.any():
            lines = shapely.shortest_line(self._prepared[0], shapely.points(pts[outside]))
            out[outside] = shapely.get_coordinates(lines).reshape(-1, 2, 2)[:, 0]
        return out

    # -- polylines ---------------------------------------------------------------------------

    def crossings(self, points) -> tuple[np.ndarray, np.ndarray]:
        """Where the polyline through ``points`` meets the region's boundary between samples.

        A meeting within rounding of a sample (at most :data:`AT_SAMPLE` times
        the segment's scale ``max(1, |a|, |b|, |b - a|)``, in the max norm, from
        the sample) is the sample itself, which :meth:`contains` classifies,
        and is not listed: the numpy and GEOS computations of such a point
        differ in the last bits, so only this rule makes them agree.

        Returns
        -------
        segment : ndarray of int
            Index ``i`` of the segment ``points[i] -> points[i + 1]``.
        t : ndarray of float
            The position in ``(0, 1)`` along that segment, sorted within each segment.
            A segment that runs along the boundary contributes the ends of the overlap.
        """
        seg, t = self._meetings(as_points(points))
        inner = (t > 0) & (t < 1)
        return seg[inner], t[inner]

    def _meetings(self, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every point where the segments meet the boundary, sorted, one per place: ``t`` in ``[0, 1]``,
        exactly 0 (1) for a meeting at (within rounding of) the segment's start (end)."""
        if len(pts) < 2:
            return np.zeros(0, dtype=np.int64), np.zeros(0)
        a, b = pts[:-1], pts[1:]
        ab = b - a
        length2 = (ab ** 2).sum(axis=1)
        if self.circle is not None:
            (cx, cy), r = self.circle
            f = a - (cx, cy)
            qa, qb, qc = length2, 2 * (f * ab).sum(axis=1), (f ** 2).sum(axis=1) - r * r
            disc = qb * qb - 4 * qa * qc
            ok = (qa > 0) & (disc >= 0)
            root = np.sqrt(np.where(ok, disc, 0.0))
            denom = np.where(ok, 2 * qa, 1.0)
            seg = np.concatenate([np.flatnonzero(ok)] * 2)
            t = np.concatenate([((-qb - root) / denom)[ok], ((-qb + root) / denom)[ok]])
        else:
            xmin, ymin, xmax, ymax = self.bounds  # only segments whose box meets the region's can cross
            near = np.flatnonzero((length2 > 0)
                                  & (np.maximum(a[:, 0], b[:, 0]) >= xmin) & (np.minimum(a[:, 0], b[:, 0]) <= xmax)
                                  & (np.maximum(a[:, 1], b[:, 1]) >= ymin) & (np.minimum(a[:, 1], b[:, 1]) <= ymax))
            edges = self._edges
            if edges is not None and len(edges) <= _NUMPY_CROSSING_EDGES:
                seg, t = _edge_crossings(a[near], b[near], length2[near], edges)
                seg = near[seg]
            else:
                import shapely
                boundary = self._prepared[1]
                lines = shapely.linestrings(np.stack([a[near], b[near]], axis=1))
                meets = shapely.intersects(boundary, lines)
                hit = near[meets]
                coords, idx = shapely.get_coordinates(shapely.intersection(lines[meets], boundary),
                                                      return_index=True)
                seg = hit[idx]
                t = ((coords - a[seg]) * ab[seg]).sum(axis=1) / length2[seg]
        # within rounding of an end: the end itself (GEOS rounds such a point onto the sample, numpy need not)
        norm = np.abs(ab[seg]).max(axis=1)
        tol = AT_SAMPLE * np.maximum.reduce([np.ones(len(seg)), np.abs(a[seg]).max(axis=1),
                                             np.abs(b[seg]).max(axis=1), norm])
        t = np.where(np.abs(t) * norm <= tol, 0.0, np.where(np.abs(1 - t) * norm <= tol, 1.0, t))
        keep = (t >= 0) & (t <= 1)
        seg, t = seg[keep], t[keep]
        order = np.lexsort((t, seg))
        seg, t = seg[order], t[order]
        if len(t):  # a tangent or a vertex hit twice: one event
            distinct = np.r_[True, (np.diff(seg) != 0) | (np.diff(t) > 1e-12)]
            seg, t = seg[distinct], t[distinct]
        return seg.astype(np.int64), t


AT_SAMPLE = 1e-12
"""How near a sample (relative to the segment's scale) a boundary meeting is the sample itself."""

# Polygons with at most this many edges get their crossings and boundary distances from numpy,
# edge by edge; larger ones from shapely (GEOS), which indexes the edges.  Crossovers measured
# with benchmarks/robustness.py's 10^5-sample path (numpy's cost grows with the edges, GEOS's barely).
_NUMPY_CROSSING_EDGES = 32
_NUMPY_DISTANCE_EDGES = 128

def _edge_crossings(a, b, length2, edges) -> tuple[np.ndarray, np.ndarray]:
    """Where the segments ``a -> b`` (positive lengths) meet the edges: (segment index, t), unsorted.

    A transversal meeting gives one point; a segment along an edge gives the
    ends of the overlap.  The tests are orientations (signs of cross products,
    exact: :func:`_orientation`), as in GEOS, so the two agree on which
    segments meet the boundary even when a segment runs within rounding of an
    edge or ends there:
    a vertex on a segment's line has the same orientation, hence the same
    answer and the same ``t`` (its projection), from both of its edges, so
    rounding neither loses a crossing through a vertex nor counts it twice,
    and a sample exactly on an edge gives ``t`` exactly 0 or 1.
    ``t`` is not yet restricted to ``(0, 1)``.
    """
    (ax, ay), (bx, by) = a.T, b.T
    abx, aby = bx - ax, by - ay
    segs, ts = [], []
    for (px, py), (qx, qy) in edges.tolist():
        apx, apy = px - ax, py - ay
        aqx, aqy = qx - ax, qy - ay
        o_p = _orientation(ax, ay, bx, by, px, py)  # the edge's ends against the segment's line
        o_q = _orientation(ax, ay, bx, by, qx, qy)
        o_a = _orientation(px, py, qx, qy, ax, ay)  # the segment's ends against the edge's line
        o_b = _orientation(px, py, qx, qy, bx, by)
        tp = (apx * abx + apy * aby) / length2  # the edge's ends projected on the segment
        tq = (aqx * abx + aqy * aby) / length2
        collinear = (o_p == 0) & (o_q == 0)
        crossing = np.flatnonzero((np.sign(o_p) * np.sign(o_q) <= 0) & (np.sign(o_a) * np.sign(o_b) <= 0)
                                  & ((o_a != 0) | (o_b != 0)) & ~collinear)
        o_a, o_b = o_a[crossing], o_b[crossing]
        t = np.where(o_p[crossing] == 0, tp[crossing],
                     np.where(o_q[crossing] == 0, tq[crossing], o_a / (o_a - o_b)))
        segs.append(crossing)
        ts.append(t)
        along = np.flatnonzero(collinear)  # on the edge's line: the overlap's ends
        if len(along):
            lo = np.maximum(np.minimum(tp[along], tq[along]), 0.0)
            hi = np.minimum(np.maximum(tp[along], tq[along]), 1.0)
            overlap = lo <= hi
            segs += [along[overlap], along[overlap]]
            ts += [lo[overlap], hi[overlap]]
    return np.concatenate(segs), np.concatenate(ts)


_ORIENTATION_BOUND = (3 + 16 * 2.0 ** -53) * 2.0 ** -53  # Shewchuk's ccwerrboundA for orient2d


def _orientation(ox, oy, ux, uy, vx, vy) -> np.ndarray:
    """``(u - o) x (v - o)`` for coordinates given as floats or ``(n,)`` arrays (at least one an array),
    with the exact sign.

    The floating-point value where Shewchuk's error bound proves its sign
    (nearly always), else the exact value (integer arithmetic) rounded, so
    it is 0 exactly when the three points are collinear (barring underflow).
    """
    left = (ux - ox) * (vy - oy)
    right = (uy - oy) * (vx - ox)
    det = left - right
    unsure = np.abs(det) < _ORIENTATION_BOUND * np.abs(left + right)  # only if left, right have one sign
    if unsure.any():
        unsure &= (ux != vx) | (uy != vy)  # v = u (a sample at a vertex): exactly 0 already
    if unsure.any():
        coords = np.broadcast_arrays(ox, oy, ux, uy, vx, vy)
        det = det.copy()
        for i in np.flatnonzero(unsure):
            c = [_fixed(float(w[i])) for w in coords]
            exact = (c[2] - c[0]) * (c[5] - c[1]) - (c[3] - c[1]) * (c[4] - c[0])  # in units of 2**-2148
            value = exact / _UNIT2  # correctly rounded
            if exact and not value:  # underflow: keep the sign
                value = math.copysign(5e-324, exact)
            det[i] = value
    return det


_UNIT2 = 1 << 2148  # the unit of a product of two _fixed numbers


def _fixed(x: float) -> int:
    """``x`` as an integer number of units ``2**-1074`` (every finite double is one, exactly)."""
    num, den = x.as_integer_ratio()
    return num << (1075 - den.bit_length())


def _boundary_distance(pts, edges) -> np.ndarray:
    """The distance from each point to the nearest edge (GEOS's point-to-segment formula, so the
    same floating-point result as shapely's)."""
    x, y = pts[:, 0], pts[:, 1]
    best = np.full(len(pts), np.inf)
    for (ax, ay), (bx, by) in edges:
        ex, ey = bx - ax, by - ay
        len2 = ex * ex + ey * ey
        r = ((x - ax) * ex + (y - ay) * ey) / len2
        s = ((ay - y) * ex - (ax - x) * ey) / len2
        d = np.where(r <= 0, np.sqrt((x - ax) ** 2 + (y - ay) ** 2),
                     np.where(r >= 1, np.sqrt((x - bx) ** 2 + (y - by) ** 2), np.abs(s) * math.sqrt(len2)))
        np.minimum(best, d, out=best)
    return best


def refine_at_crossings(points, regions, *, times=None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The polyline through ``points`` with a vertex added at every boundary crossing.

    Between two consecutive vertices of the result, no region's membership
    changes in the open segment; it can change only at a vertex.  This is
    what makes a trajectory's word (and the sign of its robustness) exact.

    A boundary meeting within rounding of a sample (see
    :meth:`Region.crossings`) is not a vertex of its own, unless the sample
    lies outside that region: then the sample is repeated as an added vertex
    (after it for its outgoing segment, before it for its incoming one), so a
    path that touches a region within rounding of a sample still has a
    vertex on the boundary.

    Parameters
    ----------
    points : (n, 2) array_like
        The samples; the trajectory is the piecewise-linear path through them.
    regions : iterable of Region
    times : (n,) array_like, optional
        Sample times; crossing times are interpolated linearly.  Without them,
        the "time" of a vertex is its position ``i + t`` along the polyline.

    Returns
    -------
    points : (m, 2) ndarray
    times : (m,) ndarray
    is_sample : (m,) ndarray of bool
        True at the original samples, False at the added crossings.

    Examples
    --------
    >>> pts, ts, sample = refine_at_crossings([[0, 0], [4, 0]], [Region("a", rect=[[1, 2], [-1, 1]])])
    >>> pts.tolist(), ts.tolist(), sample.tolist()
    ([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [4.0, 0.0]], [0.0, 0.25, 0.5, 1.0], [True, False, False, True])

    A corner touched 1e-13 from the first sample, which lies outside:

    >>> pts, ts, sample = refine_at_crossings([[1 + 1e-13, 1 - 1e-13], [1e-13, 2 - 1e-13]],
    ...                                       [Region("a", rect=[[0, 1], [0, 1]])])
    >>> sample.tolist(), bool((pts[0] == pts[1]).all())
    ([True, False, True], True)
    """
    pts = as_points(points)
    n = len(pts)
    ts = np.arange(n, dtype=float) if times is None else np.asarray(times, dtype=float)
    if ts.shape != (n,):
        raise GeometryError(f"times must have one entry per point ({n}), got shape {ts.shape}")
    segs, params = [np.arange(n, dtype=np.int64)], [np.zeros(n)]
    after = np.zeros(n, dtype=bool)  # a region outside sample k meets segment k at its start
    before = np.zeros(n, dtype=bool)  # ... or segment k - 1 at its end
    for region in regions:
        seg, t = region._meetings(pts)
        inner = (t > 0) & (t < 1)
        segs.append(seg[inner])
        params.append(t[inner])
        at_start, at_end = seg[t == 0], seg[t == 1] + 1
        if len(at_start) or len(at_end):
            outside = ~region.contains(pts[np.r_[at_start, at_end]])
            after[at_start[outside[:len(at_start)]]] = True
            before[at_end[outside[len(at_start):]]] = True
    seg, t = np.concatenate(segs), np.concatenate(params)
    order = np.lexsort((t, seg))
    seg, t = seg[order], t[order]
    keep = np.r_[True, (np.diff(seg) != 0) | (np.diff(t) > 1e-12)]  # two regions crossing at one point
    seg, t = seg[keep], t[keep]
    nxt = np.minimum(seg + 1, n - 1)
    out = pts[seg] + t[:, None] * (pts[nxt] - pts[seg])
    out_t = ts[seg] + t * (ts[nxt] - ts[seg])
    is_sample = t == 0
    if after.any() or before.any():  # the repeated samples: where they go, and copies of their values
        sample_at = np.flatnonzero(is_sample)  # the refined index of sample k
        where = np.r_[sample_at[after] + 1, sample_at[before]]
        src = np.r_[np.flatnonzero(after), np.flatnonzero(before)]
        out = np.insert(out, where, pts[src], axis=0)
        out_t = np.insert(out_t, where, ts[src])
        is_sample = np.insert(is_sample, where, False)
    return out, out_t, is_sample
