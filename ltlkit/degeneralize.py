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

__all__ = ["degeneralize"]


def degeneralize(aut: Automaton) -> Automaton:
    """An equivalent state-based Büchi automaton (one acceptance set, on states).

    Parameters
    ----------
    aut : Automaton
        Any generalized Büchi automaton.

    Returns
    -------
    Automaton
        ``origins[s]`` is the pair ``(original state, level)``.

    Notes
    -----
    The classic counter construction: a state ``(q, l)`` records that marks
    ``0 .. l-1`` have been seen since the last accepting state; level ``k``
    (the number of sets) is accepting, and the count restarts after it.  An
    edge advances the level through as many consecutive marks as it carries.
    """
    k = aut.num_sets
    if k == 1 and aut.state_based:
        return aut
    if k == 0:
        return Automaton(aps=aut.aps, num_states=aut.num_states, initial=aut.initial,
                         edges=[(e.src, e.dst, e.label, {0}) for e in aut.edges], num_sets=1,
                         state_based=True, origins=[(q, 0) for q in range(aut.num_states)],
                         name=aut.name)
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

    state(aut.initial, 0)
    edges = []
    while queue:
        q, level = queue.popleft()
        s = index[(q, level)]
        base = 0 if level == k else level
        for e in aut.out(q):
            nxt = base
            while nxt < k and nxt in e.marks:
                nxt += 1
            edges.append((s, state(e.dst, nxt), e.label, {0} if level == k else ()))
    return Automaton(aps=aut.aps, num_states=len(order), initial=0, edges=edges, num_sets=1,
                     state_based=True, origins=order, name=aut.name)
