"""Grid workspaces: bounds, cells, labelled regions and obstacles.

Examples
--------
>>> from ltlkit.planning import GridWorkspace, Region
>>> ws = GridWorkspace([[0, 2], [0, 1]], 0.5, regions=[Region("left", rect=[[0, 1], [0, 1]])])
>>> ws.shape, ws.cell_of((0.3, 0.9)), sorted(ws.label((0, 1)))
((4, 2), (0, 1), ['left'])
>>> ws.center((3, 0))
(1.75, 0.25)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from ltlkit.errors import ScenarioError
from ltlkit.system import IndexedSystem

__all__ = ["Region", "GridWorkspace", "points_in_polygon", "closest_on_polygon"]


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd rule test of many points against one simple polygon (vectorised)."""
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    x1, y1 = polygon[:, 0][None, :], polygon[:, 1][None, :]
    x2, y2 = np.roll(polygon[:, 0], -1)[None, :], np.roll(polygon[:, 1], -1)[None, :]
    crosses = (y1 > y) != (y2 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    return (crosses & (x < xi)).sum(axis=1) % 2 == 1


def closest_on_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """For each point, the nearest point of the polygon's boundary (vectorised)."""
    a, b = polygon, np.roll(polygon, -1, axis=0)
    ab = b - a
    t = np.clip(((points[:, None, :] - a[None]) * ab[None]).sum(-1) / (ab ** 2).sum(-1)[None], 0, 1)
    proj = a[None] + t[..., None] * ab[None]
    k = np.linalg.norm(points[:, None, :] - proj, axis=-1).argmin(axis=1)
    return proj[np.arange(len(points)), k]


@dataclass(frozen=True)
class Region:
    """A named area: a rectangle ``[[xmin, xmax], [ymin, ymax]]``, a polygon, or a circle.

    ``name`` is the atomic proposition that holds in the region (None for an
    obstacle).
    """

    name: str | None = None
    rect: tuple | None = None
    polygon: tuple | None = None
    circle: tuple | None = None  # ((cx, cy), radius)

    def __post_init__(self):
        given = [k for k in ("rect", "polygon", "circle") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ScenarioError(f"region {self.name!r} needs exactly one of rect, polygon or circle")
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            if not (x0 < x1 and y0 < y1):
                raise ScenarioError(f"region {self.name!r}: rect must be [[xmin, xmax], [ymin, ymax]] "
                                    "with min < max")
            object.__setattr__(self, "rect", ((float(x0), float(x1)), (float(y0), float(y1))))
        if self.polygon is not None:
            pts = tuple((float(a), float(b)) for a, b in self.polygon)
            if len(pts) < 3:
                raise ScenarioError(f"region {self.name!r}: a polygon needs at least 3 vertices")
            object.__setattr__(self, "polygon", pts)
        if self.circle is not None:
            (cx, cy), r = self.circle
            if not r > 0:
                raise ScenarioError(f"region {self.name!r}: a circle needs a positive radius")
            object.__setattr__(self, "circle", ((float(cx), float(cy)), float(r)))

    def contains(self, points) -> np.ndarray:
        """Which of the points (an ``(n, 2)`` array) lie in the region."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            return (pts[:, 0] >= x0) & (pts[:, 0] <= x1) & (pts[:, 1] >= y0) & (pts[:, 1] <= y1)
        if self.circle is not None:
            (cx, cy), r = self.circle
            return np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) <= r
        return points_in_polygon(pts, np.asarray(self.polygon))

    def distance(self, points) -> np.ndarray:
        """Euclidean distance from each point to the region (0 inside)."""
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        if self.rect is not None:
            (x0, x1), (y0, y1) = self.rect
            dx = np.maximum(np.maximum(x0 - pts[:, 0], 0), pts[:, 0] - x1)
            dy = np.maximum(np.maximum(y0 - pts[:, 1], 0), pts[:, 1] - y1)
            return np.hypot(dx, dy)
        if self.circle is not None:
            (cx, cy), r = self.circle
            return np.maximum(np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) - r, 0)
        d = np.linalg.norm(pts - closest_on_polygon(pts, np.asarray(self.polygon)), axis=1)
        return np.where(self.contains(pts), 0.0, d)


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
        Cell size in metres.  When it does not divide the bounds, the last
        row or column of cells is clipped to them, and its nodes sit at the
        centres of the clipped cells: every node lies inside the bounds.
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
    """

    def __init__(self, bounds, cell: float, *, regions: Sequence[Region] = (),
                 obstacles: Sequence[Region] = (), connectivity: int = 4,
                 partition: Sequence[str] | None = None, clearance: float = 0.0):
        (x0, x1), (y0, y1) = bounds
        if not (x0 < x1 and y0 < y1):
            raise ScenarioError("workspace.bounds must be [[xmin, xmax], [ymin, ymax]] with min < max")
        if not cell > 0:
            raise ScenarioError("workspace.cell must be positive")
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
        nx = max(1, int(math.ceil((x1 - x0) / cell - 1e-9)))
        ny = max(1, int(math.ceil((y1 - y0) / cell - 1e-9)))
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
        inside = {r.name: r.contains(centres).reshape(nx, ny) for r in self.regions}
        self._labels = [[frozenset(n for n, m in inside.items() if m[i, j]) for j in range(ny)]
                        for i in range(nx)]
        if self.partition:
            for i in range(nx):
                for j in range(ny):
                    k = sum(1 for p in self.partition if p in self._labels[i][j])
                    if k != 1 and self.free[i, j]:
                        raise ScenarioError(
                            f"workspace.partition: the cell centred at {tuple(self.centres[i, j])} lies in "
                            f"{k} of the regions {list(self.partition)}; exactly one is required")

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
        return bool(self.free[cell[0], cell[1]])

    def groups(self) -> list[set]:
        """The region partition for the translator (empty if none)."""
        return [set(self.partition)] if self.partition else []

    def system(self, start) -> IndexedSystem:
        """The transition system of the free cells, starting at the cell of ``start`` (metres)."""
        c = self.cell_of(start)
        if not self.is_free(c):
            raise ScenarioError(f"the start {tuple(start)} lies in an obstacle")
        return self.system_from_cell(c)

    def system_from_cell(self, start_cell) -> IndexedSystem:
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
                             tuple(self.label(c) for c in free_cells), (int(ids[start_cell]),))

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
