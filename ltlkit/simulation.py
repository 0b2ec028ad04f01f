"""Simulation-based reduction of generalized Büchi automata.

State ``p`` *directly simulates* ``q`` when every edge ``q --l/M--> q'`` is
matched, letter by letter, by edges ``p --l'/M'--> p'`` with ``M ⊆ M'`` and
``p'`` simulating ``q'``.  Simulation-equivalent states accept the same
language and are merged; an edge whose letters are also covered by an edge
to a simulating state with at least its marks (a "little brother") is
redundant and loses those letters [1]_ [2]_.

*Reverse simulation* (cosimulation) is the same relation on incoming edges,
where an initial state may only be simulated by an initial state; merging
reverse-simulation-equivalent states also preserves the language [1]_.
:func:`reduce_by_simulation` alternates both until nothing changes, as
Spot's ``iterated_simulations`` does.

References
----------
.. [1] F. Somenzi and R. Bloem, "Efficient Büchi automata from LTL formulae",
   CAV 2000, LNCS 1855, pp. 248-263.
.. [2] K. Etessami and G. J. Holzmann, "Optimizing Büchi automata",
   CONCUR 2000, LNCS 1877, pp. 153-167.

Examples
--------
>>> from ltlkit import parse
>>> from ltlkit.ltl2tgba import ltl_to_tgba
>>> from ltlkit.simulation import reduce_by_simulation
>>> raw = ltl_to_tgba(parse("a U (b U a)"))
>>> raw.num_states, reduce_by_simulation(raw).num_states
(3, 2)
"""

from __future__ import annotations

from collections import defaultdict

from .automaton import Automaton
from .label import MAX_TABLE_APS, Label, _covered, disjunction, from_truth_table, truth_table
from .postprocess import trim

__all__ = ["direct_simulation", "reverse_simulation", "reduce_by_simulation"]

#: How many times a cube-set inclusion test costs more than a truth-table one, roughly (the
#: F-chain ``F(a1 & F(a2 & ... F a30))``, 31 states and 496 edges over 30 propositions, took
#: over 100 s in the simulation with the tables' budget).
LABEL_COST = 100

# A move: (label, marks, other state) -- an out-edge for direct simulation,
# an in-edge (other = source) for reverse simulation.


def _letter_sets(num_aps: int):
    """``(encode, join, within)``: labels as letter sets, a union of them, and inclusion.

    Up to :data:`~ltlkit.label.MAX_TABLE_APS` propositions a letter set is a
    truth table (one integer, so union and inclusion are single operations);
    beyond, it is a tuple of cubes, and inclusion a Shannon case split.
    """
    if num_aps <= MAX_TABLE_APS:
        def join(sets: list) -> int:
            out = 0
            for x in sets:
                out |= x
            return out
        return (lambda lab: truth_table(lab, num_aps)), join, (lambda x, cover: not x & ~cover)
    return ((lambda lab: tuple(lab.cubes)), (lambda sets: tuple(c for x in sets for c in x)),
            (lambda x, cover: all(_covered(c, cover) for c in x)))


def _preorder(n: int, moves: list[list[tuple]], allowed, num_aps: int) -> set[tuple[int, int]]:
    encode, join, within = _letter_sets(num_aps)
    moves = [[(encode(lab), marks, t) for lab, marks, t in ms] for ms in moves]
    enabled = [join([x for x, _, _ in ms]) for ms in moves]
    # sims[q] has bit p when p simulates q (so far)
    sims = [sum(1 << p for p in range(n) if q == p or (allowed(q, p) and within(enabled[q], enabled[p])))
            for q in range(n)]
    # Rounds over the pairs that may have died: when (q, p) dies, the pairs whose moves lead
    # to q and p are checked again in the next round.  (A LIFO worklist re-checked dense
    # automata's pairs thousands of times.)
    back: list[set[int]] = [set() for _ in range(n)]
    for s in range(n):
        for _, _, t in moves[s]:
            back[t].add(s)
    dirty = [(q, p) for q in range(n) for p in range(n) if q != p and sims[q] >> p & 1]
    while dirty:
        again: set[tuple[int, int]] = set()
        for q, p in dirty:
            if not sims[q] >> p & 1:
                continue
            for x, marks, t in moves[q]:
                st = sims[t]
                if not within(x, join([x2 for x2, marks2, t2 in moves[p] if st >> t2 & 1 and marks <= marks2])):
                    sims[q] &= ~(1 << p)
                    for q0 in back[q]:
                        row = sims[q0]
                        again.update((q0, p0) for p0 in back[p] if q0 != p0 and row >> p0 & 1)
                    break
        dirty = sorted(again)
    return {(q, p) for q in range(n) for p in range(n) if sims[q] >> p & 1}


def direct_simulation(aut: Automaton) -> set[tuple[int, int]]:
    """The direct simulation preorder: the pairs ``(q, p)`` where ``p`` simulates ``q``."""
    moves = [[(e.label, e.marks, e.dst) for e in aut.out(s)] for s in range(aut.num_states)]
    return _preorder(aut.num_states, moves, lambda q, p: True, len(aut.aps))


