"""Obstacle shapes for the controller: :class:`ltlkit.geometry.Region` values.

The controller asks an obstacle for its distance, its nearest point (the
paper's *virtual robot*) and its centre; :class:`ltlkit.geometry.Region`
answers all three, vectorised.  ``Box``, ``Circle`` and ``Polygon`` are the
controller's historical constructors, kept as functions that return a
region (unnamed: an obstacle carries no proposition).

Examples
--------
>>> from ltlkit.control.obstacles import Box, Circle
>>> Box(0.0, 1.0, 0.0, 1.0).closest([[2.0, 0.5]]).tolist(), Circle(0.0, 0.0, 1.0).distance([[3.0, 0.0]]).tolist()
([[1.0, 0.5]], [2.0])
"""

from __future__ import annotations

import warnings

from ltlkit.geometry import Region

__all__ = ["Box", "Circle", "Polygon", "from_region"]


def Box(xmin: float, xmax: float, ymin: float, ymax: float) -> Region:  # noqa: N802 (a constructor)
    """An axis-aligned rectangle obstacle.

    Parameters
    ----------
    xmin, xmax, ymin, ymax : float

    Returns
    -------
    Region
        ``Region(rect=((xmin, xmax), (ymin, ymax)))``.

    Examples
    --------
    >>> Box(0, 2, 0, 1).rect
    ((0.0, 2.0), (0.0, 1.0))
    """
    return Region(rect=((xmin, xmax), (ymin, ymax)))


def Circle(cx: float, cy: float, r: float) -> Region:  # noqa: N802
    """A disc obstacle.

    Parameters
    ----------
    cx, cy : float
        The centre.
    r : float
        The radius (positive).

    Returns
    -------
    Region

    Examples
    --------
    >>> Circle(1, 0, 0.5).center
    (1.0, 0.0)
    """
    return Region(circle=((cx, cy), r))


def Polygon(vertices) -> Region:  # noqa: N802
    """A simple-polygon obstacle.

    Parameters
    ----------
    vertices : sequence of (x, y)

    Returns
    -------
    Region

    Examples
    --------
    >>> Polygon([(0, 0), (2, 0), (0, 2)]).contains([[0.5, 0.5]]).tolist()
    [True]
    """
    return Region(polygon=tuple(vertices))


def from_region(region: Region) -> Region:
    """Deprecated: regions are the controller's obstacles already; returns ``region``.

    Parameters
    ----------
    region : Region

    Returns
    -------
    Region
        The same object.

    Examples
    --------
    >>> import warnings
    >>> r = Box(0, 1, 0, 1)
    >>> with warnings.catch_warnings():
    ...     warnings.simplefilter("ignore")
    ...     from_region(r) is r
    True
    """
    warnings.warn("ltlkit.control.from_region is not needed: pass the Region itself", DeprecationWarning,
                  stacklevel=2)
    return region
