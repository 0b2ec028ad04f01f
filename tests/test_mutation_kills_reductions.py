"""Contracts of the automaton reductions (simulation, SCC reductions, containment), checked natively.

tests/mutation.py's survivors: a simulation step that kept a little brother whose letters equal its
big brother's (the language is the same, the automaton has a redundant edge); a reverse simulation
that let a non-initial state simulate the initial one (for pairs (q, p) with q > p, and, through
`is not`, for an initial state numbered above 256); a class representative other than the initial
state (the initial state then lost its edges); a containment check that stopped translating one
temporal operator before its documented bound; an SCC reduction that kept a mark implied by another
(more sets, the same language), marks left inside a rejecting SCC, and a transient-state merge that failed on two edges with different
marks to one destination.
"""

import itertools

import networkx as nx
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from ltlkit import Automaton, Lasso, accepts, degeneralize, holds, nnf, parse
from ltlkit import containment
from ltlkit import formula as fm
from ltlkit.containment import contained, simplify_by_containment
from ltlkit.label import Label, truth_table
from ltlkit.sccreduce import merge_transient, reduce_marks_per_scc
from ltlkit.simplify import implies, simplify
from ltlkit.simulation import _preorder_matrix, direct_simulation, reduce_by_simulation, reverse_simulation
from ltlkit.strategies import automata, formulas
from test_fast_paths import labels, letters_of  # one random-label strategy (4 propositions)

AB = ("a", "b")


def _letters(aps):
    return [frozenset(a for a, bit in zip(aps, bits) if bit) for bits in itertools.product((0, 1), repeat=len(aps))]


def short_lassos(aps, *, prefix=2, cycle=2):
    """Every lasso word over ``aps`` with a prefix of at most ``prefix`` and a cycle of at most ``cycle`` letters."""
    letters = _letters(aps)
    for p in range(prefix + 1):
        for c in range(1, cycle + 1):
            for pre in itertools.product(letters, repeat=p):
                for cyc in itertools.product(letters, repeat=c):
                    yield Lasso(list(pre), list(cyc))


def _same_language(a, b) -> bool:
    return all(accepts(a, w) == accepts(b, w) for w in short_lassos(a.aps))


def _no_little_brothers(aut) -> bool:
    """No edge shares a letter with a big brother: an edge of the same state with at least its marks
    to a state that simulates its destination (the simulation module's rule)."""
    rel = direct_simulation(aut)
    n = len(aut.aps)
    return not any(e1.marks <= e2.marks and (e1.dst, e2.dst) in rel
                   and truth_table(e1.label, n) & truth_table(e2.label, n)
                   for s in range(aut.num_states) for e1, e2 in itertools.permutations(aut.out(s), 2))


@given(automata(aps=AB, max_states=5, max_edges=14))
def test_a_simulation_reduced_automaton_has_no_little_brothers_left(aut):
    for reverse in (True, False):
        red = reduce_by_simulation(aut, reverse=reverse, max_rounds=50)
        assert _same_language(red, aut)
        assert _no_little_brothers(red), red


def test_a_little_brother_with_its_big_brothers_letters_loses_them_all():
    # 0 -a-> 1 and 0 -a/{0}-> 2, where 2 (true, accepting) simulates 1 (a, accepting): the first edge
    # is redundant, and state 1 with it.
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1,
                    edges=[(0, 1, a, ()), (0, 2, a, (0,)), (1, 1, a, (0,)), (2, 2, Label.true(), (0,))])
    red = reduce_by_simulation(aut)
    assert _same_language(red, aut) and _no_little_brothers(red)
    assert (red.num_states, red.num_edges) == (2, 2)


def _reverse_simulation_respects_the_initial_state_and_own_marks(aut) -> bool:
    rel = reverse_simulation(aut)
    return (all((q, q) in rel for q in range(aut.num_states))
            and all(p == aut.initial for q, p in rel if q == aut.initial)
            and (not aut.state_based or all(aut.state_marks(q) <= aut.state_marks(p) for q, p in rel)))


@given(automata(aps=AB, max_states=5, max_edges=14))
def test_only_the_initial_state_reverse_simulates_it(aut):
    # any state of the strategy's automata may be initial
    assert _reverse_simulation_respects_the_initial_state_and_own_marks(aut)
    assert _reverse_simulation_respects_the_initial_state_and_own_marks(degeneralize(aut))


def test_only_the_initial_state_reverse_simulates_it_when_numbered_above_256():
    # The initial state has no incoming edge, so only the initial-state rule keeps the others from
    # simulating it; 299 is not a cached small int, so `is` and `==` differ on it.
    n, a = 300, Label.literal(0)
    edges = [(n - 1, 0, a, ())] + [(i, i + 1, a, ()) for i in range(n - 2)] + [(n - 2, n - 2, a, (0,))]
    aut = Automaton(aps=("a",), num_states=n, initial=n - 1, edges=edges, num_sets=1)
    assert {p for q, p in reverse_simulation(aut) if q == n - 1} == {n - 1}


def test_an_initial_state_equivalent_to_a_lower_numbered_state_represents_its_class():
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=1, num_sets=1, edges=[(0, 0, t, (0,)), (1, 1, t, (0,))])
    red = reduce_by_simulation(aut)
    assert _same_language(red, aut) and (red.num_states, red.num_edges) == (1, 1)


def test_containment_is_decided_by_translation_at_exactly_max_temporal_operators():
    # Propositions no other test uses, so no verdict is cached; an undecided pair is not cached.
    f, g = parse("X(r1 M r0)"), parse("X r0 U r1")
    both = simplify(fm.And(nnf(f), nnf(fm.Not(g))))
    n = len({h for h in fm.subformulas(both) if h.kind in fm.TEMPORAL})
    assert n >= 2 and not implies(nnf(f), nnf(g))  # only the translation decides it
    assert contained(f, g, max_temporal=n - 1) is False  # beyond the bound: "not contained" (sound)
    assert contained(f, g, max_temporal=n) is True



def test_simplify_by_containment_bounds_its_checks_as_contained_does_by_default():
    """simplify_by_containment's max_temporal is "the bound of contained for each check", with
    contained's default, 12.  ``X^10(m1 M m0) ⊆ X^9(X m0 U m1)``, but the check's formula has 13
    temporal subformulas: by default the disjunction stays, with a bound of 13 it is the right
    disjunct.  (Survivor, seed 6: the default raised to 13.)  Propositions no other test uses, and
    the default first: a verdict decided under a larger bound is cached."""
    f, g = parse("XXXXXXXXXX(m1 M m0)"), parse("XXXXXXXXX(X m0 U m1)")
    both = simplify(fm.And(nnf(f), nnf(fm.Not(g))))
    assert len({h for h in fm.subformulas(both) if h.kind in fm.TEMPORAL}) == 13
    h = fm.Or(f, g)
    assert simplify_by_containment(h) == simplify(h) == fm.Or(simplify(f), simplify(g))
    assert contained(f, g) is False  # undecided at the default bound
    assert simplify_by_containment(h, max_temporal=13) == simplify(g)
    assert contained(f, g, max_temporal=13) is True

def _scc_reference(aut):
    """The documented result of reduce_marks_per_scc, from networkx's SCCs: its width (per accepting
    SCC, the number of distinct minimal edge sets among its marks that some internal edge lacks: a mark
    carried wherever a stronger one is, or everywhere, is not needed), and per edge whether it is
    transient or internal to a rejecting SCC (then it carries no set either way)."""
    g = nx.DiGraph()
    g.add_nodes_from(range(aut.num_states))
    g.add_edges_from((e.src, e.dst) for e in aut.edges)
    comp = {s: i for i, scc in enumerate(nx.strongly_connected_components(g)) for s in scc}
    width, kind = 1, {}
    for c in set(comp.values()):
        inner = [i for i, e in enumerate(aut.edges) if comp[e.src] == comp[e.dst] == c]
        carried = {j: frozenset(i for i in inner if j in aut.edges[i].marks) for j in range(aut.num_sets)}
        if not all(carried.values()):  # a mark missing: rejecting
            kind.update({(aut.edges[i].src, aut.edges[i].dst, aut.edges[i].label): "rejecting" for i in inner})
            continue
        open_ = {m for m in carried.values() if m != frozenset(inner)}
        width = max(width, len({m for m in open_ if not any(o < m for o in open_)}))
    kind.update({(e.src, e.dst, e.label): "transient" for e in aut.edges if comp[e.src] != comp[e.dst]})
    return width, kind


@given(automata(aps=AB, max_states=5, max_sets=3, max_edges=12))
def test_each_scc_keeps_only_the_marks_it_needs(aut):
    red = reduce_marks_per_scc(aut)
    # same states; edges whose marks become equal merge (Automaton merges equal ends and marks)
    assert red.num_states == aut.num_states and red.num_edges <= aut.num_edges
    assert _same_language(red, aut)
    if not aut.num_sets:
        assert red.num_sets == 0
        return
    width, kind = _scc_reference(aut)
    assert red.num_sets == width
    for e in red.edges:
        if kind.get((e.src, e.dst, e.label)) in ("transient", "rejecting"):
            assert not e.marks, e


def test_a_mark_implied_by_another_is_dropped():
    # one state: every edge with mark 0 carries mark 1, so only mark 0 is needed
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2,
                    edges=[(0, 0, a, (0, 1)), (0, 0, ~a, (1,)), (0, 0, Label.true(), ())])
    red = reduce_marks_per_scc(aut)
    assert red.num_sets == 1 and _same_language(red, aut)


def test_a_transient_state_with_two_edges_to_one_state_merges():
    # state 0 reaches 1 on a (marked) and on !a (unmarked): its moves are {1: true}, as state 1's are
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1,
                    edges=[(0, 1, a, (0,)), (0, 1, ~a, ()), (1, 1, Label.true(), (0,))])
    red = merge_transient(aut)
    assert red.num_states == 1 and _same_language(red, aut)


