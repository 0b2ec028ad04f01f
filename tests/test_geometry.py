"""The numpy fast paths of ltlkit.geometry (crossings, boundary distances) against shapely itself.

Two oracles: shapely (GEOS) called directly, one segment at a time, and the
module's own shapely path (the fast paths switched off).  Coordinates mix
small integers (exact arithmetic: segments along an edge, through a vertex,
touching a corner, zero-length segments, samples on the boundary) with
arbitrary floats.
"""

import numpy as np
import pytest
import shapely
from hypothesis import given
from hypothesis import strategies as st

import ltlkit.geometry as geometry
from ltlkit.geometry import Region, refine_at_crossings

GRID = st.integers(-1, 5).map(float)
# arbitrary floats rounded to 1e-9: distinct coordinates are then at least 1e-9 apart (GEOS rounds a
# crossing 1e-278 from a sample onto the sample; numpy keeps it: both right to 1e-12, counted differently)
COORD = st.one_of(GRID, st.integers(-2, 12).map(lambda v: v / 2),
                  st.floats(-1, 5, allow_nan=False).map(lambda v: round(v, 9)))

POLYGONS = [
    [(0, 0), (4, 0), (4, 3), (2, 1), (0, 3)],          # not convex: a reflex vertex
    [(0, 0), (2, 0), (4, 0), (4, 2), (0, 2)],          # a vertex in the middle of a side
    [(1, 0), (3, 1), (2, 4), (0, 2)],                  # no axis-aligned side
    [(0, 0), (4, 0), (4, 4), (3, 4), (3, 1), (1, 1), (1, 4), (0, 4)],  # a U
]


@st.composite
def regions(draw):
    kind = draw(st.sampled_from(["rect", "fixed", "star"]))
    if kind == "rect":
        x0, x1 = sorted(draw(st.lists(COORD, min_size=2, max_size=2, unique=True)))
        y0, y1 = sorted(draw(st.lists(COORD, min_size=2, max_size=2, unique=True)))
        return Region("r", rect=[[x0, x1], [y0, y1]])
    if kind == "fixed":
        return Region("p", polygon=draw(st.sampled_from(POLYGONS)))
    k = draw(st.integers(3, 40))  # a random star-shaped polygon, up to the crossover and beyond
    angles = np.sort(draw(st.lists(st.floats(0, 2 * np.pi, exclude_max=True), min_size=k, max_size=k,
                                   unique=True)))
    radii = np.array(draw(st.lists(st.floats(0.5, 3), min_size=k, max_size=k)))
    poly = np.column_stack([2 + radii * np.cos(angles), 2 + radii * np.sin(angles)])
    shape = shapely.Polygon(poly)
    if not shape.is_valid or shape.area < 1e-3:
        return Region("p", polygon=POLYGONS[0])
    return Region("p", polygon=poly.tolist())


@st.composite
def paths(draw, region):
    corners = [tuple(c) for c in region._edges[:, 0]]
    point = st.one_of(st.tuples(COORD, COORD), st.sampled_from(corners))
    return np.array(draw(st.lists(point, min_size=1, max_size=12)), dtype=float)


def shapely_crossings(region, pts):
    """Crossings from GEOS, one segment at a time (intersection points and overlap ends, t in (0, 1)),
    without those within rounding of a sample (the documented rule: such a point is the sample)."""
    out = []
    for i, (a, b) in enumerate(zip(pts[:-1], pts[1:])):
        ab = b - a
        if not ab @ ab > 0:  # zero length (or underflowing to it): no crossing
            continue
        tol = geometry.AT_SAMPLE * max(1.0, *np.abs(a), *np.abs(b), *np.abs(ab))
        hit = shapely.intersection(shapely.LineString([a, b]), region.shape.boundary)
        for c in shapely.get_coordinates(hit):
            t = float((c - a) @ ab / (ab @ ab))
            if 0 < t < 1 and min(np.abs(c - a).max(), np.abs(c - b).max()) > tol:
                out.append((i, t))
    out.sort()
    events = []
    for i, t in out:  # a vertex found from its two sides is one event
        if not events or events[-1][0] != i or t - events[-1][1] > 1e-12:
            events.append((i, t))
    return events


def as_points_on(pts, seg, t):
    a = pts[seg]
    return a + np.asarray(t)[:, None] * (pts[seg + 1] - a)


def assert_same_crossings(region, pts, seg, t, expected):
    assert [s for s, _ in expected] == seg.tolist(), (expected, seg.tolist(), t.tolist())
    want = np.array([u for _, u in expected])
    assert np.all((t > 0) & (t < 1))
    if len(t):
        # the same places, to 1e-12 of the coordinates' scale (t itself is ill-conditioned on short segments)
        scale = max(1.0, float(np.abs(pts).max()))
        np.testing.assert_allclose(as_points_on(pts, seg, t), as_points_on(pts, seg, want), rtol=0, atol=1e-12 * scale)


