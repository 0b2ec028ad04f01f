"""OMPL as a continuous-space backend: sampling-based roadmaps and path refinement.

:class:`RoadmapWorkspace` builds a PRM* roadmap (or another OMPL roadmap
planner) over the free space, with obstacles inflated by the safety
distance, and exposes the same interface as :class:`~ltlkit.planning.GridWorkspace`
(``system(start)``, ``center``, ``label``, ``groups``), so :func:`~ltlkit.planning.plan`,
the energy, relabelling and verification run on it unchanged.  Vertices are
labelled with the region propositions at their position; the start and the
key points (sources, region targets) are added as vertices.

Roadmap edges are straight segments.  An edge whose densely sampled labels
pass through a third region (``A, C, B`` on the way from ``A`` to ``B``) is
dropped, so the label sequence of any roadmap path, sampled densely, is the
sequence of its vertices' labels up to repetition: plans keep satisfying
stutter-invariant formulas (LTL without ``X``) along the continuous path.

:func:`refine` smooths a plan with OMPL's path simplifier and accepts the
result only if a dense re-check finds the same sequence of region labels.

**Seeding.**  OMPL's random generator is process-wide and can be seeded
only once per process, before it is first used.  The first roadmap built in
a process seeds it; any later build runs in a fresh worker process, so a
roadmap is a function of its seed whatever was built before.

``motion="reeds-shepp"`` or ``"dubins"`` builds the roadmap in SE(2) with the
given minimum turning radius (car-like robots); edges then follow the
corresponding curves, sampled for the label and collision checks.

Examples
--------
With OMPL installed (``pip install ltlkit[ompl]``):

>>> from ltlkit.planning import GridWorkspace, Region, plan
>>> from ltlkit.planning.roadmap import RoadmapWorkspace
>>> ws = GridWorkspace([[0, 4], [0, 2]], 0.25, regions=[Region("goal", rect=[[3, 4], [0, 2]])])
>>> p = plan(RoadmapWorkspace(ws, vertices=100, seed=1), "F goal", (0.5, 0.5))  # doctest: +SKIP
>>> "goal" in p.labels.cycle[0]  # doctest: +SKIP
True
"""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from typing import Literal, Sequence

import numpy as np

from ltlkit.errors import BackendUnavailable, OptionError
from ltlkit.system import IndexedSystem

__all__ = ["RoadmapWorkspace", "refine", "Refinement", "dense_labels"]

_SEEDED: list = []  # the seed this process gave OMPL, if any


def _ompl():
    try:
        from ompl import base as ob, geometric as og, util as ou
    except ImportError:
        raise BackendUnavailable("the roadmap backend needs OMPL: pip install ltlkit[ompl]") from None
    ou.setLogLevel(ou.LogLevel.LOG_WARN)
    return ob, og, ou


def _space(ob, bounds, motion: str, radius: float):
    (x0, x1), (y0, y1) = bounds
    if motion == "holonomic":
        space = ob.RealVectorStateSpace(2)
    elif motion == "reeds-shepp":
        space = ob.ReedsSheppStateSpace(radius)
    else:
        space = ob.DubinsStateSpace(radius)
    b = ob.RealVectorBounds(2)
    b.setLow(0, x0)
    b.setHigh(0, x1)
    b.setLow(1, y0)
    b.setHigh(1, y1)
    space.setBounds(b)
    return space


def _xy(state, motion: str) -> tuple[float, float, float]:
    if motion == "holonomic":
        return float(state[0]), float(state[1]), 0.0
    return float(state.getX()), float(state.getY()), float(state.getYaw())


