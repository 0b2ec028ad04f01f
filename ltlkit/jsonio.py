"""Strict JSON output: what ltlkit writes is valid JSON (RFC 8259) that any reader accepts.

Python's :func:`json.dumps` writes ``Infinity`` and ``NaN`` by default, which
are not JSON; and numpy scalars are not serialisable at all.  :func:`jsonable`
maps a value to plain JSON data (a non-finite number becomes ``null``, a
numpy scalar or array a plain number or list, a set a sorted list, a tuple a
list), and :func:`dumps` writes it with ``allow_nan=False``, so a value that
slipped through raises instead of writing invalid JSON.

Examples
--------
>>> import numpy as np
>>> from ltlkit.jsonio import dumps
>>> dumps({"time": float("inf"), "error": np.float64(0.25), "runs": np.int64(3), "xy": np.array([1.0, 2.0])})
'{"time": null, "error": 0.25, "runs": 3, "xy": [1.0, 2.0]}'
"""

from __future__ import annotations

import json
import math
from typing import Any

__all__ = ["jsonable", "dumps"]


def jsonable(value: Any) -> Any:
    """``value`` as plain JSON data: dicts (string keys), lists, str, int, finite float, bool or None.

    Parameters
    ----------
    value : object
        Nested dicts, lists, tuples, sets, numbers (Python or numpy), numpy arrays, strings, None.
        Anything else is written as its ``str``.

    Returns
    -------
    object
        JSON data; non-finite numbers are None.

    Examples
    --------
    >>> jsonable({"a": (1, float("nan")), 2: {"b"}})
    {'a': [1, None], '2': ['b']}
    """
    stack: list = []
    root: list = [None]
    stack.append((value, root, 0))
    while stack:  # iterative, so that deep data cannot exhaust the recursion limit
        v, parent, key = stack.pop()
        if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # numpy scalars and arrays
            v = v.tolist()
        if v is None or isinstance(v, (bool, str)):
            parent[key] = v
        elif isinstance(v, int):
            parent[key] = int(v)
        elif isinstance(v, float):
            parent[key] = float(v) if math.isfinite(v) else None
        elif isinstance(v, dict):
            out: dict = {}
            parent[key] = out
            for k, item in v.items():
                name = k if isinstance(k, str) else str(k)
                out[name] = None
                stack.append((item, out, name))
        elif isinstance(v, (list, tuple, set, frozenset)):
            items = sorted(v, key=str) if isinstance(v, (set, frozenset)) else list(v)
            seq: list = [None] * len(items)
            parent[key] = seq
            stack.extend((item, seq, i) for i, item in enumerate(items))
        else:
            parent[key] = str(v)
    return root[0]


def dumps(value: Any, **kw) -> str:
    """Strict JSON text of ``value`` (through :func:`jsonable`, with ``allow_nan=False``).

    Parameters
    ----------
    value : object
        See :func:`jsonable`.
    **kw
        Passed to :func:`json.dumps` (``indent``, ``sort_keys``, ...).

    Returns
    -------
    str

    Examples
    --------
    >>> dumps([float("-inf"), 1.5])
    '[null, 1.5]'
    """
    return json.dumps(jsonable(value), allow_nan=False, **kw)
