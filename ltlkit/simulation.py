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

import numpy as np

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
    """``(encode, join, within, covered)``: labels as letter sets, a union of them, inclusion, and
    ``covered(x, moves, above, marks)``: whether ``x`` is within the union of the letter sets of
    the ``moves`` ``(y, M, t)`` with ``t`` in the bit set ``above`` and ``marks ⊆ M``.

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

        def covered(x: int, moves: list, above: int, marks: frozenset) -> bool:
            for y, m, t in moves:
                if above >> t & 1 and marks <= m:
                    x &= ~y
                    if not x:
                        return True
            return not x
        return (lambda lab: truth_table(lab, num_aps)), join, (lambda x, cover: not x & ~cover), covered

    def within(x, cover) -> bool:
        return all(_covered(c, cover) for c in x)

    def join_cubes(sets) -> tuple:
        return tuple(c for x in sets for c in x)
    return ((lambda lab: tuple(lab.cubes)), join_cubes, within,
            lambda x, moves, above, marks: within(x, join_cubes(y for y, m, t in moves
                                                                if above >> t & 1 and marks <= m)))


def _preorder(n: int, moves: list[list[tuple]], allowed, num_aps: int) -> set[tuple[int, int]]:
    encode, join, within, covered = _letter_sets(num_aps)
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
    dirty = [(q, p) for q in range(n) for p in range(n) if q != p]  # the loop skips a pair not in sims
    while dirty:
        again: set[tuple[int, int]] = set()
        for q, p in dirty:
            if not sims[q] >> p & 1:
                continue
            mp = moves[p]
            for x, marks, t in moves[q]:
                if not covered(x, mp, sims[t], marks):
                    sims[q] &= ~(1 << p)
                    for q0 in back[q]:
                        row = sims[q0]
                        again.update((q0, p0) for p0 in back[p] if q0 != p0 and row >> p0 & 1)
                    break
        dirty = sorted(again)
    return {(q, p) for q in range(n) for p in range(n) if sims[q] >> p & 1}


def _atom_bits(tables: list[int], num_aps: int, limit: int) -> np.ndarray | None:
    """Each table (a truth table over ``2**num_aps`` letters) as a bit set of *atoms*.

    The atoms are the coarsest partition of the letters some table has into
    sets that no table splits: the letters with the same column of
    memberships.  Returns ``bits[i, w]``, the atoms of ``tables[i]`` in
    64-bit words, or None when there are more than ``limit`` atoms.
    """
    distinct = {x: i for i, x in enumerate(dict.fromkeys(tables))}
    size = max(1, (1 << num_aps) // 8)
    # member[l, i]: letter l satisfies distinct table i, one byte column per 8 tables
    member = np.unpackbits(np.frombuffer(b"".join(x.to_bytes(size, "little") for x in distinct),
                                         dtype=np.uint8).reshape(len(distinct), size),
                           axis=1, bitorder="little")[:, :1 << num_aps].T
    member = member[member.any(axis=1)]
    rows = np.ascontiguousarray(np.packbits(member, axis=1, bitorder="little"))
    # one opaque value per row: a 1-d unique, much faster than a lexicographic one on axis 0
    columns = np.unique(rows.view(np.dtype((np.void, rows.shape[1]))).ravel()).view(np.uint8).reshape(-1, rows.shape[1])
    if len(columns) > limit:
        return None
    atoms = np.unpackbits(columns, axis=1, count=len(distinct), bitorder="little").T  # [table, atom]
    words = max(1, (len(columns) + 63) // 64)
    padded = np.zeros((len(distinct), 64 * words), dtype=np.uint8)
    padded[:, :len(columns)] = atoms
    packed = np.packbits(padded, axis=1, bitorder="little").view("<u8").astype(np.uint64)
    return packed[[distinct[x] for x in tables]]


def _preorder_matrix(n: int, moves: list[list[tuple]], allowed: np.ndarray, num_aps: int,
                     budget: int) -> np.ndarray | None:
    """:func:`_preorder` as a boolean matrix (``[q, p]``: ``p`` simulates ``q``), by vectorised rounds.

    A move ``(label, M, t)`` leads to the *node* ``(M, t)``; node ``(M, t)``
    is below ``(M', t')`` when ``M ⊆ M'`` and ``t'`` simulates ``t``.  The
    letters are cut into atoms (:func:`_atom_bits`) and each label becomes a bit
    set of atoms, in 64-bit words.  A round computes, for every node ``ν``
    and state ``p``, the atoms that ``p`` covers with moves to nodes above
    ``ν`` (an OR over ``p``'s moves, ``nodes x moves`` words), and keeps
    ``(q, p)`` when each move of ``q`` is within what ``p`` covers for its
    node.  Rows of the relation only lose pairs, so after the first round
    only the nodes whose state lost pairs are computed again.  The rounds
    stop at the greatest fixpoint, the relation of :func:`_preorder`.
    Returns None when the work, ``nodes x moves x words`` summed over the
    rounds, exceeds ``budget``, or the labels have more than
    :data:`~ltlkit.label.MAX_TABLE_APS` propositions.
    """
    rel = allowed.copy()
    np.fill_diagonal(rel, True)
    if num_aps > MAX_TABLE_APS:
        return None
    flat = [(s, lab, m, t) for s, ms in enumerate(moves) for lab, m, t in ms]
    if not flat:
        return rel
    src, labels, marks, dst = zip(*flat)
    table_of = {lab: truth_table(lab, num_aps) for lab in set(labels)}
    tables = [table_of[lab] for lab in labels]
    mark_sets = list(dict.fromkeys(marks))
    mark_index = {m: i for i, m in enumerate(mark_sets)}
    edge_marks = [mark_index[m] for m in marks]
    node_index: dict[tuple, int] = {}
    node_of = np.array([node_index.setdefault(key, len(node_index)) for key in zip(edge_marks, dst)])
    # the first round, the costliest, may take a quarter of the budget
    bits = _atom_bits(tables, num_aps, 64 * (budget // (4 * len(node_index) * len(src))))
    if bits is None:
        return None
    words = bits.shape[1]
    node_marks = np.array([m for m, _ in node_index], dtype=np.intp)
    node_dst = np.array([t for _, t in node_index], dtype=np.intp)
    src = np.array(src)
    dst = np.array(dst)
    included = np.array([[a <= b for b in mark_sets] for a in mark_sets], dtype=bool)
    marks_ok = included[np.ix_(node_marks, edge_marks)]  # [ν, e]: the marks of ν are within e's
    sources, first = np.unique(src, return_index=True)  # moves are grouped by state
    by_edge = rel[:, dst]  # [t, e]: e's destination simulates t
    cover = np.zeros((words, len(node_index), n), dtype=np.uint64)  # [w, ν, p]: atoms p covers above ν
    nodes = np.arange(len(node_index))
    zero = np.uint64(0)
    work = 0
    while len(nodes):
        work += len(nodes) * len(src) * words
        if work > budget:  # long chains need as many rounds as states
            return None
        above = by_edge[node_dst[nodes]] & marks_ok[nodes]  # [ν, e]: e leads to a node above ν
        for w in range(words):
            cover[w][nodes[:, None], sources] = np.bitwise_or.reduceat(np.where(above, bits[:, w], zero),
                                                                        first, axis=1)
        again = np.zeros(len(node_index), dtype=bool)
        again[nodes] = True
        moved = np.flatnonzero(again[node_of])  # sorted by state
        states, start = np.unique(src[moved], return_index=True)
        missed = np.zeros((len(moved), n), dtype=bool)  # [move, p]: p misses atoms of the move
        for w in range(words):
            missed |= (bits[moved, w][:, None] & ~cover[w][node_of[moved]]) != zero
        kept = rel[states] & ~np.logical_or.reduceat(missed, start, axis=0)
        changed = states[(kept != rel[states]).any(axis=1)]
        rel[states] = kept
        by_edge[changed] = rel[changed][:, dst]
        lost = np.zeros(n, dtype=bool)
        lost[changed] = True
        nodes = np.flatnonzero(lost[node_dst])
    return rel


def _relation(aut: Automaton, *, reverse: bool, budget: int, matrix_budget: int) -> set[tuple[int, int]] | None:
    """The direct (or reverse) simulation preorder, the pairs ``(q, p)`` where ``p`` simulates ``q``,
    or None when over budget.

    Above :data:`_SMALL` edges, by :func:`_preorder_matrix` within
    ``matrix_budget`` (states squared, eight times states x edges, and its
    work); otherwise, on small
    automata, where it costs less than numpy's overheads, and when labels
    have too many propositions for truth tables, by :func:`_preorder` when
    ``num_edges ** 2`` is within ``budget`` (``budget // LABEL_COST`` on cubes).
    """
    n, m = aut.num_states, aut.num_edges
    matrix = m > _SMALL and len(aut.aps) <= MAX_TABLE_APS
    # a round costs about states x edges: the first is skipped beyond an eighth of the budget
    pair_budget = budget if len(aut.aps) <= MAX_TABLE_APS else budget // LABEL_COST
    if matrix and max(n * n, 8 * n * m) > matrix_budget or not matrix and m * m > pair_budget:
        return None
    moves = _reverse_moves(aut) if reverse else _direct_moves(aut)
    allowed = _allowed(aut, reverse=reverse)
    if matrix:
        rel = _preorder_matrix(n, moves, allowed, len(aut.aps), matrix_budget)
        return None if rel is None else _pairs(rel)
    rows = allowed.tolist()
    return _preorder(n, moves, lambda q, p: rows[q][p], len(aut.aps))


_SMALL = 64  # edges: the pairs algorithm is the faster one up to about this size (measured)


def _pairs(rel: np.ndarray) -> set[tuple[int, int]]:
    return set(zip(*(a.tolist() for a in np.nonzero(rel))))


def _direct_moves(aut: Automaton) -> list[list[tuple]]:
    return [[(e.label, e.marks, e.dst) for e in aut.out(s)] for s in range(aut.num_states)]


def _reverse_moves(aut: Automaton) -> list[list[tuple]]:
    """In-edges as moves."""
    moves: list[list[tuple]] = [[] for _ in range(aut.num_states)]
    for e in aut.edges:
        moves[e.dst].append((e.label, e.marks, e.src))
    return moves


def _allowed(aut: Automaton, *, reverse: bool) -> np.ndarray:
    """The pairs ``[q, p]`` that may be related before any move is compared.

    Every pair for direct simulation.  For reverse simulation the initial
    state may only be simulated by itself, and in a state-based automaton,
    where a state's own marks sit on its outgoing edges, ``p`` must carry at
    least the marks of ``q``.
    """
    n = aut.num_states
    allowed = np.ones((n, n), dtype=bool)
    if reverse:
        allowed[aut.initial, :] = False
        allowed[aut.initial, aut.initial] = True
        if aut.state_based:
            own = [aut.state_marks(s) for s in range(n)]
            sets = {m: i for i, m in enumerate(dict.fromkeys(own))}
            within = np.array([[a <= b for b in sets] for a in sets], dtype=bool)
            index = np.array([sets[m] for m in own])
            allowed &= within[np.ix_(index, index)]
    return allowed


def direct_simulation(aut: Automaton) -> set[tuple[int, int]]:
    """The direct simulation preorder: the pairs ``(q, p)`` where ``p`` simulates ``q``."""
    return _relation(aut, reverse=False, budget=_UNBOUNDED, matrix_budget=_UNBOUNDED)


def reverse_simulation(aut: Automaton) -> set[tuple[int, int]]:
    """The reverse simulation preorder, on incoming edges, respecting the initial state.

    For a state-based automaton, where a state's own marks sit on its
    outgoing edges, ``p`` must also carry at least the marks of ``q``.
    """
    return _relation(aut, reverse=True, budget=_UNBOUNDED, matrix_budget=_UNBOUNDED)


_UNBOUNDED = 1 << 62


def _classes(rel: set[tuple[int, int]], n: int, initial: int) -> list[int]:
    """A representative for each of the ``n`` states: the first state simulation-equivalent to it."""
    earlier: list[list[int]] = [[] for _ in range(n)]  # the states p < q equivalent to q
    for q, p in rel:
        if p < q and (p, q) in rel:
            earlier[q].append(p)
    rep = list(range(n))
    for q in range(n):
        for p in sorted(earlier[q]):
            if rep[p] == p:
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


def _direct_step(aut: Automaton, care, budget: int, matrix_budget: int, trimmed: bool
                 ) -> Automaton | None:
    """One direct-simulation step: merge equivalent states, prune little brothers, trim (None over budget).

    ``trimmed`` says that ``aut`` is already trimmed (the result of a step), so that a step that
    changes nothing returns it as it is.
    """
    rel = _relation(aut, reverse=False, budget=budget, matrix_budget=matrix_budget)
    if rel is None:
        return None
    rep = _classes(rel, aut.num_states, aut.initial)
    merged: dict[tuple, list] = {}
    for e in aut.edges:
        if rep[e.src] == e.src:  # a merged state's edges are those of its representative
            merged.setdefault((e.src, rep[e.dst], e.marks), []).append(e.label)
    n = len(aut.aps)
    by_src: dict[int, list] = defaultdict(list)
    for (s, d, m), labels in merged.items():
        by_src[s].append([s, d, disjunction(labels, n), m])
    edges = []
    pruned = False
    for lst in by_src.values():
        before = [e[2] for e in lst]
        if n <= MAX_TABLE_APS and care is None:
            _little_brothers_tables(lst, rel, n)
        else:
            _little_brothers(lst, rel, care)
        pruned = pruned or any(e[2] != b for e, b in zip(lst, before))
        edges += [tuple(e) for e in lst if not e[2].is_false]
    if not pruned and _identity(rep):  # the same edges: rebuilding would give this automaton again
        return aut if trimmed else trim(aut)
    return _build(aut, edges)


def _identity(rep: list[int]) -> bool:
    """Whether every state represents its own class (no two states are merged)."""
    return all(r == q for q, r in enumerate(rep))


def _reverse_step(aut: Automaton, budget: int, matrix_budget: int, trimmed: bool) -> Automaton | None:
    """One reverse-simulation step: merge equivalent states, trim (None over budget; ``trimmed`` as
    for :func:`_direct_step`)."""
    rel = _relation(aut, reverse=True, budget=budget, matrix_budget=matrix_budget)
    if rel is None:
        return None
    rep = _classes(rel, aut.num_states, aut.initial)
    if _identity(rep):  # the same edges: rebuilding would give this automaton again
        return aut if trimmed else trim(aut)
    return _build(aut, [(rep[e.src], rep[e.dst], e.label, e.marks) for e in aut.edges])


def reduce_by_simulation(aut: Automaton, *, reverse: bool = True, max_rounds: int = 6,
                         budget: int = 250_000, matrix_budget: int = 2_000_000,
                         partition=None) -> Automaton:
    """Merge simulation-equivalent states and prune little-brother edges.

    Parameters
    ----------
    aut : Automaton
    reverse : bool
        Also merge reverse-simulation-equivalent states, alternating with
        direct simulation until the automaton stops shrinking.
    max_rounds : int
        Bound on the alternations, which also end at the first step over budget.
    budget : int
        For small automata, and for automata whose labels have more than
        :data:`~ltlkit.label.MAX_TABLE_APS` propositions: skip a step when
        ``num_edges ** 2`` exceeds this (that relation matches every edge
        against every edge); beyond ``MAX_TABLE_APS`` propositions, where
        letter sets are cubes and inclusion is a case split, when it exceeds
        ``budget // LABEL_COST``.
    matrix_budget : int
        Bound on the work of the vectorised relation (see
        :func:`_preorder_matrix`: nodes times moves summed over its rounds,
        and the states squared), which is used within it.
    partition : Partition, optional
        Keep labels canonical modulo this region partition.

    Returns
    -------
    Automaton
        Same language and kind of acceptance; ``origins`` keep the origin of
        each class representative.  An edge that loses no letter and merges
        with no other keeps its label, and a trimmed automaton that nothing
        reduces is returned as it is.
    """
    size = (aut.num_states, aut.num_edges)
    start = aut
    for _ in range(max_rounds):
        step = _direct_step(aut, partition, budget, matrix_budget, trimmed=aut is not start)
        if step is None:
            break
        aut = step
        if reverse:
            step = _reverse_step(aut, budget, matrix_budget, trimmed=True)
            if step is None:
                break
            aut = step
        new = (aut.num_states, aut.num_edges)
        if new == size:
            break
        size = new
    return aut