def test_the_internal_edges_of_a_rejecting_scc_carry_no_mark():
    # state 0 needs both sets; state 1's loop never carries set 1, so that SCC is rejecting
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=2,
                    edges=[(0, 0, a, (0,)), (0, 0, ~a, (1,)), (0, 1, a, ()), (1, 1, Label.true(), (0,))])
    red = reduce_marks_per_scc(aut)
    assert red.num_sets == 2 and _same_language(red, aut)
    assert [e.marks for e in red.out(1)] == [frozenset()]
    assert [e.marks for e in red.out(0) if e.dst == 1] == [frozenset()]  # transient: no mark (scc_filter)


# -- survivors of the unseen seed-2 sample ----------------------------------------------------------

def _little_brother(num_aps, little=Label.literal(0), big=Label.literal(0)):
    """The automaton of test_a_little_brother_with_its_big_brothers_letters_loses_them_all over
    ``num_aps`` propositions: 4 edges, reduced to 2 states and 2 edges.  State 2 (true, accepting)
    simulates state 1 (``p0``, accepting), not conversely, so the edge 0 -> 1 (``little``, no mark)
    is a little brother of 0 -> 2 (``big``, marked) where they share a letter."""
    a = Label.literal(0)
    return Automaton(aps=tuple(f"p{i}" for i in range(num_aps)), num_states=3, initial=0, num_sets=1,
                     edges=[(0, 1, little, ()), (0, 2, big, (0,)), (1, 1, a, (0,)), (2, 2, Label.true(), (0,))])


def test_little_brothers_are_pruned_on_cubes_beyond_max_table_aps():
    """Beyond MAX_TABLE_APS propositions labels have no truth tables (truth_table refuses them), so
    the little brothers are pruned on cubes.  (Survivor, seed 2: the tables for n >= MAX_TABLE_APS.)"""
    from ltlkit.label import MAX_TABLE_APS
    for num_aps in (MAX_TABLE_APS, MAX_TABLE_APS + 1, 40):
        red = reduce_by_simulation(_little_brother(num_aps))
        assert (red.num_states, red.num_edges) == (2, 2), num_aps
        assert sorted((e.src, e.dst, e.marks) for e in red.edges) == [(0, 1, frozenset({0})), (1, 1, frozenset({0}))]


def test_the_pair_budget_is_divided_by_label_cost_only_beyond_max_table_aps():
    """reduce_by_simulation's ``budget``: a step is skipped when num_edges ** 2 exceeds it, or
    exceeds budget // LABEL_COST beyond MAX_TABLE_APS propositions (cubes).  With 4 edges (16):
    at MAX_TABLE_APS a budget of 16 reduces; beyond, 16 * LABEL_COST reduces and one less does
    not.  (Survivor, seed 2: `len(aps) is not MAX_TABLE_APS` for `<=`.)"""
    from ltlkit.label import MAX_TABLE_APS
    from ltlkit.simulation import LABEL_COST
    at = _little_brother(MAX_TABLE_APS)
    assert reduce_by_simulation(at, budget=16).num_states == 2
    assert reduce_by_simulation(at, budget=15) is at
    wide = _little_brother(MAX_TABLE_APS + 1)
    assert reduce_by_simulation(wide, budget=16 * LABEL_COST).num_states == 2
    assert reduce_by_simulation(wide, budget=16 * LABEL_COST - 1) is wide


def test_the_first_vectorised_round_may_take_a_quarter_of_the_budget():
    """_preorder_matrix cuts the letters into atoms, 64 to a word, and gives up before the first
    round when that round (nodes x moves x words) would exceed a quarter of the budget.  One state
    with 64 loops, one on each letter over 6 propositions: 64 atoms (one word), one node, 64 moves,
    so the first round costs 64 = 256 / 4.  (Survivor, seed 2: 63 atoms to a word in the bound.)"""
    moves = [[(Label([(i, 63 & ~i)]), frozenset(), 0) for i in range(64)]]
    allowed = np.ones((1, 1), dtype=bool)
    assert _preorder_matrix(1, moves, allowed, 6, 256).tolist() == [[True]]
    assert _preorder_matrix(1, moves, allowed, 6, 255) is None


def test_the_first_vectorised_round_counts_nodes_times_moves_times_words():
    """The quarter-budget bound on the first round of _preorder_matrix multiplies nodes by moves (and
    words).  One state with 64 loops, one on each letter over 6 propositions, half of them marked:
    two nodes, 64 moves, one word, so 4 x 2 x 64 = 512 is the least budget.
    (Survivor, seed 22: 4 / nodes * moves in the bound.)"""
    moves = [[(Label([(i, 63 & ~i)]), frozenset() if i < 32 else frozenset({0}), 0) for i in range(64)]]
    allowed = np.ones((1, 1), dtype=bool)
    assert _preorder_matrix(1, moves, allowed, 6, 512).tolist() == [[True]]
    assert _preorder_matrix(1, moves, allowed, 6, 511) is None


def _ring(n, aps=("a",)):
    """n states in a ring of accepting true edges: all simulation-equivalent, one state reduced."""
    t = Label.true()
    return Automaton(aps=aps, num_states=n, initial=0, num_sets=1,
                     edges=[(i, (i + 1) % n, t, (0,)) for i in range(n)])


def test_matrix_budget_governs_automata_above_64_edges_only():
    """_relation: above _SMALL = 64 edges the vectorised relation, within ``matrix_budget``; up to
    it the pairs algorithm, within ``budget``.  A ring of equivalent states merges into one state
    either way, unless the budget of its algorithm is 0.  (Survivor, seed 2: _SMALL = 65.)"""
    assert reduce_by_simulation(_ring(64), matrix_budget=0).num_states == 1
    assert reduce_by_simulation(_ring(64), budget=0).num_states == 64
    ring = _ring(65)
    assert reduce_by_simulation(ring, matrix_budget=0) is ring
    assert reduce_by_simulation(ring, budget=0).num_states == 1


def test_the_vectorised_relation_needs_eight_times_states_by_edges_within_matrix_budget():
    """_relation declines the vectorised relation when states squared or eight times states x edges
    exceed ``matrix_budget`` (its arrays).  A ring of 65: 8 x 65 x 65 = 33,800, above 65 ** 2 and
    above the rounds' work (65 nodes x 65 moves, one round).  (Survivor, seed 3: 8 * n ^ m.)"""
    ring = _ring(65)
    assert reduce_by_simulation(ring, matrix_budget=8 * 65 * 65).num_states == 1
    assert reduce_by_simulation(ring, matrix_budget=8 * 65 * 65 - 1) is ring


def test_the_default_matrix_budget_is_two_million():
    """reduce_by_simulation's documented default ``matrix_budget=2_000_000``: a ring of 500 needs
    8 x 500 x 500 = 2,000,000 exactly and merges; a ring of 501 is declined.  (Survivor, seed 3:
    a default of 1,999,999.)"""
    assert reduce_by_simulation(_ring(500)).num_states == 1
    ring = _ring(501)
    assert reduce_by_simulation(ring) is ring


@given(automata(aps=AB, max_states=5, max_edges=12))
def test_merge_transient_leaves_no_transient_state_with_another_states_moves(aut):
    """merge_transient repeats the merging until no group remains: in its result no transient
    state has the successors, on the same letters, of another state (tests/test_sccreduce.py checks
    the language).
    (Survivor, seed 3: the fixpoint test `target <= identity`, which stopped before merging when
    the first merged state went to a lower-numbered one.)"""
    from ltlkit.sccreduce import _same_moves, _successors, transient_states
    red = merge_transient(aut)
    transient = transient_states(red)
    moves = [_successors(red, s) for s in range(red.num_states)]
    assert not any(transient[q] and _same_moves(moves[q], moves[p])
                   for q in range(red.num_states) for p in range(red.num_states) if p != q)


def test_a_transient_initial_state_merges_into_a_lower_numbered_one():
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=1, num_sets=1, edges=[(1, 0, t, ()), (0, 0, t, (0,))])
    assert merge_transient(aut).num_states == 1


def test_the_vectorised_relation_sees_every_atom_of_the_second_word():
    """_preorder_matrix packs the atoms 64 to a word.  Over 7 propositions, 66 labels: the letters
    0..64 alone and the other 63 together, so 66 atoms, two words.  State 0 moves on each label to a
    sink of its own (all equivalent, accepting); state 1 likewise on every label but one, L: 1
    simulates 0 for no L.  Each L in turn, so each atom is the missing one once.  (Survivor, seed 4:
    the second word's atoms counted from 65 * w, which lost atom 64.)"""
    t = Label.true()
    aps = tuple(f"p{i}" for i in range(7))
    labels = [Label([(m, 127 & ~m)]) for m in range(65)] + [Label([(m, 127 & ~m) for m in range(65, 128)])]
    n = 2 + len(labels)
    sinks = [(s, s, t, (0,)) for s in range(2, n)]
    moves_of_0 = [(0, 2 + i, lab, ()) for i, lab in enumerate(labels)]
    for missing in range(len(labels)):
        moves_of_1 = [(1, 2 + i, lab, ()) for i, lab in enumerate(labels) if i != missing]
        aut = Automaton(aps=aps, num_states=n, initial=0, num_sets=1, edges=moves_of_0 + moves_of_1 + sinks)
        rel = direct_simulation(aut)
        assert (0, 1) not in rel and (1, 0) in rel and (2, n - 1) in rel, missing


# -- survivors of the unseen seed-5 and seed-6 samples ----------------------------------------------

def test_marks_on_transient_edges_are_removed_even_when_every_edge_changes():
    """reduce_marks_per_scc: transient edges carry no mark.  A chain 0 -> 1 -> 2 whose two edges
    carry the only set: no SCC is accepting, the width is 1 (= num_sets), and every edge loses its
    mark.  (Survivors, seed 5: the "every edge keeps its marks" shortcut tested with `!=` and `<`,
    which returned the input, marks and all, when every edge changed.)"""
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1, edges=[(0, 1, t, (0,)), (1, 2, t, (0,))])
    red = reduce_marks_per_scc(aut)
    assert red.num_sets == 1 and [e.marks for e in red.edges] == [frozenset(), frozenset()]
    assert _same_language(red, aut)