def reverse_simulation(aut: Automaton) -> set[tuple[int, int]]:
    """The reverse simulation preorder, on incoming edges, respecting the initial state.

    For a state-based automaton, where a state's own marks sit on its
    outgoing edges, ``p`` must also carry at least the marks of ``q``.
    """
    moves: list[list[tuple]] = [[] for _ in range(aut.num_states)]
    for e in aut.edges:
        moves[e.dst].append((e.label, e.marks, e.src))
    init = aut.initial
    if aut.state_based:
        own = [aut.state_marks(s) for s in range(aut.num_states)]
        return _preorder(aut.num_states, moves, lambda q, p: (q != init or p == init) and own[q] <= own[p],
                         len(aut.aps))
    return _preorder(aut.num_states, moves, lambda q, p: q != init or p == init, len(aut.aps))


def _classes(n: int, rel: set, initial: int) -> list[int]:
    rep = list(range(n))
    for q in range(n):
        for p in range(q):
            if rep[p] == p and (q, p) in rel and (p, q) in rel:
                rep[q] = p
                break
    root = rep[initial]
    if root != initial:  # the initial state represents its class
        rep = [initial if r == root else r for r in rep]
    return rep


def _build(aut: Automaton, edges) -> Automaton:
    return trim(Automaton(aps=aut.aps, num_states=aut.num_states, initial=aut.initial, edges=edges,
                          num_sets=aut.num_sets, state_based=aut.state_based, origins=aut.origins,
                          name=aut.name))


def _intersect(a: Label, b: Label) -> bool:
    """Whether some letter satisfies both labels."""
    return any(not ((p1 | p2) & (n1 | n2)) for p1, n1 in a.cubes for p2, n2 in b.cubes)


def _little_brothers(lst: list[list], rel, care) -> None:
    """Little brothers (edges ``[src, dst, label, marks]`` of one state) lose the letters
    their big brothers cover: edges with at least their marks to a simulating state."""
    negated: dict[int, Label] = {}  # a big brother's complement, from its label when first used
    for e1 in lst:
        for i, e2 in enumerate(lst):
            if e1 is not e2 and e1[3] <= e2[3] and (e1[1], e2[1]) in rel and _intersect(e1[2], e2[2]):
                if i not in negated:
                    negated[i] = ~e2[2]
                e1[2] = e1[2] & negated[i]
                if care is not None:
                    e1[2] = care.canonical(e1[2])


def _little_brothers_tables(lst: list[list], rel, n: int) -> None:
    """:func:`_little_brothers` on truth tables over ``n`` propositions (no partition)."""
    tables = [truth_table(e[2], n) for e in lst]
    first: dict[int, int] = {}
    for j, e1 in enumerate(lst):
        t1 = tables[j]
        for i, e2 in enumerate(lst):
            if i != j and e1[3] <= e2[3] and (e1[1], e2[1]) in rel and t1 & tables[i]:
                t1 &= ~first.setdefault(i, tables[i])
                if not t1:
                    break
        if t1 != tables[j]:
            tables[j] = t1
            e1[2] = from_truth_table(t1, n) if t1 else Label.false()


def _direct_step(aut: Automaton, care) -> Automaton:
    rel = direct_simulation(aut)
    rep = _classes(aut.num_states, rel, aut.initial)
    merged: dict[tuple, list] = {}
    for e in aut.edges:
        if rep[e.src] == e.src:  # a merged state's edges are those of its representative
            merged.setdefault((e.src, rep[e.dst], e.marks), []).append(e.label)
    n = len(aut.aps)
    by_src: dict[int, list] = defaultdict(list)
    for (s, d, m), labels in merged.items():
        by_src[s].append([s, d, disjunction(labels, n), m])
    edges = []
    for lst in by_src.values():
        if n <= MAX_TABLE_APS and care is None:
            _little_brothers_tables(lst, rel, n)
        else:
            _little_brothers(lst, rel, care)
        edges += [tuple(e) for e in lst if not e[2].is_false]
    return _build(aut, edges)


def _reverse_step(aut: Automaton) -> Automaton:
    rep = _classes(aut.num_states, reverse_simulation(aut), aut.initial)
    return _build(aut, [(rep[e.src], rep[e.dst], e.label, e.marks) for e in aut.edges])


def reduce_by_simulation(aut: Automaton, *, reverse: bool = True, max_rounds: int = 6,
                         budget: int = 250_000, partition=None) -> Automaton:
    """Merge simulation-equivalent states and prune little-brother edges.

    Parameters
    ----------
    aut : Automaton
    reverse : bool
        Also merge reverse-simulation-equivalent states, alternating with
        direct simulation until the automaton stops shrinking.
    max_rounds : int
        Bound on the alternations.
    budget : int
        Skip the reduction when ``num_edges ** 2`` exceeds this: a round of
        the relation matches every edge against every edge.  Beyond
        :data:`~ltlkit.label.MAX_TABLE_APS` propositions, where letter sets
        are cubes and inclusion is a case split, when it exceeds
        ``budget // LABEL_COST``.
    partition : Partition, optional
        Keep labels canonical modulo this region partition.

    Returns
    -------
    Automaton
        Same language and kind of acceptance; ``origins`` keep the origin of
        each class representative.
    """
    size = (aut.num_states, aut.num_edges)
    if size[1] ** 2 > (budget if len(aut.aps) <= MAX_TABLE_APS else budget // LABEL_COST):
        return aut
    for _ in range(max_rounds):
        aut = _direct_step(aut, partition)
        if reverse:
            aut = _reverse_step(aut)
        new = (aut.num_states, aut.num_edges)
        if new == size:
            break
        size = new
    return aut
