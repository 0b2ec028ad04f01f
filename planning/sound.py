"""A workspace abstraction that a tracking controller can realise: one labelling for ``plan`` and ``simulate``.

A robot driven along a plan does not sit on its nodes: it follows the
polyline through them within a *tracking tolerance* ``tau``
(:attr:`Scenario.tracking_tolerance`).  :class:`SoundWorkspace` wraps any
:class:`~ltlkit.planning.workspace.Workspace` (the grid, the OMPL roadmap)
and plans on a transition system whose word the robot really produces,
whatever its tracking error up to ``tau``.  Both backends go through it, by
the same code: ``ltlkit plan`` and ``ltlkit simulate`` plan on it alike
(:meth:`Scenario.planning_workspace`).

Two regimes, chosen by the formula (:func:`strict_propositions`):

**Monotone** (every region proposition of the formula occurs with one
polarity in its negation normal form, and none belongs to a declared
partition: ``F goal``, ``G F a & G !hazard``).  No node is removed; a
positive-only proposition labels a node only when the closed disc of radius
``tau + reach(n)`` around it lies inside the region, a negative-only one
whenever that disc meets it.  ``reach(n)`` is half the longest move into or
out of ``n`` (at least the workspace's own ``reach``: ``cell/sqrt(2)`` on an
8-connected grid), so the disc holds the robot while the plan is at ``n``.
The proof (monotonicity in NNF, stutter-invariance for X-free formulas) is
in :mod:`ltlkit.planning.workspace`.

**Exact** (some region proposition of the formula has both polarities, such
as ``A -> A U B``, or belongs to the partition, as in the paper's formula
(4)).  A robot that touches the ``A|B`` boundary and returns to ``A``
violates ``B -> B U C`` (regions are closed, so the boundary letter is
``AB``): no labelling of an ambiguous node is sound.  So every region
proposition ``p`` of the formula is read exactly, and

(a) a node is kept only when it is *sure*: for every such ``p`` its signed
    distance to ``p`` exceeds ``tau`` in absolute value (the robot within
    ``tau`` of it is surely in, or surely out);
(b) a move between two sure nodes is kept only when its straight segment's
    exact word (:func:`ltlkit.trajectory.trajectory_word`, closed regions)
    is realised by any path within ``tau`` of the segment that crosses each
    boundary once: either the segment stays farther than ``tau`` from
    every boundary (the word is the one letter of its ends), or it crosses
    the boundaries of the propositions that differ between its ends at a
    single point, transversally (the stretch within ``tau`` of each boundary
    is one interval no longer than ``2 tau / sin(min_crossing_angle)``), and
    stays farther than ``tau`` from every other boundary, so a third region
    (a corner) is never clipped;
(c) such a crossing move is split at the crossing point by a
    :class:`Crossing` node carrying the boundary letter (``{A, B}``), so the
    product reads the segment's exact word ``A, AB, B`` with the ordinary
    guard convention (the label of the state entered);
(d) where the nodes next to a boundary are not sure (a grid whose cells are
    smaller than ``2 tau``), a straight chain of moves through them counts
    as one move between the sure nodes at its ends (the nodes inside are
    pure pass-through), judged by (b).

The partition assumption is dropped in this regime (a boundary letter lies
in two partition regions), so :meth:`SoundWorkspace.groups` is empty and
the automaton is translated without it.

*What this proves, and what it assumes.*  Let the robot stay within ``tau``
of the plan's polyline.  Away from the boundaries' ``tau``-bands its letter
is the letter of the nodes and segments it is near, by (a) and (b); it
enters a band only along a crossing move, where by (b) only the crossing's
propositions are uncertain.  *Assuming* the robot crosses each such band
once, as a tracker of a straight, transversal segment does, its stutter-free
word equals the plan's stutter-free word on the formula's propositions, so
an X-free formula that the plan satisfies, the robot satisfies.  The
assumption is not proved: each run is judged on its exact word
(``verdict``), and the runs record their tracking error to check the
tolerance.  The start node is kept even if it is not sure (the robot is
there), labelled by its centre, and left by its own moves.

Examples
--------
Two halves ``A | B`` of a strip, ordered by ``A U B``: the cells within
``tau`` of the boundary are dropped, and the one crossing move is split at
the boundary by a node in both regions.

>>> from ltlkit.planning import GridWorkspace, Region, plan
>>> from ltlkit.planning.sound import SoundWorkspace
>>> grid = GridWorkspace([[0, 2], [0, 1]], 0.25, partition=["A", "B"],
...                      regions=[Region("A", rect=[[0, 1], [0, 1]]), Region("B", rect=[[1, 2], [0, 1]])])
>>> ws = SoundWorkspace(grid, "A U B & F G B", tolerance=0.15)
>>> p = plan(ws, "A U B & F G B", (0.4, 0.4))
>>> [sorted(lab) for lab in p.labels.prefix], [sorted(lab) for lab in p.labels.cycle]
([['A'], ['A'], ['A', 'B']], [['B'], ['B']])
>>> p.cells.prefix[-1]
Crossing(point=(1.0, 0.375))
>>> ws.groups()
[]
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Hashable

import numpy as np

from ltlkit.errors import OptionError
from ltlkit.system import IndexedSystem
from ltlkit.trajectory import trajectory_word

from .workspace import polarities

__all__ = ["SoundWorkspace", "Crossing", "strict_propositions", "MIN_CROSSING_ANGLE"]

MIN_CROSSING_ANGLE = 30.0
"""Degrees: the shallowest crossing of a boundary a plan may use (a longer band invites wobbling)."""


@dataclass(frozen=True)
class Crossing:
    """A pass-through node where a move crosses a boundary: the robot never stops at it.

    Attributes
    ----------
    point : (float, float)
        Where the straight move meets the boundary.
    src, dst : node
        The sure nodes the move joins (a move and its reverse have one crossing node each).
    """

    point: tuple
    src: Hashable = None
    dst: Hashable = None

    def __repr__(self) -> str:
        return f"Crossing(point={self.point})"


def strict_propositions(formula, regions, partition=()) -> frozenset:
    """The region propositions that ``formula`` needs read exactly (see the module docstring).

    Empty when the formula is monotone in its regions: each occurs with one
    polarity and none belongs to ``partition``.  Otherwise every region
    proposition of the formula.

    Examples
    --------
    >>> sorted(strict_propositions("F goal & G !hazard", ["goal", "hazard"]))
    []
    >>> sorted(strict_propositions("G(a -> F b) & F b", ["a", "b", "c"]))
    []
    >>> sorted(strict_propositions("F goal & G(a -> a U b)", ["a", "b", "goal"]))
    ['a', 'b', 'goal']
    >>> sorted(strict_propositions("F a & F b", ["a", "b"], partition=["a", "b"]))
    ['a', 'b']
    """
    pos, neg = polarities(formula)
    names = {r if isinstance(r, str) else r.name for r in regions}
    used = (pos | neg) & names
    if (pos & neg & used) or (used & set(partition)):
        return frozenset(used)
    return frozenset()


def _signed(regions, names, pts: np.ndarray) -> dict:
    """Per name: the signed distance of each point to the union of the regions of that name (a lower
    bound inside, where regions of one name overlap; exact outside)."""
    out: dict = {}
    for r in regions:
        if r.name in names:
            sd = r.signed_distance(pts)
            out[r.name] = np.maximum(out[r.name], sd) if r.name in out else sd
    return out


class SoundWorkspace:
    """A workspace whose plans a controller tracking within ``tolerance`` realises (module docstring).

    Parameters
    ----------
    base : Workspace
        The grid or roadmap to abstract.
    formula : Formula or str
        The mission's formula: its propositions' polarities choose the regime.
    tolerance : float
        The tracking tolerance ``tau`` (metres, >= 0).
    min_crossing_angle : float
        Degrees in (0, 90]: crossings shallower than this are not used.

    Raises
    ------
    OptionError
        For a negative tolerance or an angle out of range.
    """

    def __init__(self, base, formula, *, tolerance: float, min_crossing_angle: float = MIN_CROSSING_ANGLE):
        if not (isinstance(tolerance, (int, float)) and math.isfinite(tolerance) and tolerance >= 0):
            raise OptionError(f"tolerance: must be a finite number >= 0, not {tolerance}")
        if not 0 < min_crossing_angle <= 90:
            raise OptionError(f"min_crossing_angle: must be in (0, 90] degrees, not {min_crossing_angle}")
        self.base, self.formula = base, formula
        self.tolerance, self.min_crossing_angle = float(tolerance), float(min_crossing_angle)
        self.bounds, self.regions, self.obstacles = base.bounds, base.regions, base.obstacles
        self.partition = base.partition
        names = [r.name for r in self.regions]
        self.strict = strict_propositions(formula, names, self.partition)
        pos, neg = polarities(formula)
        self.up, self.down = (pos - neg) & set(names), (neg - pos) & set(names)
        self._cache: dict = {}
        self._last = None
        self._step = max(min(self.tolerance, base.resolution) / 8, 1e-3)  # metres between samples of a move

    def __getattr__(self, name):  # the base's other attributes (a grid's cell, free, clearance, ...)
        if name.startswith("__") or name in ("base", "_cache", "_last"):
            raise AttributeError(name)
        return getattr(self.base, name)

    @property
    def resolution(self) -> float:
        """The base's resolution."""
        return self.base.resolution

    # -- the planning system -----------------------------------------------------------------

    def system(self, start) -> IndexedSystem:
        """The sound transition system from ``start`` (metres); see the module docstring."""
        key = tuple(float(v) for v in start[:2])
        hit = self._cache.get(key)
        if hit is None:
            hit = self._build(self.base.system(start))
            self._cache[key] = hit
        self._last = hit
        return hit[0]

    def _build(self, raw: IndexedSystem):
        n = raw.num_states
        xy = np.array([self.base.center(s) for s in raw.states], dtype=float).reshape(n, 2)
        start = int(raw.initial[0])
        if not self.strict:
            return self._monotone(raw, xy)
        tau = self.tolerance
        sd = _signed(self.regions, self.strict, xy)
        sure = np.ones(n, dtype=bool)
        for v in sd.values():  # beyond the band by a sampling step, so that a sure end is never in a band
            sure &= np.abs(v) > tau + self._step
        keep = sure.copy()
        keep[start] = True
        strict_label = [frozenset(p for p in self.strict if sd[p][k] >= 0) for k in range(n)]
        # candidate moves: the raw ones between kept nodes, and straight chains through unsure nodes
        src, dst, cost = raw.src, raw.dst, raw.cost
        direct = keep[src] & keep[dst]
        cand = [(int(a), int(b), float(c)) for a, b, c in zip(src[direct], dst[direct], cost[direct])]
        cand += self._chains(raw, xy, sure, keep)
        ok, crossing = self._judge(cand, xy, sd, strict_label, start)
        keep = self._prune(cand, ok, keep, start)
        ok = [good and keep[a] and keep[b] for (a, b, _), good in zip(cand, ok)]
        states, labels, pos = [], [], []
        index = -np.ones(n, dtype=np.int64)
        for k in np.flatnonzero(keep):
            index[k] = len(states)
            states.append(raw.states[k])
            labels.append(raw.labels[k] if k == start and not sure[k]
                          else frozenset((raw.labels[k] - set(self.strict)) | strict_label[k]))
            pos.append(xy[k])
        e_src, e_dst, e_cost = [], [], []
        for (a, b, c), good, cross in zip(cand, ok, crossing):
            if not good:
                continue
            if cross is None:
                e_src.append(index[a])
                e_dst.append(index[b])
                e_cost.append(c)
                continue
            t, letter = cross
            point = tuple(float(v) for v in xy[a] + t * (xy[b] - xy[a]))
            node = Crossing(point, raw.states[a], raw.states[b])
            m = len(states)
            states.append(node)
            labels.append(frozenset((raw.labels[a] - set(self.strict)) | letter))
            pos.append(np.array(point))
            e_src += [index[a], m]
            e_dst += [m, index[b]]
            e_cost += [c * t, c * (1 - t)]
        system = IndexedSystem(tuple(states), np.array(e_src, dtype=np.int64), np.array(e_dst, dtype=np.int64),
                               np.array(e_cost, dtype=float), tuple(labels), (int(index[start]),))
        return system, self._lookup(system, np.array(pos).reshape(-1, 2))

    def _monotone(self, raw: IndexedSystem, xy: np.ndarray):
        """The monotone regime: the same system, positive-only labels definite, negative-only possible."""
        n = raw.num_states
        half = np.zeros(n)
        if len(raw.src):
            np.maximum.at(half, raw.src, raw.cost / 2)
            np.maximum.at(half, raw.dst, raw.cost / 2)
        rho = self.tolerance + np.maximum(half, float(getattr(self.base, "reach", 0.0)))
        sd = _signed(self.regions, self.up | self.down, xy)
        labels = []
        for k in range(n):
            lab = set(raw.labels[k]) - self.up - self.down
            lab |= {p for p in self.up if sd[p][k] >= rho[k]} | {p for p in self.down if sd[p][k] >= -rho[k]}
            labels.append(frozenset(lab))
        system = IndexedSystem(raw.states, raw.src, raw.dst, raw.cost, tuple(labels), raw.initial)
        return system, self._lookup(system, xy)

    @staticmethod
    def _prune(cand: list, ok: list, keep: np.ndarray, start: int) -> np.ndarray:
        """Drop the kept nodes (but the start) that no kept move enters or leaves, until none is left:
        the robot's node is then never a dead end."""
        keep = keep.copy()
        edges = np.array([(a, b) for (a, b, _), good in zip(cand, ok) if good], dtype=np.int64).reshape(-1, 2)
        while True:
            live = keep[edges[:, 0]] & keep[edges[:, 1]]
            out = np.bincount(edges[live, 0], minlength=len(keep)) > 0
            into = np.bincount(edges[live, 1], minlength=len(keep)) > 0
            new = keep & out & into
            new[start] = keep[start]
            if (new == keep).all():
                return keep
            keep = new

    def _chains(self, raw: IndexedSystem, xy: np.ndarray, sure: np.ndarray, keep: np.ndarray) -> list:
        """Moves ``u -> v`` between kept nodes along a straight chain of raw moves through unsure nodes."""
        d = xy[raw.dst] - xy[raw.src]
        d = d / np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-12)[:, None]
        way: dict = {}  # node -> {direction (rounded): (next node, cost)}
        for a, b, c, dx, dy in zip(raw.src.tolist(), raw.dst.tolist(), raw.cost.tolist(), *d.T.tolist()):
            way.setdefault(a, {})[(round(dx, 6), round(dy, 6))] = (b, c)
        reach = 4 * self.tolerance / math.sin(math.radians(self.min_crossing_angle)) + 2 * self.resolution
        out: dict = {}
        for u in np.flatnonzero(keep).tolist():
            for direction, (b, c) in way.get(u, {}).items():
                if keep[b]:
                    continue
                cur, total = b, c
                while total <= reach and direction in way.get(cur, ()):
                    cur, step = way[cur][direction]
                    total += step
                    if keep[cur]:
                        if sure[cur] and cur != u:
                            out.setdefault((u, cur), total)
                        break
        return [(a, b, c) for (a, b), c in out.items()]

    def _judge(self, cand: list, xy: np.ndarray, sd_nodes: dict, strict_label: list, start: int):
        """For each candidate move: whether it is kept, and for a crossing its ``(t, boundary letter)``."""
        tau = self.tolerance
        if not cand:
            return [], []
        longest = 2 * tau / math.sin(math.radians(self.min_crossing_angle))
        h = self._step
        a = np.array([c[0] for c in cand])
        b = np.array([c[1] for c in cand])
        length = np.hypot(*(xy[b] - xy[a]).T)
        count = np.maximum(2, np.ceil(length / h).astype(int) + 1)
        offsets = np.concatenate([[0], np.cumsum(count)[:-1]])
        which = np.repeat(np.arange(len(cand)), count)
        k = np.arange(len(which)) - offsets[which]  # the sample's index along its move
        t = k / (count[which] - 1)
        pts = xy[a][which] + t[:, None] * (xy[b] - xy[a])[which]
        sd = _signed(self.regions, self.strict, pts)
        spacing = length / (count - 1)
        slack = (tau + spacing / 2)[which]  # 1-Lipschitz: a dip into a band between samples shows within it
        names = sorted(self.strict)
        member = {p: np.array([p in lab for lab in strict_label]) for p in names}
        good = np.ones(len(cand), dtype=bool)
        changes = np.zeros(len(cand), dtype=bool)
        for p in names:
            band = np.abs(sd[p]) <= slack
            n_band = np.add.reduceat(band.astype(np.int64), offsets)
            changed = member[p][a] != member[p][b]
            changes |= changed
            first = np.minimum.reduceat(np.where(band, k, np.iinfo(np.int64).max), offsets)
            last = np.maximum.reduceat(np.where(band, k, -1), offsets)
            # unchanged: never within tau of p's boundary; changed: one stretch, no longer than a crossing at
            # the shallowest angle allowed
            one = (n_band > 0) & (last - first + 1 == n_band) & ((n_band - 1) * spacing <= longest + 2 * spacing)
            good &= np.where(changed, one, n_band == 0)
        unsure_start = not all(abs(sd_nodes[p][start]) > tau + h for p in names)
        if unsure_start:  # the start, where the robot is: left by its own moves
            good |= a == start
        crossing: list = [None] * len(cand)
        todo = np.flatnonzero(good & changes & ~((a == start) & unsure_start))
        if len(todo):  # the exact words of the crossing moves, in one call (moves joined end to start)
            polyline = np.empty((2 * len(todo), 2))
            polyline[0::2], polyline[1::2] = xy[a[todo]], xy[b[todo]]
            strict_regions = [r for r in self.regions if r.name in self.strict]
            word = trajectory_word(polyline, strict_regions, times=np.arange(2 * len(todo), dtype=float))
            starts = np.asarray(word.times)
            for n, e in enumerate(todo.tolist()):
                lo = int(np.searchsorted(starts, 2 * n, side="right")) - 1  # the letter at the move's start
                hi = int(np.searchsorted(starts, 2 * n + 1, side="left"))  # letters beginning inside it
                letters = [frozenset(x) for x in word.letters[lo:hi]]
                ok = len(letters) in (2, 3) and letters[0] == strict_label[a[e]] and \
                    letters[-1] == strict_label[b[e]]
                if ok and len(letters) == 3:  # the boundary letter (in both regions): a node of its own
                    tc = float(starts[lo + 1] - 2 * n)
                    ok = 0.0 < tc < 1.0
                    crossing[e] = (tc, letters[1])
                good[e] = ok
        return good.tolist(), crossing

    def _lookup(self, system: IndexedSystem, pos: np.ndarray) -> dict:
        """Where to find a point's node: the kept nodes (no crossing) by their label on the strict
        propositions, each group in a k-d tree."""
        from scipy.spatial import cKDTree

        real = [k for k, s in enumerate(system.states) if not isinstance(s, Crossing)]
        groups: dict = {}
        for k in real:
            groups.setdefault(system.labels[k] & self.strict, []).append(k)
        trees = {lab: (cKDTree(pos[ks]), ks) for lab, ks in groups.items()}
        if real:
            trees[None] = (cKDTree(pos[real]), real)
        return {"states": system.states, "index": {s: k for k, s in enumerate(system.states)},
                "trees": trees, "labels": system.labels}

    # -- the Workspace protocol --------------------------------------------------------------

    def _built(self):
        if self._last is None:
            raise OptionError("the workspace has no planning system yet: call system(start) first")
        return self._last[1]

    def node(self, point) -> Hashable:
        """The node of the planning system for a point (never a :class:`Crossing`): the base's node when the
        system keeps it and it lies on the point's side of every boundary the formula reads exactly, else the
        nearest kept node on that side (the nearest kept node when none is, as on a boundary)."""
        if self._last is None:
            return self.base.node(point)
        info = self._built()
        xy = np.asarray(point[:2], dtype=float)
        side = frozenset(p for p, v in _signed(self.regions, self.strict, xy[None]).items() if v[0] >= 0)
        own = self.base.node(point)
        k = info["index"].get(own)
        if k is not None and info["labels"][k] & self.strict == side:
            return own
        tree, ks = info["trees"].get(side) or info["trees"][None]
        _, j = tree.query(xy)
        return info["states"][ks[int(j)]]

    def center(self, node) -> tuple[float, float]:
        """The position of a node (a crossing's point)."""
        if isinstance(node, Crossing):
            return node.point
        return self.base.center(node)

    def label(self, node) -> frozenset:
        """The label the planning system gives a node."""
        info = self._built() if self._last is not None else None
        if info is not None:
            k = info["index"].get(node)
            if k is not None:
                return info["labels"][k]
        for _, (system, other) in self._cache.items():
            k = other["index"].get(node)
            if k is not None:
                return other["labels"][k]
        return self.base.label(node)

    def is_pass_through(self, node) -> bool:
        """Whether a node is a :class:`Crossing` (a point the robot passes, never a place it stops)."""
        return isinstance(node, Crossing)

    def label_of_point(self, point) -> frozenset:
        """The base's label of a point."""
        return self.base.label_of_point(point)

    def segment_labels(self, a, b) -> list[frozenset]:
        """The base's labels along a straight move."""
        return self.base.segment_labels(a, b)

    def in_free_space(self, points) -> np.ndarray:
        """Which points lie outside every obstacle."""
        return self.base.in_free_space(points)

    def groups(self) -> list:
        """The base's partition, unless a node of the last system built breaks it (a boundary letter)."""
        groups = self.base.groups()
        if not groups or self._last is None:
            return groups
        return groups if all(len(lab & groups[0]) == 1 for lab in self._last[0].labels) else []