@given(automata(aps=AB, max_states=4, max_sets=2, max_edges=10))
def test_reduce_marks_per_scc_returns_its_input_when_every_edge_keeps_its_marks(aut):
    """The documented shortcut: ``aut`` itself when the reduction changes no mark and no width, and a
    new automaton otherwise.  Reducing twice reaches that point (the reduction is idempotent), so the
    second call returns its input.  (Survivor, seed 5: the shortcut tested with `>`, which never holds
    for every edge, so an unchanged automaton was rebuilt.)"""
    red = reduce_marks_per_scc(aut)
    def key(a):
        return a.num_sets, sorted((e.src, e.dst, e.label.cubes, sorted(e.marks)) for e in a.edges)
    assert (red is aut) == (key(red) == key(aut))
    again = reduce_marks_per_scc(red)
    assert again is red


def test_simulation_rounds_go_on_while_the_automaton_shrinks():
    """reduce_by_simulation alternates the direct and reverse steps until the automaton stops
    shrinking.  The tableau of ``!G(p0 | (X!p1 & Xp1))`` (4 states, 6 edges) takes two rounds: 3 states
    and 4 edges after the first, 2 and 3 after the second, where a third changes nothing.  (Survivor,
    seed 5: the loop stopped when the size did not grow, that is after one round.)"""
    from ltlkit.ltl2tgba import ltl_to_tgba
    raw = ltl_to_tgba(parse("!G(p0 | (X!p1 & Xp1))"))
    assert (raw.num_states, raw.num_edges) == (4, 6)
    one = reduce_by_simulation(raw, max_rounds=1)
    red = reduce_by_simulation(raw)
    assert (one.num_states, one.num_edges, red.num_states, red.num_edges) == (3, 4, 2, 3)
    assert _same_language(red, raw)
    again = reduce_by_simulation(red)
    assert (again.num_states, again.num_edges) == (2, 3)


def test_an_initial_state_taking_over_its_class_leaves_the_other_classes_alone():
    """The initial state 2 is simulation-equivalent to state 0 (the same moves), so it represents
    their class; state 1 (true, accepting) is a class of its own, numbered between them.  The
    language is a^ω | a* b Σ^ω.  (Survivor, seed 5: `r >= root`, which merged every class whose
    representative is at least 0's, state 1's included, into the initial state's.)"""
    a, b, t = Label.literal(0), Label.literal(1), Label.true()
    aut = Automaton(aps=AB, num_states=3, initial=2, num_sets=1, edges=[
        (0, 0, a, (0,)), (0, 1, b, ()), (1, 1, t, (0,)), (2, 2, a, (0,)), (2, 1, b, ())])
    red = reduce_by_simulation(aut)
    assert _same_language(red, aut)
    assert accepts(red, Lasso([{"b"}], [set()])) and not accepts(red, Lasso([{"a"}], [set()]))
    assert (red.num_states, red.num_edges) == (2, 3)


def test_an_automaton_that_nothing_reduces_is_returned_with_its_labels():
    """reduce_by_simulation returns a trimmed automaton that no simulation reduces as it is: an edge
    that loses no letter keeps its label's cubes (here ``a | !a & b``, whose canonical cover would be
    ``a | b``).  (Survivor, seed 6: the little-brother pruning on truth tables rewrote every label
    from its table, `t1 <= tables[j]` holding for an unchanged table too.)"""
    lab = Label([(1, 0), (2, 1)])
    for aut in (Automaton(aps=AB, num_states=1, initial=0, num_sets=1, edges=[(0, 0, lab, (0,))]),
                Automaton(aps=AB, num_states=2, initial=0, num_sets=1,
                          edges=[(0, 0, lab, (0,)), (0, 1, ~lab, ()), (1, 1, Label.literal(0), (0,))])):
        red = reduce_by_simulation(aut)
        assert red is aut
        assert sorted(red.edges[0].label.cubes) == [(1, 0), (2, 1)]


# -- survivors of the unseen seed-7 and seed-8 samples ----------------------------------------------

def test_an_initial_state_taking_over_its_class_leaves_lower_classes_alone():
    """The mirror of the test above: state 0 (true, accepting) is a class of its own, numbered below
    the class of states 1 and 2 (the same moves: a-loop accepting, b to 0), whose representative is 1
    until the initial state 2 takes it over.  The language is a^ω | a* b Σ^ω, two states, three
    edges.  (Survivor, seed 8: `r <= root`, which merged every class whose representative is at most
    1's, state 0's included, into the initial state's: Σ^ω.)"""
    a, b, t = Label.literal(0), Label.literal(1), Label.true()
    aut = Automaton(aps=AB, num_states=3, initial=2, num_sets=1, edges=[
        (0, 0, t, (0,)), (1, 1, a, (0,)), (1, 0, b, ()), (2, 2, a, (0,)), (2, 0, b, ())])
    red = reduce_by_simulation(aut)
    assert _same_language(red, aut)
    assert accepts(red, Lasso([{"b"}], [set()])) and not accepts(red, Lasso([{"a"}], [set()]))
    assert (red.num_states, red.num_edges) == (2, 3)


