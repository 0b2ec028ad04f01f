"""Following a planner's path: one waypoint per predicted step.

:class:`PathTracker` turns a polyline (the cell centres of a plan, say) into
the ``(N, 2)`` targets the controller tracks: the robot's progress is its
nearest point on the path (never moving backwards), and the waypoints lie
ahead of it at the distances the robot could cover at full speed.

Examples
--------
>>> import numpy as np
>>> from ltlkit.control.tracking import PathTracker
>>> tr = PathTracker([[0, 0], [2, 0], [2, 2]], speed=0.5, dt=1.0, horizon=3)
>>> tr.targets(np.array([0.0, 0.0, 0.0]))
array([[0.5, 0. ],
       [1. , 0. ],
       [1.5, 0. ]])
"""

from __future__ import annotations

from typing import Callable, Sequence

import numpy as np
from ltlkit.errors import OptionError

__all__ = ["PathTracker", "shortcut"]


class PathTracker:
    """Waypoints along a polyline for a receding horizon of ``horizon`` steps.

    Parameters
    ----------
    points : sequence of [x, y]
        The polyline, in metres (repeated points are dropped).
    speed : float
        Speed the waypoints advance at, in m/s.
    dt : float
        Control period, in seconds: consecutive waypoints are ``speed * dt`` apart.
    horizon : int
        Number of waypoints :meth:`targets` returns.

    Raises
    ------
    ValueError
        If ``points`` is not a non-empty list of ``[x, y]``.
    """

    def __init__(self, points: Sequence, *, speed: float, dt: float, horizon: int):
        pts = np.asarray(points, dtype=float)
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 1:
            raise OptionError("a path needs at least one [x, y] point")
        keep = np.ones(len(pts), dtype=bool)
        keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 1e-12
        self.points = pts[keep]
        seg = np.hypot(*np.diff(self.points, axis=0).T) if len(self.points) > 1 else np.zeros(0)
        self.arc = np.concatenate([[0.0], np.cumsum(seg)])
        self.length = float(self.arc[-1])
        self.step = speed * dt
        self.horizon = horizon
        self.progress = 0.0

    def _point(self, s: float) -> np.ndarray:
        s = min(max(s, 0.0), self.length)
        if len(self.points) == 1:
            return self.points[0]
        i = min(int(np.searchsorted(self.arc, s, side="right")) - 1, len(self.points) - 2)
        t = (s - self.arc[i]) / max(self.arc[i + 1] - self.arc[i], 1e-12)
        return self.points[i] + t * (self.points[i + 1] - self.points[i])

    def _project(self, p: np.ndarray) -> float:
        if len(self.points) == 1:
            return 0.0
        a, b = self.points[:-1], self.points[1:]
        ab = b - a
        t = np.clip(((p - a) * ab).sum(1) / np.maximum((ab ** 2).sum(1), 1e-12), 0, 1)
        d = np.hypot(*(a + t[:, None] * ab - p).T)
        # only look a little ahead of the current progress, so loops in the path are followed in order
        window = (self.arc[:-1] <= self.progress + 3 * self.step * self.horizon)
        d = np.where(window, d, np.inf)
        k = int(np.argmin(d))
        return float(self.arc[k] + t[k] * (self.arc[k + 1] - self.arc[k]))

    def targets(self, state) -> np.ndarray:
        """The ``(horizon, 2)`` waypoints ahead of the robot."""
        self.progress = max(self.progress, self._project(np.asarray(state[:2], dtype=float)))
        return np.array([self._point(self.progress + (k + 1) * self.step) for k in range(self.horizon)])

    def remaining(self, state) -> float:
        """Distance along the path from the robot's progress to the end."""
        self.progress = max(self.progress, self._project(np.asarray(state[:2], dtype=float)))
        return self.length - self.progress


def shortcut(points: Sequence, visible: Callable[[np.ndarray, np.ndarray], bool]) -> np.ndarray:
    """Greedy line-of-sight shortcutting: from each kept point, jump to the farthest visible one.

    Parameters
    ----------
    points : sequence of [x, y]
        The polyline.
    visible : callable
        ``visible(a, b)`` is true when the segment from ``a`` to ``b`` is free.

    Returns
    -------
    numpy.ndarray
        The kept points, ``(k, 2)``, from the first to the last point.
    """
    pts = np.asarray(points, dtype=float)
    out = [pts[0]]
    i = 0
    while i < len(pts) - 1:
        j = len(pts) - 1
        while j > i + 1 and not visible(pts[i], pts[j]):
            j -= 1
        out.append(pts[j])
        i = j
    return np.array(out)
