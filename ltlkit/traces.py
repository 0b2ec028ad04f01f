"""Read traces (words) from JSON.

A trace is a JSON object ``{"prefix": [[ap, ...], ...], "cycle": [[ap, ...], ...]}``
whose letters list the propositions that are true.  ``cycle`` must not be
empty.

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

__all__ = ["lasso_from_json", "load_trace"]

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


def load_trace(path: str | Path) -> Lasso:
    """Read a JSON trace file."""
    text = Path(path).read_text(encoding="utf-8")
    if not text.strip():
        raise TraceError(f"{path}: the file is empty")
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise TraceError(f"{path}: invalid JSON at line {e.lineno}, column {e.colno}: {e.msg}") from None
    try:
        return lasso_from_json(obj)
    except TraceError as e:
        raise TraceError(f"{path}: {e}") from None