def test_atoms_are_packed_in_as_many_64_bit_words_as_they_need():
    """_atom_bits: ``bits[i, w]``, the atoms of table i in 64-bit words, ceil(atoms / 64) of them (the
    matrix relation's work, which its budget bounds, is counted per word).  Over 7 propositions, the
    letters 0 .. k-2 alone and the others together: k atoms, each table exactly one of them, all
    different.  (Survivor, seed 8: the word count divided by 63, an extra zero word at 63 and 64
    atoms.)"""
    from ltlkit.simulation import _atom_bits
    for k in (1, 2, 63, 64, 65, 127, 128):
        tables = [1 << m for m in range(k - 1)] + [((1 << 128) - 1) & ~((1 << (k - 1)) - 1)]
        bits = _atom_bits(tables, 7, 1 << 20)
        assert bits.shape == (k, -(-k // 64)), k
        atoms = [[w * 64 + j for w in range(bits.shape[1]) for j in range(64) if int(bits[i, w]) >> j & 1]
                 for i in range(k)]
        assert all(len(x) == 1 for x in atoms) and sorted(x[0] for x in atoms) == list(range(k)), k


def test_states_numbered_above_256_compare_by_value():
    # 299 is not a cached small int: the numbers CPython builds at run time (int("299"), range's)
    # are other objects than the ones an edge holds, so states must be compared with ==.
    from ltlkit.sccreduce import transient_states

    n, t = 300, Label.true()
    edges = [(i, i + 1, t, ()) for i in range(n - 1)] + [(int("299"), int("299"), t, (0,))]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=1, edges=edges)
    assert transient_states(aut) == [True] * (n - 1) + [False]
    # 297 and 298 have the same moves: merge_transient sends 298 to 297 and keeps the other edges
    a = Label.literal(0)
    edges = [(i, i - 1, t, ()) for i in range(1, 298)] + [(298, 296, t, ()), (299, 298, t, ()), (0, 0, a, (0,))]
    aut = Automaton(aps=("a",), num_states=n, initial=299, num_sets=1, edges=edges)
    red = merge_transient(aut)
    assert red.num_states == n - 1 and accepts(red, Lasso([], [{"a"}])) and not accepts(red, Lasso([], [set()]))


def _assert_signature_is_the_semantics(text, aps=AB):
    """_signature lays the sample words end to end, one bit per (word, position); each bit must be
    holds() there (a wrong bit refutes a containment that holds: contained() then answers False)."""
    from ltlkit.containment import _sample, _signature

    f = nnf(parse(text))
    sig, i = _signature(f, aps), 0
    for w in _sample(aps):
        for j in range(w.length):
            assert (sig >> i & 1) == holds(f, w, j), (text, w, j)
            i += 1


def test_the_sample_signatures_are_the_semantics_on_the_sample_words():
    """(Survivor, seed 11: ``last |= 1 + (i - 1)``, which left most last positions of a word reading X
    from the first position of the next word.  Under the mutation profile the memos start empty
    (conftest.MEMOS), so tests/mutation.py maps this test to ``_Sample.__init__``.)"""
    for text in ("a", "b", "X a", "F a", "G a", "a U b", "a R b", "G F b", "F G a"):
        _assert_signature_is_the_semantics(text)


# -- survivors of seeds 9 and 10 ---------------------------------------------------------------------

@given(formulas(aps=("a", "b"), max_leaves=6), formulas(aps=("a", "b"), max_leaves=6))
@example(parse("G a & b"), parse("!(b -> F !a)"))
def test_containment_does_not_depend_on_the_operands_being_written_in_nnf(f, g):
    """contained() reads ``f`` and ``g`` in negation normal form (nnf of an NNF formula is the same
    formula), so its verdict is the same for a formula and its NNF, also with ``max_temporal=0``,
    where only the syntactic test :func:`implies` decides a temporal pair: ``b & G a`` implies
    ``b & G a``, written ``!(b -> F !a)``.  (Survivor, seed 9: ``g`` kept as given when not in NNF,
    where implies() does not see through the negation.)"""
    assert contained(f, g, max_temporal=0) == contained(nnf(f), nnf(g), max_temporal=0)


def test_a_partitioned_automaton_that_nothing_reduces_is_returned_as_it_is():
    """reduce_by_simulation's Returns: a trimmed automaton that nothing reduces is returned as it is.
    With a region partition the little-brother pruning works on labels: the edge ``A`` to state 1 has
    a big brother, ``B`` to state 2 (which simulates 1: a true loop against an ``A`` loop, both
    accepting), and the cubes ``A`` and ``B`` intersect, so it is pruned to ``A & !B``, whose
    canonical form modulo the partition is ``A`` again: an equal label, another object.  Nothing
    changed.  (Survivor, seed 9: `e[2] is not b`, which took the new object for a pruned label and
    rebuilt the automaton.)"""
    from ltlkit.partition import Partition
    part = Partition(("A", "B"), [("A", "B")], exhaustive=False)
    a, b, t = (part.canonical(x) for x in (Label.literal(0), Label.literal(1), Label.true()))
    aut = Automaton(aps=("A", "B"), num_states=3, initial=0, num_sets=1,
                    edges=[(0, 1, a, ()), (0, 2, b, ()), (1, 1, a, (0,)), (2, 2, t, (0,))])
    assert part.canonical(Label.literal(0) & ~Label.literal(1)) == a
    assert reduce_by_simulation(aut, partition=part) is aut


def test_the_vectorised_simulation_work_counts_the_words_of_atoms(monkeypatch):
    """_preorder_matrix returns None when its work, ``nodes x moves x words`` summed over the rounds,
    exceeds the budget (its docstring).  The same automaton with every atom bit set padded by a
    zero word (atoms that no label has, so the rounds, and the relation, are the same) takes twice
    the work, so the least budget that gives the relation doubles.  The automaton: a chain of 8
    states on true ending in an accepting ``a`` loop, so that a state's pairs are lost one round
    after its successor's (several rounds).  (Survivor, seed 9: the work divided by the words.)"""
    from ltlkit import simulation
    t = Label.true()
    edges = [(i, i + 1, t, ()) for i in range(8)] + [(8, 8, Label.literal(0), (0,)), (0, 0, Label.literal(1), ())]
    aut = Automaton(aps=AB, num_states=9, initial=0, num_sets=1, edges=edges)
    moves, allowed = simulation._direct_moves(aut), simulation._allowed(aut, reverse=False)

    def least_budget():
        lo, hi = 1, 1 << 20
        while lo < hi:
            mid = (lo + hi) // 2
            if simulation._preorder_matrix(9, moves, allowed, 2, mid) is None:
                lo = mid + 1
            else:
                hi = mid
        return lo

    plain = least_budget()
    relation = simulation._preorder_matrix(9, moves, allowed, 2, plain)
    atom_bits = simulation._atom_bits
    monkeypatch.setattr(simulation, "_atom_bits", lambda *args: None if (bits := atom_bits(*args)) is None
                        else np.hstack([bits, np.zeros_like(bits)]))
    assert least_budget() == 2 * plain
    assert (simulation._preorder_matrix(9, moves, allowed, 2, 2 * plain) == relation).all()


def test_the_rounds_work_is_nodes_times_moves_times_words_summed_exactly():
    """_preorder_matrix's work is ``nodes x moves x words`` summed over the rounds, and it returns None
    only above the budget.  A chain 0 -> 1 -> ... -> 8 on true, state 8 dead: ``p`` simulates ``q`` iff
    ``p <= q``; (q, p) is lost in round 9 - p, so round r recomputes the nodes 1 .. 9 - r (8, 7, ..., 1
    nodes), each over 8 moves, one word: W = 8 x 36 = 288.  Budgets 287 and 288 both pass the first
    round's atom bound (a quarter: 4 x 8 x 8 = 256).  (Survivor, seed 24: nodes * moves << words.)"""
    t = Label.true()
    moves = [[(t, frozenset(), i + 1)] for i in range(8)] + [[]]
    allowed = np.ones((9, 9), dtype=bool)
    assert _preorder_matrix(9, moves, allowed, 1, 288).tolist() == np.tril(np.ones((9, 9), dtype=bool)).tolist()
    assert _preorder_matrix(9, moves, allowed, 1, 287) is None


# -- survivors of the seed-11 and seed-12 samples -----------------------------------------------

@given(labels(), labels())
@example(Label.cube(4, 2), Label.literal(1, False)).via("p2 & !p1 and !p1 meet: (4 | 0) & (2 * 2) != 0")
@example(Label.literal(0), Label.literal(0, False)).via("p0 and !p0 do not: (1 | 0) & (0 * 1) == 0")
@example(Label.literal(1, False), Label.literal(0)).via("!p1 and p0 meet: (0 - 1) & (2 | 0) != 0")
@example(Label.literal(1), Label.cube(1, 2)).via("p1 and p0 & !p1 do not: (2 - 1) & (0 | 2) == 0")
def test_two_labels_intersect_when_some_letter_satisfies_both(a, b):
    """_intersect(a, b) against the letters, enumerated: two cubes meet unless one's positive
    literals hit the other's negative ones, ``(p1 | p2) & (n1 | n2)``.  (Survivor, seed 11: ``n1 * n2``,
    which says p0 and !p0 meet and p2 & !p1 and !p1 do not.)  (Survivor, seed 19: ``p1 - p2``, which
    says !p1 and p0 do not meet and p1 and p0 & !p1 do; the 60 derandomized examples of the
    ``mutation`` profile missed it, the explicit examples do not.)"""
    from ltlkit.simulation import _intersect
    assert _intersect(a, b) == bool(letters_of(a) & letters_of(b))


def test_little_brothers_on_cubes_lose_the_letters_they_share_and_only_those():
    """Beyond MAX_TABLE_APS propositions (and with a partition) little brothers are pruned on cubes,
    where _intersect decides which big brothers to subtract.  Little ``p2 & !p1`` within big ``!p1``
    loses everything: 2 states, 2 edges.  Little ``p0 & p1 & !p2 | !p0 & p1`` disjoint from big
    ``p0 & p1 & p2`` loses nothing, and nothing else reduces, so the automaton is returned as it is
    (reduce_by_simulation's Returns: an edge that loses no letter keeps its label).  (Survivor, seed 11:
    ``n1 * n2`` in _intersect kept the first little brother and rewrote the second's cubes as
    ``!p0 & p1 | p1 & !p2``, the same letters.)"""
    from ltlkit.label import MAX_TABLE_APS
    inside = _little_brother(MAX_TABLE_APS + 1, Label.cube(4, 2), Label.literal(1, False))
    red = reduce_by_simulation(inside)
    assert (red.num_states, red.num_edges) == (2, 2)
    assert all(e.marks == frozenset({0}) for e in red.edges)
    disjoint = _little_brother(MAX_TABLE_APS + 1, Label([(3, 4), (2, 1)]), Label.cube(7, 0))
    assert reduce_by_simulation(disjoint) is disjoint


def test_the_vectorised_relation_takes_labels_up_to_max_table_aps_propositions():
    """_preorder_matrix works on truth tables, so it returns None (its docstring) for labels over more
    than MAX_TABLE_APS propositions, and computes the relation up to them: a ring of 65 true edges
    (above _SMALL, so the vectorised relation) over MAX_TABLE_APS propositions merges into one state.
    (Survivor, seed 12: ``num_aps is MAX_TABLE_APS`` for ``>``, which declined exactly MAX_TABLE_APS.)"""
    from ltlkit.label import MAX_TABLE_APS
    from ltlkit.simulation import _direct_moves, _preorder_matrix
    ring = _ring(65, tuple(f"p{i}" for i in range(MAX_TABLE_APS)))
    assert reduce_by_simulation(ring).num_states == 1
    wide = _ring(65, tuple(f"p{i}" for i in range(MAX_TABLE_APS + 1)))
    assert _preorder_matrix(65, _direct_moves(wide), np.ones((65, 65), dtype=bool), MAX_TABLE_APS + 1,
                            1 << 40) is None


def test_containment_is_decided_by_translation_up_to_12_temporal_operators_by_default():
    """contained's documented default bound is 12: ``X^9(n1 M n0) ⊆ X^8(X n0 U n1)``, whose check
    formula has exactly 12 temporal subformulas, is decided (True) by default and not with a bound of
    11 (beyond the bound: False, and not cached).  Propositions no other test uses, so that no cached
    verdict answers.  (Survivor, seed 12: the default lowered to 11.)"""
    f, g = parse("XXXXXXXXX(n1 M n0)"), parse("XXXXXXXX(X n0 U n1)")
    both = simplify(fm.And(nnf(f), nnf(fm.Not(g))))
    assert len({h for h in fm.subformulas(both) if h.kind in fm.TEMPORAL}) == 12
    assert not implies(nnf(f), nnf(g))  # only the translation decides it
    assert contained(f, g, max_temporal=11) is False
    assert contained(f, g) is True


def test_the_containment_options_are_keyword_only():
    """``contained(f, g, *, max_temporal, aps)`` and ``simplify_by_containment(f, *, max_temporal)``:
    options are keyword-only, as everywhere in ltlkit, so a bound passed by position is a TypeError
    (and the formula may be passed by keyword).  (Survivor, seed 12: ``simplify_by_containment(f, /,
    max_temporal=12)``, which took the bound by position and refused ``f=``.)"""
    f, g = parse("G a"), parse("a W b")
    with pytest.raises(TypeError):
        simplify_by_containment(f, 12)
    with pytest.raises(TypeError):
        contained(f, g, 12)
    assert simplify_by_containment(f=f, max_temporal=12) == simplify_by_containment(f)


# -- survivors of the seed-102 training sample ---------------------------------------------------

def test_signatures_of_operands_true_on_every_constant_word():
    """The first sample words are constant (∅, every letter, each proposition alone), each one
    position looping on itself, where a changed left operand of U (or of the U inside R, W, G)
    changes nothing; ``a -> X a`` holds on all of them and fails on the random lassos only where
    ``a`` is followed by ``!a``.  The signatures of R, W, G, U and -> over it must still be holds()
    on every position.  (Survivor, seed 102: ``every + ~c[0]`` for ``every & ~c[0]`` in R, which is
    ``(every & ~c[0]) - 1``: it moves the lowest bit of ``!(a -> X a)``, the second position of the
    lasso ``({b} {a})^ω``, to every bit below it, and ``(a -> X a) R b`` loses the first position of
    that lasso, where it holds.)"""
    for text in ("(a -> X a) R b", "b R (a -> X a)", "(a -> X a) W b", "b W (a -> X a)",
                 "(a -> X a) U b", "G (a -> X a)", "(a -> X a) -> b", "(a -> X a) M b"):
        _assert_signature_is_the_semantics(text)


@st.composite
def _graphs(draw, max_states=6):
    """An automaton whose edges (all labelled true, unmarked) form a random directed graph."""
    n = draw(st.integers(1, max_states))
    pairs = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=2 * n))
    return Automaton(aps=("a",), num_states=n, initial=0, num_sets=1,
                     edges=[(s, d, Label.true(), ()) for s, d in pairs])