def _checker(obstacles, safety: float, motion: str):
    """A fast validity test: scalar arithmetic for rectangles and circles (OMPL calls it per state)."""
    rects = [(o.rect[0][0] - safety, o.rect[0][1] + safety, o.rect[1][0] - safety, o.rect[1][1] + safety,
              o.rect) for o in obstacles if o.rect is not None]
    circles = [(o.circle[0][0], o.circle[0][1], (o.circle[1] + safety) ** 2) for o in obstacles
               if o.circle is not None]
    # other shapes (polygons, grown regions) through the shared geometry, behind a bounding-box test
    others = [(o.bounds[0] - safety, o.bounds[2] + safety, o.bounds[1] - safety, o.bounds[3] + safety, o)
              for o in obstacles if o.rect is None and o.circle is None]
    s2 = safety * safety

    def valid(s) -> bool:
        x, y, _ = _xy(s, motion)
        for a0, a1, b0, b1, ((r0, r1), (q0, q1)) in rects:
            if a0 <= x <= a1 and b0 <= y <= b1:  # near the rectangle: exact distance
                dx = max(r0 - x, 0.0, x - r1)
                dy = max(q0 - y, 0.0, y - q1)
                if dx * dx + dy * dy < s2:
                    return False
        for cx, cy, r2 in circles:
            if (x - cx) ** 2 + (y - cy) ** 2 < r2:
                return False
        return not any(a0 <= x <= a1 and b0 <= y <= b1 and float(o.distance(np.array([[x, y]]))[0]) < safety
                       for a0, a1, b0, b1, o in others)

    return valid


def _build(bounds, obstacles, safety, seed, budget, planner, motion, radius, extra_points):
    """Build the roadmap (in this process); returns vertices (n, 3) and edges [(i, j, length)]."""
    ob, og, ou = _ompl()
    if not _SEEDED:
        ou.RNG.setSeed(int(seed) % (2 ** 31 - 1) or 1)
        _SEEDED.append(seed)
    space = _space(ob, bounds, motion, radius)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(_checker(obstacles, safety, motion))
    (x0, x1), (y0, y1) = bounds
    si.setStateValidityCheckingResolution(0.05 / math.hypot(x1 - x0, y1 - y0))  # every 5 cm
    si.setup()
    pdef = ob.ProblemDefinition(si)
    pts = [space.allocState() for _ in extra_points]
    for s, (x, y, th) in zip(pts, extra_points):
        if motion == "holonomic":
            s[0], s[1] = x, y
        else:
            s.setX(x)
            s.setY(y)
            s.setYaw(th)
    if len(pts) < 2:
        raise OptionError("a roadmap needs a start and at least one key point")
    pdef.setStartAndGoalStates(pts[0], pts[1])
    for s in pts[2:]:
        pdef.addStartState(s)
    cls = getattr(og, planner, None)
    if cls is None:
        raise OptionError(f"unknown OMPL planner {planner!r}")
    pl = cls(si)
    pl.setProblemDefinition(pdef)
    pl.setup()
    vertices, seconds = budget
    # stop on the vertex count (deterministic for a seed); the time cap only guards against slow checks
    count = ob.PlannerTerminationCondition(lambda: pl.milestoneCount() >= vertices)
    pl.growRoadmapPtc(ob.plannerOrTerminationCondition(count, ob.timedPlannerTerminationCondition(seconds)))
    pl.solve(ob.timedPlannerTerminationCondition(0.0))  # adds the start and key-point milestones, no sampling
    data = ob.PlannerData(si)
    pl.getPlannerData(data)
    n = data.numVertices()
    verts = np.array([_xy(data.getVertex(i).getState(), motion) for i in range(n)])
    edges = []
    for i in range(n):
        for j in data.getEdges(i):
            j = int(j)
            a, b = data.getVertex(i).getState(), data.getVertex(j).getState()
            edges.append((i, j, float(space.distance(a, b))))
    return verts, edges


