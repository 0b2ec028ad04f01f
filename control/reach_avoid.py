"""Reach-avoid helpers shared by the tests, the benchmark and the examples.

:func:`route` plans a collision-free polyline on a fine grid around obstacles
inflated by the safety distance, then shortcuts it by line of sight;
:func:`shortest_path_length` is the reference length of the shortest path
keeping the clearance, from a visibility graph over the inflated obstacles'
vertices (placed 2 cm outside the clearance boundary, circles as
circumscribed 24-gons, visibility tested at ``d - 5 mm``), so the reference
is within about 1 % of the true optimum.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from ltlkit.geometry import Region, as_points

from .tracking import shortcut

__all__ = ["route", "shortest_path_length", "clearance"]


def clearance(obstacles, points) -> float:
    """The smallest distance from the points to any obstacle (regions)."""
    pts = as_points(points)
    return min((float(o.distance(pts).min()) for o in obstacles), default=math.inf)


def _visible(obstacles, d: float):
    def test(a, b) -> bool:
        n = int(math.ceil(math.hypot(*(b - a)) / 0.01)) + 1
        return clearance(obstacles, a + np.linspace(0, 1, n)[:, None] * (b - a)) >= d
    return test


def route(obstacles, start, goal, bounds, *, safety: float = 0.3, cell: float = 0.1) -> np.ndarray:
    """A shortcut grid path from ``start`` to ``goal`` keeping ``safety`` (plus a margin) from obstacles."""
    from ltlkit.planning import GridWorkspace, plan  # the grid planner, for this helper only

    margin = safety + 0.02
    ws = GridWorkspace(bounds, cell, regions=[Region("goal", circle=(tuple(goal), cell * 0.8))],
                       obstacles=[o.grown(margin) for o in obstacles], connectivity=8)
    p = plan(ws, "F goal", start)
    pts = np.array([start] + list(p.waypoints.prefix[1:]) + [p.waypoints.cycle[0], goal], dtype=float)
    return shortcut(pts, _visible(obstacles, safety))


def shortest_path_length(obstacles, start, goal, *, safety: float = 0.3) -> float:
    """Length of the shortest path from start to goal keeping ``safety`` clearance (visibility graph)."""
    eps = 0.02
    nodes = [np.asarray(start, float), np.asarray(goal, float)]
    for o in obstacles:
        if o.rect is not None:
            r = safety + eps
            (x0, x1), (y0, y1) = o.rect
            corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
            for cx, cy in corners:  # the rounded corner of the inflated box, as a few points
                for ang in np.linspace(0, 2 * math.pi, 16, endpoint=False):
                    q = np.array([cx + r * math.cos(ang), cy + r * math.sin(ang)])
                    if clearance([o], [q]) >= safety:
                        nodes.append(q)
        elif o.circle is not None:
            k = 24
            (cx, cy), radius = o.circle
            r = (radius + safety) / math.cos(math.pi / k) + eps
            nodes += [np.array([cx + r * math.cos(a), cy + r * math.sin(a)])
                      for a in np.linspace(0, 2 * math.pi, k, endpoint=False)]
        elif o.polygon is not None:
            c = np.asarray(o.center)
            for v in np.asarray(o.polygon, dtype=float):
                u = (v - c) / np.linalg.norm(v - c)
                nodes.append(v + u * (safety * 1.5 + eps))
    nodes = [q for q in nodes if clearance(obstacles, [q]) >= safety]
    vis = _visible(obstacles, safety - 0.005)
    n = len(nodes)
    src, dst, w = [], [], []
    for i in range(n):
        for j in range(i + 1, n):
            if vis(nodes[i], nodes[j]):
                length = float(np.hypot(*(nodes[j] - nodes[i])))
                src += [i, j]
                dst += [j, i]
                w += [length, length]
    g = csr_matrix((w, (src, dst)), shape=(n, n))
    return float(dijkstra(g, indices=0)[1])