@given(_graphs())
@example(Automaton(aps=("a",), num_states=2, initial=0, num_sets=1,
                   edges=[(0, 1, Label.true(), (0,)), (1, 0, Label.true(), ())]))
def test_transient_states_are_the_states_on_no_cycle(aut):
    """transient_states against networkx: a state is transient when no path leads from it back to
    itself (only the graph of the edges counts, so the labels are all true).  (Survivor, seed 102:
    ``size[c] >= 1`` for ``size[c] == 1``, which called every state without a self-loop transient,
    the two states of a 2-cycle too.)"""
    from ltlkit.sccreduce import transient_states
    g = nx.DiGraph()
    g.add_nodes_from(range(aut.num_states))
    g.add_edges_from((e.src, e.dst) for e in aut.edges)
    expected = [not (g.has_edge(s, s) or any(nx.has_path(g, d, s) for d in g.successors(s)))
                for s in range(aut.num_states)]
    assert transient_states(aut) == expected


# -- survivors of the seed-13 and seed-14 samples -----------------------------------------------

def test_an_accepting_scc_numbered_above_256_keeps_its_marks():
    """An accepting 2-cycle 0 <-> 1 (both sets on each edge) at the initial state, before a chain of 298
    states: strongly_connected numbers components as they close, so the cycle's is 298, not a cached
    small int, and ``comp[0]``, ``comp[1]`` are two int objects.  The cycle keeps a mark, so ``(∅)^ω``
    (accepted only by staying on it) is still accepted.  (Survivor, seeds 13 and 14:
    ``c is not comp[e.dst]``, which took the cycle's edges for transient ones: no mark, and the word was
    rejected.)"""
    from ltlkit.sccreduce import _components

    n, t = 300, Label.true()
    edges = [(0, 1, t, (0, 1)), (1, 0, t, (0, 1))] + [(i, i + 1, t, ()) for i in range(1, n - 1)]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=2, edges=edges)
    assert _components(aut).tolist()[0] > 256
    word = Lasso([], [set()])
    assert accepts(aut, word) and accepts(reduce_marks_per_scc(aut), word)


def test_a_conjunct_implied_by_an_earlier_one_leaves_the_later_conjuncts_in():
    """``!(X p0 U p1)`` implies ``!X(p1 M p0)`` (as ``X(p1 M p0) ⊆ X p0 U p1``, the module's example),
    so _junction skips the second conjunct, and the third, ``X[!] y``, which sorts after it, must be
    kept: the rewrite is equivalent to the formula (checked with ``holds`` on every short lasso, among
    them one where ``y`` is false at position 1).  (Survivor, seed 13: `break` for `continue` in
    _junction, which dropped every operand after a redundant one and returned ``X!p0 R !p1``.)"""
    f = parse("!(X p0 U p1) & !X(p1 M p0) & X[!] y")
    g = simplify_by_containment(f)
    assert all(holds(g, w) == holds(f, w) for w in short_lassos(("p0", "p1", "y"), prefix=1, cycle=1))


# -- survivors of the full run of ltlkit/sccreduce.py (every mutant) ------------------------------

def test_edges_leaving_an_scc_do_not_count_for_its_acceptance():
    """State 0's loop carries set 0 only, so its SCC is rejecting; its edge to state 1 carries set 1,
    but that edge is transient and says nothing about the SCC.  _scc_reference (networkx) gives width 1
    and calls the loop rejecting (no mark).  (Survivor: ``comp[e.src] >= comp[e.dst]`` when collecting
    the internal edges, which, components being numbered in reverse topological order, counted every
    edge leaving an SCC as internal: set 1 made the SCC look accepting, width 2, the loop kept set 0.)"""
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=2,
                    edges=[(0, 0, t, (0,)), (0, 1, t, (1,)), (1, 1, t, (0, 1))])
    red = reduce_marks_per_scc(aut)
    width, kind = _scc_reference(aut)
    assert kind[(0, 0, t)] == "rejecting" and red.num_sets == width == 1
    assert [e.marks for e in red.out(0) if e.dst == 0] == [frozenset()]
    assert _same_language(red, aut)


def test_a_mark_equal_to_two_others_leaves_one_of_the_three():
    """Sets 0, 1 and 2 are on the same edges of the only SCC (the a-loop; the !a-loop has none): each
    is implied by the others, so one suffices (_scc_reference: width 1).  (Survivor: ``changed = False``
    after a drop in _needed, which stopped after dropping one of the three: width 2.)"""
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=3,
                    edges=[(0, 0, a, (0, 1, 2)), (0, 0, ~a, ())])
    red = reduce_marks_per_scc(aut)
    assert red.num_sets == _scc_reference(aut)[0] == 1
    assert sorted((str(e.label), sorted(e.marks)) for e in red.edges) == sorted([(str(a), [0]), (str(~a), [])])
    assert _same_language(red, aut)


def test_an_scc_needing_fewer_marks_gets_the_other_sets_on_every_internal_edge():
    """The documented form: inside an accepting SCC the needed marks are renumbered from 0 "and the
    other sets are on every internal edge".  State 0's SCC needs both sets (width 2 = num_sets); in
    state 1's, every edge with set 0 has set 1, so only set 0 is needed and set 1 goes on every internal
    edge, the unmarked !a & !b loop too: the marks grow there and shrink nowhere.  (Survivor: the
    "every edge keeps its marks" shortcut tested with ``m >= e.marks``, which returned ``aut`` itself.)"""
    a, b, t = Label.literal(0), Label.literal(1), Label.true()
    aut = Automaton(aps=AB, num_states=2, initial=0, num_sets=2, edges=[
        (0, 0, a, (0,)), (0, 0, ~a, (1,)), (0, 1, t, ()),
        (1, 1, a, (0, 1)), (1, 1, ~a & b, (1,)), (1, 1, ~a & ~b, ())])
    red = reduce_marks_per_scc(aut)
    assert red is not aut and red.num_sets == 2
    assert all(1 in e.marks for e in red.out(1))
    assert _same_language(red, aut)


def test_the_input_comes_back_with_more_than_256_sets_when_no_mark_changes():
    """The documented shortcut (``aut`` itself when no mark and not ``num_sets`` changes) with 257
    sets, above CPython's cached small ints: one state, 11 loops, set j on the loops of the j-th
    5-subset of them.  No two of these subsets contain each other and none is all 11, so every set is
    needed, renumbered to itself.  (Survivor: ``width is k``: ``len`` builds a new 257, another object
    than ``aut.num_sets``, so a copy came back.)"""
    subsets = list(itertools.combinations(range(11), 5))[:257]
    loops = [(0, 0, Label.true(), [j for j, s in enumerate(subsets) if i in s]) for i in range(11)]
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=257, edges=loops)
    assert reduce_marks_per_scc(aut) is aut


def test_a_merged_transient_state_takes_none_of_its_own_edges_along():
    """State 1 (initial, transient) moves as state 0 does (everything to 0), so it merges into 0, and
    only 0's own edges remain: its unmarked loop, so the language is empty, as the input's (its only
    cycle is that loop).  (Survivor: ``target[e.src] <= e.src`` when keeping edges, which also kept the
    merged state's edges, redirected: a marked loop on 0, accepting every word.)"""
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=1, num_sets=1, edges=[(0, 0, t, ()), (1, 0, t, (0,))])
    red = merge_transient(aut)
    assert red.num_states == 1 and not any(e.marks for e in red.edges)
    assert _same_language(red, aut) and not any(accepts(red, w) for w in short_lassos(("a",)))


def test_moves_to_other_destinations_are_not_the_same_moves():
    """_same_moves (the oracle of test_merge_transient_leaves_no_transient_state_with_another_states_moves)
    compares destination sets first: moves to {0, 1} and to {0} differ, either way round.  (Survivor:
    ``a.keys() >= b.keys()``, which looked up the missing destination and raised KeyError; within
    merge_transient it cannot differ, as only states of one bucket, keyed by the destination set, are
    compared.)"""
    from ltlkit.sccreduce import _same_moves
    t = Label.true()
    assert not _same_moves({0: t, 1: t}, {0: t}) and not _same_moves({0: t}, {0: t, 1: t})
    assert _same_moves({0: t, 1: t}, {1: t, 0: t})


# -- survivors of the seed-15 and seed-16 samples ---------------------------------------------------

def test_the_sample_words_refute_pairs_that_only_a_varying_word_refutes(monkeypatch):
    """_sample's words are the constant ones "and seeded random lassos" (its docstring), and the
    filter refutes a pair that a sample word satisfies f and not g before any translation (the
    comment in contained()).  ``F a ⊆ G a``, ``a ⊆ X a`` and ``X a ⊆ a`` fail, but only on a word whose
    letters vary (each constant word satisfies both sides or neither): the random lassos refute them,
    so contained() answers False with the translator replaced by one that fails.  Fresh memos, so the
    sample is built here.  (Survivor, seed 15: ``for _ in []``, no random lasso: every pair above went
    to the translator.)"""

    def no_translation(*args, **kwargs):
        raise AssertionError("translated a pair that the sample words refute")

    for memo in ("_verdicts", "_words", "_signatures", "_samples"):
        monkeypatch.setattr(containment, memo, {})
    monkeypatch.setattr(containment, "ltl_to_tgba", no_translation)
    for f, g in [("F a", "G a"), ("a", "X a"), ("X a", "a")]:
        assert not contained(parse(f), parse(g)), (f, g)


def test_a_simulation_step_is_skipped_when_the_states_squared_exceed_the_matrix_budget():
    """600 states, 65 edges (a star 0 -> 1..32 with self-loops): above _SMALL edges the vectorised
    relation is used, and its documented bound counts the states squared (360 000) as well as eight
    times states x edges (312 000).  With ``matrix_budget`` one below n * n no step runs, so the
    automaton (567 unreachable states, which any step would trim) comes back as it is.  (Survivor,
    seed 16: ``n // n`` for ``n * n``, which ran the step.)"""
    n, t = 600, Label.true()
    edges = [(0, 0, t, (0,))] + [(0, i, t, (0,)) for i in range(1, 33)] + [(i, i, t, (0,)) for i in range(1, 33)]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=1, edges=edges)
    assert aut.num_edges > 64 and 8 * n * aut.num_edges < n * n - 1
    assert reduce_by_simulation(aut, reverse=False, matrix_budget=n * n - 1) is aut