def _sample_edge(motion: str, radius: float, a, b, step: float = 0.02) -> np.ndarray:
    """Points along the edge from vertex a to b (straight, or the car's curve)."""
    if motion == "holonomic":
        n = max(2, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / step)) + 1)
        t = np.linspace(0, 1, n)[:, None]
        return np.asarray(a[:2]) + t * (np.asarray(b[:2]) - np.asarray(a[:2]))
    ob, _, _ = _ompl()
    space = _space(ob, [[-1e6, 1e6], [-1e6, 1e6]], motion, radius)
    sa, sb, tmp = space.allocState(), space.allocState(), space.allocState()
    for s, (x, y, th) in ((sa, a), (sb, b)):
        s.setX(x)
        s.setY(y)
        s.setYaw(th)
    length = space.distance(sa, sb)
    out = []
    for t in np.linspace(0, 1, max(2, int(math.ceil(length / step)) + 1)):
        space.interpolate(sa, sb, float(t), tmp)
        out.append((tmp.getX(), tmp.getY()))
    return np.array(out)


def _changes(labels: list) -> list:
    out = []
    for lab in labels:
        if not out or out[-1] != lab:
            out.append(lab)
    return out


class RoadmapWorkspace:
    """A sampling-based roadmap over a workspace's free space (see the module docstring).

    Parameters
    ----------
    workspace : GridWorkspace
        Supplies the bounds, regions, obstacles and partition.
    key_points : sequence of [x, y]
        Points that must be vertices (sources, region targets).
    safety : float
        Obstacles are inflated by this distance.
    seed : int
        Roadmap seed (see "Seeding" above).
    vertices : int
        Roadmap size: sampling stops at this many vertices, so a seed gives
        one roadmap.
    max_seconds : float
        A cap on sampling time (only reached when validity checks are very
        slow; the roadmap then depends on timing).
    planner : str
        An OMPL roadmap planner class name (``"PRMstar"``, ``"PRM"``).
    motion : {"holonomic", "reeds-shepp", "dubins"}
    turning_radius : float
        Minimum turning radius for the car-like motions.
    """

    def __init__(self, workspace, *, key_points: Sequence = (), safety: float = 0.3, seed: int = 0,
                 vertices: int = 600, max_seconds: float = 10.0, planner: str = "PRMstar",
                 motion: Literal["holonomic", "reeds-shepp", "dubins"] = "holonomic",
                 turning_radius: float = 0.3):
        if motion not in ("holonomic", "reeds-shepp", "dubins"):
            raise OptionError(f"unknown motion {motion!r}; choose 'holonomic', 'reeds-shepp' or 'dubins'")
        self.base = workspace
        self.bounds = workspace.bounds
        self.regions = workspace.regions
        self.obstacles = workspace.obstacles
        self.partition = workspace.partition
        if vertices < 2 or max_seconds <= 0:
            raise OptionError("vertices must be >= 2 and max_seconds positive")
        self.safety, self.seed, self.budget = safety, seed, (int(vertices), float(max_seconds))
        self.planner, self.motion, self.turning_radius = planner, motion, turning_radius
        self.key_points = [tuple(map(float, p)) for p in key_points]
        self._cache: dict = {}

    def groups(self) -> list:
        return self.base.groups()

    def _junction_points(self, offset: float = 0.15) -> list[tuple[float, float]]:
        """Region targets: points just inside each region around its corners (where regions meet)."""
        (x0, x1), (y0, y1) = self.bounds
        corners = set()
        for r in self.regions:
            if r.rect is not None:
                (a0, a1), (b0, b1) = r.rect
                corners |= {(a0, b0), (a0, b1), (a1, b0), (a1, b1)}
            elif r.polygon is not None:
                corners |= set(r.polygon)
        out = []
        for cx, cy in sorted(corners):
            for dx in (-offset, offset):
                for dy in (-offset, offset):
                    x, y = cx + dx, cy + dy
                    if x0 < x < x1 and y0 < y < y1 and all(
                            float(o.distance(np.array([[x, y]]))[0]) >= self.safety for o in self.obstacles):
                        out.append((x, y))
        return out

    def _labels_at(self, pts: np.ndarray) -> list[frozenset]:
        inside = [(r.name, r.contains(pts)) for r in self.regions]
        return [frozenset(n for n, m in inside if m[k]) for k in range(len(pts))]

    def label_of_point(self, p) -> frozenset:
        return self._labels_at(np.array([p[:2]], dtype=float))[0]

    def system(self, start) -> IndexedSystem:
        """The roadmap as a transition system from ``start`` (a vertex is added there)."""
        start = tuple(map(float, start[:2])) + ((float(start[2]),) if len(start) > 2 else (0.0,))
        key = start
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        points = [start] + [(x, y, 0.0) for x, y in self.key_points + self._junction_points()]
        if len(points) < 2:  # PRM needs a goal: use the centre of the largest region
            (x0, x1), (y0, y1) = self.bounds
            points.append(((x0 + x1) / 2, (y0 + y1) / 2, 0.0))
        args = (self.bounds, self.obstacles, self.safety, self.seed, self.budget, self.planner, self.motion,
                self.turning_radius, points)
        if not _SEEDED:
            verts, edges = _build(*args)
        else:  # OMPL's RNG is already seeded here: build in a fresh process for determinism
            import multiprocessing as mp

            with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
                verts, edges = pool.submit(_build, *args).result()
        labels = self._labels_at(verts[:, :2])
        e = np.array(edges, dtype=float).reshape(-1, 3)
        i, j = e[:, 0].astype(np.int64), e[:, 1].astype(np.int64)
        ok = self._single_crossing(verts, i, j)
        keep_src, keep_dst, cost = i[ok], j[ok], e[ok, 2]
        if self.motion != "dubins":  # straight and Reeds-Shepp edges work both ways
            keep_src, keep_dst, cost = (np.concatenate([keep_src, keep_dst]), np.concatenate([keep_dst, keep_src]),
                                        np.concatenate([cost, cost]))
        states = tuple(tuple(v) for v in verts)
        sys_ = IndexedSystem(states, keep_src, keep_dst, cost, tuple(labels), (0,))
        self._vertex = {s: v for s, v in zip(states, verts)}
        self._states, self._xy = states, verts[:, :2]
        self._labels = dict(zip(states, labels))
        self._cache[key] = sys_
        return sys_

    def _single_crossing(self, verts: np.ndarray, i: np.ndarray, j: np.ndarray, samples: int = 24) -> np.ndarray:
        """Edges along which the region labels change at most once (no third region on the way)."""
        if self.motion != "holonomic":
            return np.array([len(_changes(self._labels_at(_sample_edge(self.motion, self.turning_radius,
                                                                       verts[a], verts[b])))) <= 2
                             for a, b in zip(i.tolist(), j.tolist())], dtype=bool)
        t = np.linspace(0, 1, samples)
        a, b = verts[i, :2], verts[j, :2]
        pts = (a[:, None, :] + t[None, :, None] * (b - a)[:, None, :]).reshape(-1, 2)
        code = np.zeros(len(pts), dtype=np.int64)
        for k, r in enumerate(self.regions):  # labels as bit codes
            code |= r.contains(pts).astype(np.int64) << k
        code = code.reshape(len(i), samples)
        changes = (np.diff(code, axis=1) != 0).sum(axis=1)
        return changes <= 1

    def center(self, state) -> tuple[float, float]:
        """The position of a vertex."""
        return float(state[0]), float(state[1])

    def label(self, state) -> frozenset:
        """The region propositions at a vertex."""
        return self._labels[state]

    @property
    def resolution(self) -> float:
        """The base grid's cell size: how near a vertex counts as reaching it."""
        return float(self.base.cell)

    def node(self, point) -> tuple:
        """The vertex nearest a point, among those of the last system built (build one first)."""
        if not self._cache:
            raise OptionError("the roadmap has no vertices yet: call system(start) first")
        states = self._states
        xy = self._xy
        d = np.hypot(xy[:, 0] - float(point[0]), xy[:, 1] - float(point[1]))
        return states[int(np.argmin(d))]

    def segment_labels(self, a, b) -> list[frozenset]:
        """The labels entered moving straight from ``a`` to ``b`` (sampled every centimetre, repeats collapsed).

        A sample on the common boundary of two partition regions (in both,
        as regions are closed) is an instant of the crossing, not a letter
        of its own: it is skipped.
        """
        a, b = np.asarray(a[:2], dtype=float), np.asarray(b[:2], dtype=float)
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / 0.01)))
        labels = self._labels_at(a + np.linspace(0, 1, n + 1)[:, None] * (b - a))
        part = set(self.partition)
        if part:
            labels = [lab for lab in labels if len(lab & part) <= 1] or labels[-1:]
        return _changes(labels)[1:]

    def in_free_space(self, points) -> np.ndarray:
        """Which points lie outside every obstacle."""
        return self.base.in_free_space(points)


