"""Spatial robustness of LTL over trajectories: how well, not only whether.

The space robustness of Fainekos and Pappas [1]_ gives a formula a value in
metres on a trajectory:

- an atomic proposition ``p`` at a point is the signed distance to the
  boundary of region ``p`` (positive inside, negative outside, 0 on it;
  :meth:`ltlkit.geometry.Region.signed_distance`); several regions with one
  name count as their union (the largest of their signed distances, exact
  outside and a lower bound on the depth inside);
- ``!`` negates, ``&`` and ``|`` take the minimum and the maximum, ``->``,
  ``<->`` and ``xor`` are their usual Boolean expansions, ``true`` is
  ``+inf`` and ``false`` is ``-inf``;
- the temporal operators take minima and maxima over positions:
  ``a U b`` is ``max_j min(b_j, min_{i<=k<j} a_k)``, ``F``, ``G``, ``R``,
  ``W`` and ``M`` follow by their identities.

Semantics.  A finite trajectory uses finite-trace (LTLf) semantics, as
:func:`ltlkit.semantics.holds_finite`: ``F``, ``U`` and ``M`` need their
witness inside the trace, ``G``, ``R`` and ``W`` only constrain the trace,
the weak next ``X f`` is ``+inf`` at the last position (true there) and the
strong next ``X[!] f`` is ``-inf`` (false).  A lasso (``Lasso(prefix,
cycle)`` of points, the cycle closed by the segment from its last point back
to its first) uses ω semantics, as :func:`ltlkit.holds`.

The sign.  The value and the Boolean verdict agree: ``rho > 0`` implies the
formula holds on the word of the evaluated positions, and ``rho < 0`` that it
fails (regions are closed, so a point on a boundary is inside).  ``rho == 0``
decides nothing: some proposition that the value hinges on sits on a
boundary, and the Boolean verdict (which the caller computes) can go either
way under the smallest displacement.  ``+inf``/``-inf`` mean the verdict does
not depend on any distance (``true``, or a weak next at the end of a trace).

Continuous trajectories.  A trajectory is the piecewise-linear path through
its samples.  It is evaluated at the samples and at every point where the
path crosses a region's boundary between samples
(:func:`ltlkit.geometry.refine_at_crossings`).  Between two consecutive
evaluated positions no region's membership changes, so for formulas without
``X`` the sign is also exact for the continuous path: ``rho > 0`` (``< 0``)
implies that the path's own word (samples, crossings and the open pieces
between them, stuttering removed) satisfies (violates) the formula.  Proof:
``rho > 0`` iff the negation normal form holds on the word whose literal
``p`` is true where ``d_p > 0`` and ``!p`` where ``d_p < 0``; on the open
piece after a position every literal that is strictly true at that position
stays true (a strict sign cannot change without a crossing), so the path's
word dominates, literal by literal, a stuttering of that word; an ``X``-free
formula in negation normal form is stutter-invariant and monotone in its
literals.  With ``X`` the positions themselves are the word.

The value.  The signed distance is 1-Lipschitz, so a proposition's value at
any point between two consecutive positions differs from its value at the
nearer one by at most half the segment's length; ``Robustness.resolution``
is the longest segment ``h``, and for ``F``/``G`` of a Boolean combination
of propositions (``G !hazard``, ``F goal``) the reported value is within
``h/2`` of the robustness of the continuous path (Boolean combinations of
1-Lipschitz functions are 1-Lipschitz).  Crossings are computed in floating
point, so a distance within ``1e-9`` (relative to the coordinates) of 0 is
taken as 0: on the boundary, which decides nothing.  ``densify=s`` adds positions so that
no segment is longer than ``s`` metres, for a tighter value.

References
----------
.. [1] G. E. Fainekos and G. J. Pappas, "Robustness of temporal logic
   specifications for continuous-time signals", Theoretical Computer
   Science 410(42), 2009.

Examples
--------
>>> from ltlkit.geometry import Region
>>> from ltlkit.robustness import diagnose, robustness
>>> regions = [Region("goal", rect=[[4, 6], [0, 2]]), Region("hazard", circle=((2, 1), 0.5))]
>>> path = [[0, 0.0], [3, 0.0], [5, 1.0]]          # x, y samples
>>> r = diagnose("F goal & G !hazard", path, regions)   # at the samples and crossings
>>> round(r.value, 3), r.critical.subformula, r.critical.point, r.resolution
(0.914, 'hazard', (3.0, 0.0), 3.0)
>>> r = diagnose("F goal & G !hazard", path, regions, densify=0.01)
>>> round(r.value, 3), r.critical.subformula, r.critical.point
(0.5, 'hazard', (2.0, 0.0))
>>> robustness("G goal", path, regions) < 0
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal, Mapping, NamedTuple

import numpy as np

from . import formula as fm
from .errors import GeometryError, OptionError, TraceError
from .formula import Formula
from .geometry import Region, as_points, refine_at_crossings
from .lasso import Lasso

__all__ = ["robustness", "diagnose", "evaluate", "Robustness", "Critical", "RobustMonitor", "Interval"]

Semantics = Literal["ltlf", "lasso"]
INF = math.inf


# -- the evaluator -------------------------------------------------------------------------------


def _postorder(root: Formula) -> list[Formula]:
    order: list[Formula] = []
    stack, seen = [root], set()
    while stack:  # post-order without recursion, as in ltlkit.semantics
        g = stack[-1]
        pending = [c for c in g.children if c not in seen]
        if pending:
            stack.extend(pending)
            continue
        stack.pop()
        if g not in seen:
            seen.add(g)
            order.append(g)
    return order


def _until(a: np.ndarray, b: np.ndarray, init: float) -> np.ndarray:
    """``r_i = max(b_i, min(a_i, r_{i+1}))`` backwards from ``r_n = init``, vectorised.

    Each step is the clamp ``x -> clip(x, b_i, max(a_i, b_i))``, and clamps
    compose into clamps, so the suffix compositions come from a doubling scan
    in ``log2(n)`` array operations instead of ``n`` Python iterations.
    """
    lo = np.array(b, dtype=float)
    hi = np.maximum(a, b)
    n, w = len(lo), 1
    while w < n:  # lo/hi[i] become the clamp f_i o ... o f_{i+2w-1}
        outer_lo, outer_hi = lo[:-w], hi[:-w]
        new_lo = np.minimum(np.maximum(lo[w:], outer_lo), outer_hi)
        new_hi = np.minimum(np.maximum(hi[w:], outer_lo), outer_hi)
        lo[:-w], hi[:-w] = new_lo, new_hi
        w *= 2
    return np.minimum(np.maximum(init, lo), hi)


class _Word:
    """Where the positions go: ``n`` positions, then the end of a trace, a loop, or an unknown future."""

    def __init__(self, n: int, loop_start: int | None = None, tail: Mapping[Formula, float] | None = None):
        self.n, self.loop_start, self.tail = n, loop_start, tail
        # A lasso's fixpoints are read on the word unrolled twice: a witness never needs more than one cycle.
        self.unroll = None if loop_start is None else np.r_[0:n, loop_start:n]

    def next(self, g: Formula, v: np.ndarray) -> np.ndarray:
        if self.loop_start is not None:
            return np.r_[v[1:], v[self.loop_start]]
        if self.tail is not None:
            return np.r_[v[1:], self.tail[g.children[0]]]
        return np.r_[v[1:], -INF if g.kind == fm.STRONG_NEXT else INF]

    def until(self, g: Formula, a: np.ndarray, b: np.ndarray, weak: bool) -> np.ndarray:
        """``a U b`` (``weak``: ``a W b``), also used for ``R``/``M`` through negation."""
        init = (INF if weak else -INF) if self.tail is None else self.tail[g]
        if self.unroll is None:
            return _until(a, b, init)
        return _until(a[self.unroll], b[self.unroll], init)[: self.n]


def _table(root: Formula, signals: Mapping[str, np.ndarray], word: _Word) -> dict[Formula, np.ndarray]:
    """Robustness of every subformula at every position, bottom up."""
    n = word.n
    memo: dict[Formula, np.ndarray] = {}
    ones = np.full(n, INF)
    for g in _postorder(root):
        k, c = g.kind, [memo[x] for x in g.children]
        if k == fm.TT:
            v = ones
        elif k == fm.FF:
            v = -ones
        elif k == fm.AP:
            v = signals[g.name]
        elif k == fm.NOT:
            v = -c[0]
        elif k == fm.AND:
            v = np.minimum.reduce(c)
        elif k == fm.OR:
            v = np.maximum.reduce(c)
        elif k == fm.IMPLIES:
            v = np.maximum(-c[0], c[1])
        elif k in (fm.XOR, fm.EQUIV):
            x = np.maximum(np.minimum(c[0], -c[1]), np.minimum(-c[0], c[1]))
            v = x if k == fm.XOR else -x
        elif k in (fm.NEXT, fm.STRONG_NEXT):
            v = word.next(g, c[0])
        elif k == fm.EVENTUALLY:
            v = word.until(g, ones, c[0], weak=False)
        elif k == fm.ALWAYS:  # G b = false R b
            v = -word.until(_Neg(g), ones, -c[0], weak=False)
        elif k == fm.UNTIL:
            v = word.until(g, c[0], c[1], weak=False)
        elif k == fm.WEAK_UNTIL:
            v = word.until(g, c[0], c[1], weak=True)
        elif k == fm.RELEASE:  # a R b = !(!a U !b)
            v = -word.until(_Neg(g), -c[0], -c[1], weak=False)
        elif k == fm.STRONG_RELEASE:  # a M b = !(!a W !b)
            v = -word.until(_Neg(g), -c[0], -c[1], weak=True)
        else:  # pragma: no cover
            raise AssertionError(k)
        memo[g] = v
    return memo


class _Neg:
    """Stands for ``!g`` when ``G``, ``R`` and ``M`` run on the until of the negations.

    With a weak flag, the end of a trace gives ``!(... weak)``: ``G``/``R``
    hold at the end (the negated until is strong) and ``M`` fails (its
    negation ``W`` is weak).  An unknown future's bound negates.
    """

    def __init__(self, g: Formula):
        self.g = g

    def __hash__(self):  # only used as a key of a _Tail
        return hash(("!", self.g))

    def __eq__(self, other):
        return isinstance(other, _Neg) and other.g is self.g


class _Tail(dict):
    """Values of subformulas on an unknown future; a negated key reads the negated value."""

    def __missing__(self, key):
        if isinstance(key, _Neg):
            return -self[key.g]
        raise AssertionError(f"no bound for {key}")  # every subformula gets one in _tails


# -- results -----------------------------------------------------------------------------------


class Critical(NamedTuple):
    """Where the robustness is attained: the position, time and point, and the subformula.

    ``subformula`` is the atomic proposition (or constant) whose value the
    formula's value equals, up to sign; ``path`` lists the subformulas from
    the root down to it.  ``position``, ``t`` and ``point`` are None when a
    constant decides (``true``, or a weak next at the end of a trace).
    """

    position: int | None
    t: float | None
    point: tuple[float, float] | None
    subformula: str
    path: tuple[str, ...]


@dataclass(frozen=True)
class Robustness:
    """The robustness of a formula on a trajectory, with every subformula's trace.

    Attributes
    ----------
    value : float
        The robustness at position 0, in metres.
    formula : Formula
    semantics : {"ltlf", "lasso"}
    traces : mapping of Formula to ndarray
        Each subformula's value at every position (read-only arrays).
    times : ndarray
        The time of each position (the polyline parameter ``i + t`` when
        the trajectory has no times).
    points : ndarray or None
        The ``(m, 2)`` evaluated points (None for :func:`evaluate`).
    is_sample : ndarray of bool
        True at the given samples, False at added crossings and densification points.
    loop_start : int or None
        For a lasso, the position the last one loops back to.
    resolution : float
        The longest segment between consecutive positions, ``h`` (0 without
        points): between positions a proposition is within ``h/2`` of its
        value at the nearer position.
    critical : Critical
        Where the value is attained.
    """

    value: float
    formula: Formula
    semantics: str
    traces: Mapping[Formula, np.ndarray]
    times: np.ndarray
    points: np.ndarray | None
    is_sample: np.ndarray
    loop_start: int | None
    resolution: float
    critical: Critical

    @property
    def verdict(self) -> str:
        """``"satisfied"`` for a positive value, ``"violated"`` for a negative one, ``"undecided"`` at 0."""
        return "satisfied" if self.value > 0 else "violated" if self.value < 0 else "undecided"

    def letters(self) -> list[frozenset]:
        """The Boolean word at the positions: ``p`` holds where its value is ``>= 0`` (closed regions)."""
        aps = sorted(self.formula.aps)
        inside = [self.traces[fm.Ap(p)] >= 0 for p in aps]
        return [frozenset(p for p, m in zip(aps, inside) if m[i]) for i in range(len(self.times))]

    def holds(self) -> bool:
        """The Boolean verdict of the same semantics on the same positions (:func:`ltlkit.holds` or
        :func:`ltlkit.semantics.holds_finite` on :meth:`letters`); it agrees with the sign of a nonzero value."""
        from .semantics import holds, holds_finite

        word = self.letters()
        if self.loop_start is None:
            return holds_finite(self.formula, word)
        return holds(self.formula, Lasso(word[: self.loop_start], word[self.loop_start:]))

    def trace(self, subformula: Formula | str) -> np.ndarray:
        """The values of one subformula at every position (text is parsed)."""
        from .parser import parse

        g = parse(subformula)
        if g not in self.traces:
            raise OptionError(f"{g} is not a subformula of {self.formula}")
        return self.traces[g]


def _future(i: int, n: int, loop_start: int | None) -> np.ndarray:
    """Positions from ``i`` in the order they are first visited."""
    if loop_start is None or i < loop_start:
        return np.arange(i, n) if loop_start is None else np.r_[i:n]
    return np.r_[i:n, loop_start:i]


def _critical(root: Formula, traces, n: int, loop_start: int | None, times, points) -> Critical:
    """Walk down from the root at position 0 to the proposition whose value it takes."""
    g, i, path = root, 0, [str(root)]
    while True:
        k, v = g.kind, traces[g][i]
        if k in (fm.TT, fm.FF) or (k == fm.AP):
            break
        if k in (fm.NEXT, fm.STRONG_NEXT):
            if i + 1 < n:
                g, i = g.children[0], i + 1
            elif loop_start is not None:
                g, i = g.children[0], loop_start
            else:  # a constant at the end of a trace
                return Critical(None, None, None, str(g), tuple(path))
        elif k in fm.TEMPORAL:
            seq = _future(i, n, loop_start)
            a, b = ((None, g.children[0]) if k in (fm.EVENTUALLY, fm.ALWAYS) else g.children)
            bv = traces[b][seq]
            if a is None:  # F and G: the extremum of b
                hits = np.flatnonzero(bv == v)
                if not len(hits):
                    return Critical(None, None, None, str(g), tuple(path))
                g, i = b, int(seq[hits[0]])
            else:
                av = traces[a][seq]
                before = np.r_[INF if k in (fm.UNTIL, fm.WEAK_UNTIL) else -INF, av[:-1]]
                if k in (fm.UNTIL, fm.WEAK_UNTIL):  # b's witness must come before a drops below v
                    ok = (bv == v) & (np.minimum.accumulate(before) >= v)
                else:
                    ok = (bv == v) & (np.maximum.accumulate(before) <= v)
                hits = np.flatnonzero(ok)
                if len(hits):
                    g, i = b, int(seq[hits[0]])
                else:
                    hits = np.flatnonzero(av == v)
                    if not len(hits):
                        return Critical(None, None, None, str(g), tuple(path))
                    g, i = a, int(seq[hits[0]])
        else:  # Boolean: the child whose value (or its negation) the node takes
            c = g.children
            val = [traces[x][i] for x in c]
            if k == fm.NOT:
                g = c[0]
            elif k in (fm.AND, fm.OR):
                g = c[val.index(v)]
            elif k == fm.IMPLIES:  # max(-a, b)
                g = c[1] if val[1] == v else c[0]
            else:  # xor: max(min(a, -b), min(-a, b)); <-> is its negation
                x = v if k == fm.XOR else -v
                if min(val[0], -val[1]) == x:
                    g = c[0] if val[0] == x else c[1]
                else:
                    g = c[0] if -val[0] == x else c[1]
        path.append(str(g))
    if g.kind != fm.AP:
        return Critical(None, None, None, str(g), tuple(path))
    pt = None if points is None else (float(points[i, 0]), float(points[i, 1]))
    return Critical(i, float(times[i]), pt, g.name, tuple(path))


def _result(f: Formula, signals, n: int, *, loop_start, times, points, is_sample, semantics) -> Robustness:
    traces = _table(f, signals, _Word(n, loop_start))
    for v in traces.values():
        v.setflags(write=False)
    res = 0.0
    if points is not None and len(points) > 1:
        steps = np.hypot(*np.diff(points, axis=0).T)
        if loop_start is not None:
            steps = np.r_[steps, math.dist(points[-1], points[loop_start])]
        res = float(steps.max())
    return Robustness(float(traces[f][0]), f, semantics, MappingProxyType(traces), times, points, is_sample,
                      loop_start, res, _critical(f, traces, n, loop_start, times, points))


def evaluate(formula: Formula | str, signals: Mapping[str, object], *, loop_start: int | None = None) -> Robustness:
    """Robustness of a formula over given signals: one value per proposition and position.

    Parameters
    ----------
    formula : Formula or str
    signals : mapping of str to array_like
        For every proposition of the formula, its values at positions ``0 .. n-1``.
    loop_start : int, optional
        Read the positions as a lasso whose last position loops back to
        ``loop_start`` (ω semantics); without it, a finite trace (LTLf).

    Returns
    -------
    Robustness

    Raises
    ------
    TraceError
        If a signal is missing, not finite-or-infinite numbers, of the wrong length, or empty.

    Examples
    --------
    >>> from ltlkit.robustness import evaluate
    >>> evaluate("a U b", {"a": [1.0, 0.5, -2.0], "b": [-1.0, -1.0, 3.0]}).value
    0.5
    >>> evaluate("G F a", {"a": [-1.0, 2.0, -3.0]}, loop_start=1).value
    2.0
    >>> evaluate("X a", {"a": [1.0]}).value, evaluate("X[!] a", {"a": [1.0]}).value
    (inf, -inf)
    """
    from .parser import parse

    f = parse(formula)
    for ap in sorted(f.aps):
        if ap not in signals:
            raise TraceError(f"no signal for proposition {ap!r}")
    arrays = {}
    for ap in signals:  # every signal counts for the length, also for a formula without propositions
        try:
            arr = np.array(signals[ap], dtype=float).reshape(-1)
        except (TypeError, ValueError) as err:
            raise TraceError(f"signal {ap!r} must be numbers") from err
        if np.isnan(arr).any():
            raise TraceError(f"signal {ap!r} has a NaN at position {int(np.isnan(arr).argmax())}")
        arrays[ap] = arr
    lengths = {len(v) for v in arrays.values()}
    if len(lengths) > 1:
        raise TraceError(f"the signals have different lengths {sorted(lengths)}")
    n = lengths.pop() if lengths else 1
    if n == 0:
        raise TraceError("robustness needs at least one position")
    if loop_start is not None and not (isinstance(loop_start, (int, np.integer)) and 0 <= loop_start < n):
        raise TraceError(f"loop_start must be a position in 0..{n - 1}, got {loop_start!r}")
    return _result(f, arrays, n, loop_start=None if loop_start is None else int(loop_start),
                   times=np.arange(n, dtype=float), points=None, is_sample=np.ones(n, dtype=bool),
                   semantics="ltlf" if loop_start is None else "lasso")


# -- trajectories --------------------------------------------------------------------------------


def _regions_of(workspace_or_regions) -> tuple[list[Region], float | None]:
    """Named geometry regions, and the workspace's diameter when it has bounds."""
    source = getattr(workspace_or_regions, "regions", workspace_or_regions)
    out = []
    for r in source:
        if getattr(r, "name", None) is None:
            continue
        out.append(r if isinstance(r, Region) else Region(r.name, rect=r.rect, polygon=r.polygon, circle=r.circle))
    bounds = getattr(workspace_or_regions, "bounds", None)
    diameter = None
    if bounds is not None:
        (x0, x1), (y0, y1) = bounds
        diameter = math.hypot(x1 - x0, y1 - y0)
    return out, diameter