def test_an_initial_state_numbered_above_256_merges_with_its_lower_numbered_equivalent():
    """States 300 and 301 (initial) go to 300 on ``a`` and to 301 on ``!a``, all marks on each edge:
    they simulate each other, so the first direct step merges them and gives the one-state universal
    automaton (the padding states 0..299, a self-loop each with its own mark, are unreachable; one
    round, as trimming renumbers the states 0 and 1, where `is` and `==` agree).  (Survivor,
    seed 16: ``r is root`` in _classes: the representative 300 taken from the relation is not the int
    object in ``rep[300]``, so state 300 kept its own class and nothing was merged.)"""
    a, n, k = Label.literal(0), 302, 300
    full = tuple(range(k))
    edges = [(301, 300, a, full), (301, 301, ~a, full), (300, 300, a, full), (300, 301, ~a, full)]
    aut = Automaton(aps=("a",), num_states=n, initial=301, num_sets=k,
                    edges=edges + [(i, i, a, (i,)) for i in range(k)])
    assert {(300, 301), (301, 300)} <= direct_simulation(aut)
    red = reduce_by_simulation(aut, reverse=False, max_rounds=1)
    assert (red.num_states, red.num_edges) == (1, 1) and red.out(0)[0].label.is_true


def _brute_reverse_simulation(aut) -> set[tuple[int, int]]:
    """The greatest reverse simulation by its definition, letter by letter: (q, p) survives while every
    in-edge of q on a letter is matched by an in-edge of p on it with at least its marks from a state
    that reverse-simulates q's source; the initial state only by itself, and on state-based automata
    p carries at least q's own marks."""
    n, num = aut.num_states, len(aut.aps)
    into = [[(truth_table(e.label, num), e.marks, e.src) for e in aut.edges if e.dst == s] for s in range(n)]
    rel = {(q, p) for q in range(n) for p in range(n)
           if q == p or (q != aut.initial
                         and (not aut.state_based or aut.state_marks(q) <= aut.state_marks(p)))}
    changed = True
    while changed:
        changed = False
        for q, p in sorted(rel):
            if not all(any(y >> x & 1 and m <= m2 and (s, s2) in rel for y, m2, s2 in into[p])
                       for t, m, s in into[q] for x in range(1 << num) if t >> x & 1):
                rel.discard((q, p))
                changed = True
    return rel


def test_reverse_simulation_lets_a_state_with_more_own_marks_simulate():
    """0 -a-> 1 and 0 -a-> 2, state 1 (no mark) and 2 (mark 0) each with a true self-loop: 2 reverse-
    simulates 1 (the same in-edges, and its own marks include 1's), not the converse, as the brute force
    says.  (Survivor, seed 16: ``a == b`` for ``a <= b`` in _allowed, which kept only pairs with equal
    own marks; random automata rarely have such a pair, so the case is explicit.)"""
    a, t = Label.literal(0), Label.true()
    sba = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 1, a, ()), (0, 2, a, ()), (1, 1, t, ()), (2, 2, t, (0,))])
    rel = reverse_simulation(sba)
    assert rel == _brute_reverse_simulation(sba) and (1, 2) in rel and (2, 1) not in rel


# -- survivors of the seed-201 and seed-202 training samples ----------------------------------------

_LIVENESS = [("G(a -> F b)", "G F b | F G !a"), ("G(b -> F a)", "G F a | F G !b")]  # translation decides them


def _count_calls(monkeypatch, module, name) -> list:
    """Replace ``module.name`` by a wrapper that appends its first argument to the returned list."""
    calls: list = []
    original = getattr(module, name)

    def counted(*args, **kwargs):
        calls.append(args[0])
        return original(*args, **kwargs)
    monkeypatch.setattr(module, name, counted)
    return calls


def test_contained_answers_a_repeated_question_from_its_memo(monkeypatch):
    """contained() keeps its decided verdicts (the memo ``_verdicts``): two liveness pairs that only the
    translation decides are translated once each, and asked again (in any order) not at all.  The memo
    is emptied once it holds more than 100 000 verdicts: over the bound, a new verdict leaves it with that
    one.  (Survivor, seed 201: ``len(_verdicts) < 100_000``, which emptied the memo on every translation,
    so a repeated pair was translated again.)"""
    monkeypatch.setattr(containment, "_verdicts", {})
    calls = _count_calls(monkeypatch, containment, "ltl_to_tgba")
    pairs = [(parse(f), parse(g)) for f, g in _LIVENESS]
    for f, g in pairs + pairs[::-1]:
        assert contained(f, g)
    assert len(calls) == 2 and len(containment._verdicts) == 2
    full = {("filler", i): True for i in range(100_001)}
    monkeypatch.setattr(containment, "_verdicts", full)
    assert contained(*pairs[0]) and len(calls) == 3
    assert list(full.values()) == [True]


def test_simplify_by_containment_answers_a_repeated_formula_from_its_memo(monkeypatch):
    """simplify_by_containment() keeps its rewrites (the memo ``_rewrites``, by formula and bound): two
    formulas are rewritten once each, and asked again (in any order) not at all; the memo is emptied once
    it holds more than 10 000 rewrites.  (Survivor, seed 201: ``len(_rewrites) < 10_000``, which emptied
    the memo on every rewrite, so a repeated formula was rewritten again.)"""
    monkeypatch.setattr(containment, "_rewrites", {})
    calls = _count_calls(monkeypatch, containment, "_rewritten")
    fs = [parse("(X p0 U p1) | G F q | X(p1 M p0)"), parse("a U (a & b) | G a")]
    first = [simplify_by_containment(f) for f in fs]
    assert [simplify_by_containment(f) for f in fs[::-1]] == first[::-1]
    assert calls == fs and len(containment._rewrites) == 2
    full = {("filler", i): fm.TRUE for i in range(10_001)}
    monkeypatch.setattr(containment, "_rewrites", full)
    assert simplify_by_containment(fs[0]) is first[0] and len(calls) == 3
    assert list(full) == [(fs[0], 12)]


@st.composite
def _preorders(draw, max_states=7):
    """``(rel, n, initial)``: a random preorder on ``n`` states (the reflexive transitive closure of
    random pairs), as _relation returns it."""
    n = draw(st.integers(1, max_states))
    pairs = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=3 * n))
    g = nx.DiGraph(pairs)
    g.add_nodes_from(range(n))
    rel = {(q, p) for q in range(n) for p in nx.descendants(g, q) | {q}}
    return rel, n, draw(st.integers(0, n - 1))


@given(_preorders())
@example(({(q, p) for q in range(4) for p in range(4) if (q == 0) == (p == 0)}, 4, 0))
def test_each_class_is_represented_by_its_first_state_or_the_initial_one(case):
    """_classes: each state's representative is the first (lowest-numbered) state simulation-equivalent
    to it, except that the initial state represents its own class.  With 1, 2, 3 equivalent and 0 the
    initial state alone, all three go to 1.  (Survivor, seed 202: ``p is not q`` for ``p < q``, which
    also took later equivalent states: 1 went to 2 and 2 to 3, a chain of representatives.)"""
    from ltlkit.simulation import _classes
    rel, n, initial = case
    rep = _classes(rel, n, initial)
    for q in range(n):
        cls = {p for p in range(n) if (q, p) in rel and (p, q) in rel}
        assert rep[q] == (initial if initial in cls else min(cls))


def test_beyond_max_table_aps_propositions_the_pairs_algorithm_runs_above_64_edges():
    """_relation: labels over more than MAX_TABLE_APS propositions have no truth tables, so the pairs
    algorithm on cubes computes the relation, above _SMALL edges too, within ``budget // LABEL_COST``:
    a ring of 65 true edges over MAX_TABLE_APS + 1 propositions merges into one state when the budget
    allows 65 ** 2 cube pairs, and direct_simulation relates every pair.  (Survivor, seed 202:
    ``len(aut.aps) is not MAX_TABLE_APS``, which sent such automata to _preorder_matrix, which declines
    them: no step ran and direct_simulation returned None.)"""
    from ltlkit.label import MAX_TABLE_APS
    from ltlkit.simulation import LABEL_COST
    ring = _ring(65, tuple(f"p{i}" for i in range(MAX_TABLE_APS + 1)))
    assert direct_simulation(ring) == {(q, p) for q in range(65) for p in range(65)}
    assert reduce_by_simulation(ring, budget=65 ** 2 * LABEL_COST).num_states == 1
    assert reduce_by_simulation(ring, budget=65 ** 2 * LABEL_COST - 1).num_states == 65


def test_the_signature_memo_keeps_each_alphabets_table_up_to_its_bound(monkeypatch):
    """_signature memoises per alphabet (``_signatures``: alphabet -> formula -> bits): a formula asked
    again is answered from its table without the sample, and a second alphabet's table is added beside
    the first; the memo is emptied only once it holds more than 1 000 alphabets.  (Survivor, seed 26:
    ``len(_signatures) < 1_000``, which emptied the memo on every new alphabet.)"""
    monkeypatch.setattr(containment, "_signatures", {})
    monkeypatch.setattr(containment, "_samples", {})
    f = parse("a U b")
    ab, abc = ("a", "b"), ("a", "b", "c")
    first = containment._signature(f, ab)
    containment._signature(f, abc)
    assert set(containment._signatures) == {ab, abc} and f in containment._signatures[ab]
    containment._samples.clear()  # answered from the memo: the sample is not built again
    assert containment._signature(f, ab) == first and not containment._samples
    full = {("filler", i): {} for i in range(1_001)}
    monkeypatch.setattr(containment, "_signatures", full)
    assert containment._signature(f, ab) == first and list(full) == [ab]