class Refinement:
    """A refined plan: the points of the prefix and of the closed cycle, and what was kept.

    ``prefix_accepted`` / ``cycle_accepted`` say whether each part was
    smoothed (it keeps the original where smoothing changed its labels).
    """

    def __init__(self, prefix, cycle, prefix_accepted: bool, cycle_accepted: bool, length_before: float,
                 length_after: float):
        self.prefix, self.cycle = prefix, cycle
        self.prefix_accepted, self.cycle_accepted = prefix_accepted, cycle_accepted
        self.length_before, self.length_after = length_before, length_after

    @property
    def accepted(self) -> bool:
        return self.prefix_accepted or self.cycle_accepted


def _length(pts: np.ndarray) -> float:
    return float(np.hypot(*np.diff(pts, axis=0).T).sum()) if len(pts) > 1 else 0.0


def dense_labels(workspace, pts: np.ndarray, step: float = 0.01) -> list:
    """The sequence of region labels along a polyline sampled every ``step`` metres (repeats removed)."""
    samples = [pts[0]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(2, int(math.ceil(math.hypot(*(b - a)) / step)) + 1)
        samples += list(a + np.linspace(0, 1, n)[1:, None] * (b - a))
    arr = np.array(samples)
    inside = [(r.name, r.contains(arr)) for r in workspace.regions]
    return _changes([frozenset(nm for nm, m in inside if m[k]) for k in range(len(arr))])


def refine(plan, workspace, *, safety: float = 0.3, attempts: int = 10) -> Refinement:
    """Shortcut a plan's waypoints with OMPL's path simplifier, keeping its region-label sequence.

    The prefix (up to the cycle's first point) and the closed cycle are
    refined separately and re-verified densely; a part whose label sequence
    changed keeps its original points.
    """
    ob, og, _ = _ompl()
    space = _space(ob, workspace.bounds, "holonomic", 0.0)
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(_checker(list(workspace.obstacles), safety, "holonomic"))
    (x0, x1), (y0, y1) = workspace.bounds
    si.setStateValidityCheckingResolution(0.01 / math.hypot(x1 - x0, y1 - y0))
    si.setup()

    def simplify(pts: np.ndarray) -> np.ndarray:
        if len(pts) < 3:
            return pts
        path = og.PathGeometric(si)
        for x, y in pts:
            st = space.allocState()
            st[0], st[1] = float(x), float(y)
            path.append(st)
        ps = og.PathSimplifier(si)
        for _ in range(attempts):
            ps.ropeShortcutPath(path)
        ps.reduceVertices(path)
        return np.array([[path.getState(i)[0], path.getState(i)[1]] for i in range(path.getStateCount())])

    wp = plan.waypoints
    parts = [np.array(list(wp.prefix) + [wp.cycle[0]], dtype=float),
             np.array(list(wp.cycle) + [wp.cycle[0]], dtype=float)]
    out, kept = [], []
    for pts in parts:
        new = simplify(pts)
        ok = dense_labels(workspace, new) == dense_labels(workspace, pts)
        out.append(new if ok else pts)
        kept.append(ok and len(new) < len(pts))
    before = sum(_length(p) for p in parts)
    return Refinement(out[0], out[1], kept[0], kept[1], before, sum(_length(p) for p in out))
