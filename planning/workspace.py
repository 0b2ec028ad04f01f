"""Grid workspaces: bounds, cells, labelled regions and obstacles.

Sound labels for a tracking controller
--------------------------------------
A robot driven along a plan does not sit on cell centres: it follows the
polyline through the centres, within a *tracking tolerance* ``tau`` of it.
While the plan is at node ``n`` (from halfway along the segment into ``n``
to halfway along the segment out of it) the robot is therefore inside the
closed disc ``N(n)`` of radius ``rho = tau + reach`` around the centre of
``n``, where ``reach`` is how far the half-segments go: ``cell / 2`` with
4-connectivity, ``cell / sqrt(2)`` with 8.  For every proposition ``p`` a
node is

- **definitely in p** when ``N(n)`` lies inside ``p`` (signed distance of the
  centre ``>= rho``): :meth:`GridWorkspace.definite`;
- **definitely out of p** when ``N(n)`` misses ``p`` (distance ``> rho``);
  :meth:`GridWorkspace.possible` is what is not definitely out;
- **ambiguous** otherwise.

:meth:`GridWorkspace.sound_labels` labels the planning system for a formula
so that the plan never relies on an ambiguous label in the direction that
could fail.  In the negation normal form of the formula, a proposition that
occurs only positively (a region to enter: ``F goal``, ``G F a``) is put on
a node only when the node is definitely in it; one that occurs only
negatively (a region to avoid: ``G !hazard``) is put on a node whenever the
node is possibly in it, so the product forbids the whole band.

*Why this is sound.*  Let the plan visit ``n0 n1 ...`` with word
``v = L(n0) L(n1) ...`` satisfying ``phi``.  While the plan is at ``n_i`` the
robot's letters (its exact word, :func:`ltlkit.trajectory.trajectory_word`)
each contain every positive-only proposition of ``L(n_i)`` (definite in) and
no negative-only proposition missing from ``L(n_i)`` (definite out).  So the
robot's word, before stuttering is removed, is ``w' = s_0 s_1 ...`` where each
block ``s_i`` is a nonempty sequence of letters that *dominate* ``L(n_i)``:
true at least where ``L(n_i)`` is on positive atoms, false at least where it
is on negative ones.  An NNF formula is monotone in that order, so the
stuttering ``L(n0)^k0 L(n1)^k1 ...`` of ``v`` satisfying ``phi`` implies that
``w'`` does; and if ``phi`` has no ``X`` it is stutter-invariant, so ``v``
satisfying it implies the stuttering does, and ``w'`` satisfying it implies
that the stutter-free word of the robot does.  Hence: for an X-free formula
whose every proposition has one polarity, a plan's word satisfying ``phi``
implies the robot's word satisfies ``phi``, provided the robot stays within
``tau`` of the plan's polyline (the runs record their tracking error to
check it, see :mod:`ltlkit.planning.mission`).

A proposition of both polarities (``A -> A U B``) has no such monotone
reading: an ambiguous node could make a letter that the plan did not
consider, and a boundary crossing can chatter.  Nor do the regions of a
declared partition: on the band along a shared boundary the truth is "left
or middle", which no single label says, and a crossing that chatters does
violate an ordering such as ``left U middle``.  For those formulas
:class:`~ltlkit.planning.sound.SoundWorkspace` (which both ``ltlkit plan``
and ``ltlkit simulate`` plan on, on the grid and on the roadmap) reads the
regions exactly instead: it uses only nodes farther than ``tau`` from every
boundary and crosses a boundary only along a straight, transversal move whose
exact word the product reads.  :meth:`GridWorkspace.sound_labels` is the
monotone labelling alone.  Every run is judged on its exact word (its
``verdict``), which is what the reports count.

Examples
--------
>>> from ltlkit.planning import GridWorkspace, Region
>>> ws = GridWorkspace([[0, 2], [0, 1]], 0.5, regions=[Region("left", rect=[[0, 1], [0, 1]])])
>>> ws.shape, ws.cell_of((0.3, 0.9)), sorted(ws.label((0, 1)))
((4, 2), (0, 1), ['left'])
>>> ws.center((3, 0))
(1.75, 0.25)

With a tolerance, the cells along the border of ``left`` are ambiguous:

>>> ws = GridWorkspace([[0, 2], [0, 1]], 0.5, regions=[Region("left", rect=[[0, 1], [0, 1]])],
...                    tolerance=0.1)
>>> [sorted(ws.definite((i, 0))) for i in range(4)], [sorted(ws.possible((i, 0))) for i in range(4)]
([[], [], [], []], [['left'], ['left'], ['left'], []])
"""

