"""Language-preserving clean-ups of automata.

Examples
--------
>>> from ltlkit import parse
>>> from ltlkit.ltl2tgba import ltl_to_tgba
>>> from ltlkit.postprocess import trim
>>> raw = ltl_to_tgba(parse("a U (b & G F c) | X G !d & F false"))
>>> trim(raw).num_states <= raw.num_states
True
"""

from __future__ import annotations

from collections import deque

import numpy as np

from .automaton import Automaton
from .graph import strongly_connected

__all__ = ["trim", "useful_states", "simplify_acceptance"]


def useful_states(aut: Automaton) -> np.ndarray:
    """Boolean mask of the states that are reachable and lie on or before an accepting cycle."""
    n = aut.num_states
    edges = aut.edges
    comp = strongly_connected(n, [e.src for e in edges], [e.dst for e in edges]).tolist()
    full = (1 << aut.num_sets) - 1
    marks: dict[int, int] = {}
    bits: dict[frozenset, int] = {}
    for e in edges:
        c = comp[e.src]
        if c == comp[e.dst]:
            m = bits.get(e.marks)
            if m is None:
                m = bits[e.marks] = sum(1 << k for k in e.marks)
            marks[c] = marks.get(c, 0) | m
    accepting_comps = {c for c, m in marks.items() if m & full == full}
    good = [c in accepting_comps for c in comp]
    # backward closure: states that can reach an accepting component
    preds: list[list[int]] = [[] for _ in range(n)]
    for e in edges:
        preds[e.dst].append(e.src)
    queue = deque(v for v in range(n) if good[v])
    while queue:
        v = queue.popleft()
        for u in preds[v]:
            if not good[u]:
                good[u] = True
                queue.append(u)
    reach = [False] * n
    reach[aut.initial] = True
    queue = deque([aut.initial])
    while queue:
        u = queue.popleft()
        for e in aut.out(u):
            if not reach[e.dst]:
                reach[e.dst] = True
                queue.append(e.dst)
    return np.array([g and r for g, r in zip(good, reach)], dtype=bool)


def trim(aut: Automaton) -> Automaton:
    """Remove states that are unreachable or cannot reach an accepting cycle.

    States are renumbered in breadth-first order from the initial state;
    ``origins`` follow.  An automaton with an empty language becomes a single
    state without edges.
    """
    keep = useful_states(aut).tolist()
    order = [aut.initial]
    index = {aut.initial: 0}
    queue = deque([aut.initial])
    while queue:
        u = queue.popleft()
        for e in aut.out(u):
            if keep[e.dst] and e.dst not in index:
                index[e.dst] = len(order)
                order.append(e.dst)
                queue.append(e.dst)
    if not keep[aut.initial]:
        order, index = [aut.initial], {aut.initial: 0}
    elif len(order) == aut.num_states and all(q == i for i, q in enumerate(order)):
        return aut  # nothing to remove, already in breadth-first order
    edges = [(index[e.src], index[e.dst], e.label, e.marks) for e in aut.edges
             if e.src in index and e.dst in index and keep[e.src] and keep[e.dst]]
    origins = None if aut.origins is None else [aut.origins[q] for q in order]
    return Automaton(aps=aut.aps, num_states=len(order), initial=0, edges=edges,
                     num_sets=aut.num_sets, state_based=aut.state_based, origins=origins, name=aut.name)


def simplify_acceptance(aut: Automaton) -> Automaton:
    """Drop acceptance sets implied by others; clear marks that cannot matter.

    Only edges inside an SCC are repeated by a run, so marks on the other
    edges are irrelevant and are set to every set (which helps simulation).
    Set ``j`` is dropped when every SCC-internal edge that carries some other
    set ``i`` carries ``j`` as well: then ``Inf(i)`` implies ``Inf(j)``.

    >>> from ltlkit import parse
    >>> from ltlkit.ltl2tgba import ltl_to_tgba
    >>> raw = ltl_to_tgba(parse("G F a & G F (a & b)"))
    >>> raw.num_sets, simplify_acceptance(raw).num_sets
    (2, 1)
    """
    k = aut.num_sets
    if k == 0 or aut.state_based:
        return aut
    comp = strongly_connected(aut.num_states, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    inner = [e for e in aut.edges if comp[e.src] == comp[e.dst]]
    # common[i]: the sets on every inner edge that carries i (all sets when none does)
    common = [frozenset(range(k))] * k
    for e in inner:
        for i in e.marks:
            common[i] = common[i] & e.marks
    alive = set(range(k))
    for j in range(k):  # dropping j never makes an earlier set droppable (it only shrinks alive)
        if any(j in common[i] for i in alive if i != j):
            alive.discard(j)
    rank = {s: n for n, s in enumerate(sorted(alive))}
    full = frozenset(range(len(rank)))
    edges = [(e.src, e.dst, e.label,
              frozenset(rank[m] for m in e.marks if m in rank) if comp[e.src] == comp[e.dst] else full)
             for e in aut.edges]
    return Automaton(aps=aut.aps, num_states=aut.num_states, initial=aut.initial, edges=edges,
                     num_sets=len(rank), origins=aut.origins, name=aut.name)
