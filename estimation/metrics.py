"""Localisation metrics: per-source error, RMSE over runs, time to localise, OSPA.

Examples
--------
>>> import numpy as np
>>> from ltlkit.estimation.metrics import ospa, rmse
>>> round(ospa([[0, 0], [1, 1]], [[0, 0.1], [1, 1]], cutoff=1.0), 4)
0.0707
>>> rmse([0.1, 0.2, 0.2])
0.1732...
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["errors", "rmse", "time_to_localise", "ospa"]


def errors(estimates, truth) -> np.ndarray:
    """Euclidean error of each estimate against the matching true position.

    Parameters
    ----------
    estimates, truth : array_like
        Positions ``(..., 2)`` of the same shape.

    Returns
    -------
    numpy.ndarray
        The distances, in metres, of shape ``(...)``.
    """
    return np.linalg.norm(np.asarray(estimates, float) - np.asarray(truth, float), axis=-1)


def rmse(errs) -> float:
    """Root mean square of errors (over runs or sources).

    Parameters
    ----------
    errs : array_like
        Errors, in metres.

    Returns
    -------
    float
        ``sqrt(mean(errs²))``.
    """
    e = np.asarray(errs, dtype=float)
    return float(np.sqrt(np.mean(e ** 2)))


def time_to_localise(times, errs, radius: float) -> float:
    """The first time after which the error stays within ``radius`` (inf if never).

    Parameters
    ----------
    times : array_like
        Sample times, in seconds, increasing.
    errs : array_like
        The error at each time, in metres.
    radius : float
        The tolerance, in metres.

    Returns
    -------
    float
        The time from which every later error is at most ``radius``, or inf
        when the last error exceeds it.
    """
    times, errs = np.asarray(times, float), np.asarray(errs, float)
    ok = errs <= radius
    if not ok.any() or not ok[-1]:
        return float("inf")
    bad = np.flatnonzero(~ok)
    return float(times[bad[-1] + 1] if len(bad) else times[0])


def ospa(estimates, truth, *, cutoff: float = 1.0, order: int = 2) -> float:
    """Optimal sub-pattern assignment distance between two point sets (Schuhmacher et al. 2008).

    Handles sets of different sizes, so it applies when the number of
    sources is uncertain; ``cutoff`` bounds the cost of a missing point.

    Parameters
    ----------
    estimates, truth : array_like
        Point sets ``(m, 2)`` and ``(n, 2)``; either may be empty.
    cutoff : float
        ``c``: distances are capped at it, and it is the cost of each
        unmatched point.
    order : int
        ``p``, the order of the mean.

    Returns
    -------
    float
        The OSPA distance, between 0 and ``cutoff``.
    """
    x, y = np.atleast_2d(np.asarray(estimates, float)), np.atleast_2d(np.asarray(truth, float))
    if x.size == 0 and y.size == 0:
        return 0.0
    if x.size == 0 or y.size == 0:
        return float(cutoff)
    if len(x) > len(y):
        x, y = y, x
    d = np.minimum(np.linalg.norm(x[:, None] - y[None], axis=-1), cutoff) ** order
    rows, cols = linear_sum_assignment(d)
    total = d[rows, cols].sum() + cutoff ** order * (len(y) - len(x))
    return float((total / len(y)) ** (1 / order))