@pytest.fixture
def shapely_only(monkeypatch):
    def switch_off():
        monkeypatch.setattr(geometry, "_NUMPY_CROSSING_EDGES", 0)
        monkeypatch.setattr(geometry, "_NUMPY_DISTANCE_EDGES", 0)
    return switch_off


@given(st.data())
def test_crossings_agree_with_shapely(data):
    region = data.draw(regions())
    pts = data.draw(paths(region))
    seg, t = region.crossings(pts)
    assert_same_crossings(region, pts, seg, t, shapely_crossings(region, pts))


@given(st.data())
def test_boundary_distance_is_shapelys(data):
    region = data.draw(regions())
    pts = data.draw(paths(region))
    got = region.boundary_distance(pts)
    want = shapely.distance(region.shape.boundary, shapely.points(pts))
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    if region.polygon is not None and len(region._edges) <= geometry._NUMPY_DISTANCE_EDGES:
        assert got.tolist() == want.tolist()  # GEOS's own formula, so the same floats


def test_fast_paths_match_the_shapely_paths(shapely_only):
    rng = np.random.default_rng(7)
    regs = [Region("p", polygon=p) for p in POLYGONS] + [Region("r", rect=[[0, 2], [0, 1.5]])]
    pts = np.vstack([rng.uniform(-1, 5, size=(2000, 2)), rng.integers(-1, 6, size=(2000, 2))]).astype(float)
    fast = [(r.crossings(pts), r.signed_distance(pts), refine_at_crossings(pts, regs)) for r in regs]
    shapely_only()
    for r, ((seg, t), sd, (rp, rt, rs)) in zip(regs, fast):
        seg0, t0 = r.crossings(pts)
        assert seg.tolist() == seg0.tolist()
        np.testing.assert_allclose(as_points_on(pts, seg, t), as_points_on(pts, seg0, t0), rtol=0, atol=1e-12)
        np.testing.assert_allclose(sd, r.signed_distance(pts), rtol=0, atol=1e-12)
        rp0, rt0, rs0 = refine_at_crossings(pts, regs)
        assert rs.tolist() == rs0.tolist()
        np.testing.assert_allclose(rp, rp0, rtol=0, atol=1e-12)


@pytest.mark.parametrize("path, expected", [
    ([[-1, 0], [5, 0]], [(0, 1 / 6), (0, 5 / 6)]),        # along the bottom side: the overlap's ends
    ([[0, -1], [0, 5]], [(0, 1 / 6), (0, 4 / 6)]),        # along the left side
    ([[-1, -1], [1, 1]], [(0, 0.5)]),                     # through a corner
    ([[-1, 1], [1, -1]], [(0, 0.5)]),                     # touching a corner from outside
    ([[2, -1], [2, 0.5], [2, 0.5], [2, -1.5]], [(0, 2 / 3), (2, 0.25)]),  # a zero-length segment between
    ([[4, 0], [4, 3]], []),                               # exactly the right side, samples at its ends
    ([[1, 1], [3, 1]], [(0, 0.5)]),                       # through the reflex vertex (2, 1) from inside
    ([[2, 2], [2, 0]], [(0, 0.5)]),                       # down into the reflex vertex
])
def test_degenerate_crossings_by_hand(path, expected):
    region = Region("p", polygon=POLYGONS[0])
    pts = np.array(path, dtype=float)
    assert expected == shapely_crossings(region, pts)  # the oracle agrees with the hand answer
    seg, t = region.crossings(pts)
    assert_same_crossings(region, pts, seg, t, expected)


# The CI failure of session 2: a star polygon's spike (3.5, 2) -> (3, 2) -> (4, 2.0000000000000004) and
# segments leaving its vertex (3.5, 2), which lies 2.2e-16 below the spike's other edge.  numpy reported
# that edge at t ~ 1e-16, GEOS (rounding the point onto the sample) nothing; now both report nothing.
SPIKE = [(3.5, 2.0), (3.0, 2.0), (4.0, 2.0000000000000004), (2 + 2 * np.cos(1.5), 2 + 2 * np.sin(1.5)),
         (2 + 2 * np.cos(3.0), 2 + 2 * np.sin(3.0)), (2 + 2 * np.cos(4.5), 2 + 2 * np.sin(4.5))]


@pytest.mark.parametrize("fast", [True, False])
@pytest.mark.parametrize("end", [(3.5, 3.0), (3.6, 3.0), (3.4, 3.0), (4.0, 4.0), (2.0, 4.0), (3.5, 5.0),
                                 (np.nextafter(3.5, 4), 3.0), (np.nextafter(3.5, 3), 3.0)])