def _signals(aps, regions: list[Region], points: np.ndarray) -> dict[str, np.ndarray]:
    """Each proposition's signed distance at the points, with values within rounding of 0 made 0.

    A crossing computed in floating point lies up to an ulp off the boundary
    (and a crossing within an ulp of a sample is dropped), so a value within
    ``1e-9`` (relative to the coordinates' size) of 0 counts as on the
    boundary: 0 claims nothing, which keeps the sign exact.
    """
    tol = 1e-9 * max(1.0, float(np.abs(points).max(initial=0.0)))
    by_name: dict[str, list[Region]] = {}
    for r in regions:
        by_name.setdefault(r.name, []).append(r)
    out = {}
    for ap in sorted(aps):
        if ap not in by_name:
            raise GeometryError(f"proposition {ap!r} names no region (regions: {', '.join(sorted(by_name)) or 'none'})")
        d = np.maximum.reduce([r.signed_distance(points) for r in by_name[ap]])
        d[np.abs(d) <= tol] = 0.0
        out[ap] = d
    return out


def _split(samples, what: str) -> tuple[np.ndarray, np.ndarray | None]:
    """Points and times (None) from ``(n, 2)`` x, y or ``(n, 3)`` t, x, y samples."""
    try:
        arr = np.asarray(samples, dtype=float)
    except (TypeError, ValueError) as err:
        raise TraceError(f"{what} must be rows of numbers (x, y) or (t, x, y)") from err
    if arr.ndim == 2 and arr.shape[1] == 3:
        if not np.isfinite(arr[:, 0]).all() or (np.diff(arr[:, 0]) < 0).any():
            raise TraceError(f"{what}: times must be finite and must not decrease")
        return as_points(arr[:, 1:], what=what), arr[:, 0]
    return as_points(arr, what=what), None