from __future__ import annotations

import math
import warnings
from typing import Callable, Hashable, Iterable, Protocol, Sequence, runtime_checkable

import numpy as np

from ltlkit.errors import ScenarioError
from ltlkit.geometry import Region
from ltlkit.system import IndexedSystem

__all__ = ["Workspace", "Region", "GridWorkspace", "polarities", "points_in_polygon", "closest_on_polygon",
           "grid_shape", "MAX_GRID_CELLS"]

#: The most cells a grid workspace may have (1000 x 1000): a finer grid is refused before anything
#: is allocated (labels, the transition system and the product all grow with it).
MAX_GRID_CELLS = 1_000_000


def grid_shape(bounds, cell, *, where: str = "workspace") -> tuple[int, int]:
    """The number of cells ``(nx, ny)`` of a grid over ``bounds`` with square cells of ``cell`` metres.

    The last cell of a row or column may stick out of the bounds when ``cell``
    does not divide the extent.

    Parameters
    ----------
    bounds : [[xmin, xmax], [ymin, ymax]]
        Finite, with min < max.
    cell : float
        Positive and finite.
    where : str
        The key errors name (``workspace`` gives ``workspace.bounds`` and ``workspace.cell``).

    Returns
    -------
    tuple of int

    Raises
    ------
    ScenarioError
        If the bounds or the cell are invalid, or the grid would have more than
        :data:`MAX_GRID_CELLS` cells.

    Examples
    --------
    >>> grid_shape([[0, 4], [0, 2]], 0.5)
    (8, 4)
    >>> grid_shape([[0, 10], [0, 10]], 0.001)
    Traceback (most recent call last):
    ...
    ltlkit.errors.ScenarioError: workspace.cell: 0.001 m cuts the workspace into 10000 x 10000 cells, more than the limit of 1000000 (MAX_GRID_CELLS); use a larger cell
    """
    key = (lambda k: f"{where}.{k}" if where else k)
    try:
        (x0, x1), (y0, y1) = bounds
        x0, x1, y0, y1 = (float(v) for v in (x0, x1, y0, y1))
    except (TypeError, ValueError):
        raise ScenarioError(f"{key('bounds')}: must be [[xmin, xmax], [ymin, ymax]]") from None
    if not all(math.isfinite(v) for v in (x0, x1, y0, y1)):
        raise ScenarioError(f"{key('bounds')}: must be finite, not {[[x0, x1], [y0, y1]]}")
    if not (x0 < x1 and y0 < y1):
        raise ScenarioError(f"{key('bounds')}: must be [[xmin, xmax], [ymin, ymax]] with min < max, "
                            f"not {[[x0, x1], [y0, y1]]}")
    try:
        cell = float(cell)
    except (TypeError, ValueError):
        raise ScenarioError(f"{key('cell')}: must be a positive number") from None
    if not (math.isfinite(cell) and cell > 0):
        raise ScenarioError(f"{key('cell')}: must be a positive number, not {cell}")
    fx, fy = (x1 - x0) / cell, (y1 - y0) / cell
    if not fx * fy <= MAX_GRID_CELLS * (1 + 1e-9):  # before any rounding, so that 1e300 cells cannot overflow
        nx, ny = (f"{math.ceil(v - 1e-9)}" if v < 1e12 else f"{v:.3g}" for v in (fx, fy))
        raise ScenarioError(f"{key('cell')}: {cell:g} m cuts the workspace into {nx} x {ny} cells, more than "
                            f"the limit of {MAX_GRID_CELLS} (MAX_GRID_CELLS); use a larger cell")
    nx = max(1, int(math.ceil(fx - 1e-9)))
    ny = max(1, int(math.ceil(fy - 1e-9)))
    if nx * ny > MAX_GRID_CELLS:
        raise ScenarioError(f"{key('cell')}: {cell:g} m cuts the workspace into {nx} x {ny} cells, more than "
                            f"the limit of {MAX_GRID_CELLS} (MAX_GRID_CELLS); use a larger cell")
    return nx, ny