def test_spike_vertex_crossings(fast, end, shapely_only):
    region = Region("p", polygon=SPIKE)
    for start in [(3.5, 2.0), (3.5, np.nextafter(2.0, 3)), (3.5, np.nextafter(2.0, 1))]:
        pts = np.array([start, end])
        if not fast:
            shapely_only()
        seg, t = region.crossings(pts)
        assert seg.tolist() == [0] and 0.1 < t[0] < 1, (start, end, t)  # the far side only, not the spike
        assert_same_crossings(region, pts, seg, t, shapely_crossings(region, pts))
        back, tb = region.crossings(pts[::-1])  # and the other way round: the same point, near t = 1
        assert back.tolist() == [0] and np.allclose(tb, 1 - t, rtol=0, atol=1e-12)


@pytest.mark.parametrize("fast", [True, False])
@pytest.mark.parametrize("d", [2.0 ** -52, 1e-15, 1e-13])
def test_touch_within_rounding_of_a_sample_is_kept(fast, d, shapely_only):
    """A path whose first segment touches a corner d from its start (outside): the crossing is the sample
    itself, and refine_at_crossings repeats the sample as a boundary vertex, so the touch is in the word."""
    from ltlkit.trajectory import trajectory_word
    from fractions import Fraction
    region = Region("r", polygon=[(0, 0), (1, 0), (1, 1), (0, 1)])
    a = np.array([1 + d, 1 - d])
    k = 2.0 ** int(-np.log2(d))  # b = a + (k + 1) ((1, 1) - a), exactly: the segment passes through (1, 1)
    pts = np.array([a, (1 - k * (a[0] - 1), 1 + k * (1 - a[1]))])
    (ax, ay), (bx, by) = [[Fraction(float(v)) for v in p] for p in pts]
    assert (bx - ax) * (1 - ay) == (by - ay) * (1 - ax) and 0 < (1 - ax) / (bx - ax) < 1e-12
    if not fast:
        shapely_only()
    assert not region.contains(pts).any() and region.boundary_distance(pts[:1])[0] <= 2 * d
    seg, t = region.crossings(pts)
    assert len(seg) == 0
    for path, near in ((pts, 0), (pts[::-1], 1)):  # the repeated sample: after the start, before the end
        out, ts, sample = refine_at_crossings(path, [region], times=[0.0, 2.0])
        assert sample.tolist() == [True, False, True]
        assert (out[1] == path[near]).all() and ts[1] == 2.0 * near
        assert [sorted(x) for x in trajectory_word(path, [region]).letters] == [[], ["r"], []]
    # a segment entering the region there keeps the outside sample's letter first
    into = np.array([a, (0.5, 0.5)])
    assert [sorted(x) for x in trajectory_word(into, [region]).letters] == [[], ["r"]]


FLOAT = st.floats(-1, 5).map(lambda v: round(v, 9))


@given(st.tuples(FLOAT, FLOAT), st.tuples(FLOAT, FLOAT), st.floats(-2, 3), st.integers(-3, 3), st.integers(-3, 3))
def test_orientation_sign_is_exact(o, u, s, dx, dy):
    """Near-collinear triples (v on the line o-u, moved a few ulps): the sign is the rational one
    (v is kept off the subnormals, where the products underflow)."""
    from fractions import Fraction
    o, u = np.array(o), np.array(u)
    v = o + s * (u - o)
    v = v + np.array([dx, dy]) * np.spacing(np.maximum(np.abs(v), 1e-300))
    got = geometry._orientation(*o, *u, *np.atleast_2d(v).T)
    (ox, oy), (ux, uy), (vx, vy) = [[Fraction(float(c)) for c in p] for p in (o, u, v)]
    exact = (ux - ox) * (vy - oy) - (uy - oy) * (vx - ox)
    assert got.shape == (1,) and np.sign(got[0]) == np.sign(exact)


def test_near_collinear_segment_agrees_with_geos(shapely_only):
    """A segment from one vertex to the next, each end moved one ulp: it crosses the edge between them
    (GEOS's exact orientations say so); floating-point orientations missed that crossing."""
    poly = [(5.0, 2.0), (1.747267145642115, 2.431423346990072), (0.0283374504132341, 1.6645200593820633),
            (1.3475479904161465, 1.2421699562632853), (1.7775519407369913, 1.5522089092778633),
            (2.1061310443225145, 0.0028179348314254504)]
    region = Region("p", polygon=poly)
    pts = np.array([(1.3475479904161467, 1.2421699562632853), (5.0, 1.9999999999999998),
                    (1.7472671456421152, 2.431423346990072)])
    expected = shapely_crossings(region, pts)
    assert [s for s, _ in expected] == [0, 1]
    for fast in (True, False):
        if not fast:
            shapely_only()
        seg, t = region.crossings(pts)
        assert_same_crossings(region, pts, seg, t, expected)
