"""Obstacle shapes for the controller: closest points and distances.

Examples
--------
>>> from ltlkit.control.obstacles import Box, Circle
>>> Box(0.0, 1.0, 0.0, 1.0).closest((2.0, 0.5)), Circle(0.0, 0.0, 1.0).distance((3.0, 0.0))
((1.0, 0.5), 2.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ltlkit.planning.workspace import closest_on_polygon, points_in_polygon

__all__ = ["Box", "Circle", "Polygon", "from_region"]


@dataclass(frozen=True)
class Box:
    """An axis-aligned rectangle.

    Parameters
    ----------
    xmin, xmax, ymin, ymax : float
        Its sides, in metres.
    """

    xmin: float
    xmax: float
    ymin: float
    ymax: float

    def closest(self, p) -> tuple[float, float]:
        """The point of the box nearest ``p`` (the paper's virtual robot); ``p`` itself if inside."""
        return (min(max(p[0], self.xmin), self.xmax), min(max(p[1], self.ymin), self.ymax))

    def contains(self, p) -> bool:
        return self.xmin <= p[0] <= self.xmax and self.ymin <= p[1] <= self.ymax

    def center(self) -> tuple[float, float]:
        return ((self.xmin + self.xmax) / 2, (self.ymin + self.ymax) / 2)

    def distance(self, p) -> float:
        c = self.closest(p)
        return math.hypot(p[0] - c[0], p[1] - c[1])


@dataclass(frozen=True)
class Circle:
    """A disc.

    Parameters
    ----------
    cx, cy : float
        Its centre, in metres.
    r : float
        Its radius, in metres.
    """

    cx: float
    cy: float
    r: float

    def closest(self, p) -> tuple[float, float]:
        dx, dy = p[0] - self.cx, p[1] - self.cy
        d = math.hypot(dx, dy)
        if d <= self.r:
            return (float(p[0]), float(p[1]))
        return (self.cx + self.r * dx / d, self.cy + self.r * dy / d)

    def contains(self, p) -> bool:
        return math.hypot(p[0] - self.cx, p[1] - self.cy) <= self.r

    def center(self) -> tuple[float, float]:
        return (self.cx, self.cy)

    def distance(self, p) -> float:
        return max(math.hypot(p[0] - self.cx, p[1] - self.cy) - self.r, 0.0)


@dataclass(frozen=True)
class Polygon:
    """A simple polygon.

    Parameters
    ----------
    vertices : tuple of (x, y)
        Its vertices in order, in metres.
    """

    vertices: tuple

    def closest(self, p) -> tuple[float, float]:
        if self.contains(p):
            return (float(p[0]), float(p[1]))
        c = closest_on_polygon(np.array([p], dtype=float), np.asarray(self.vertices, dtype=float))[0]
        return (float(c[0]), float(c[1]))

    def contains(self, p) -> bool:
        return bool(points_in_polygon(np.array([p], dtype=float), np.asarray(self.vertices, dtype=float))[0])

    def center(self) -> tuple[float, float]:
        v = np.asarray(self.vertices, dtype=float)
        return (float(v[:, 0].mean()), float(v[:, 1].mean()))

    def distance(self, p) -> float:
        c = self.closest(p)
        return math.hypot(p[0] - c[0], p[1] - c[1])


def from_region(region):
    """The controller shape of a :class:`ltlkit.planning.Region` (rect, circle or polygon).

    Parameters
    ----------
    region : ltlkit.planning.Region
        A rectangle, circle or polygon region.

    Returns
    -------
    Box, Circle or Polygon
        The same shape, for :class:`RecedingHorizonController`'s obstacles.
    """
    if region.rect is not None:
        (x0, x1), (y0, y1) = region.rect
        return Box(x0, x1, y0, y1)
    if region.circle is not None:
        (cx, cy), r = region.circle
        return Circle(cx, cy, r)
    return Polygon(tuple(region.polygon))