@runtime_checkable
class Workspace(Protocol):
    """What plans, energy, relabelling, verification and the mission loop need from a workspace.

    A workspace abstracts the plane into *nodes* (grid cells, roadmap
    vertices) with region labels.  :class:`GridWorkspace` and
    :class:`~ltlkit.planning.roadmap.RoadmapWorkspace` implement it.

    Attributes
    ----------
    bounds : ((xmin, xmax), (ymin, ymax))
    regions, obstacles : tuple of Region
    partition : tuple of str
        Region names of which exactly one holds everywhere (empty if none).
    resolution : float
        How far a point may be from its node (a grid's cell size): the
        tolerance of "the robot has reached this node".
    """

    bounds: tuple
    regions: tuple
    obstacles: tuple
    partition: tuple
    resolution: float

    def system(self, start) -> IndexedSystem:
        """The labelled transition system of the nodes, starting at the node of ``start`` (metres)."""

    def node(self, point) -> Hashable:
        """The traversable node of a point (the nearest one when the point's own is not)."""

    def center(self, node) -> tuple[float, float]:
        """The position of a node, in metres."""

    def label(self, node) -> frozenset:
        """The region propositions of a node."""

    def label_of_point(self, point) -> frozenset:
        """The region propositions at a point."""

    def segment_labels(self, a, b) -> list[frozenset]:
        """The labels entered, in order, moving straight from ``a`` to ``b`` (repeats collapsed;
        empty when the label never changes)."""

    def in_free_space(self, points) -> np.ndarray:
        """Which points (an ``(n, 2)`` array) lie outside every obstacle."""

    def groups(self) -> list[set]:
        """The region partition for the translator (empty if none)."""

def polarities(formula) -> tuple[frozenset, frozenset]:
    """The propositions occurring positively, and negatively, in the negation normal form of ``formula``.

    Examples
    --------
    >>> pos, neg = polarities("G !hazard & F goal & G(a -> F b)")
    >>> sorted(pos), sorted(neg)
    (['b', 'goal'], ['a', 'hazard'])
    """
    from ltlkit import formula as fm
    from ltlkit.parser import parse

    pos, neg = set(), set()
    seen = set()
    stack = [fm.nnf(parse(formula))]
    while stack:
        g = stack.pop()
        if g in seen:
            continue
        seen.add(g)
        if g.kind == fm.AP:
            pos.add(g.name)
        elif g.kind == fm.NOT and g.children[0].kind == fm.AP:
            neg.add(g.children[0].name)
        else:
            stack.extend(g.children)
    return frozenset(pos), frozenset(neg)


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Deprecated: ``Region(polygon=polygon).contains(points)`` (closed polygon, vectorised GEOS)."""
    warnings.warn("points_in_polygon is deprecated: use ltlkit.geometry.Region(polygon=...).contains",
                  DeprecationWarning, stacklevel=2)
    return Region(polygon=tuple(map(tuple, np.asarray(polygon, dtype=float)))).contains(points)


def closest_on_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Deprecated: the nearest boundary point of a polygon; use ``ltlkit.geometry.Region``."""
    warnings.warn("closest_on_polygon is deprecated: use ltlkit.geometry.Region(polygon=...)",
                  DeprecationWarning, stacklevel=2)
    import shapely

    poly = Region(polygon=tuple(map(tuple, np.asarray(polygon, dtype=float))))
    lines = shapely.shortest_line(poly.shape.boundary, shapely.points(np.asarray(points, dtype=float)))
    return shapely.get_coordinates(lines).reshape(-1, 2, 2)[:, 0]


def _axis_centres(lo: float, hi: float, cell: float, n: int) -> np.ndarray:
    """Centres of the ``n`` cells of ``[lo, hi]``, the last one clipped to ``hi`` when it overhangs."""
    i = np.arange(n)
    left = lo + i * cell
    return np.where(left + cell <= hi + 1e-9, lo + (i + 0.5) * cell, (left + hi) / 2)