# -- survivors of the full run of ltlkit/containment.py (3568c9e) ------------------------------------------

def test_simplify_by_containment_simplifies_under_every_operator():
    # an operand made redundant by containment below X, G, F, ! and friends is dropped there too.
    # (Survivor: `rebuild(...) if not c else f`, which kept every such node as written; the dead `else f`
    # is gone since.)
    # X(p1 M p0) implies X p0 U p1 (its docstring example) though no syntactic rule of simplify sees it.
    inner, kept = "(X p0 U p1) | X(p1 M p0)", "X p0 U p1"
    for op in ("X", "G", "X[!]"):
        assert simplify_by_containment(parse(f"{op}({inner})")) == parse(f"{op}({kept})"), op
    assert simplify_by_containment(parse(f"F({inner})")) == parse("F p1")  # F(a U b) = F b after it
    assert simplify_by_containment(parse(f"({inner}) U q")) == parse(f"({kept}) U q")


def test_a_junction_tries_both_orders_of_each_pair_for_a_complement():
    # contained is incomplete past its bound (the syntactic test alone), so `o ⊆ !k` may be shown where
    # `k ⊆ !o` is not: the junction asks in both orders.  (Survivors: i > j and i < j for i != j, which
    # asked once.)
    from ltlkit.containment import _junction

    p, q = parse("p"), parse("q")

    for known in ((q, p), (p, q)):  # a check that knows only known[0] ⊆ !known[1] (for |, !known[0] ⊆ known[1])
        def check(a, b, *, not_a=False, not_b=False):
            return (a, b) == known and (not_a or not_b)

        assert _junction(fm.AND, [p, q], check) == fm.FALSE, known
        assert _junction(fm.OR, [p, q], check) == fm.TRUE, known
    assert _junction(fm.AND, [p, q], lambda a, b, **kw: False) == parse("p & q")


def test_a_containment_that_simplification_alone_decides_is_true():
    # simplify(f & !g) is false for these, though the syntactic implies() does not see f ⊆ g; contained
    # needs no translation then.  (Survivor: verdict = False when `both is fm.FALSE`.)
    from ltlkit.simplify import implies, simplify

    for f, g in [("!b U X a", "F a"), ("F(b U !a)", "F !a"), ("X a W !b", "G(!b W b)")]:
        f, g = parse(f), parse(g)
        assert not implies(f, g) and simplify(fm.And(f, nnf(fm.Not(g)))) is fm.FALSE
        assert contained(f, g) is True


def test_the_sample_words_set_exactly_one_bit_per_position():
    # the complement of a signature is taken within `all`, the bits of the sample's positions; a
    # complement with bits beyond them refutes every check with a negated operand, and these two
    # formulas, whose disjuncts cover every word, stay as written.  (Survivors: all = (1 // i) - 1 and
    # (0 << i) - 1, both -1: every bit set.)
    sample = containment._Sample(("a", "b"))
    assert sample.all == (1 << sum(w.length for w in sample.words)) - 1
    assert simplify_by_containment(parse("(F b W (a R b)) | X F !b")) == fm.TRUE
    assert simplify_by_containment(parse("((!b M b) | X !b) W F b")) == fm.TRUE


def test_contained_puts_its_operands_in_negation_normal_form_before_the_syntactic_test():
    # implies() reads negation normal form: !F !p is G p to it only once rewritten.  With max_temporal=0
    # nothing is translated, so the syntactic test alone decides.  (Survivor: `f if not in_nnf(f) else
    # nnf(f)`, which passed a formula not in nnf as it was.)
    from ltlkit.simplify import implies

    # (simplify(f & !g) does not decide these either.)
    for f, g in [("b & !F a", "!a R b"), ("b | !F a", "((a U b) R !a) | (F a U b)")]:
        f, g = parse(f), parse(g)
        assert not implies(f, g) and implies(nnf(f), g)
        assert contained(f, g, max_temporal=0) is True


def test_the_signature_of_a_negated_operand_is_the_complement_within_the_sample():
    # `a R b` is `G b` when b ⊆ !a (here b is !a itself), and `G b M !b` is false (!b ⊆ !G b).
    # (Survivor: every & -sb for every & ~sb, a wrong complement that refuted these checks.)
    assert simplify_by_containment(parse("a | (a R !a)")) == parse("a | G !a")
    assert simplify_by_containment(parse("G b M !b")) == fm.FALSE


# ---- full run of simulation, lines 1..223 ----


def test_the_default_budget_allows_50_edges_of_cubes_beyond_max_table_aps():
    """reduce_by_simulation's default ``budget`` (250,000) beyond MAX_TABLE_APS propositions is
    ``budget // LABEL_COST`` = 2,500 edge pairs, LABEL_COST being 100: a ring of 50 equivalent states
    (2,500 pairs) over MAX_TABLE_APS + 1 propositions merges into one state, a ring of 51 (2,601) is
    left alone; with an explicit budget, the ring of 51 needs 2,601 * 100.  (Survivors, full run:
    LABEL_COST = 101 and 99.)"""
    import inspect

    from ltlkit.label import MAX_TABLE_APS
    from ltlkit.simulation import LABEL_COST
    assert inspect.signature(reduce_by_simulation).parameters["budget"].default == 250_000
    assert LABEL_COST == 100
    aps = tuple(f"p{i}" for i in range(MAX_TABLE_APS + 1))
    assert reduce_by_simulation(_ring(50, aps)).num_states == 1
    assert reduce_by_simulation(_ring(51, aps)).num_states == 51
    assert reduce_by_simulation(_ring(51, aps), budget=2601 * 100).num_states == 1
    assert reduce_by_simulation(_ring(51, aps), budget=2601 * 100 - 1).num_states == 51


def test_a_zero_matrix_budget_declines_every_input_with_a_move():
    """_preorder_matrix's work, nodes x moves x words summed over its rounds, counts at least one word
    per round, so a budget of 0 returns None for any input with a move: labels without a letter (no
    atom at all) included.  (Survivor, full run: `max(0, ...)` for `max(1, ...)` in _atom_bits' word
    count, which made such rounds free.)"""
    allowed = np.ones((2, 2), dtype=bool)
    for guards in ([Label.false()], [Label.false(), Label.false()], [Label.true(), Label.false()]):
        moves = [[(lab, frozenset(), 1) for lab in guards], []]
        assert _preorder_matrix(2, moves, allowed, 2, 0) is None
        assert _preorder_matrix(2, moves, allowed, 2, 1 << 20) is not None


def test_the_first_vectorised_round_is_bounded_by_whole_quarters_of_the_budget():
    """_preorder_matrix allows its first round ``budget // (4 x nodes x moves)`` whole words of atoms, so
    a budget below 4 x nodes x moves declines even one atom: one state with one true loop (one node,
    one move, one atom) needs a budget of 4.  (Survivor, full run: `/` for `//` in that bound, which
    allowed a fraction of a word, 48 atoms at a budget of 3.)"""
    moves = [[(Label.true(), frozenset(), 0)]]
    allowed = np.ones((1, 1), dtype=bool)
    assert _preorder_matrix(1, moves, allowed, 1, 4).tolist() == [[True]]
    assert _preorder_matrix(1, moves, allowed, 1, 3) is None


def test_both_preorders_relate_every_state_to_itself_whatever_allowed_says():
    """_preorder and _preorder_matrix compute a preorder: every state simulates itself, even where
    ``allowed`` is False on the diagonal (_preorder_matrix fills it), states numbered above 256 included.
    300 states with one true loop each and nothing else allowed: the relation is the diagonal.
    (Survivor, full run: `q is p` for `q == p` in _preorder's initial relation, False for equal ints
    above 256 taken from two range iterators.)"""
    from ltlkit.simulation import _preorder
    n = 300
    moves = [[(Label.true(), frozenset(), q)] for q in range(n)]
    diagonal = {(q, q) for q in range(n)}
    assert _preorder(n, moves, lambda q, p: False, 1) == diagonal
    matrix = _preorder_matrix(n, moves, np.zeros((n, n), dtype=bool), 1, 1 << 30)
    assert {(int(q), int(p)) for q, p in np.argwhere(matrix)} == diagonal


def test_the_first_vectorised_round_allows_64_atoms_per_word_of_its_quarter_budget():
    """The quarter-budget bound of _preorder_matrix's first round is on words of 64 atoms: one state
    with 65 loops, each on one letter of 7 propositions (65 atoms, two words, one node), needs
    4 x 65 moves x 2 words = 520; at 519 the quarter allows one word, 64 atoms, and it declines.
    (Survivor, full run: 65 atoms to a word in that bound.)"""
    moves = [[(Label([(i, 127 & ~i)]), frozenset(), 0) for i in range(65)]]
    allowed = np.ones((1, 1), dtype=bool)
    assert _preorder_matrix(1, moves, allowed, 7, 520).tolist() == [[True]]
    assert _preorder_matrix(1, moves, allowed, 7, 519) is None
# ---- full run of simulation, lines 224..469 ----

def test_reverse_simulation_relates_two_states_with_the_same_own_marks():
    """In a state-based automaton a state p reverse-simulates q only if p carries at least q's marks:
    equal marks qualify.  States 1 and 2 (both accepting, a true loop each, entered from 0 on a) are
    reverse-simulation-equivalent, and reduce_by_simulation merges them.  (Survivor, full run:
    `a < b` for `a <= b` between the states' own mark sets.)"""
    a, t = Label.literal(0), Label.true()
    aut = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 1, a, ()), (0, 2, a, ()), (1, 1, t, (0,)), (2, 2, t, (0,))])
    assert {(1, 2), (2, 1)} <= reverse_simulation(aut)
    assert reverse_simulation(aut) == {(0, 0), (1, 1), (2, 2), (1, 2), (2, 1)}


