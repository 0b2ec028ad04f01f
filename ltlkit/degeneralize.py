"""Degeneralization: generalized Büchi to state-based Büchi.

Examples
--------
>>> from ltlkit import translate, degeneralize
>>> tgba = translate("G F a & G F b", acceptance="generalized")
>>> tgba.num_sets
2
>>> ba = degeneralize(tgba)
>>> ba.num_sets, ba.state_based
(1, True)
"""

from __future__ import annotations

from collections import deque

from .automaton import Automaton
from .graph import strongly_connected
from .errors import OptionError

__all__ = ["degeneralize", "single_mark"]


def degeneralize(aut: Automaton, *, order: tuple[int, ...] | None = None) -> Automaton:
    """An equivalent state-based Büchi automaton (one acceptance set, on states).

    Parameters
    ----------
    aut : Automaton
        Any generalized Büchi automaton.
    order : tuple of int, optional
        A permutation of the acceptance sets; by default ``0, 1, ..., k-1``.

    Returns
    -------
    Automaton
        ``origins[s]`` is the pair ``(original state, level)``; an automaton
        that is already state-based with one set is returned as it is, with
        its own origins.

    Notes
    -----
    The counter construction, made SCC-aware as in Spot [1]_: a state
    ``(q, l)`` records that marks ``0 .. l-1`` have been seen since the last
    accepting state; level ``k`` (the number of sets) is accepting and the
    count restarts after it, and an edge advances the level through as many
    consecutive marks as it carries.  Levels only matter inside an accepting
    SCC: states of other SCCs keep a single copy, and an edge that enters an
    accepting SCC reuses a copy of its target that already exists (the level
    cache), since any level is as good when the cycle has not started.

    References
    ----------
    .. [1] S. Babiak, T. Badie, A. Duret-Lutz, M. Křetínský and J. Strejček,
       "Compositional approach to suspension and other improvements to
       LTL translation", SPIN 2013.
    """
    k = aut.num_sets
    if k == 1 and aut.state_based:
        return aut
    rank = list(range(k)) if order is None else list(order)
    if sorted(rank) != list(range(k)):
        raise OptionError(f"order must be a permutation of 0..{k - 1}")
    comp = strongly_connected(aut.num_states, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    full = frozenset(range(k))
    seen: dict[int, set] = {}
    for e in aut.edges:
        if comp[e.src] == comp[e.dst]:
            seen.setdefault(comp[e.src], set()).update(e.marks)
    accepting = {c for c, m in seen.items() if m >= full}

    # Levels 0 and k have the same future (the count restarts), so a fresh
    # entry -- the initial state, or an edge entering an SCC -- may take
    # either.  Take k for states that are always re-entered at level k from
    # inside their SCC (every internal incoming edge carries every mark).
    always_full = [True] * aut.num_states
    for e in aut.edges:
        if comp[e.src] == comp[e.dst] and not e.marks >= full:
            always_full[e.dst] = False

    def fresh(q: int, marks) -> int:
        if always_full[q]:
            return k
        nxt = 0
        while nxt < k and rank[nxt] in marks:
            nxt += 1
        return nxt

    index: dict[tuple[int, int], int] = {}
    order: list[tuple[int, int]] = []
    queue: deque[tuple[int, int]] = deque()

    def state(q: int, level: int) -> int:
        key = (q, level)
        if key not in index:
            index[key] = len(order)
            order.append(key)
            queue.append(key)
        return index[key]

    state(aut.initial, fresh(aut.initial, ()) if comp[aut.initial] in accepting else 0)
    edges = []
    while queue:
        q, level = queue.popleft()
        s = index[(q, level)]
        base = 0 if level == k else level
        for e in aut.out(q):
            d = e.dst
            if comp[d] not in accepting:
                nxt = 0
            elif comp[d] != comp[q]:
                nxt = fresh(d, e.marks)
            else:
                nxt = base
                while nxt < k and rank[nxt] in e.marks:
                    nxt += 1
            edges.append((s, state(d, nxt), e.label, {0} if level == k else ()))
    return Automaton(aps=aut.aps, num_states=len(order), initial=0, edges=edges, num_sets=1,
                     state_based=True, origins=order, name=aut.name)


def _accepting_cycle(n: int, edges: list, k: int) -> bool:
    """Whether the graph of ``edges`` (src, dst, marks) has a cycle through every mark ``0..k-1``."""
    if not edges:
        return False
    comp = strongly_connected(n, [e[0] for e in edges], [e[1] for e in edges]).tolist()
    seen: dict[int, set] = {}
    for s, d, marks in edges:
        if comp[s] == comp[d]:
            seen.setdefault(comp[s], set()).update(marks)
    return any(len(m) == k for m in seen.values())


def single_mark(aut: Automaton, *, max_work: int = 40_000) -> Automaton | None:
    """An equivalent transition-based Büchi automaton on the same states, or None.

    In each SCC, look for a set ``E`` of edges such that a run that stays in
    the SCC takes ``E`` infinitely often exactly when it takes every
    acceptance set infinitely often; marking ``E`` alone then keeps the
    language, and degeneralizing one set costs at most one copy of the
    states that ``E`` enters, instead of a counter over all sets.

    Parameters
    ----------
    aut : Automaton
        A transition-based generalized Büchi automaton.
    max_work : int
        Shrink ``E`` edge by edge only when ``|E|`` times the number of edges
        of the SCC is at most this (each step is one SCC decomposition).

    Returns
    -------
    Automaton or None
        One acceptance set, or None when ``aut`` has fewer than two
        acceptance sets (nothing to merge) or some accepting SCC has no such
        set.

    Notes
    -----
    An edge may be in ``E`` only if it lies on no cycle of the SCC that
    misses some set ``j`` (a cycle in the SCC without the ``j`` edges):
    otherwise repeating that cycle takes ``E`` but not ``j``.  Conversely
    every accepting cycle must take ``E``: the SCC without ``E`` must have no
    cycle through every set.  Both are checked exactly, on the SCC graphs,
    and then edges are dropped from ``E`` greedily while the second holds.

    Examples
    --------
    >>> from ltlkit import translate
    >>> from ltlkit.degeneralize import single_mark
    >>> phi = "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))"
    >>> part = dict(exclusive=[{"A", "B", "C", "D"}], exhaustive=True)
    >>> tgba = translate(phi, acceptance="generalized", **part)
    >>> tgba.num_sets, single_mark(tgba).num_sets
    (4, 1)
    >>> degeneralize(single_mark(tgba)).num_states
    6
    """
    k = aut.num_sets
    n = aut.num_states
    if k < 2:
        return None
    edges = aut.edges
    comp = strongly_connected(n, [e.src for e in edges], [e.dst for e in edges]).tolist()
    by_comp: dict[int, list[int]] = {}
    for i, e in enumerate(edges):
        if comp[e.src] == comp[e.dst]:
            by_comp.setdefault(comp[e.src], []).append(i)
    chosen: set[int] = set()  # marks outside SCCs never repeat: leave them off
    for members in by_comp.values():
        inner = [(edges[i].src, edges[i].dst, edges[i].marks) for i in members]
        if not _accepting_cycle(n, inner, k):
            continue  # no accepting cycle here: mark nothing
        bad: set[int] = set()
        for j in range(k):
            rest = [i for i in members if j not in edges[i].marks]
            if not rest:
                continue
            sub = strongly_connected(n, [edges[i].src for i in rest], [edges[i].dst for i in rest]).tolist()
            bad.update(i for i in rest if sub[edges[i].src] == sub[edges[i].dst])
        good = [i for i in members if i not in bad]
        if _accepting_cycle(n, [(edges[i].src, edges[i].dst, edges[i].marks)
                                for i in members if i in bad], k):
            return None
        if len(good) * len(members) <= max_work:
            kept = set(good)
            for i in good:
                kept.discard(i)
                if _accepting_cycle(n, [(edges[m].src, edges[m].dst, edges[m].marks)
                                        for m in members if m not in kept], k):
                    kept.add(i)
            good = sorted(kept)
        chosen.update(good)
    return Automaton(aps=aut.aps, num_states=n, initial=aut.initial, num_sets=1, origins=aut.origins,
                     name=aut.name,
                     edges=[(e.src, e.dst, e.label, {0} if i in chosen else ()) for i, e in enumerate(edges)])