def _densify(points: np.ndarray, times: np.ndarray, spacing: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points added on each segment so that none is longer than ``spacing``; flags the originals."""
    if len(points) < 2:
        return points, times, np.ones(len(points), dtype=bool)
    length = np.hypot(*np.diff(points, axis=0).T)
    k = np.maximum(1, np.ceil(length / spacing - 1e-12)).astype(np.int64)
    seg = np.repeat(np.arange(len(k)), k)
    frac = (np.arange(k.sum()) - np.repeat(np.cumsum(k) - k, k)) / np.repeat(k, k)
    pts = np.vstack([points[seg] + frac[:, None] * (points[seg + 1] - points[seg]), points[-1:]])
    ts = np.r_[times[seg] + frac * (times[seg + 1] - times[seg]), times[-1]]
    return pts, ts, np.r_[frac == 0, True]


def _positions(trajectory, regions, densify):
    """The evaluated positions: points, times, sample flags and the loop start (lasso)."""
    if densify is not None and not (isinstance(densify, (int, float)) and math.isfinite(densify) and densify > 0):
        raise OptionError(f"densify must be a positive spacing in metres, got {densify!r}")
    if isinstance(trajectory, Lasso):
        pre, pre_t = _split(trajectory.prefix, "the lasso's prefix") if trajectory.prefix else (np.zeros((0, 2)), None)
        cyc, cyc_t = _split(trajectory.cycle, "the lasso's cycle")
        if (pre_t is None) != (cyc_t is None) and len(pre):
            raise TraceError("the lasso's prefix and cycle must both have times, or neither")
        pts = np.vstack([pre, cyc, cyc[:1]])
        if cyc_t is None:
            ts = np.arange(len(pts), dtype=float)
        else:
            t = np.r_[pre_t if pre_t is not None else [], cyc_t]
            step = t[-1] - t[-2] if len(t) > 1 else 1.0  # the closing segment lasts as long as the last one
            ts = np.r_[t, t[-1] + step]
            if (np.diff(ts) < 0).any():
                raise TraceError("the lasso's times must not decrease")
        loop_index = len(pre)
    else:
        pts, ts = _split(trajectory, "trajectory")
        ts = np.arange(len(pts), dtype=float) if ts is None else ts
        loop_index = None
    if len(pts) == 0:
        raise TraceError("the trajectory has no samples")
    original = np.ones(len(pts), dtype=bool)
    if densify is not None:
        pts, ts, original = _densify(pts, ts, float(densify))
    out, out_t, vertex = refine_at_crossings(pts, regions, times=ts)
    is_sample = np.zeros(len(out), dtype=bool)
    is_sample[vertex] = original
    loop_start = None
    if loop_index is not None:
        vertex_ids = np.flatnonzero(vertex)  # refined index of every densified point
        orig_ids = vertex_ids[original]
        loop_start = int(orig_ids[loop_index])
        out, out_t, is_sample = out[:-1], out_t[:-1], is_sample[:-1]  # the closing point repeats the loop's start
    return out, out_t, is_sample, loop_start


def diagnose(formula: Formula | str, trajectory, workspace_or_regions, *, semantics: Semantics | None = None,
             densify: float | None = None) -> Robustness:
    """The robustness of a formula on a trajectory, with every subformula's trace and the critical point.

    Parameters
    ----------
    formula : Formula or str
    trajectory : (n, 2) or (n, 3) array_like, or Lasso
        Samples ``x, y`` or ``t, x, y`` of a piecewise-linear path; a
        :class:`~ltlkit.Lasso` of such rows is an infinite path whose cycle
        is closed by a segment back to its first point (that segment lasts
        as long as the one before it).
    workspace_or_regions : workspace or iterable of Region
        Anything with ``.regions`` (and ``.bounds``), or the regions
        themselves; unnamed regions (obstacles) are ignored.
    semantics : {"ltlf", "lasso"}, optional
        Default: ``"lasso"`` for a Lasso, ``"ltlf"`` for samples.
    densify : float, optional
        Largest spacing in metres between consecutive positions.

    Returns
    -------
    Robustness

    Raises
    ------
    GeometryError
        If a proposition of the formula names no region, or a point is not finite.
    TraceError
        If the trajectory is empty or malformed.
    OptionError
        If ``semantics`` does not fit the trajectory or ``densify`` is not positive.

    Examples
    --------
    >>> from ltlkit import Lasso
    >>> from ltlkit.geometry import Region
    >>> rooms = [Region("a", rect=[[0, 1], [0, 1]]), Region("b", rect=[[2, 3], [0, 1]])]
    >>> patrol = Lasso([], [[0.5, 0.5], [2.5, 0.5]])
    >>> r = diagnose("G F a & G F b", patrol, rooms)
    >>> r.value, r.semantics, r.loop_start, len(r.times)
    (0.5, 'lasso', 0, 6)
    >>> diagnose("F b", [[0.5, 0.5], [2.5, 0.5]], rooms, densify=0.5).is_sample.tolist()
    [True, False, False, False, True]
    """
    from .parser import parse

    f = parse(formula)
    expected = "lasso" if isinstance(trajectory, Lasso) else "ltlf"
    if semantics is None:
        semantics = expected
    if semantics not in ("ltlf", "lasso"):
        raise OptionError(f"semantics must be 'ltlf' or 'lasso', got {semantics!r}")
    if semantics != expected:
        raise OptionError(f"semantics {semantics!r} needs {'a Lasso of points' if semantics == 'lasso' else 'finite samples'}")
    regions, _ = _regions_of(workspace_or_regions)
    points, times, is_sample, loop_start = _positions(trajectory, regions, densify)
    signals = _signals(f.aps, regions, points)
    return _result(f, signals, len(points), loop_start=loop_start, times=times, points=points,
                   is_sample=is_sample, semantics=semantics)


def robustness(formula: Formula | str, trajectory, workspace_or_regions, *, semantics: Semantics | None = None,
               densify: float | None = None) -> float:
    """The robustness of a formula on a trajectory, in metres: :func:`diagnose`'s value.

    >>> from ltlkit.geometry import Region
    >>> robustness("F a", [[0, 0], [0.5, 0.75]], [Region("a", rect=[[0, 1], [0, 1]])])
    0.25
    """
    return diagnose(formula, trajectory, workspace_or_regions, semantics=semantics, densify=densify).value


# -- online ----------------------------------------------------------------------------------------


class Interval(NamedTuple):
    """Bounds ``[lo, hi]`` on the final robustness of every continuation."""

    lo: float
    hi: float

    @property
    def verdict(self) -> str:
        """``"satisfied"`` if ``lo > 0``, ``"violated"`` if ``hi < 0``, else ``"inconclusive"``."""
        return "satisfied" if self.lo > 0 else "violated" if self.hi < 0 else "inconclusive"


_NEGATED = "\x00not "  # the prefix of the monitor's fresh negated propositions (no formula text has NUL)


def _tails(root: Formula, bound: float) -> tuple[dict, dict]:
    """Compositional bounds of every subformula of an NNF formula over a wholly unknown future."""
    lo, hi = _Tail(), _Tail()
    for g in _postorder(root):
        k, c = g.kind, g.children
        if k == fm.TT:
            lo[g] = hi[g] = INF
        elif k == fm.FF:
            lo[g] = hi[g] = -INF
        elif k in (fm.AP, fm.NOT):  # a literal: any signed distance lies within the bound
            lo[g], hi[g] = -bound, bound
        elif k == fm.AND:
            lo[g], hi[g] = min(lo[x] for x in c), min(hi[x] for x in c)
        elif k == fm.OR:
            lo[g], hi[g] = max(lo[x] for x in c), max(hi[x] for x in c)
        elif k in (fm.NEXT, fm.STRONG_NEXT, fm.EVENTUALLY, fm.ALWAYS):
            lo[g], hi[g] = lo[c[0]], hi[c[0]]
        elif k in (fm.UNTIL, fm.RELEASE):  # the value is some value of b, or ... bounded by b's
            lo[g], hi[g] = lo[c[1]], hi[c[1]]
        elif k == fm.WEAK_UNTIL:  # max(a U b, G a)
            lo[g], hi[g] = max(lo[c[0]], lo[c[1]]), max(hi[c[0]], hi[c[1]])
        elif k == fm.STRONG_RELEASE:  # min(a R b, F a)
            lo[g], hi[g] = min(lo[c[0]], lo[c[1]]), min(hi[c[0]], hi[c[1]])
        else:  # pragma: no cover - NNF has no other operator
            raise AssertionError(k)
    return lo, hi


class RobustMonitor:
    """An online robustness monitor: after each sample, bounds on the final robustness.

    After each sample, :attr:`interval` contains the ω-robustness of every
    infinite continuation of the trajectory so far whose propositions'
    values stay within ``[-bound, bound]`` (any signed distance inside the
    workspace does, with ``bound`` its diameter), so it handles unbounded
    operators.  The bounds are compositional: known positions are exact, the
    unknown future of each subformula is bounded by interval arithmetic on
    the formula's negation normal form, and the bounds meet the recurrences
    at the last known position.

    Its Boolean projection (:attr:`Interval.verdict`) is sound for the LTL3
    monitor (:class:`ltlkit.monitor.Monitor`) on the same letters: when it
    says satisfied or violated, so does LTL3.  It can stay inconclusive
    where LTL3 has decided, for two reasons: a value that hinges on a
    proposition exactly on a boundary (0 decides nothing), and formulas whose
    verdict comes from their Boolean structure rather than from the values
    (``F a | F !a`` holds whatever happens, ``G a & F !a`` never does), which
    interval bounds do not see.

    Each step re-evaluates the known positions (vectorised, linear in their
    number), so a run of ``n`` samples costs ``O(n^2)`` array work.

    Parameters
    ----------
    formula : Formula or str
    workspace_or_regions : workspace or iterable of Region, optional
        Needed by :meth:`step` (points); :meth:`step_values` takes values.
    bound : float, optional
        Bound on every proposition's value; default: the workspace's diameter.

    Raises
    ------
    OptionError
        If no bound is given and the workspace has no bounds.

    Examples
    --------
    >>> from ltlkit.geometry import Region
    >>> class Room:
    ...     bounds = ((0, 4), (0, 3))
    ...     regions = [Region("goal", rect=[[3, 4], [2, 3]]), Region("hazard", circle=((2, 1), 0.5))]
    >>> m = RobustMonitor("F goal & G !hazard", Room())
    >>> m.step((0.5, 0.5))
    Interval(lo=-5.0, hi=1.081...)
    >>> m.step((3.5, 2.5)).verdict        # reached the goal, never near the hazard: not final for G
    'inconclusive'
    >>> m.step((2.0, 1.2)).verdict        # in the hazard: violated whatever follows
    'violated'
    """

    def __init__(self, formula: Formula | str, workspace_or_regions=None, *, bound: float | None = None):
        from .parser import parse

        self.formula = parse(formula)
        # Negated propositions become fresh ones (valued -p), so that And/Or's Boolean identities
        # (p & !p = false) do not change the value: the NNF then has the robustness of the formula.
        self._nnf = fm.nnf(self.formula, negated_atom=lambda p: fm.Ap(_NEGATED + p.name))
        self._regions, diameter = ([], None) if workspace_or_regions is None else _regions_of(workspace_or_regions)
        bound = diameter if bound is None else bound
        if bound is None or not (isinstance(bound, (int, float)) and math.isfinite(bound) and bound > 0):
            raise OptionError("RobustMonitor needs a positive finite bound= or a workspace with bounds")
        self.bound = float(bound)
        self._lo_tail, self._hi_tail = _tails(self._nnf, self.bound)
        self._values: dict[str, list[float]] = {ap: [] for ap in self.formula.aps}
        self._last_point: np.ndarray | None = None
        self.position = 0  # positions read so far: samples and the crossings between them
        self.interval = Interval(self._lo_tail[self._nnf], self._hi_tail[self._nnf])

    def step_values(self, values: Mapping[str, float]) -> Interval:
        """Read one position given each proposition's value; return the interval so far."""
        for ap in self._values:
            if ap not in values:
                raise TraceError(f"no value for proposition {ap!r}")
        for ap, vals in self._values.items():
            v = float(values[ap])
            if math.isnan(v):
                raise TraceError(f"the value of {ap!r} is NaN")
            vals.append(v)
        self.position += 1
        return self._update()

    def step(self, point) -> Interval:
        """Read one sample ``(x, y)``; the crossings since the previous sample are read first."""
        pt = as_points(point, what="sample")[0]
        if self._last_point is None:
            new = pt[None, :]
        else:
            new = refine_at_crossings(np.stack([self._last_point, pt]), self._regions)[0][1:]
        self._last_point = pt
        signals = _signals(self.formula.aps, self._regions, new)
        for ap, vals in self._values.items():
            vals.extend(signals[ap].tolist())
        self.position += len(new)
        return self._update()

    def _update(self) -> Interval:
        n = self.position
        signals = {ap: np.asarray(v) for ap, v in self._values.items()}
        signals.update({_NEGATED + ap: -v for ap, v in signals.items()})
        lo = _table(self._nnf, signals, _Word(n, tail=self._lo_tail))[self._nnf][0]
        hi = _table(self._nnf, signals, _Word(n, tail=self._hi_tail))[self._nnf][0]
        self.interval = Interval(float(lo), float(hi))
        return self.interval
