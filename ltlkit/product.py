"""Products: of two ω-automata, and of a labelled system with an automaton.

:func:`product` is the synchronous product of two ω-automata.

The product reads a letter with both automata at once.  Its labels are the
conjunctions of the two labels (over the union of the propositions), and its
acceptance is the conjunction of both: the marks of the first automaton keep
their numbers and those of the second are shifted by ``left.num_sets``.  The
product remembers where it came from: ``origins[s]`` is the pair of states.

:class:`SystemProduct` is the product of a labelled transition system with a
state-based Büchi automaton, on which plans are searched.  **Guard
convention** (the same in planning and in verification): an edge
``(x, q) -> (x', q')`` exists when the system moves ``x -> x'`` and the
automaton moves ``q -> q'`` on the label of ``x'``, the state being entered;
the initial product states are ``(x0, q')`` for the automaton's moves from
its initial state on the label of ``x0``.  So the word of a product path
``(x0, q1) (x1, q2) ...`` is ``L(x0) L(x1) ...``, exactly the labels of the
system states visited, and a product state is accepting when its automaton
state is.

Examples
--------
>>> from ltlkit import translate, is_empty
>>> from ltlkit.product import product
>>> p = product(translate("G F a"), translate("F G !a"))
>>> is_empty(p), p.origins[p.initial]
(True, (0, 0))
"""

from __future__ import annotations

from collections import deque
from functools import cached_property
from typing import Hashable, Mapping

import numpy as np
from scipy.sparse import csr_matrix

from .automaton import Automaton, letter_mask
from .degeneralize import degeneralize
from .graph import predecessor_path
from .system import IndexedSystem, LabelledSystem
from .errors import OptionError

__all__ = ["product", "SystemProduct"]


def product(left: Automaton, right: Automaton) -> Automaton:
    """The synchronous product of ``left`` and ``right`` (reachable part only).

    Parameters
    ----------
    left, right : Automaton

    Returns
    -------
    Automaton
        Over the union of the propositions, accepting when both are (the
        marks of ``right`` shifted by ``left.num_sets``); ``origins[s]`` is
        the pair of states.

    Examples
    --------
    >>> from ltlkit import translate, accepting_word, holds
    >>> p = product(translate("G F a"), translate("G F b"))
    >>> w = accepting_word(p)
    >>> holds("G F a & G F b", w)
    True
    """
    aps = tuple(dict.fromkeys(left.aps + right.aps))
    pos = {a: i for i, a in enumerate(aps)}
    lmap = [pos[a] for a in left.aps]
    rmap = [pos[a] for a in right.aps]
    lout = [[(e.label.remap(lmap), e.marks, e.dst) for e in left.out(s)] for s in range(left.num_states)]
    rout = [[(e.label.remap(rmap), e.marks, e.dst) for e in right.out(s)] for s in range(right.num_states)]
    shift = left.num_sets
    index = {(left.initial, right.initial): 0}
    order = [(left.initial, right.initial)]
    queue = deque(order)
    edges = []
    while queue:
        p, q = queue.popleft()
        s = index[(p, q)]
        for l1, m1, d1 in lout[p]:
            for l2, m2, d2 in rout[q]:
                lab = l1 & l2
                if lab.is_false:
                    continue
                key = (d1, d2)
                if key not in index:
                    index[key] = len(order)
                    order.append(key)
                    queue.append(key)
                edges.append((s, index[key], lab, m1 | {m + shift for m in m2}))
    return Automaton(aps=aps, num_states=len(order), initial=0, edges=edges,
                     num_sets=left.num_sets + right.num_sets, origins=order,
                     name=f"({left.name}) x ({right.name})")


def _satisfying(label, masks: np.ndarray) -> np.ndarray:
    """Which letters (an array of bit masks) satisfy ``label``."""
    out = np.zeros(len(masks), dtype=bool)
    for p, n in label.cubes:
        out |= ((masks & p) == p) & ((masks & n) == 0)
    return out


def _as_buchi(aut: Automaton) -> Automaton:
    return aut if (aut.state_based and aut.num_sets == 1) else degeneralize(aut)