def test_a_little_brother_loses_the_letters_of_every_big_brother_in_one_step():
    """_little_brothers_tables removes from an edge the letters of each of its big brothers, not only
    the first one's: the unmarked true loop is covered by the a loop (mark 0) and the !a loop (mark 1)
    together and disappears, so one step leaves two edges.  (Survivor, full run: `if t1: break` and
    `if not not t1: break` for `if not t1: break`, which stopped after the first big brother.)"""
    a, t = Label.literal(0), Label.true()
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2,
                    edges=[(0, 0, t, ()), (0, 0, a, (0,)), (0, 0, ~a, (1,))])
    for max_rounds in (1, 6):
        red = reduce_by_simulation(aut, reverse=False, max_rounds=max_rounds)
        assert sorted((e.label == a, e.marks) for e in red.edges) == [(False, frozenset({1})),
                                                                     (True, frozenset({0}))]


def test_an_untrimmed_automaton_that_simulation_does_not_reduce_comes_back_trimmed():
    """reduce_by_simulation returns as it is only a *trimmed* automaton that nothing reduces; an
    untrimmed input is trimmed even when no state merges and no edge loses letters (state 1, with a !a
    loop, is unreachable and neither simulates nor is simulated by state 0).  (Survivor, full run:
    `trimmed=aut is start`, which took the input for trimmed in the first round.)"""
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1,
                    edges=[(0, 0, a, (0,)), (1, 1, ~a, (0,))])
    for reverse in (False, True):
        red = reduce_by_simulation(aut, reverse=reverse)
        assert (red.num_states, red.num_edges) == (1, 1)
        assert reduce_by_simulation(red, reverse=reverse) is red


def test_the_default_budget_is_a_quarter_million():
    """reduce_by_simulation's documented default ``budget=250_000``: beyond MAX_TABLE_APS propositions
    a step needs num_edges ** 2 within 250_000 // LABEL_COST = 2_500, so a ring of 50 equivalent
    states (2,500) merges and a ring of 51 is declined.  250_001 has the same quotient, so the
    signature is checked too.  (Survivor, full run: a default of 249,999 or 250,001.)"""
    import inspect

    from ltlkit.label import MAX_TABLE_APS
    aps = tuple(f"p{i}" for i in range(MAX_TABLE_APS + 1))
    assert inspect.signature(reduce_by_simulation).parameters["budget"].default == 250_000
    assert reduce_by_simulation(_ring(50, aps), reverse=False).num_states == 1
    ring = _ring(51, aps)
    assert reduce_by_simulation(ring, reverse=False) is ring


def test_up_to_max_table_aps_a_pruned_label_is_rebuilt_from_its_truth_table():
    """Up to MAX_TABLE_APS propositions little brothers are pruned on truth tables, and a pruned
    label is from_truth_table's irredundant sum of products: (p1 | p2) & !(!p0&p1 | !p1&!p2) is
    p0&p1 | !p1&p2 at 13 and 14 propositions; the cubes beyond write it with a redundant p0&p2.
    (Survivor, full run: `n < MAX_TABLE_APS`, the cubes at exactly MAX_TABLE_APS.)"""
    from ltlkit.label import MAX_TABLE_APS
    p = [Label.literal(i) for i in range(3)]
    little, big = p[1] | p[2], (~p[0] & p[1]) | (~p[1] & ~p[2])
    for num_aps in (MAX_TABLE_APS - 1, MAX_TABLE_APS, MAX_TABLE_APS + 1):
        red = reduce_by_simulation(_little_brother(num_aps, little, big))
        (pruned,) = [e.label for e in red.out(0) if not e.marks]
        assert truth_table(pruned, 3) == truth_table(little & ~big, 3)
        assert (pruned.to_hoa() == "0&1 | !1&2") == (num_aps <= MAX_TABLE_APS), num_aps


def test_an_edge_is_not_its_own_big_brother_beyond_256_edges():
    """A state with 300 true loops, each with its own mark: no loop has another's marks, so none is
    a little brother and nothing changes (the 258th loop on is not compared with itself either).
    (Survivor, full run: `i is not j` for `i != j`, False only for indices up to 256.)"""
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=300,
                    edges=[(0, 0, t, (k,)) for k in range(300)])
    assert reduce_by_simulation(aut, reverse=False) is aut


def _chain(n, extra=()):
    """n states in a chain, each with an accepting loop on its own letter (a minterm over 9
    propositions) and an unmarked true edge to the next: no two states simulate each other either
    way.  ``extra`` edges may add states."""
    t = Label.true()
    edges = [(i, i, Label([(i, 511 & ~i)]), (0,)) for i in range(n)] + [(i, i + 1, t, ()) for i in range(n - 1)]
    edges += list(extra)
    return Automaton(aps=tuple(f"p{i}" for i in range(9)), num_states=max([n - 1, *(e[1] for e in extra)]) + 1,
                     initial=0, num_sets=1, edges=edges)


def test_a_trimmed_automaton_of_300_states_that_nothing_reduces_comes_back_as_it_is():
    """A chain of 300 states that simulation cannot reduce: reduce_by_simulation returns the automaton
    itself.  (Survivor, full run: `r is q` for `r == q` in _identity, False for the states numbered
    above 256.)"""
    chain = _chain(300)
    assert reduce_by_simulation(chain, matrix_budget=10 ** 8) is chain


def test_merging_two_states_keeps_the_edges_of_representatives_numbered_above_256():
    """The chain of 300 with state 300, a copy of state 299 (its loop) entered from 298 on true:
    300 merges into 299 and every other state keeps its edges, 599 of the 601.  (Survivor, full run:
    `rep[e.src] is e.src` for `==`, which dropped the edges of the states above 256.)"""
    chain = _chain(300, [(300, 300, Label([(299, 511 & ~299)]), (0,)), (298, 300, Label.true(), ())])
    red = reduce_by_simulation(chain, reverse=False, matrix_budget=10 ** 8)
    assert (red.num_states, red.num_edges) == (300, 599)


def test_the_default_max_rounds_is_six():
    """reduce_by_simulation's documented default ``max_rounds=6``.  (Survivor, full run: a default of 7.)"""
    import inspect
    assert inspect.signature(reduce_by_simulation).parameters["max_rounds"].default == 6


def _core_and_grid(k=8):
    """An automaton whose first direct step trims a dead state (1, entered from 4) and so leaves
    state 2 (then 1) with a little brother only a second direct step prunes, next to a grid of k
    states, edge i -> j on its own letter (a minterm over p0..p6) with marks by j % 4: the reverse
    relation has four nodes (marks, source) per state where the direct one has one (marks,
    destination), so its first round needs about four times the matrix budget."""
    p = [Label.literal(i) for i in range(8)]
    t = Label.true()
    core = [(1, 3, ~p[0], (0, 1)), (1, 3, t, (1,)), (1, 4, ~p[1] & p[2], ()), (1, 4, ~p[0] & p[1], (0, 1)),
            (3, 1, (p[0] & ~p[1] & ~p[2]) | (~p[0] & p[2]), (1,)), (3, 3, (p[0] & ~p[1]) | (p[0] & ~p[2]), ()),
            (3, 4, p[0] | ~p[2], ()), (4, 2, p[0] & ~p[1], (0,)), (4, 3, ~p[0] & p[1] & p[2], (0, 1))]
    marks = [(), (0,), (1,), (0, 1)]
    grid = [(5 + i, 5 + j, Label([(i * k + j, 127 & ~(i * k + j))]), marks[j % 4]) for i in range(k) for j in range(k)]
    return Automaton(aps=tuple(f"p{i}" for i in range(8)), num_states=5 + k, initial=0, num_sets=2,
                     edges=core + grid + [(0, 1, ~p[7], ()), (0, 5, p[7], ())])


def test_the_alternation_ends_at_the_first_step_over_budget():
    """reduce_by_simulation stops at the first step declined for its budget: with a matrix budget
    of 20,000 the direct steps of _core_and_grid run and its reverse step does not, so the result
    is that of one direct step, though a second direct step would prune more.  (Survivor, full run:
    `continue` for the `break` after a declined reverse step, which went on with direct steps.)"""
    from ltlkit.simulation import _relation

    def key(a):
        return a.num_states, sorted((e.src, e.dst, e.label.to_hoa(), e.marks) for e in a.edges)

    aut, budget = _core_and_grid(), 20_000
    one = reduce_by_simulation(aut, reverse=False, max_rounds=1, matrix_budget=budget)
    assert _relation(one, reverse=True, budget=0, matrix_budget=budget) is None
    assert _relation(one, reverse=False, budget=0, matrix_budget=budget) is not None
    assert key(reduce_by_simulation(aut, reverse=False, max_rounds=2, matrix_budget=budget)) != key(one)
    assert key(reduce_by_simulation(aut, matrix_budget=budget)) == key(one)


def test_the_documented_defaults_and_keyword_only_options_of_reduce_by_simulation():
    """reduce_by_simulation(aut, *, ...): the automaton may be passed by keyword, the options only by
    keyword, and matrix_budget defaults to exactly 2,000,000 (the rings of
    test_the_default_matrix_budget_is_two_million cannot tell 2,000,001 from it: 8 x states x edges
    is even).  (Survivors, full run: `aut, /, reverse` for
    `aut, *, reverse`; a default matrix_budget of 2,000,001.)"""
    import inspect
    aut = _ring(2)
    assert reduce_by_simulation(aut=aut).num_states == 1
    with pytest.raises(TypeError):
        reduce_by_simulation(aut, False)
    assert inspect.signature(reduce_by_simulation).parameters["matrix_budget"].default == 2_000_000


def test_at_max_table_aps_matrix_budget_governs_automata_above_64_edges():
    """The vectorised relation runs on truth tables, so up to MAX_TABLE_APS propositions (included)
    it, within ``matrix_budget``, decides automata above 64 edges: at MAX_TABLE_APS a ring of 65 is
    declined with matrix_budget=0 and reduced with budget=0.  (Survivor, full run:
    `len(aut.aps) < MAX_TABLE_APS` for `<=` in _relation's choice.)"""
    from ltlkit.label import MAX_TABLE_APS
    ring = _ring(65, tuple(f"p{i}" for i in range(MAX_TABLE_APS)))
    assert reduce_by_simulation(ring, matrix_budget=0) is ring
    assert reduce_by_simulation(ring, budget=0).num_states == 1
