"""Read traces (words) from JSON.

A trace is a JSON object ``{"prefix": [[ap, ...], ...], "cycle": [[ap, ...], ...]}``
whose letters list the propositions that are true: an infinite lasso word.
Without ``cycle`` it is a finite trace (``{"prefix": [...]}``).  A ``cycle``
that is present must not be empty.  A trace has at most
:data:`ltlkit.limits.MAX_TRACE_LENGTH` letters.

Files are read as UTF-8 (a byte-order mark is accepted); every problem,
down to nesting that is too deep for a trace, is a :class:`TraceError`
that names the file and, for JSON syntax and CSV rows, the line.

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
import reprlib
from pathlib import Path

from .errors import TraceError, TraceLimitError
from .lasso import Lasso
from .limits import MAX_TRACE_LENGTH

__all__ = ["lasso_from_json", "trace_from_json", "load_trace", "load_trajectory", "trajectory_word"]

_KEYS = ("prefix", "cycle")
_SHORT = reprlib.Repr()  # bounded, never deep: for values quoted in messages
_SHORT.maxlevel, _SHORT.maxlist, _SHORT.maxdict, _SHORT.maxstring, _SHORT.maxother = 2, 4, 4, 40, 40


def _letters(value, key: str, used: int = 0) -> list[frozenset]:
    if not isinstance(value, list):
        raise TraceError(f"trace key {key!r} must be a list of letters, not {type(value).__name__}")
    if used + len(value) > MAX_TRACE_LENGTH:
        raise TraceLimitError(f"the trace has more than the limit of {MAX_TRACE_LENGTH} letters "
                              "(ltlkit.limits.MAX_TRACE_LENGTH)", limit="MAX_TRACE_LENGTH",
                              maximum=MAX_TRACE_LENGTH)
    out = []
    for i, letter in enumerate(value):
        if not isinstance(letter, list) or not all(isinstance(a, str) for a in letter):
            raise TraceError(f"{key}[{i}] must be a list of proposition names, got {_SHORT.repr(letter)}")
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
    return Lasso(_letters(obj.get("prefix", []), "prefix", len(cycle)), cycle)


#: A trace is an object of lists of lists of names: JSON nested deeper than this is not a trace.
_TRACE_DEPTH = 3


def _too_deep(text: str) -> tuple[int, int] | None:
    """(line, column) of the first bracket nested deeper than a trace can be, outside strings."""
    import re

    depth = 0
    for m in re.finditer(r'"(?:[^"\\]|\\.)*"|[\[{]|[\]}]', text):
        tok = m.group()
        if tok in "[{":
            depth += 1
            if depth > _TRACE_DEPTH:
                line = text.count("\n", 0, m.start()) + 1
                return line, m.start() - (text.rfind("\n", 0, m.start()) + 1) + 1
        elif tok in "]}":
            depth -= 1
    return None


def load_trace(path: str | Path) -> Lasso | list[frozenset]:
    """Read a JSON trace file: a lasso word, or a finite trace without ``cycle``.

    Raises
    ------
    TraceError
        ``PATH: problem`` for a file that is missing, not UTF-8, not JSON
        (with the line and column), nested deeper than a trace, or not a
        trace (naming the key, such as ``prefix[3]``).
    TraceLimitError
        More than :data:`ltlkit.limits.MAX_TRACE_LENGTH` letters.
    """
    from .textfile import read_text

    text = read_text(path, what="trace", error=TraceError)
    if not text.strip():
        raise TraceError(f"{path}: the file is empty")
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise TraceError(f"{path}: invalid JSON at line {e.lineno}, column {e.colno}: {e.msg}") from None
    except (RecursionError, ValueError) as e:  # nesting past the decoder's stack, a 5000-digit number
        where = _too_deep(text)
        if where is not None:
            raise TraceError(f"{path}: line {where[0]}, column {where[1]}: JSON nested deeper than a trace "
                             f"(an object of lists of letters: {_TRACE_DEPTH} levels)") from None
        raise TraceError(f"{path}: invalid JSON: {str(e).splitlines()[0]}") from None
    try:
        return trace_from_json(obj)
    except TraceLimitError as e:
        raise TraceLimitError(f"{path}: {e}", limit=e.limit, maximum=e.maximum) from None
    except TraceError as e:
        where = _too_deep(text)
        if where is not None:
            raise TraceError(f"{path}: line {where[0]}, column {where[1]}: JSON nested deeper than a trace "
                             f"(an object of lists of letters: {_TRACE_DEPTH} levels)") from None
        raise TraceError(f"{path}: {e}") from None


def load_trajectory(path: str | Path):
    """Read a CSV trajectory with columns ``t,x,y`` (and optionally ``theta``).

    Returns an ``(n, 3)`` array of ``t, x, y``; time must not decrease.

    Raises
    ------
    TraceError
        ``PATH: line N: problem`` for a missing column, a short row, a value
        that is not a number or not finite, time that goes backwards, CSV
        syntax; and for a file that is missing or not UTF-8 (a byte-order
        mark is accepted).
    TraceLimitError
        More than :data:`ltlkit.limits.MAX_TRACE_LENGTH` samples.
    """
    import csv
    import io
    import math

    import numpy as np

    from .textfile import read_text

    text = read_text(path, what="trajectory", error=TraceError)
    rows: list[list[float]] = []
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        header = next(reader, None)
        if header is None:
            raise TraceError(f"{path}: the file is empty")
        names = [h.strip() for h in header]
        missing = [c for c in ("t", "x", "y") if c not in names]
        if missing:
            raise TraceError(f"{path}: line 1: the header needs columns t, x, y (missing {', '.join(missing)}; "
                             f"found {', '.join(map(repr, names[:8]))})")
        cols = [names.index(c) for c in ("t", "x", "y")]
        for row in reader:
            n = reader.line_num
            if not row or not "".join(row).strip():
                continue
            if len(rows) >= MAX_TRACE_LENGTH:
                raise TraceLimitError(f"{path}: line {n}: more than the limit of {MAX_TRACE_LENGTH} samples "
                                      "(ltlkit.limits.MAX_TRACE_LENGTH)", limit="MAX_TRACE_LENGTH",
                                      maximum=MAX_TRACE_LENGTH)
            if len(row) <= max(cols):
                raise TraceError(f"{path}: line {n}: {len(row)} fields, but the header has {len(names)} "
                                 "(columns t, x, y need a value)")
            vals = []
            for name, c in zip(("t", "x", "y"), cols):
                try:
                    v = float(row[c])
                except ValueError:
                    raise TraceError(f"{path}: line {n}: column {name}: {_SHORT.repr(row[c])} "
                                     "is not a number") from None
                if not math.isfinite(v):
                    raise TraceError(f"{path}: line {n}: column {name}: {row[c].strip()} "
                                     "is not finite; values must be finite numbers")
                vals.append(v)
            if rows and vals[0] < rows[-1][0]:
                raise TraceError(f"{path}: line {n}: time goes backwards ({vals[0]:g} after {rows[-1][0]:g})")
            rows.append(vals)
    except csv.Error as e:
        raise TraceError(f"{path}: line {reader.line_num}: malformed CSV: {e}") from None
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
        If a sample lies outside the workspace or inside an obstacle (the line number assumes a
        one-line header).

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
    for k, obstacle in enumerate(getattr(workspace, "obstacles", ())):
        inside = obstacle.signed_distance(pts[:, 1:3]) > eps  # the interior: touching is no collision
        if inside.any():
            i = int(inside.argmax())
            raise TraceError(f"{source}: line {i + 2}: the point ({pts[i, 1]:g}, {pts[i, 2]:g}) lies inside "
                             f"obstacle {k} of the workspace (a collision, not a trajectory to judge)")
    return exact_word(pts[:, 1:3], workspace.regions, times=pts[:, 0])
