"""The word of a continuous trajectory: region sets along a piecewise-linear path, exactly.

A trajectory is the piecewise-linear path through its samples ``(t, x, y)``.
Its *word* is the sequence of sets of region names that hold along that
path, read in order, **with stuttering removed** (two consecutive letters
always differ), each letter with the time and the position where it begins.

How it is computed (exact geometry, no cell centres):

1. :func:`ltlkit.geometry.refine_at_crossings` inserts a vertex at every
   point where the path meets a region's boundary between two samples.
2. Between two consecutive refined vertices no membership changes on the
   *open* segment, so the path is a sequence of pieces
   ``v0, (v0, v1), v1, (v1, v2), ..., v_m``: the vertices, and the open
   segments between them, each labelled once (an open segment at its
   midpoint).  A path that touches a boundary at one point, or crosses two
   overlapping regions' boundaries at one point, yields a one-point letter.
3. Regions are closed sets (:mod:`ltlkit.geometry`): a point on a boundary
   is inside.  A crossing vertex lies on a boundary by construction, so its
   membership is read with a tolerance of ``1e-9`` m to absorb rounding in
   the interpolated coordinates; samples and open pieces are read exactly.
4. Consecutive equal letters are merged; a letter keeps the time and
   position of its first piece (for an open piece, its left end).

On a shared boundary of two regions (for instance the regions of a declared
partition) a point lies in both, so a trajectory's word need not respect a
partition; judge such words without the partition assumption.

Examples
--------
>>> from ltlkit.geometry import Region
>>> from ltlkit.trajectory import trajectory_word
>>> a = Region("a", rect=[[1, 2], [-1, 1]])
>>> w = trajectory_word([[0, 0], [4, 0]], [a], times=[0, 8])
>>> [sorted(x) for x in w.letters]
[[], ['a'], []]
>>> w.times.tolist(), w.points[:, 0].tolist()
([0.0, 2.0, 4.0], [0.0, 1.0, 2.0])

A path that only touches a region at one point gives a one-point letter:

>>> [sorted(x) for x in trajectory_word([[0, 2], [1.5, 1], [3, 2]], [a]).letters]
[[], ['a'], []]
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from .geometry import Region, as_points, refine_at_crossings

__all__ = ["TrajectoryWord", "trajectory_word", "ON_BOUNDARY"]

ON_BOUNDARY = 1e-9
"""Metres: how far from a boundary an interpolated crossing vertex may land and still count as on it."""


@dataclass(frozen=True)
class TrajectoryWord:
    """A stutter-free finite word with where and when each letter begins.

    Attributes
    ----------
    letters : tuple of frozenset
        The region names true along each piece; consecutive letters differ.
    times : ndarray, shape (n,)
        When each letter begins (sample times are interpolated linearly).
    points : ndarray, shape (n, 2)
        Where each letter begins.
    """

    letters: tuple
    times: np.ndarray
    points: np.ndarray

    def __len__(self) -> int:
        return len(self.letters)

    def __iter__(self):
        return iter(self.letters)

    def __getitem__(self, i):
        return self.letters[i]

    def where(self, position: int) -> tuple[float, float, float]:
        """``(t, x, y)`` at which letter ``position`` begins (e.g. where a verdict became certain)."""
        return float(self.times[position]), float(self.points[position, 0]), float(self.points[position, 1])


def _memberships(points: np.ndarray, regions: Sequence[Region], on_boundary: np.ndarray) -> list[frozenset]:
    names = sorted({r.name for r in regions})
    inside = {n: np.zeros(len(points), dtype=bool) for n in names}
    for r in regions:
        m = r.contains(points)
        if on_boundary.any():
            near = np.zeros(len(points), dtype=bool)
            near[on_boundary] = r.boundary_distance(points[on_boundary]) <= ON_BOUNDARY
            m = m | near
        inside[r.name] |= m
    cols = [inside[n] for n in names]
    return [frozenset(n for n, c in zip(names, cols) if c[k]) for k in range(len(points))]


def trajectory_word(points, regions: Iterable[Region], *, times=None) -> TrajectoryWord:
    """The word of the piecewise-linear path through ``points``, over the named ``regions``.

    Parameters
    ----------
    points : (n, 2) array_like
        The samples, ``n >= 1``.
    regions : iterable of Region
        Labelled regions; a region without a name (an obstacle) is ignored,
        and regions sharing a name act as their union.
    times : (n,) array_like, optional
        Sample times (default: the sample index).

    Returns
    -------
    TrajectoryWord

    Raises
    ------
    GeometryError
        If the points are not finite pairs or ``times`` has the wrong length.

    Examples
    --------
    >>> from ltlkit.geometry import Region
    >>> rooms = [Region("a", rect=[[0, 1], [0, 1]]), Region("b", rect=[[1, 2], [0, 1]])]
    >>> w = trajectory_word([[0.5, 0.5], [1.5, 0.5]], rooms)
    >>> [sorted(x) for x in w.letters], w.where(1)
    ([['a'], ['a', 'b'], ['b']], (0.5, 1.0, 0.5))
    """
    pts = as_points(points)
    named = [r for r in regions if r.name is not None]
    if len(pts) == 0:
        return TrajectoryWord((), np.zeros(0), np.zeros((0, 2)))
    vs, ts, is_sample = refine_at_crossings(pts, named, times=times)
    m = len(vs)
    # pieces in order: v0, (v0, v1), v1, ..., v_{m-1}; open pieces labelled at their midpoints
    piece_pts = np.empty((2 * m - 1, 2))
    piece_pts[0::2] = vs
    piece_pts[1::2] = (vs[:-1] + vs[1:]) / 2
    start_pts = np.repeat(vs, 2, axis=0)[: 2 * m - 1]
    start_ts = np.repeat(ts, 2)[: 2 * m - 1]
    on_boundary = np.zeros(2 * m - 1, dtype=bool)
    on_boundary[0::2] = ~is_sample
    letters = _memberships(piece_pts, named, on_boundary)
    keep = [0] + [k for k in range(1, len(letters)) if letters[k] != letters[k - 1]]
    return TrajectoryWord(tuple(letters[k] for k in keep), start_ts[keep].astype(float), start_pts[keep])
