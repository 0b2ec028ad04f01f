"""Synchronous product of two ω-automata.

The product reads a letter with both automata at once.  Its labels are the
conjunctions of the two labels (over the union of the propositions), and its
acceptance is the conjunction of both: the marks of the first automaton keep
their numbers and those of the second are shifted by ``left.num_sets``.  The
product remembers where it came from: ``origins[s]`` is the pair of states.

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

from .automaton import Automaton

__all__ = ["product"]


def product(left: Automaton, right: Automaton) -> Automaton:
    """The synchronous product of ``left`` and ``right`` (reachable part only)."""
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