class GridWorkspace:
    """A rectangular workspace cut into square cells.

    Parameters
    ----------
    bounds : [[xmin, xmax], [ymin, ymax]]
        The workspace, in metres.
    cell : float
        Cell size in metres; the grid may have at most :data:`MAX_GRID_CELLS` cells.
        When it does not divide the bounds, the last row or column of cells is
        clipped to them, and its nodes sit at the centres of the clipped cells:
        every node lies inside the bounds.  (Scenarios require a cell that
        divides the bounds.)
    regions : sequence of Region
        Labelled regions; a cell carries a region's proposition when its
        centre lies in the region.
    obstacles : sequence of Region
        A cell whose centre lies in an obstacle is not traversable.
    connectivity : {4, 8}
        Moves between side neighbours, or also diagonal ones (a diagonal
        move needs both side cells free, so it never cuts an obstacle's
        corner).  Moves cost their length in metres.
    partition : sequence of str, optional
        Region names of which exactly one holds everywhere; passed to the
        translator (:func:`ltlkit.translate`'s ``exclusive``).
    clearance : float
        Cells whose centre is closer than this to an obstacle are not
        traversable either, so that plans keep the distance a controller
        needs (its safety distance).
    tolerance : float
        The tracking tolerance ``tau`` (metres) of the three-valued labels
        (:meth:`definite`, :meth:`possible`, :meth:`sound_labels`; see the
        module docstring).  :meth:`label` stays the label of the cell centre.
    """

    def __init__(self, bounds, cell: float, *, regions: Sequence[Region] = (),
                 obstacles: Sequence[Region] = (), connectivity: int = 4,
                 partition: Sequence[str] | None = None, clearance: float = 0.0,
                 tolerance: float = 0.0):
        nx, ny = grid_shape(bounds, cell)
        (x0, x1), (y0, y1) = bounds
        if connectivity not in (4, 8):
            raise ScenarioError("workspace.connectivity must be 4 or 8")
        self.bounds = ((float(x0), float(x1)), (float(y0), float(y1)))
        self.cell = float(cell)
        self.regions = tuple(regions)
        self.obstacles = tuple(obstacles)
        self.connectivity = connectivity
        names = [r.name for r in self.regions]
        self.partition = tuple(partition) if partition else ()
        unknown = [p for p in self.partition if p not in names]
        if unknown:
            raise ScenarioError(f"workspace.partition names unknown regions {unknown}")
        self.shape = (nx, ny)
        # node i sits at the centre of its cell clipped to the bounds: every node lies inside them
        self._cx, self._cy = _axis_centres(x0, x1, cell, nx), _axis_centres(y0, y1, cell, ny)
        ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
        centres = np.stack([self._cx[ii.ravel()], self._cy[jj.ravel()]], axis=1)
        self.centres = centres.reshape(nx, ny, 2)
        if clearance < 0:
            raise ScenarioError("clearance must be >= 0")
        self.clearance = float(clearance)
        free = np.ones(nx * ny, dtype=bool)
        for ob in self.obstacles:
            free &= ~ob.contains(centres) if clearance == 0 else ob.distance(centres) >= clearance
        self.free = free.reshape(nx, ny)
        if not tolerance >= 0:
            raise ScenarioError("tolerance must be >= 0")
        self.tolerance = float(tolerance)
        self.reach = self.cell / (2 if connectivity == 4 else math.sqrt(2))
        self._definite, self._possible = self._three_valued(centres, self.tolerance + self.reach)
        inside: dict = {}
        for r in self.regions:  # regions sharing a name act as their union
            inside[r.name] = inside.get(r.name, False) | r.contains(centres).reshape(nx, ny)
        self._labels = [[frozenset(n for n, m in inside.items() if m[i, j]) for j in range(ny)]
                        for i in range(nx)]
        if self.partition:
            for i in range(nx):
                for j in range(ny):
                    k = sum(1 for p in self.partition if p in self._labels[i][j])
                    if k != 1 and self.free[i, j]:
                        raise ScenarioError(
                            f"workspace.partition: the cell centred at {tuple(self.centres[i, j].tolist())} lies in "
                            f"{k} of the regions {list(self.partition)}; exactly one is required")

    def _three_valued(self, centres: np.ndarray, rho: float):
        """Per cell: the names whose region surely holds on the disc of radius rho, and those it may."""
        nx, ny = self.shape
        sure: dict = {}
        maybe: dict = {}
        for r in self.regions:
            sd = r.signed_distance(centres)
            sure[r.name] = sure.get(r.name, False) | (sd >= rho)
            maybe[r.name] = maybe.get(r.name, False) | (sd >= -rho)
        pick = (lambda m, k: frozenset(n for n, v in m.items() if v[k]))
        return ([pick(sure, k) for k in range(nx * ny)], [pick(maybe, k) for k in range(nx * ny)])

    def definite(self, cell) -> frozenset:
        """The names whose region holds everywhere within ``tolerance + reach`` of the cell's centre."""
        return self._definite[cell[0] * self.shape[1] + cell[1]]

    def possible(self, cell) -> frozenset:
        """The names whose region comes within ``tolerance + reach`` of the cell's centre."""
        return self._possible[cell[0] * self.shape[1] + cell[1]]

    def sound_labels(self, formula) -> Callable:
        """The labelling of the module docstring for ``formula``: a function from a cell to its label.

        Positive-only propositions: :meth:`definite`; negative-only ones:
        :meth:`possible`; the others, the regions of a declared partition and
        names the formula does not use: the centre's :meth:`label`.

        Examples
        --------
        >>> from ltlkit.planning import GridWorkspace, Region
        >>> ws = GridWorkspace([[0, 3], [0, 1]], 0.5, tolerance=0.1,
        ...                    regions=[Region("goal", rect=[[0, 1], [0, 1]]), Region("hazard", rect=[[2, 3], [0, 1]])])
        >>> label = ws.sound_labels("F goal & G !hazard")
        >>> [sorted(label((i, 0))) for i in range(6)]
        [[], [], [], ['hazard'], ['hazard'], ['hazard']]
        >>> [sorted(ws.label((i, 0))) for i in range(6)]
        [['goal'], ['goal'], [], [], ['hazard'], ['hazard']]
        """
        pos, neg = polarities(formula)
        shared = set(self.partition)
        up, down = pos - neg - shared, neg - pos - shared

        def label(cell) -> frozenset:
            centre = self.label(cell)
            return frozenset((centre - up - down) | (self.definite(cell) & up) | (self.possible(cell) & down))

        return label

    def cell_of(self, point) -> tuple[int, int]:
        """The cell containing a point (the paper's o(p)); points on the border are clamped."""
        (x0, x1), (y0, y1) = self.bounds
        x, y = float(point[0]), float(point[1])
        if not (x0 - 1e-9 <= x <= x1 + 1e-9 and y0 - 1e-9 <= y <= y1 + 1e-9):
            raise ScenarioError(f"point {(x, y)} lies outside the workspace bounds {self.bounds}")
        i = min(int((x - x0) / self.cell), self.shape[0] - 1)
        j = min(int((y - y0) / self.cell), self.shape[1] - 1)
        return max(i, 0), max(j, 0)

    def cells_of(self, points) -> np.ndarray:
        """Cells of many points, as an ``(n, 2)`` integer array."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        (x0, _), (y0, _) = self.bounds
        ij = np.floor((pts - [x0, y0]) / self.cell).astype(int)
        return np.clip(ij, 0, np.array(self.shape) - 1)

    def center(self, cell) -> tuple[float, float]:
        """The centre of a cell, in metres."""
        c = self.centres[cell[0], cell[1]]
        return float(c[0]), float(c[1])

    def label(self, cell) -> frozenset:
        """The region propositions of a cell."""
        return self._labels[cell[0]][cell[1]]

    def label_of_point(self, point) -> frozenset:
        """The region propositions at a point (by its cell, the planner's view)."""
        return self.label(self.cell_of(point))

    def is_free(self, cell) -> bool:
        """Whether a cell is traversable (outside the obstacles and their clearance)."""
        return bool(self.free[cell[0], cell[1]])

    @property
    def resolution(self) -> float:
        """The cell size (the :class:`Workspace` tolerance)."""
        return self.cell

    def node(self, point) -> tuple[int, int]:
        """The free cell of a point (clamped to the bounds), or the free cell nearest it."""
        c = self.cell_of(np.clip(np.asarray(point[:2], dtype=float), *np.array(self.bounds).T))
        if self.free[c]:
            return c
        free = np.argwhere(self.free)
        if not len(free):
            raise ScenarioError("the workspace has no free cell")
        k = int(np.argmin(((free - np.array(c)) ** 2).sum(1)))
        return tuple(int(v) for v in free[k])

    def segment_labels(self, a, b) -> list[frozenset]:
        """The labels of the cells entered moving straight from ``a`` to ``b`` (repeats collapsed)."""
        a, b = np.asarray(a[:2], dtype=float), np.asarray(b[:2], dtype=float)
        n = max(1, int(math.ceil(float(np.hypot(*(b - a))) / (self.cell / 8))))
        cells = self.cells_of(a + np.linspace(0, 1, n + 1)[:, None] * (b - a))
        out, prev = [], self.label(tuple(cells[0]))
        for c in cells[1:]:
            lab = self.label(tuple(c))
            if lab != prev:
                out.append(lab)
                prev = lab
        return out

    def in_free_space(self, points) -> np.ndarray:
        """Which points lie outside every obstacle."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        inside = np.zeros(len(pts), dtype=bool)
        for ob in self.obstacles:
            inside |= ob.contains(pts)
        return ~inside

    def groups(self) -> list[set]:
        """The region partition for the translator (empty if none)."""
        return [set(self.partition)] if self.partition else []

    def system(self, start) -> IndexedSystem:
        """The transition system of the free cells, starting at the cell of ``start`` (metres)."""
        if not self.in_free_space([start[:2]])[0]:
            raise ScenarioError(f"the start {tuple(float(v) for v in start[:2])} lies in an obstacle")
        return self.system_from_cell(self.node(start))  # a start within the clearance: its nearest free cell

    def system_from_cell(self, start_cell, *, labels: Callable | None = None) -> IndexedSystem:
        """The transition system of the free cells from ``start_cell``; ``labels`` maps a cell to its
        label (default :meth:`label`; e.g. :meth:`sound_labels`)."""
        label = self.label if labels is None else labels
        nx, ny = self.shape
        ids = -np.ones((nx, ny), dtype=np.int64)
        free_cells = [(i, j) for i in range(nx) for j in range(ny) if self.free[i, j]]
        for k, (i, j) in enumerate(free_cells):
            ids[i, j] = k
        steps = [(1, 0), (-1, 0), (0, 1), (0, -1)]
        if self.connectivity == 8:
            steps += [(1, 1), (1, -1), (-1, 1), (-1, -1)]
        src, dst, cost = [], [], []
        fi = np.array([c[0] for c in free_cells])
        fj = np.array([c[1] for c in free_cells])
        for di, dj in steps:
            ti, tj = fi + di, fj + dj
            ok = (ti >= 0) & (ti < nx) & (tj >= 0) & (tj < ny)
            ok[ok] &= self.free[ti[ok], tj[ok]]
            if di and dj:  # no corner cutting
                ok[ok] &= self.free[fi[ok] + di, fj[ok]] & self.free[fi[ok], fj[ok] + dj]
            src.append(ids[fi[ok], fj[ok]])
            dst.append(ids[ti[ok], tj[ok]])
            cost.append(self._step_cost(fi[ok], fj[ok], di, dj))
        return IndexedSystem(tuple(free_cells), np.concatenate(src), np.concatenate(dst), np.concatenate(cost),
                             tuple(label(c) for c in free_cells), (int(ids[start_cell]),))

    def _step_cost(self, i: np.ndarray, j: np.ndarray, di: int, dj: int) -> np.ndarray:
        """Lengths of the moves ``(i, j) -> (i + di, j + dj)``: ``cell * hypot(di, dj)`` between whole
        cells, the distance between the nodes where a clipped cell at the bounds is involved."""
        sx = np.abs(self._cx[i + di] - self._cx[i])
        sy = np.abs(self._cy[j + dj] - self._cy[j])
        whole = np.isclose(sx, abs(di) * self.cell, rtol=0, atol=1e-12) & \
            np.isclose(sy, abs(dj) * self.cell, rtol=0, atol=1e-12)
        return np.where(whole, self.cell * math.hypot(di, dj), np.hypot(sx, sy))

    def labels_along(self, points: Iterable) -> list[frozenset]:
        """The labels of the cells a sequence of points lies in."""
        return [self.label(tuple(c)) for c in self.cells_of(np.asarray(list(points), dtype=float))]
