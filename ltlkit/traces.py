"""Read traces (words) from JSON.

A trace is a JSON object ``{"prefix": [[ap, ...], ...], "cycle": [[ap, ...], ...]}``
whose letters list the propositions that are true: an infinite lasso word.
Without ``cycle`` it is a finite trace (``{"prefix": [...]}``).  A ``cycle``
that is present must not be empty.

Examples
--------
>>> from ltlkit.traces import lasso_from_json
>>> w = lasso_from_json({"prefix": [["a"]], "cycle": [["b"], []]})
>>> w.length
3
>>> lasso_from_json({"prefix": [], "cycle": [], "extra": 1})
Traceback (most recent call last):
...
ltlkit.errors.TraceError: unknown key 'extra' in trace; the keys are 'prefix' and 'cycle'
"""

from __future__ import annotations

import json
from pathlib import Path

from .errors import TraceError
from .lasso import Lasso

__all__ = ["lasso_from_json", "trace_from_json", "load_trace", "load_trajectory", "trajectory_word"]

_KEYS = ("prefix", "cycle")


def _letters(value, key: str) -> list[frozenset]:
    if not isinstance(value, list):
        raise TraceError(f"trace key {key!r} must be a list of letters, not {type(value).__name__}")
    out = []
    for i, letter in enumerate(value):
        if not isinstance(letter, list) or not all(isinstance(a, str) for a in letter):
            raise TraceError(f"{key}[{i}] must be a list of proposition names, got {letter!r}")
        out.append(frozenset(letter))
    return out


def trace_from_json(obj) -> Lasso | list[frozenset]:
    """A lasso word, or a finite trace (a list of letters) when there is no ``cycle``."""
    if isinstance(obj, dict) and "cycle" not in obj and "prefix" in obj and set(obj) <= set(_KEYS):
        return _letters(obj["prefix"], "prefix")
    return lasso_from_json(obj)


def lasso_from_json(obj) -> Lasso:
    """Validate a decoded JSON trace and return its :class:`~ltlkit.Lasso` word."""
    if not isinstance(obj, dict):
        raise TraceError(f"a trace must be a JSON object with 'prefix' and 'cycle', not {type(obj).__name__}")
    for key in obj:
        if key not in _KEYS:
            raise TraceError(f"unknown key {key!r} in trace; the keys are 'prefix' and 'cycle'")
    if "cycle" not in obj:
        raise TraceError("the trace has no 'cycle'")
    cycle = _letters(obj["cycle"], "cycle")
    if not cycle:
        raise TraceError("the trace's 'cycle' is empty; an infinite word needs at least one letter there")
    return Lasso(_letters(obj.get("prefix", []), "prefix"), cycle)


def load_trace(path: str | Path) -> Lasso | list[frozenset]:
    """Read a JSON trace file: a lasso word, or a finite trace without ``cycle``."""
    text = Path(path).read_text(encoding="utf-8")
    if not text.strip():
        raise TraceError(f"{path}: the file is empty")
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise TraceError(f"{path}: invalid JSON at line {e.lineno}, column {e.colno}: {e.msg}") from None
    try:
        return trace_from_json(obj)
    except TraceError as e:
        raise TraceError(f"{path}: {e}") from None


def load_trajectory(path: str | Path):
    """Read a CSV trajectory with columns ``t,x,y`` (and optionally ``theta``).

    Returns an ``(n, 3)`` array of ``t, x, y``; time must not decrease.
    """
    import csv

    import numpy as np

    rows = []
    with open(path, newline="", encoding="utf-8") as fh:
        reader = csv.reader(fh)
        header = next(reader, None)
        if header is None:
            raise TraceError(f"{path}: the file is empty")
        names = [h.strip() for h in header]
        missing = [c for c in ("t", "x", "y") if c not in names]
        if missing:
            raise TraceError(f"{path}: line 1: the header needs columns t, x, y (missing {', '.join(missing)})")
        cols = [names.index(c) for c in ("t", "x", "y")]
        for n, row in enumerate(reader, 2):
            if not row or not "".join(row).strip():
                continue
            try:
                vals = [float(row[c]) for c in cols]
            except (IndexError, ValueError):
                raise TraceError(f"{path}: line {n}: expected numbers in columns t, x, y") from None
            if not all(np.isfinite(vals)):
                raise TraceError(f"{path}: line {n}: values must be finite")
            if rows and vals[0] < rows[-1][0]:
                raise TraceError(f"{path}: line {n}: time goes backwards")
            rows.append(vals)
    if not rows:
        raise TraceError(f"{path}: no samples after the header")
    return np.array(rows)


def trajectory_word(samples, workspace, *, source: str = "trajectory"):
    """The exact word of a sampled trajectory over a workspace's regions.

    The samples' piecewise-linear path, labelled by
    :func:`ltlkit.trajectory.trajectory_word` (every boundary crossing
    between samples, stutter-free, each letter with its time and place);
    this wrapper checks the samples against the workspace's bounds first.

    Parameters
    ----------
    samples : (n, 3) array_like
        Rows ``t, x, y`` (as from :func:`load_trajectory`).
    workspace : object
        With ``bounds`` and ``regions`` (a planning workspace).
    source : str
        Named in errors (the file the samples came from).

    Returns
    -------
    ltlkit.trajectory.TrajectoryWord

    Raises
    ------
    TraceError
        If a sample lies outside the workspace (the line number assumes a one-line header).

    Examples
    --------
    >>> from ltlkit.planning import GridWorkspace, Region
    >>> ws = GridWorkspace([[0, 2], [0, 1]], 0.5, regions=[Region("a", rect=[[1, 2], [0, 1]])])
    >>> w = trajectory_word([[0, 0.5, 0.2], [1, 1.5, 0.2]], ws)
    >>> [sorted(x) for x in w], w.times.tolist()
    ([[], ['a']], [0.0, 0.5])
    """
    import numpy as np

    from .trajectory import trajectory_word as exact_word

    pts = np.asarray(samples, dtype=float)
    (x0, x1), (y0, y1) = workspace.bounds
    eps = 1e-9
    outside = (pts[:, 1] < x0 - eps) | (pts[:, 1] > x1 + eps) | (pts[:, 2] < y0 - eps) | (pts[:, 2] > y1 + eps)
    if outside.any():
        raise TraceError(f"{source}: line {int(outside.argmax()) + 2}: the point lies outside the workspace")
    return exact_word(pts[:, 1:3], workspace.regions, times=pts[:, 0])