class SystemProduct:
    """The product of a labelled system with a state-based Büchi automaton.

    Build it with :meth:`build` (eager and vectorised, for systems with
    ``indexed()``) or :meth:`explore` (lazy: only the reachable part, for any
    :class:`~ltlkit.system.LabelledSystem`).  Product states are the integers
    ``0 .. num_states-1``; their provenance is ``system_index[p]`` (into
    ``system_states``) and ``automaton_state[p]``.

    Parameters
    ----------
    automaton : Automaton
        The state-based Büchi automaton (generalized ones are degeneralized).
    system_states : tuple
        The system's state objects.
    system_index, automaton_state : numpy.ndarray of int
        Provenance of each product state.
    src, dst, cost : numpy.ndarray
        Product edges (deduplicated, cheapest kept).
    initial : numpy.ndarray of int
        Initial product states.
    system : LabelledSystem, optional
        The system the product was built from.
    labels : tuple of frozenset, optional
        The label of each system state (``labels[system_index[p]]``).
    full : bool
        Whether every (system state, automaton state) pair is a product
        state (:meth:`build`), or only the reachable ones (:meth:`explore`).

    Attributes
    ----------
    accepting : numpy.ndarray of bool
        Accepting product states.

    The arrays (``system_index``, ``automaton_state``, ``src``, ``dst``,
    ``cost``, ``initial``, ``accepting``) are read-only.

    Examples
    --------
    >>> from ltlkit import translate, optimal_lasso
    >>> from ltlkit.system import IndexedSystem
    >>> ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 1)], {"b": {"goal"}}, initial=["a"])
    >>> p = SystemProduct.build(ts, translate("G F goal"))
    >>> p.num_states, optimal_lasso(p).lasso
    (4, Lasso(prefix=(), cycle=('a', 'b')))
    """

    def __init__(self, *, automaton, system_states, system_index, automaton_state, src, dst, cost,
                 initial, system=None, labels=None, full=False):
        self.automaton = automaton
        self.full = full  # every (system state, automaton state) pair, from build()
        self.system = system
        self.system_states = tuple(system_states)
        self.labels = labels
        self.system_index = np.asarray(system_index, dtype=np.int64)
        self.automaton_state = np.asarray(automaton_state, dtype=np.int64)
        src, dst, cost = (np.asarray(src, dtype=np.int64), np.asarray(dst, dtype=np.int64),
                          np.asarray(cost, dtype=float))
        if len(src):  # keep the cheapest of parallel edges (sparse matrices would add them)
            order = np.lexsort((cost, dst, src))
            src, dst, cost = src[order], dst[order], cost[order]
            keep = np.ones(len(src), dtype=bool)
            keep[1:] = (src[1:] != src[:-1]) | (dst[1:] != dst[:-1])
            src, dst, cost = src[keep], dst[keep], cost[keep]
        self.src, self.dst, self.cost = src, dst, cost
        self.initial = np.unique(np.asarray(initial, dtype=np.int64))
        acc = np.array([bool(automaton.state_marks(q)) for q in range(automaton.num_states)], dtype=bool)
        self.accepting = acc[self.automaton_state] if len(self.automaton_state) else np.zeros(0, bool)
        for arr in (self.system_index, self.automaton_state, self.src, self.dst, self.cost,
                    self.initial, self.accepting):
            arr.setflags(write=False)

    @property
    def num_states(self) -> int:
        return len(self.system_index)

    @property
    def num_edges(self) -> int:
        return len(self.src)

    def pair(self, p: int) -> tuple[Hashable, int]:
        """``(system state, automaton state)`` of product state ``p``."""
        return self.system_states[self.system_index[p]], int(self.automaton_state[p])

    def system_position(self, system_state) -> int:
        """The index of a system state in ``system_states`` (and in the system's own numbering)."""
        return self._state_index[system_state]

    def states_at(self, system_state) -> np.ndarray:
        """The product states over ``system_state`` (one per automaton state in a full product).

        Examples
        --------
        >>> from ltlkit import translate
        >>> from ltlkit.system import IndexedSystem
        >>> ts = IndexedSystem.from_edges("ab", [("a", "b", 1), ("b", "a", 1)], {"b": {"g"}}, initial=["a"])
        >>> p = SystemProduct.build(ts, translate("G F g"))
        >>> [p.pair(int(s))[0] for s in p.states_at("b")]
        ['b', 'b']
        """
        i = self._state_index[system_state]
        if self.full:
            m = self.automaton.num_states
            return np.arange(i * m, (i + 1) * m)
        return np.flatnonzero(self.system_index == i)

    def state(self, system_state, automaton_state: int) -> int | None:
        """The product state ``(system_state, automaton_state)``, or None if the product lacks it."""
        i = self._state_index.get(system_state)
        if i is None or not 0 <= int(automaton_state) < self.automaton.num_states:
            return None
        if self.full:
            return i * self.automaton.num_states + int(automaton_state)
        return self._pair_index.get((i, int(automaton_state)))

    def enter(self, p: int, system_state) -> np.ndarray:
        """The product states reached from ``p`` by entering ``system_state``, whatever the system's edges.

        The automaton reads the label of the state entered (the guard
        convention).  Stepping the automaton rather than following a product
        edge lets a caller track a robot whose nearest system state jumped by
        more than one edge.  Empty when the automaton cannot move.
        """
        aut = self.automaton
        mask = letter_mask(aut.aps, self.labels[self._state_index[system_state]])
        out = [self.state(system_state, e.dst) for e in aut.out(int(self.automaton_state[p]))
               if e.label.evaluate(mask)]
        return np.array([s for s in out if s is not None], dtype=np.int64)

    def initial_at(self, system_state) -> np.ndarray:
        """The initial product states over ``system_state``."""
        i = self._state_index[system_state]
        return self.initial[self.system_index[self.initial] == i]

    def path(self, start: int, goals) -> tuple[float, list[int]] | None:
        """The cheapest product path from ``start`` to any of ``goals``: ``(cost, states)``, or None.

        Examples
        --------
        >>> from ltlkit import translate
        >>> from ltlkit.system import IndexedSystem
        >>> ts = IndexedSystem.from_edges("abc", [("a", "b", 1), ("b", "c", 2)], {}, initial=["a"])
        >>> p = SystemProduct.build(ts, translate("G 1"))
        >>> cost, states = p.path(int(p.initial[0]), p.states_at("c"))
        >>> cost, [p.pair(s)[0] for s in states]
        (3.0, ['a', 'b', 'c'])
        """
        from scipy.sparse.csgraph import dijkstra

        goals = np.asarray(goals, dtype=np.int64)
        dist, pred = dijkstra(self.graph, indices=int(start), return_predecessors=True)
        ok = goals[np.isfinite(dist[goals])]
        if not len(ok):
            return None
        n = int(ok[np.argmin(dist[ok])])
        return float(dist[n]), predecessor_path(pred, n)

    @cached_property
    def _pair_index(self) -> dict:
        return {(int(i), int(q)): p for p, (i, q) in enumerate(zip(self.system_index, self.automaton_state))}

    @cached_property
    def graph(self) -> csr_matrix:
        """The weighted adjacency matrix (explicit zeros are zero-cost edges)."""
        n = self.num_states
        return csr_matrix((self.cost, (self.src, self.dst)), shape=(n, n))

    @cached_property
    def reverse_graph(self) -> csr_matrix:
        n = self.num_states
        return csr_matrix((self.cost, (self.dst, self.src)), shape=(n, n))

    @classmethod
    def build(cls, system, automaton: Automaton) -> "SystemProduct":
        """The full product, vectorised over the system's edges."""
        ts: IndexedSystem = system.indexed()
        return cls._from_indexed(ts, _as_buchi(automaton), ts.labels, system=system)

    @classmethod
    def _from_indexed(cls, ts: IndexedSystem, aut: Automaton, labels, *, system) -> "SystemProduct":
        m, n = aut.num_states, ts.num_states
        masks = np.array([letter_mask(aut.aps, lab) for lab in labels], dtype=np.int64)
        sat = {}
        src, dst, cost, init = [], [], [], []
        for e in aut.edges:
            ok = sat.get(e.label)
            if ok is None:
                ok = sat[e.label] = _satisfying(e.label, masks)
            sel = ok[ts.dst]
            src.append(ts.src[sel] * m + e.src)
            dst.append(ts.dst[sel] * m + e.dst)
            cost.append(ts.cost[sel])
            if e.src == aut.initial:
                init += [x * m + e.dst for x in ts.initial if ok[x]]
        cat = (lambda parts, dt: np.concatenate(parts).astype(dt) if parts else np.zeros(0, dt))
        return cls(automaton=aut, system_states=ts.states, system_index=np.repeat(np.arange(n), m),
                   automaton_state=np.tile(np.arange(m), n), src=cat(src, np.int64),
                   dst=cat(dst, np.int64), cost=cat(cost, float), initial=init, system=system,
                   labels=tuple(labels), full=True)

    @classmethod
    def explore(cls, system: LabelledSystem, automaton: Automaton) -> "SystemProduct":
        """The reachable part of the product, built on the fly."""
        aut = _as_buchi(automaton)
        sys_index: dict = {}
        states: list = []
        labels: list = []

        def sid(x) -> int:
            i = sys_index.get(x)
            if i is None:
                i = sys_index[x] = len(states)
                states.append(x)
                labels.append(letter_mask(aut.aps, system.label(x)))
            return i

        index: dict[tuple[int, int], int] = {}
        pairs: list[tuple[int, int]] = []
        queue: deque = deque()

        def node(i: int, q: int) -> int:
            key = (i, q)
            p = index.get(key)
            if p is None:
                p = index[key] = len(pairs)
                pairs.append(key)
                queue.append(key)
            return p

        init = []
        for x0 in system.initial_states():
            i = sid(x0)
            init += [node(i, e.dst) for e in aut.out(aut.initial) if e.label.evaluate(labels[i])]
        src, dst, cost = [], [], []
        while queue:
            i, q = queue.popleft()
            p = index[(i, q)]
            for y, c in system.successors(states[i]):
                j = sid(y)
                for e in aut.out(q):
                    if e.label.evaluate(labels[j]):
                        src.append(p)
                        dst.append(node(j, e.dst))
                        cost.append(float(c))
        return cls(automaton=aut, system_states=states, system_index=[i for i, _ in pairs],
                   automaton_state=[q for _, q in pairs], src=src, dst=dst, cost=cost, initial=init,
                   system=system, labels=tuple(frozenset(system.label(x)) for x in states))

    def relabel(self, changes: Mapping[Hashable, frozenset]) -> "SystemProduct":
        """The product after the labels of some system states change.

        Only the edges that enter a changed state are recomputed (the guard
        reads the label of the state entered), plus the initial states if an
        initial system state changed.  A state given the label it already
        has is no change; with no change at all, the product itself is
        returned.
        """
        if self.labels is None:
            raise OptionError("this product does not record its system's labels")
        aut, m = self.automaton, self.automaton.num_states
        if not self.full:
            # an explored product: explore again with every label change so far
            known = dict(zip(self.system_states, self.labels))
            known.update({k: frozenset(v) for k, v in changes.items()})
            return SystemProduct.explore(_Relabelled(self.system, known), aut)
        index = self._state_index
        labels = list(self.labels)
        changed = []
        for state, lab in changes.items():
            i = index[state]
            if frozenset(lab) != labels[i]:
                labels[i] = frozenset(lab)
                changed.append(i)
        if not changed:
            return self
        changed_mask = np.zeros(len(self.system_states), dtype=bool)
        changed_mask[changed] = True
        keep = ~changed_mask[self.system_index[self.dst]]
        ts = self.system.indexed()
        into = changed_mask[ts.dst]  # the system edges whose guard must be re-read
        tsrc, tdst, tcost = ts.src[into], ts.dst[into], ts.cost[into]
        masks = np.array([letter_mask(aut.aps, labels[j]) for j in tdst.tolist()], dtype=np.int64)
        src, dst, cost = [self.src[keep]], [self.dst[keep]], [self.cost[keep]]
        for e in aut.edges:
            ok = _satisfying(e.label, masks)
            src.append(tsrc[ok] * m + e.src)
            dst.append(tdst[ok] * m + e.dst)
            cost.append(tcost[ok])
        init = []
        for x in ts.initial:
            mask = letter_mask(aut.aps, labels[x])
            init += [x * m + e.dst for e in aut.out(aut.initial) if e.label.evaluate(mask)]
        return SystemProduct(automaton=aut, system_states=self.system_states, system_index=self.system_index,
                             automaton_state=self.automaton_state, src=np.concatenate(src),
                             dst=np.concatenate(dst), cost=np.concatenate(cost), initial=init,
                             system=self.system, labels=tuple(labels), full=True)

    @cached_property
    def _state_index(self) -> dict:
        return {s: i for i, s in enumerate(self.system_states)}

    def __repr__(self) -> str:
        return (f"<SystemProduct {self.num_states} states, {self.num_edges} edges, "
                f"{int(self.accepting.sum())} accepting>")


class _Relabelled:
    """A system with some labels replaced (for re-exploring a lazy product)."""

    def __init__(self, system, changes):
        self.system, self.changes = system, changes

    def initial_states(self):
        return self.system.initial_states()

    def successors(self, state):
        return self.system.successors(state)

    def label(self, state):
        return frozenset(self.changes[state]) if state in self.changes else self.system.label(state)
