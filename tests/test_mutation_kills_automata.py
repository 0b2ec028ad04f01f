"""Degeneralization and WDBA minimization at the edges the other tests miss.

Each test pins one behaviour that a survivor of tests/mutation.py (``ltlkit/degeneralize.py``,
``ltlkit/wdba.py``, seed 1, sample 15) changed: a state-based automaton with no acceptance set,
the always-full shortcut of the counter, the exact ``max_work`` budget of :func:`single_mark`, and
truth-table signatures at exactly :data:`~ltlkit.label.MAX_TABLE_APS` propositions.  The figures
are worked out by hand in each docstring.
"""

import itertools

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from ltlkit import Lasso, accepts, degeneralize, translate
from ltlkit.automaton import Automaton
from ltlkit.degeneralize import single_mark
from ltlkit.errors import OptionError
from ltlkit.label import MAX_TABLE_APS, Label, from_truth_table
from ltlkit.strategies import automata
from ltlkit.wdba import _complete, _normal_acceptance, minimize_weak_deterministic


def test_state_based_without_sets_becomes_one_set_accepting_everything():
    """No acceptance set: every infinite run accepts, so the result marks every state with set 0."""
    t = Label.true()
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=0, state_based=True,
                    edges=[(0, 1, a, ()), (0, 0, ~a, ()), (1, 1, t, ())])
    ba = degeneralize(aut)
    assert ba.num_sets == 1 and ba.state_based
    assert ba.num_states == 2
    assert len(ba.edges) == 3 and all(e.marks == frozenset({0}) for e in ba.edges)
    assert list(ba.origins) == [(0, 0), (1, 0)]


def test_always_full_state_gets_one_copy():
    """A self-loop carrying both sets: the initial state starts at level k, so one state suffices.

    Without the always-full shortcut the initial copy is at level 0 and its loop leads to the
    level-2 copy: two states.
    """
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, edges=[(0, 0, t, {0, 1})])
    ba = degeneralize(aut)
    assert ba.num_states == 1
    assert ba.origins[0] == (0, 2)
    assert [(e.src, e.dst, e.marks) for e in ba.edges] == [(0, 0, frozenset({0}))]


def _ring(n):
    t = Label.true()
    return Automaton(aps=("a",), num_states=n, initial=0, num_sets=2,
                     edges=[(i, (i + 1) % n, t, {0, 1}) for i in range(n)])


def test_single_mark_budget_is_inclusive():
    """A ring whose edges all carry both sets: every edge may be in ``E``, and one is enough.

    With ``n`` edges the shrink costs ``|E| * n = n * n``; at the default ``max_work = 40_000`` a
    ring of 200 (exactly the budget) is shrunk to one marked edge (the last one tried: dropping it
    would leave the whole ring unmarked), while a ring of 201 (over the budget) keeps all marked.
    """
    assert 200 * 200 == 40_000
    small = single_mark(_ring(200))
    assert [i for i, e in enumerate(small.edges) if e.marks] == [199]
    big = single_mark(_ring(201))
    assert all(e.marks == frozenset({0}) for e in big.edges)
    # the same shrink is reachable under the budget by passing it explicitly
    assert sum(1 for e in single_mark(_ring(201), max_work=201 * 201).edges if e.marks) == 1
    assert sum(1 for e in single_mark(_ring(200), max_work=200 * 200 - 1).edges if e.marks) == 200


def _two_covers():
    """Two irredundant covers of 'p0, p1, p2 not all equal': equal letters, different cubes."""
    p0, p1, p2 = (Label.literal(i) for i in range(3))
    first = (p0 & ~p1) | (p1 & ~p2) | (p2 & ~p0)
    second = (~p0 & p1) | (~p1 & p2) | (~p2 & p0)
    return first, second


def _diamond(num_aps):
    """0 -p0-> 1, 0 -!p0-> 2; 1 and 2 go to the accepting sink 3 on the same letters, written
    with different cubes, and to the rejecting sink 4 otherwise; 1 and 2 are Moore-equivalent."""
    first, second = _two_covers()
    assert first != second and first.cubes != second.cubes
    assert (first & ~second).is_false and (second & ~first).is_false  # the same letters
    t = Label.true()
    p0 = Label.literal(0)
    aps = tuple(f"p{i}" for i in range(num_aps))
    return Automaton(aps=aps, num_states=5, initial=0, num_sets=1, state_based=True, edges=[
        (0, 1, p0, ()), (0, 2, ~p0, ()),
        (1, 3, first, ()), (1, 4, ~first, ()),
        (2, 3, second, ()), (2, 4, ~second, ()),
        (3, 3, t, {0}), (4, 4, t, ())])


def test_moore_merges_equal_letter_sets_at_max_table_aps():
    """Up to MAX_TABLE_APS propositions the signatures compare truth tables, so states 1 and 2
    merge: four states (0, {1, 2}, accepting sink, rejecting sink), at 3 and at exactly 14."""
    assert MAX_TABLE_APS == 14
    for num_aps in (3, MAX_TABLE_APS):
        small = minimize_weak_deterministic(_diamond(num_aps))
        assert small.num_states == 4, num_aps
        assert sorted(min(o) for o in small.origins) == [0, 1, 3, 4]  # one class holds 1 and 2


def test_quotient_numbers_cycle_classes_before_transient_ones():
    """The state order of the minimized automaton: the initial class first, then the classes of the
    states that reach a cycle (numbered by the refinement over those states alone), then the
    transient classes, successors first.  On the diamond: 0, sink 3, sink 4, then {1, 2}.

    (Refining every state together gives the same partition but numbers the classes in state
    order, 0, {1, 2}, 3, 4, and costs one refinement round per transient state of a chain.)
    """
    small = minimize_weak_deterministic(_diamond(3))
    assert list(small.origins) == [frozenset({0}), frozenset({3}), frozenset({4}), frozenset({1})]
    assert [(e.src, e.dst) for e in small.edges if e.marks] == [(1, 1)]  # sink 3 accepts


@st.composite
def _weak_parts(draw):
    """A random automaton as _normal_acceptance takes it: states, edges over 2 propositions (some
    letters missing), a verdict per state."""
    n = draw(st.integers(1, 6))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1), st.integers(1, 15)),
                          max_size=3 * n))
    accepting = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    return n, [(s, d, from_truth_table(t, 2)) for s, d, t in edges], accepting


@given(_weak_parts())
@example((2, [(0, 1, from_truth_table(1, 2)), (1, 1, from_truth_table(15, 2))], [False, True]))
def test_normal_acceptance_treats_missing_letters_as_an_explicit_rejecting_sink(parts):
    """A state missing a letter has the implicit rejecting sink as successor: adding that sink
    explicitly (a rejecting state looping on every letter) leaves every state's verdict unchanged.
    (The survivor gave the implicit sink an even colour, an accepting one: a transient state whose
    only way out is a missing letter then accepted.  Survivor, seed 102: ``top | 1`` for ``top - 1``,
    an odd colour above the accepting sinks' ``top``: the example's transient state 0, which misses
    three letters and goes to the accepting sink 1 on the fourth, took ``min(top + 1, top)``, even,
    where the explicit sink gives ``min(top, top - 1)``, odd.)"""
    n, edges, accepting = parts
    care = Label.true()
    implicit = _normal_acceptance(n, edges, accepting, care)
    explicit = _normal_acceptance(n + 1, *_complete(n, edges, accepting, care, 2), care)
    assert explicit[n] is False
    assert implicit == explicit[:n]


def test_normal_acceptance_of_a_state_with_no_way_out_is_rejecting():
    assert _normal_acceptance(1, [], [True], Label.true()) == [False]


def test_the_powerset_ranges_over_every_letter_by_default():
    """Survivor (seed 2): the default ``care`` (every letter) inverted into None."""
    from ltlkit.wdba import powerset
    aut = translate("a U b", acceptance="generalized")
    assert powerset(aut, max_states=16) == powerset(aut, max_states=16, care=Label.true())


# -- survivors of the unseen seed-2 sample ----------------------------------------------------------

def _accepting_sccs(aut):
    """Per state, whether its SCC (networkx's) has internal edges that together carry every set."""
    import networkx as nx
    g = nx.DiGraph()
    g.add_nodes_from(range(aut.num_states))
    g.add_edges_from((e.src, e.dst) for e in aut.edges)
    comp = {s: i for i, scc in enumerate(nx.strongly_connected_components(g)) for s in scc}
    seen: dict = {}
    for e in aut.edges:
        if comp[e.src] == comp[e.dst]:
            seen.setdefault(comp[e.src], set()).update(e.marks)
    return [comp[s] in seen and len(seen[comp[s]]) == aut.num_sets for s in range(aut.num_states)]


def _lassos(aps, prefix=2, cycle=2):
    import itertools
    letters = [frozenset(a for a, bit in zip(aps, bits) if bit) for bits in itertools.product((0, 1), repeat=len(aps))]
    return [Lasso(list(pre), list(cyc)) for p in range(prefix + 1) for c in range(1, cycle + 1)
            for pre in itertools.product(letters, repeat=p) for cyc in itertools.product(letters, repeat=c)]


@given(automata(aps=("a", "b"), max_states=5, max_sets=3, max_edges=12))
def test_states_outside_accepting_sccs_keep_a_single_copy(aut):
    """degeneralize's Notes: levels only matter inside an accepting SCC, states of other SCCs keep a
    single copy.  (Survivor, seed 2: a state entered from its own rejecting SCC at level -1 while
    the initial state starts at level 0: two copies of it.)"""
    ba = degeneralize(aut)
    if ba is aut:
        return
    accepting = _accepting_sccs(aut)
    copies = [0] * aut.num_states
    for q, _ in ba.origins:
        copies[q] += 1
    assert all(copies[q] <= 1 for q in range(aut.num_states) if not accepting[q]), (copies, accepting)
    assert all(accepts(ba, w) == accepts(aut, w) for w in _lassos(aut.aps, 1, 2))


def test_an_initial_state_on_a_rejecting_cycle_has_one_copy():
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1,
                    edges=[(0, 0, ~a, ()), (0, 1, a, ()), (1, 1, Label.true(), (0,))])
    ba = degeneralize(aut)
    assert ba.num_states == 2 and sorted(q for q, _ in ba.origins) == [0, 1]


def test_the_label_split_spends_the_product_of_cube_counts():
    """_split beyond MAX_TABLE_APS: each split of the regions by a label ``t`` costs (cubes of the
    regions) x (cubes of t + cubes of !t).  Splitting 'every letter' by a, then by b: 1 x (1 + 1)
    then 2 x (1 + 1), 6 in all: a budget of 6 suffices and is used up, one of 5 does not.
    (Survivor, seed 2: the cost as 1 & 1.)"""
    from ltlkit.wdba import _TooLarge, _split
    a, b = Label.literal(0), Label.literal(1)
    work = [6]
    regions = _split([(a, 0), (b, 1)], Label.true(), MAX_TABLE_APS + 1, work=work)
    assert work == [0] and len(regions) == 3
    with pytest.raises(_TooLarge):
        _split([(a, 0), (b, 1)], Label.true(), MAX_TABLE_APS + 1, work=[5])


@given(automata(aps=("a", "b"), max_states=3, max_edges=6), automata(aps=("a", "b"), max_states=3, max_edges=6))
def test_the_on_the_fly_meet_on_cubes_agrees_with_the_one_on_truth_tables(left, right):
    """Over more than MAX_TABLE_APS propositions _meet intersects labels as cubes; propositions that
    no label mentions change nothing, so the verdict is the truth-table one (which
    tests/test_fast_paths.py checks against the product).  (Survivor, seed 2: the cube test
    inverted.)"""
    from ltlkit.wdba import _meet
    wide = Automaton(aps=right.aps + tuple(f"z{i}" for i in range(MAX_TABLE_APS)),
                     num_states=right.num_states, initial=right.initial, num_sets=right.num_sets,
                     edges=[(e.src, e.dst, e.label, e.marks) for e in right.edges])
    assert _meet(left, wide) == _meet(left, right)


def test_completion_on_cubes_beyond_max_table_aps():
    """_complete adds a rejecting sink for the missing letters; beyond MAX_TABLE_APS propositions on
    labels (no truth tables).  The same edges over 2 and over MAX_TABLE_APS + 1 propositions give
    the same sink edges.  (Survivor, seed 3: the two paths swapped; tests/test_translate_depth.py
    compares them on random labels.)"""
    from ltlkit.wdba import _complete
    a, b = Label.literal(0), Label.literal(1)
    edges = [(0, 1, a), (0, 0, ~a & b), (1, 1, Label.true())]
    for num_aps in (2, MAX_TABLE_APS + 1):
        full, acc = _complete(2, edges, [False, True], Label.true(), num_aps)
        assert acc == [False, True, False]
        extra = full[len(edges):]
        assert [(s, d) for s, d, _ in extra] == [(0, 2), (2, 2)], num_aps
        assert extra[0][2].equivalent(~a & ~b) and extra[1][2] == Label.true()


def test_an_edge_entering_an_accepting_scc_advances_the_level_through_its_marks():
    """degeneralize's Notes: an edge advances the level through as many consecutive marks as it
    carries, an edge entering an SCC included.  State 1's loops always carry set 0 (a: {0},
    !a: {0, 1}), so inside its SCC only levels 1 and 2 occur; the entering edge 0 -> 1 carries {0},
    so it enters at level 1: three states.  Entering at level 0 adds a fourth.  (Survivor, seed 3:
    the entry's loop condition `nxt >= k`, which never advanced.)"""
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=2,
                    edges=[(0, 1, Label.true(), (0,)), (1, 1, a, (0,)), (1, 1, ~a, (0, 1))])
    ba = degeneralize(aut)
    assert sorted(ba.origins) == [(0, 0), (1, 1), (1, 2)]
    assert all(accepts(ba, w) == accepts(aut, w) for w in _lassos(aut.aps, 1, 2))


def test_degeneralize_rejects_an_order_that_is_no_permutation_and_says_of_what():
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, edges=[(0, 0, Label.true(), {0})])
    with pytest.raises(OptionError, match=r"order must be a permutation of 0\.\.1$"):
        degeneralize(aut, order=(0, 0))


def test_an_accepting_scc_numbered_above_256_is_accepting():
    """Components are numbered as they close, so a cycle before a chain of 300 states gets a label
    above 256, which CPython does not cache: two states' labels are equal but not the same object.
    (Survivor, seed 2: `comp[e.src] is comp[e.dst]`, which found that SCC rejecting.)"""
    t = Label.true()
    chain = [(i, i + 1, t, ()) for i in range(1, 301)]
    aut = Automaton(aps=("a",), num_states=302, initial=0, num_sets=1,
                    edges=[(0, 1, t, (0,)), (1, 0, t, (0,))] + chain)
    from ltlkit.graph import strongly_connected
    comp = strongly_connected(302, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    assert comp[0] == comp[1] > 256
    assert accepts(aut, Lasso([], [frozenset()])) and accepts(degeneralize(aut), Lasso([], [frozenset()]))


def test_components_are_numbered_in_reverse_topological_order():
    """strongly_connected labels a component when it closes (Tarjan's order, and scipy's for large
    graphs), so every edge between components goes from a higher label to a lower one; degeneralize
    relies on it (EQUIVALENT in tests/mutation.py: `comp[e.src] <= comp[e.dst]`)."""
    import numpy as np
    from ltlkit.graph import _SMALL_GRAPH, strongly_connected
    rng = np.random.default_rng(7)
    for n, m in [(50, 60), (400, 500), (5000, 2 * _SMALL_GRAPH)]:  # the last goes to scipy
        src, dst = rng.integers(0, n, m), rng.integers(0, n, m)
        comp = strongly_connected(n, src.tolist(), dst.tolist())
        assert len(set(comp.tolist())) > n // 2
        assert not (comp[src] < comp[dst]).any()


def test_a_rejecting_scc_with_a_marked_way_out_keeps_single_copies():
    """States 0 and 1 form an SCC whose edges carry only set 0 (rejecting: set 1 is missing); the
    edge out of it to the accepting sink 2 carries set 1.  An outgoing edge is no part of the SCC,
    so 0 and 1 keep one copy each.  (Survivor, seed 4: `comp[e.src] >= comp[e.dst]`, which counted
    the marks of edges leaving an SCC, labelled higher than their targets, as its own.)"""
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=3, initial=0, num_sets=2,
                    edges=[(0, 1, t, (0,)), (1, 0, t, (0,)), (1, 2, t, (1,)), (2, 2, t, (0, 1))])
    ba = degeneralize(aut)
    assert sorted(q for q, _ in ba.origins) == [0, 1, 2]
    assert all(accepts(ba, w) == accepts(aut, w) for w in _lassos(aut.aps, 1, 2))


def test_the_wdba_of_an_automaton_with_more_than_256_subsets_keeps_its_accepting_cycle():
    """A chain of 300 states into an accepting sink (every word accepted): the powerset has 301
    subsets, and the sample cycle of the sink, numbered 300, is found by comparing state numbers by
    value (CPython caches only small ints).  (Survivor, seed 4: `v is s`, which found no cycle there
    and gave a WDBA that accepts nothing.)"""
    from ltlkit.wdba import minimize_wdba
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=301, initial=0, num_sets=1, state_based=True,
                    edges=[(i, i + 1, t, ()) for i in range(300)] + [(300, 300, t, (0,))])
    wdba = minimize_wdba(aut, negation=None, obligation=True)
    assert wdba is not None and accepts(wdba, Lasso([], [frozenset()]))


# -- survivors of the unseen seed-5 and seed-6 samples ----------------------------------------------

def test_single_mark_sees_an_accepting_scc_numbered_above_256():
    """single_mark on a two-state cycle before a chain of 300 states: the cycle's component closes
    last, so its label is above 256 (not a cached small int).  Its edges 0 -a/{0}-> 1 and
    1 -true/{1}-> 0 are both on every cycle, so one of them carries the single set, and (a x)^ω stays
    accepted.  (Survivor, seed 6: `comp[e.src] is comp[e.dst]`, which found no internal edge there
    and marked nothing, an automaton with an empty language.)"""
    from ltlkit.graph import strongly_connected
    a, t = Label.literal(0), Label.true()
    chain = [(i, i + 1, t, ()) for i in range(1, 301)]
    aut = Automaton(aps=("a",), num_states=302, initial=0, num_sets=2,
                    edges=[(0, 1, a, (0,)), (1, 0, t, (1,))] + chain)
    comp = strongly_connected(302, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    assert comp[0] == comp[1] > 256
    one = single_mark(aut)
    assert one is not None and one.num_sets == 1
    assert sum(1 for e in one.edges if e.marks) == 1
    for w, verdict in [(Lasso([], [{"a"}, set()]), True), (Lasso([], [{"a"}]), True), (Lasso([], [set()]), False),
                       (Lasso([{"a"}], [set()]), False)]:
        assert accepts(aut, w) == accepts(one, w) == verdict, w


def test_a_weak_deterministic_automaton_with_any_initial_state_is_minimized():
    """minimize_weak_deterministic returns None only when its input is no weak deterministic
    automaton: the diamond with its states numbered backwards (initial state 4) has the same
    minimal automaton, 4 states with the initial class first, and the same language.  (Survivor,
    seed 5: the `aut.initial != 0` guard, unreachable from translate(), which numbers the initial
    state 0, returned None for any other initial state; it is gone, the quotient starts from the
    initial state's class.)"""
    import itertools
    aut = _diamond(3)
    n = aut.num_states
    back = Automaton(aps=aut.aps, num_states=n, initial=n - 1 - aut.initial, num_sets=1, state_based=True,
                     edges=[(n - 1 - e.src, n - 1 - e.dst, e.label, e.marks) for e in aut.edges])
    small, other = minimize_weak_deterministic(aut), minimize_weak_deterministic(back)
    assert other is not None and other.initial == 0 and other.num_states == small.num_states == 4
    assert other.origins[0] == frozenset({4})
    letters = [frozenset(s) for k in range(4) for s in itertools.combinations(aut.aps, k)]
    verdicts = set()
    for pre in itertools.product(letters, repeat=2):
        w = Lasso(list(pre), [frozenset()])
        assert accepts(other, w) == accepts(back, w) == accepts(aut, w), w
        verdicts.add(accepts(aut, w))
    assert verdicts == {True, False}


# -- survivors of the unseen seed-7 and seed-8 samples ----------------------------------------------

def test_a_state_based_automaton_with_two_sets_is_degeneralized():
    """degeneralize returns one acceptance set whatever it gets; only a state-based automaton that
    already has exactly one is returned as it is.  State 0 (set 0) and state 1 (set 1), 0 -a-> 1,
    0 -!a-> 0, 1 -> 0: both sets infinitely often is G F a, checked directly on the result (a lasso
    satisfies it when its cycle has a letter with a); the origins are (state, level) pairs.
    (Survivor, seed 7: the shortcut tested `k == 2`, which returned the two-set automaton.)"""
    a, t = Label.literal(0), Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=2, state_based=True,
                    edges=[(0, 1, a, {0}), (0, 0, ~a, {0}), (1, 0, t, {1})])
    ba = degeneralize(aut)
    assert ba is not aut and ba.num_sets == 1 and ba.state_based
    assert all(isinstance(o, tuple) and len(o) == 2 for o in ba.origins)
    words = _lassos(aut.aps, 2, 3)
    assert all(accepts(ba, w) == any("a" in x for x in w.cycle) for w in words)
    one = Automaton(aps=("a",), num_states=1, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 0, a, {0})])
    assert degeneralize(one) is one


def test_moore_merges_destinations_of_one_class_beyond_max_table_aps():
    """Beyond MAX_TABLE_APS propositions the signatures keep labels (cubes), and a state with two
    edges into one class joins their labels with ``|``.  Over 15 propositions: 0 -p0-> 1,
    0 -(!p0 & p1)-> 2, 0 -(!p0 & !p1)-> 0, where 1 and 2 are accepting true-sinks (one class): the
    minimal WDBA of F(p0 | p1) has two states.  (Survivor, seed 8: the join written `+`, which
    labels do not define: a TypeError.)"""
    t = Label.true()
    p0, p1 = Label.literal(0), Label.literal(1)
    aps = tuple(f"p{i}" for i in range(MAX_TABLE_APS + 1))
    aut = Automaton(aps=aps, num_states=3, initial=0, num_sets=1, state_based=True, edges=[
        (0, 1, p0, ()), (0, 2, ~p0 & p1, ()), (0, 0, ~p0 & ~p1, ()), (1, 1, t, {0}), (2, 2, t, {0})])
    small = minimize_weak_deterministic(aut)
    assert small.num_states == 2
    assert sorted(min(o) for o in small.origins) == [0, 1]  # one class for the two sinks
    for pre, cyc, want in (([], [set()], False), ([set()], [{"p1"}], True), ([{"p0"}], [set()], True),
                           ([{"p2"}, {"p14"}], [{"p3"}], False), ([], [{"p1", "p14"}], True)):
        assert accepts(small, Lasso(pre, cyc)) == want == accepts(aut, Lasso(pre, cyc)), (pre, cyc)


# -- branches no test reached (q6b, seeds 7 and 8) ---------------------------------------------------

def test_minimize_wdba_checks_its_options_and_gives_up_beyond_max_states():
    """minimize_wdba refuses a non-bool ``obligation`` and a missing negation (unless obligation=True),
    naming the option; the powerset of ``a U b`` has more than one subset, so max_states=1 gives None
    (powerset likewise), and the default bound builds its two-state WDBA, checked on lassos."""
    from ltlkit.wdba import minimize_wdba, powerset
    aut = translate("a U b", acceptance="generalized")
    neg = translate("!(a U b)", acceptance="generalized")
    with pytest.raises(OptionError, match="obligation must be True or False, not 'yes'"):
        minimize_wdba(aut, negation=neg, obligation="yes")
    with pytest.raises(OptionError, match="needs the negation's automaton unless obligation=True"):
        minimize_wdba(aut, negation=None)
    assert powerset(aut, max_states=1) is None
    assert minimize_wdba(aut, negation=neg, max_states=1) is None
    small = minimize_wdba(aut, negation=neg)
    assert small.num_states == 2  # waiting (a & !b) and the accepting true-sink after b
    assert all(accepts(small, w) == accepts(aut, w) for w in _lassos(aut.aps, 1, 2))


def test_an_order_that_sorts_above_the_marks_is_not_a_permutation():

    t = Label.true()
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, edges=[(0, 0, t, (0, 1))])
    assert degeneralize(aut, order=(1, 0)).num_states == 1
    for order in ((1, 2), (0, 2), (2, 1)):
        with pytest.raises(OptionError, match="order must be a permutation of 0..1"):
            degeneralize(aut, order=order)


# -- survivors of seeds 9 and 10 ---------------------------------------------------------------------

def test_the_powerset_label_work_budget_is_spent_up_to_exactly_label_work():
    """powerset returns None beyond LABEL_WORK (25,000) cube pairs over more than MAX_TABLE_APS
    propositions, so a construction that needs exactly 25,000 succeeds and one that needs 25,001 does
    not.  A chain over 100 propositions: state i goes to i + 1 on one cube of w_i positive literals,
    the last state loops on true.  Each subset is one state with one edge, so _split conjoins the
    care region (true, one cube) with the label (one cube) and its complement (w_i cubes): w_i + 1
    pairs; the last state 1 (true's complement has no cube).  247 cubes of 100 literals and one of
    51: 247 * 101 + 52 + 1 = 25,000.  (Survivors, seed 9: LABEL_WORK 24_999, and 25_001.)"""
    from ltlkit import wdba
    aps = tuple(f"p{i}" for i in range(100))
    assert len(aps) > MAX_TABLE_APS

    def chain(widths):
        edges = [(i, i + 1, Label.cube((1 << w) - 1, 0), ()) for i, w in enumerate(widths)]
        edges.append((len(widths), len(widths), Label.true(), ()))
        return Automaton(aps=aps, num_states=len(widths) + 1, initial=0, num_sets=1, edges=edges)

    exact = wdba.powerset(chain([100] * 247 + [51]), max_states=1000)
    assert exact is not None and len(exact[0]) == 249
    assert wdba.powerset(chain([100] * 247 + [52]), max_states=1000) is None


# -- survivors of the seed-11 and seed-12 samples ----------------------------------------------------

def test_an_accepting_cycle_without_self_loops_is_found_in_the_powerset():
    """``a & G(a <-> X !a)``: its powerset is the two subsets {0} -a-> {1} -!a-> {0}, one SCC without a
    self-loop, so its sample cycle is found only by a search that goes through the other state.  The
    minimal WDBA is that 2-cycle, accepting: (a !a)^ω is accepted, with or without the exactness check.
    (Survivor, seed 12: ``not v not in back``, which searched only self-loops: the SCC got no sample word,
    so it was rejecting, the check failed and minimize_wdba gave None, or with obligation=True a 2-cycle
    that accepts nothing.)"""
    from ltlkit.wdba import minimize_wdba
    f = "a & G(a <-> X !a)"
    aut = translate(f, acceptance="generalized")
    for wdba in (minimize_wdba(aut, negation=translate(f"!({f})", acceptance="generalized")),
                 minimize_wdba(aut, negation=None, obligation=True)):
        assert wdba is not None and wdba.num_states == 2
        assert accepts(wdba, Lasso([], [{"a"}, set()]))
        assert all(accepts(wdba, w) == accepts(aut, w) for w in _lassos(aut.aps, 1, 2))


# -- survivors of the seed-13 and seed-14 samples ----------------------------------------------------

def test_single_mark_budget_counts_only_the_edges_inside_the_scc():
    """The ring of :func:`test_single_mark_budget_is_inclusive` (200 edges with both sets, exactly the
    default budget) plus one unmarked edge that leaves it: the docstring's budget is ``|E|`` times the
    number of edges *of the SCC*, so the leaving edge does not count, the ring is still shrunk to one
    marked edge, and the leaving edge (on no cycle) gets no mark.  (Survivor, seed 14:
    ``comp[e.src] >= comp[e.dst]``, which also put the edges leaving an SCC among its members:
    201 * 201 > 40,000, so every ring edge stayed marked, and so did the leaving one.)"""
    t = Label.true()
    ring = [(i, (i + 1) % 200, t, {0, 1}) for i in range(200)]
    aut = Automaton(aps=("a",), num_states=201, initial=0, num_sets=2, edges=ring + [(0, 200, t, ())])
    red = single_mark(aut)
    assert [(e.src, e.dst) for e in red.edges if e.marks] == [(199, 0)]


def test_the_order_error_names_the_last_mark():
    """``order`` must be a permutation of ``0 .. k-1`` (k = 3 sets here: the message ends in 2).
    (Survivor, seed 14: ``k >> 1`` in the message, which said 0..1.)"""
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=3, edges=[(0, 0, Label.true(), {0, 1, 2})])
    with pytest.raises(OptionError, match=r"permutation of 0\.\.2$"):
        degeneralize(aut, order=(0, 1, 1))


def test_minimize_wdba_gives_up_beyond_eight_subsets_per_state_by_default():
    """The default ``max_states`` is ``max(64, 8 * aut.num_states)`` (docstring).  ``F(a & X^6 true)``
    as an NFA of 8 states (0 loops and guesses the ``a``, then a chain of 6 to an accepting sink) has a
    powerset of 2^7 = 128 subsets; with 7 unused states, 15 in all, the default is 120 < 128, so
    minimize_wdba gives up, while 135 = 9 * 15 subsets are enough for the 2-state WDBA of ``F a``.
    (Survivor, seed 13: ``9 * aut.num_states``.)"""
    from ltlkit.wdba import minimize_wdba, powerset
    t, a = Label.true(), Label.literal(0)
    edges = [(0, 0, t, ()), (0, 1, a, ())] + [(i, i + 1, t, ()) for i in range(1, 7)] + [(7, 7, t, {0})]
    aut = Automaton(aps=("a",), num_states=15, initial=0, num_sets=1, edges=edges)
    assert len(powerset(aut, max_states=1000)[0]) == 128
    assert minimize_wdba(aut, negation=None, obligation=True) is None
    wdba = minimize_wdba(aut, negation=None, obligation=True, max_states=9 * 15)
    assert wdba is not None and wdba.num_states == 2
    assert accepts(wdba, Lasso([set(), {"a"}], [set()])) and not accepts(wdba, Lasso([], [set()]))


def test_moore_refinement_stops_with_more_than_256_classes():
    """A ring of 300 states whose edge from 0 needs ``a`` and the others ``!a``, all accepting: from
    state i, ``a`` holds exactly at the positions k with (i + k) % 300 == 0, so the 300 states have 300
    different languages and the minimal WDBA keeps them all.  (Survivor, seed 14: ``len(table) is
    len(...)``, where two equal counts above 256 are different int objects: the refinement never saw
    that it was stable and looped for ever; the job's time limit kills it.)"""
    from ltlkit.wdba import minimize_wdba
    n, a = 300, Label.literal(0)
    edges = [(i, (i + 1) % n, a if i == 0 else ~a, {0}) for i in range(n)]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=1, edges=edges)
    wdba = minimize_wdba(aut, negation=None, obligation=True)
    assert wdba is not None and wdba.num_states == n
    assert accepts(wdba, Lasso([], [{"a"}] + [set()] * (n - 1)))
    assert not accepts(wdba, Lasso([], [{"a"}] + [set()] * (n - 2)))


# -- survivors of the full run of ltlkit/degeneralize.py ----------------------------------------------


def test_the_accepting_level_above_256_is_recognized():
    """With k = 257 sets, state 0 enters state 1 by an edge carrying every set, and 1 returns by an
    unmarked edge: both in one accepting SCC, the word ``a^omega`` is accepted (every set on every
    second step).  The counter reaches level 257 by ``nxt += 1``, an int equal to ``k`` but not the
    same object (CPython caches only -5..256), and state ``(1, 257)`` must still be accepting.
    (Survivor, full run: ``{0} if level is k``, whose automaton accepted nothing.)"""
    k, t = 257, Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=k,
                    edges=[(0, 1, t, range(k)), (1, 0, t, ())])
    word = Lasso([], [{"a"}])
    assert accepts(aut, word)
    ba = degeneralize(aut)
    assert sorted(ba.origins) == [(0, 0), (1, k)]
    assert accepts(ba, word)


def test_single_mark_does_not_shrink_one_over_the_default_budget():
    """single_mark's docstring: ``E`` is shrunk only when ``|E|`` times the SCC's edge count is at
    most ``max_work`` (default 40_000).  A ring of 181 edges (the first carrying set 0, the second
    set 1) plus 40 unmarked self-loops: the self-loops lie on cycles missing set 0, so ``E`` is the
    181 ring edges, the SCC has 221 edges, and 181 * 221 = 40_001 is one over the budget: every ring
    edge stays marked (a shrink would keep one).  (Survivor, full run: ``max_work: int = 40001``.)"""
    assert 181 * 221 == 40_001
    n, t = 181, Label.true()
    ring = [(i, (i + 1) % n, t, {0} if i == 0 else {1} if i == 1 else ()) for i in range(n)]
    loops = [(i, i, t, ()) for i in range(40)]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=2, edges=ring + loops)
    red = single_mark(aut)
    assert sorted((e.src, e.dst) for e in red.edges if e.marks) == sorted((s, d) for s, d, _, _ in ring)
    assert sum(1 for e in single_mark(aut, max_work=40_001).edges if e.marks) == 1


def _two_state_cycle_after_300_isolated_states():
    """States 0..299 unreachable and edgeless, then the cycle ``300 -{0}-> 301 -{1}-> 300`` (initial
    300, labels true): it accepts every word, and the SCC of the cycle gets the label 300 (Tarjan
    numbers the 300 isolated states first), an int above 256, so two equal labels read from the list
    of labels at different positions are different objects."""
    from ltlkit.graph import strongly_connected
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=302, initial=300, num_sets=2,
                    edges=[(300, 301, t, {0}), (301, 300, t, {1})])
    comp = strongly_connected(302, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    assert comp[300] == comp[301] > 256 and comp[300] is not comp[301]
    return aut


def test_single_mark_finds_accepting_cycle_in_scc_labelled_above_256():
    """Both edges of the cycle are needed for both sets, so single_mark must keep an accepting
    cycle: the result accepts the word it accepted before.  (Survivor, full run: ``comp[s] is
    comp[d]`` in ``_accepting_cycle`` drops the two edges between distinct states, sees no accepting
    cycle, marks nothing, and the result accepts nothing.)"""
    aut = _two_state_cycle_after_300_isolated_states()
    word = Lasso([], [set()])
    assert accepts(aut, word)
    one = single_mark(aut)
    assert one is not None and one.num_sets == 1
    assert accepts(one, word)


def test_degeneralize_advances_level_inside_scc_labelled_above_256():
    """The counter goes (300, 0) -> (301, 1) -> (300, 2), accepting, so the Büchi automaton accepts the
    word the TGBA accepts.  (Survivor, full run: ``comp[d] is not comp[q]`` takes the edges between
    the two states for SCC entries and restarts the level each time, at 1 after the {0} edge and at
    0 after the {1} edge: level 2 is never reached and the result accepts nothing.)"""
    aut = _two_state_cycle_after_300_isolated_states()
    word = Lasso([], [set()])
    assert accepts(aut, word)
    ba = degeneralize(aut)
    assert ba.num_sets == 1 and ba.state_based
    assert accepts(ba, word)


def test_degeneralize_takes_aut_by_keyword_and_order_only_by_keyword():
    """The signature ``degeneralize(aut, *, order=None)``: ``aut`` may be passed by name and ``order``
    only by name.  (Survivor: ``/`` for ``*``, which made ``aut`` positional-only and ``order``
    positional.)"""
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, edges=[(0, 0, Label.true(), {0, 1})])
    assert degeneralize(aut=aut).num_sets == 1
    with pytest.raises(TypeError):
        degeneralize(aut, (1, 0))


def test_degeneralize_enters_an_scc_numbered_above_256_at_its_fresh_level():
    """0 enters the SCC {1, 2} (1 -{0}-> 2, 2 -> 1 unmarked, 2 -{1}-> 2) of k = 2 sets, and 1 has 300
    dead-end successors, which the SCC numbering (sinks first) puts before the SCC: its id is 300.
    1 is re-entered from inside its SCC by an unmarked edge, so it is not always full and the entry
    takes the level of the entering marks, 0; inside, (1, 2) is unreachable (the only edge into 1
    carries no mark), so the SCC has the five copies (1, 0), (1, 1), (2, 0), (2, 1), (2, 2).
    (Survivor: ``comp[e.src] is comp[e.dst]`` in the always-full pass: two equal ids above 256 are
    different objects, 1 looked always full, was entered at level 2 and got a sixth copy (1, 2).)"""
    t = Label.true()
    edges = [(0, 1, t, ()), (1, 2, t, {0}), (2, 1, t, ()), (2, 2, t, {1})] + [(1, 3 + i, t, ()) for i in range(300)]
    aut = Automaton(aps=("a",), num_states=303, initial=0, num_sets=2, edges=edges)
    ba = degeneralize(aut)
    assert sorted(o for o in ba.origins if o[0] in (1, 2)) == [(1, 0), (1, 1), (2, 0), (2, 1), (2, 2)]
    assert ba.num_states == 1 + 5 + 300


def test_single_mark_with_300_sets_marks_the_loop_that_carries_them_all():
    """One state, one self-loop carrying all of k = 300 sets: the loop is an accepting cycle, so
    single_mark marks it and the result accepts ``true^ω`` like the input.  (Survivor:
    ``len(m) is k`` in ``_accepting_cycle``: 300 is not cached, so no cycle looked accepting and
    nothing was marked.)"""
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=300,
                    edges=[(0, 0, Label.true(), set(range(300)))])
    red = single_mark(aut)
    assert [e.marks for e in red.edges] == [frozenset({0})]
    assert accepts(red, Lasso([], [set()])) and accepts(aut, Lasso([], [set()]))


def test_degeneralize_enters_at_level_k_when_the_entering_edge_carries_all_300_sets():
    """0 enters 1 by an edge carrying all of k = 300 sets; 1 loops with all sets and without any,
    so it is not always full and ``fresh`` counts the entering marks up to level k = 300 (accepting).
    The result is (0, 0), (1, 300), (1, 0) and accepts ``true^ω``.  (Survivor: ``nxt is not k`` in
    ``fresh``: the counted 300 is a new int object, so the loop ran past k and raised IndexError.)"""
    t, every = Label.true(), set(range(300))
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=300,
                    edges=[(0, 1, t, every), (1, 1, t, every), (1, 1, t, ())])
    ba = degeneralize(aut)
    assert sorted(ba.origins) == [(0, 0), (1, 0), (1, 300)]
    assert accepts(ba, Lasso([], [set()]))


def test_single_mark_without_shrinking_still_checks_every_set():
    """One state with loops ``a`` -{0, 1}-> and ``!a`` -{0}->: the language is ``G F a``.  Set 0 is on
    every edge, set 1 is missed by the ``!a`` loop, so that loop is on a cycle missing a set and must
    not be marked; with ``max_work=0`` nothing is shrunk, so only this check keeps it out.
    (Survivor: ``break`` for ``continue`` when no edge misses set 0: set 1 was never checked, the
    ``!a`` loop was marked and ``(!a)^ω`` accepted.)"""
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2,
                    edges=[(0, 0, a, {0, 1}), (0, 0, ~a, {0})])
    red = single_mark(aut, max_work=0)
    assert sorted((e.label == a, e.marks) for e in red.edges) == [(False, frozenset()), (True, frozenset({0}))]
    word = Lasso([], [set()])
    assert not accepts(aut, word) and not accepts(red, word)
    assert accepts(red, Lasso([], [{"a"}]))


def test_single_mark_takes_max_work_by_keyword_only_and_aut_by_either():
    """The signature ``single_mark(aut, *, max_work=...)``: ``max_work`` is keyword-only and ``aut``
    may be passed by name.  (Survivor, full run: ``*`` -> ``/``, which made ``aut`` positional-only
    and ``max_work`` positional.)"""
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, edges=[(0, 0, Label.true(), (0, 1))])
    assert single_mark(aut=aut, max_work=10).num_sets == 1
    with pytest.raises(TypeError):
        single_mark(aut, 10)


def test_degeneralize_counts_through_257_sets():
    """One state with loops ``a``/all 257 sets and ``!a``/none: the language is ``G F a``.  The level
    reaches k = 257 by ``nxt += 1``, an int equal to ``k`` but (above 256) not the same object.
    (Survivors, full run: ``nxt is not k`` in the edge loop, which read ``rank[257]``, and
    ``level is k`` for the base, which never restarted the count and so accepted ``a (!a)^ω``.)"""
    a, k = Label.literal(0), 257
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=k,
                    edges=[(0, 0, a, tuple(range(k))), (0, 0, ~a, ())])
    ba = degeneralize(aut)
    for w, verdict in [(Lasso([], [{"a"}]), True), (Lasso([], [set()]), False),
                       (Lasso([{"a"}], [set()]), False), (Lasso([], [{"a"}, set()]), True)]:
        assert accepts(aut, w) == accepts(ba, w) == verdict, w


def test_single_mark_finds_no_set_in_an_scc_labelled_above_256():
    """A chain 0 -> ... -> 299 into the 2-cycle 299 <-> 300, each way once by ``a``/{0} and once by
    ``!a``/{1}: the ``a`` edges and the ``!a`` edges each form a cycle missing the other set, so no
    edge set E works and single_mark returns None (its Returns).  In the SCC decompositions without
    set j's edges, the 299 chain states close first, so the 2-cycle is labelled above 256, an int that
    ``tolist()`` makes anew for each state.  (Survivor, full run: ``sub[src] is sub[dst]``, which
    found no edge on a cycle missing a set and so returned an automaton with a smaller language.)"""
    from ltlkit.graph import strongly_connected
    a, t, n = Label.literal(0), Label.true(), 301
    loops = [(299, 300, a, (0,)), (300, 299, a, (0,)), (299, 300, ~a, (1,)), (300, 299, ~a, (1,))]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=2,
                    edges=[(i, i + 1, t, ()) for i in range(n - 2)] + loops)
    sub = strongly_connected(n, [299, 300], [300, 299]).tolist()
    assert sub[299] == sub[300] > 256
    assert single_mark(aut) is None


def test_an_edge_entering_with_every_mark_enters_at_level_k():
    """k = 1, transition-based: 0 -true/{0}-> 1, where 1 loops ``a``/{0} and ``!a``/none (so not
    always re-entered full).  The entering edge carries the one mark, so it enters at level 1 = k;
    the language is ``X G F a``.  (Survivor, full run: ``nxt += 2`` in ``fresh``, which entered at
    level 2 > k, from which the count never reaches k: an empty language.)"""
    a, t = Label.literal(0), Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1,
                    edges=[(0, 1, t, (0,)), (1, 1, a, (0,)), (1, 1, ~a, ())])
    ba = degeneralize(aut)
    assert sorted(ba.origins) == [(0, 0), (1, 0), (1, 1)]
    for w, verdict in [(Lasso([], [{"a"}]), True), (Lasso([], [set()]), False), (Lasso([], [{"a"}, set()]), True)]:
        assert accepts(aut, w) == accepts(ba, w) == verdict, w


def test_single_mark_leaves_an_automaton_of_fewer_than_two_sets_alone():
    """single_mark's Returns: None when ``aut`` has fewer than two acceptance sets (nothing to merge),
    also where a set for ``E`` exists, as for a one-set ``G F a``.  (Survivor, the full run: the guard
    ``k < 2`` as ``k < 1``, which rebuilt a one-set automaton.)"""
    one = translate("G F a", acceptance="generalized")
    assert one.num_sets == 1 and single_mark(one) is None
    none = Automaton(aps=("a",), num_states=1, initial=0, num_sets=0, edges=[(0, 0, Label.true(), ())])
    assert single_mark(none) is None



def _fan(num_aps: int, labels) -> Automaton:
    """State 0 with an edge to a fresh dead-end state per label of ``labels``, over ``num_aps`` propositions."""
    aps = tuple(f"p{i}" for i in range(num_aps))
    return Automaton(aps=aps, num_states=len(labels) + 1, initial=0, num_sets=0,
                     edges=[(0, i + 1, lab, ()) for i, lab in enumerate(labels)])


def test_the_powerset_splits_a_subset_into_256_regions_but_not_257():
    """powerset's Returns: None when the letters of one subset fall into more than 256 regions before its
    next destination splits them.  Edges ``0 -p_i-> i+1`` for 8 propositions cut the letters into the 256
    regions of (p0, ..., p7); a ninth edge (true) may still split them, which gives 256 successor subsets
    (257 with {0}); one more region (p0 & ... & p8 cuts one in two) before that edge is one too many.
    (Survivor, seed 201: the default ``max_regions: int = 255``, which gave up at 256.)"""
    from ltlkit.wdba import powerset
    lits = [Label.literal(i) for i in range(9)]
    every = lits[0]
    for lit in lits[1:]:
        every = every & lit
    built = powerset(_fan(9, lits[:8] + [Label.true()]), max_states=1000)
    assert built is not None and len(built[0]) == 257
    assert powerset(_fan(9, lits[:8] + [every, Label.true()]), max_states=1000) is None


def test_moore_classes_a_cycle_numbered_above_256_by_its_futures():
    """A weak deterministic automaton: the rejecting cycle 0 -a-> 1 -a-> 0, whose ``!a`` edges lead from 0
    into a chain of 300 states to the accepting sink 302 and from 1 to the rejecting sink 303.  ``a^k !a``
    then anything is accepted exactly for even k, so 0 and 1 stay apart.  The cycle's SCC closes last, so
    its label is above 256 and its two states' labels are equal ints but different objects.  (Survivor,
    seed 201: ``comp[s] is comp[d]`` in _moore, which did not see the cycle and left both states in the
    class -1, so that the quotient failed with an OptionError.)"""
    from ltlkit.graph import strongly_connected
    a, t = Label.literal(0), Label.true()
    edges = ([(0, 1, a, ()), (0, 2, ~a, ()), (1, 0, a, ()), (1, 303, ~a, ())]
             + [(i, i + 1, t, ()) for i in range(2, 302)] + [(302, 302, t, {0}), (303, 303, t, ())])
    aut = Automaton(aps=("a",), num_states=304, initial=0, num_sets=1, state_based=True, edges=edges)
    comp = strongly_connected(304, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    assert comp[0] == comp[1] > 256 and comp[0] is not comp[1]
    wdba = minimize_weak_deterministic(aut)
    assert wdba is not None and wdba.is_deterministic()
    for k, verdict in [(0, True), (1, False), (2, True), (3, False)]:
        word = Lasso([{"a"}] * k + [set()], [set()])
        assert accepts(aut, word) == accepts(wdba, word) == verdict, k
    assert not accepts(wdba, Lasso([], [{"a"}]))


def test_the_powerset_label_work_budget_binds_only_beyond_max_table_aps():
    """powerset's Returns: None beyond LABEL_WORK only for labels over more than MAX_TABLE_APS
    propositions; up to MAX_TABLE_APS (here 13, not only exactly 14) _split uses truth tables and spends
    no work.  A chain of 200 states, each going on with the two cubes of 13 literals (all positive, all
    negative), costs 158 cube pairs per subset as labels, above 25,000 in all.
    (Survivor, seed 21: truth tables only when ``num_aps is MAX_TABLE_APS``.)"""
    from ltlkit import wdba
    full = (1 << 13) - 1

    def chain(num_aps):
        edges = [(i, i + 1, lab, ()) for i in range(200) for lab in (Label.cube(full, 0), Label.cube(0, full))]
        edges.append((200, 200, Label.true(), ()))
        return Automaton(aps=tuple(f"p{i}" for i in range(num_aps)), num_states=201, initial=0, num_sets=0,
                         edges=edges)

    assert MAX_TABLE_APS == 14
    built = wdba.powerset(chain(13), max_states=1000)
    assert built is not None and len(built[0]) == 201
    assert wdba.powerset(chain(15), max_states=1000) is None  # the same splits on labels exceed LABEL_WORK


# ---- full run of wdba, lines 307..547 ----


def test_minimize_wdba_default_powerset_bound_is_max_64_or_8_per_state(monkeypatch):
    """minimize_wdba's documented default ``max_states``: the powerset is bounded by
    ``max(64, 8 * aut.num_states)`` subsets, 64 for a 1-state automaton and 80 for a 10-state one.
    (Survivor, full run: ``max(63, ...)``, ``max(65, ...)``, ``7 * aut.num_states``,
    ``8 + aut.num_states`` and ``8 | aut.num_states`` as the default bound.)"""
    from ltlkit import wdba
    seen = []

    def record(aut, *, max_states, care=None):
        seen.append(max_states)
        return None

    monkeypatch.setattr(wdba, "powerset", record)
    t = Label.true()
    for n in (1, 10):
        aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=1, state_based=True,
                        edges=[(i, (i + 1) % n, t, {0}) for i in range(n)])
        assert wdba.minimize_wdba(aut, negation=None, obligation=True) is None
    assert seen == [64, 80]
    assert wdba.minimize_wdba(aut, negation=None, obligation=True, max_states=5) is None
    assert seen[-1] == 5


def test_minimize_wdba_options_are_keyword_only():
    """minimize_wdba(aut, *, negation, ...): ``aut`` may be passed by name and the options only by
    name.  (Survivor, full run: ``/`` for ``*`` in the signature.)"""
    import inspect
    from ltlkit.wdba import minimize_wdba
    params = inspect.signature(minimize_wdba).parameters
    assert params["aut"].kind is inspect.Parameter.POSITIONAL_OR_KEYWORD
    assert all(params[p].kind is inspect.Parameter.KEYWORD_ONLY
               for p in ("negation", "max_states", "partition", "obligation"))
    t = Label.true()
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=1, state_based=True, edges=[(0, 0, t, {0})])
    assert minimize_wdba(aut=aut, negation=None, obligation=True).num_states == 1
    with pytest.raises(TypeError):
        minimize_wdba(aut, None, obligation=True)


def test_minimize_wdba_reads_a_negation_over_permuted_propositions():
    """The exactness check maps the negation's propositions onto the candidate's by name:
    ``G(a & !b)`` over ("a", "b") with the negation ``F(!a | b)`` built over ("b", "a") is exact, so the
    WDBA is returned; read without the renaming, the negation would be ``F(!b | a)``, which meets the
    candidate.  (Survivor, full run: ``mapping > list(range(...))``, ``>=``, ``!=`` and ``is not``
    for ``==``, and ``not same`` for ``same`` in _meet's renaming.)"""
    from ltlkit.wdba import minimize_wdba
    a, b = Label.literal(0), Label.literal(1)
    aut = Automaton(aps=("a", "b"), num_states=1, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 0, a & ~b, {0})])
    ok = b & ~a  # a & !b over ("b", "a")
    neg = Automaton(aps=("b", "a"), num_states=2, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 0, ok, ()), (0, 1, ~ok, ()), (1, 1, Label.true(), {0})])
    wdba = minimize_wdba(aut, negation=neg)
    assert wdba is not None and wdba.aps == ("a", "b")
    assert accepts(wdba, Lasso([], [{"a"}])) and not accepts(wdba, Lasso([], [{"b"}]))


def test_minimize_weak_deterministic_refuses_zero_or_two_acceptance_sets():
    """Only one acceptance set is the Büchi condition it reads as "marked": a self-loop marked only
    with set 0 of two sets is rejecting, and with no set at all every run accepts though no state is
    marked, so neither automaton is taken for a weak one.  (Survivor, full run: ``num_sets >= 1`` and
    ``num_sets <= 1`` for ``num_sets == 1``.)"""
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, state_based=True,
                    edges=[(0, 0, Label.true(), {0})])
    assert minimize_weak_deterministic(aut) is None
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=0, state_based=True,
                    edges=[(0, 0, Label.true(), ())])
    assert accepts(aut, Lasso([], [set()]))
    assert minimize_weak_deterministic(aut) is None


def test_moore_closes_the_states_reached_from_cycles():
    """Two rejecting a-loops 0 and 3 leave on !a through the acyclic states 1 and 4 to the accepting
    sink 2 and the rejecting sink 5: 1 and 4 lie on no cycle but are reached from one, so they are
    refined with the cycles, and 0 and 3 stay apart.  (Survivor, full run: an empty loop over
    ``out[u]`` and ``closed[d] = False`` in _moore's closure, which left 1 and 4 in class -1 during
    refinement, merged 0 with 3 and made the quotient nondeterministic.)"""
    a, t = Label.literal(0), Label.true()
    aut = Automaton(aps=("a",), num_states=7, initial=6, num_sets=1, state_based=True,
                    edges=[(6, 0, a, ()), (6, 3, ~a, ()), (0, 0, a, ()), (0, 1, ~a, ()), (3, 3, a, ()),
                           (3, 4, ~a, ()), (1, 2, t, ()), (4, 5, t, ()), (2, 2, t, {0}), (5, 5, t, ())])
    wdba = minimize_weak_deterministic(aut)
    assert wdba is not None and wdba.is_deterministic()
    for word in [Lasso([{"a"}, set()], [set()]), Lasso([set(), set()], [set()]),
                 Lasso([set(), {"a"}, set()], [set()]), Lasso([{"a"}], [{"a"}])]:
        assert accepts(wdba, word) == accepts(aut, word), word
    assert wdba.num_states == 4  # {6}, {0}, {1, 2}, {3, 4, 5}


def test_meet_shifts_the_right_operands_sets_past_the_left_ones():
    """_meet numbers the right automaton's set k as ``left.num_sets + k``: a Büchi loop against a loop
    marked with both of two sets meets.  (Survivor, full run: ``k ^ shift`` and ``k | shift`` for
    ``k + shift``, which fold the right's set 1 onto bit 1 or 0 and leave a set unvisited.)"""
    from ltlkit.wdba import _meet
    t = Label.true()
    left = Automaton(aps=("a",), num_states=1, initial=0, num_sets=1, edges=[(0, 0, t, {0})])
    right = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2, edges=[(0, 0, t, {0, 1})])
    assert _meet(left, right)


def test_minimize_weak_deterministic_sees_a_mixed_cycle_beyond_256_sccs():
    """A cycle 0 -a-> 1 -a-> 0 with 0 accepting and 1 not is not weak, so the answer is None, also
    when the cycle's SCC label is above 256 (its two states' labels are then equal ints but different
    objects): here the !a edges lead from 0 through a chain of 300 states to a sink.  (Survivor, full
    run: ``comp[e.src] is comp[e.dst]`` in minimize_weak_deterministic, which missed the cycle.)"""
    from ltlkit.graph import strongly_connected
    a, t = Label.literal(0), Label.true()
    edges = ([(0, 1, a, {0}), (0, 2, ~a, {0}), (1, 0, a, ()), (1, 2, ~a, ())]
             + [(i, i + 1, t, ()) for i in range(2, 302)] + [(302, 302, t, {0})])
    aut = Automaton(aps=("a",), num_states=303, initial=0, num_sets=1, state_based=True, edges=edges)
    comp = strongly_connected(303, [e.src for e in aut.edges], [e.dst for e in aut.edges]).tolist()
    assert comp[0] == comp[1] > 256 and comp[0] is not comp[1]
    assert minimize_weak_deterministic(aut) is None


def test_moore_on_cube_labels_refines_until_the_partition_is_stable():
    """Beyond MAX_TABLE_APS propositions _moore's signatures compare labels by their cubes, which
    depend on the order of the edges they join: s and t below go to x, y, z (one class at first) on
    ``a&b``, ``a&!b``, ``!a&b`` in two orders, so their first signatures differ ({a, !a&b} against
    {b, a&!b}).  Without the class so far in the key, round 1 parted them and round 2 joined them
    again with fewer classes, not stable.  The classes of the truth tables (6 propositions) are 8.
    (Survivor, full run: ``len(table) <= ...`` for ``==`` in the stability test, which stopped after
    round 2; now that each round refines the last, ``<=`` is ``==``, listed equivalent.)"""
    from ltlkit.wdba import _moore
    a, b, c, d, e, f = (Label.literal(i) for i in range(6))
    t_ = Label.true()
    init, u, v, j, s, t, s2, t2, x, y, z, acc, rej = range(13)
    edges = [(init, init, e & f), (init, u, e & ~f), (init, v, ~e & f), (init, s2, ~e & ~f & c),
             (init, t2, ~e & ~f & ~c & d), (init, acc, ~e & ~f & ~c & ~d),
             (u, s, a), (u, acc, ~a), (v, t, a), (v, acc, ~a), (j, rej, t_),  # j: unreachable, not closed
             (s, x, a & b), (s, y, a & ~b), (s, z, ~a & b), (s, acc, ~a & ~b),
             (t, x, a & b), (t, z, ~a & b), (t, y, a & ~b), (t, acc, ~a & ~b),
             (s2, x, c & d), (s2, y, c & ~d), (s2, z, ~c & d), (s2, acc, ~c & ~d),
             (t2, x, c & d), (t2, z, ~c & d), (t2, y, c & ~d), (t2, acc, ~c & ~d),
             (x, acc, t_), (y, rej, t_), (z, acc, a), (z, rej, ~a), (acc, acc, t_), (rej, rej, t_)]
    accepting = [q == acc for q in range(13)]
    tables = _moore(13, edges, accepting, 6)
    assert len(set(tables)) == 8
    assert tables[s] == tables[t] and tables[u] == tables[v] and tables[j] == tables[y] == tables[rej]
    cubes = _moore(13, edges, accepting, MAX_TABLE_APS + 1)
    # beyond the table limit each round refines the last (so the refinement ends on a stable partition,
    # see test_minimizing_beyond_max_table_aps_stops_only_on_a_stable_partition); classes may then be
    # finer than the tables' but never coarser, and each class moves to one class on every letter
    assert all(tables[p] == tables[q] for p in range(13) for q in range(13) if cubes[p] == cubes[q])
    succ: dict = {}
    for src, dst, lab in edges:
        for letter in range(64):
            if lab.evaluate(letter):
                assert succ.setdefault((cubes[src], letter), cubes[dst]) == cubes[dst], (src, letter)


def test_moore_on_cube_labels_starts_from_the_acceptance_partition():
    """_moore's refinement starts from the classes accepting / rejecting.  Beyond MAX_TABLE_APS the
    signatures compare cubes, which depend on the order of the edges they join, so the starting
    partition matters: on this automaton (found by a random search, 2 of 15 propositions used) the
    classes are those of the truth tables, 6 (states 0 and 6 merged); started from one class, the
    first round compares the join of every edge of a state and ends with 7.  (Survivor, full run:
    an empty loop for the initial ``cls[s] = int(accepting[s])``.)"""
    from ltlkit.wdba import _moore
    rows = [(4, 1, ((0, 3),)), (1, 6, ((0, 3),)), (0, 1, ((2, 1),)), (6, 2, ((1, 2),)),
            (6, 6, ((3, 0), (0, 3))), (0, 2, ((1, 2),)), (4, 0, ((1, 2),)), (5, 6, ((3, 0),)),
            (3, 5, ((0, 3),)), (1, 4, ((1, 2), (2, 0))), (4, 4, ((3, 0),)), (0, 0, ((3, 0),)),
            (3, 1, ((1, 0),)), (4, 2, ((2, 1),)), (0, 6, ((0, 3),)), (6, 1, ((2, 1),)),
            (3, 0, ((2, 1),)), (5, 0, ((1, 2),)), (2, 0, ((2, 1),))]
    edges = [(s, d, Label(cubes)) for s, d, cubes in rows]  # cubes as (positive, negative) bit masks
    accepting = [q == 4 for q in range(7)]
    tables = _moore(7, edges, accepting, 6)
    assert len(set(tables)) == 6 and tables[0] == tables[6]
    assert _moore(7, edges, accepting, MAX_TABLE_APS + 1) == tables
# ---- full run of wdba, lines 1..306 ----


def _rotated_pairs(offset: int) -> Label:
    """(a0 & a1) | (a2 & a3) | ... over 14 propositions, shifted by ``offset``: 7 cubes, 128 in its
    complement."""
    lab = Label.false()
    for i in range(0, 14, 2):
        lab = lab | (Label.literal((i + offset) % 14) & Label.literal((i + 1 + offset) % 14))
    return lab


def _three_way(num_aps: int) -> Automaton:
    """State 0 leads to three sinks on labels with many cubes (over 14 of ``num_aps`` propositions)."""
    labs = [_rotated_pairs(0), _rotated_pairs(1)]
    labs.append(labs[0] & labs[1])
    edges = [(0, 1 + k, lab, ()) for k, lab in enumerate(labs)]
    edges += [(1 + k, 1 + k, Label.true(), ()) for k in range(3)]
    return Automaton(aps=tuple(f"a{i}" for i in range(num_aps)), num_states=4, initial=0, num_sets=1,
                     state_based=True, edges=edges)


def test_powerset_spends_label_work_only_beyond_max_table_aps():
    """powerset documents LABEL_WORK for labels over more than MAX_TABLE_APS propositions: at exactly
    14 the letters are split on truth tables, for free, so three many-cube labels that exhaust the
    budget at 15 propositions (over 25,000 cube pairs) still give the four subsets.
    (Survivor, full run: _split's tables = num_aps < MAX_TABLE_APS.)"""
    from ltlkit.wdba import powerset
    assert MAX_TABLE_APS == 14
    built = powerset(_three_way(MAX_TABLE_APS), max_states=10)
    assert built is not None and len(built[0]) == 4
    assert powerset(_three_way(MAX_TABLE_APS + 1), max_states=10) is None


def test_powerset_max_states_above_256():
    """powerset gives up beyond max_states subsets, also above CPython's small-int cache: a chain of
    301 states has 301 singleton subsets, too many for max_states=300 and enough for 301.
    (Survivor, full run: len(subsets) is max_states for >=.)"""
    from ltlkit.wdba import powerset
    n = 301
    t = Label.true()
    chain = Automaton(aps=(), num_states=n, initial=0, num_sets=1, state_based=True,
                      edges=[(s, min(s + 1, n - 1), t, ()) for s in range(n)])
    assert powerset(chain, max_states=int("300")) is None
    built = powerset(chain, max_states=int("301"))
    assert built is not None and len(built[0]) == n


def test_completion_up_to_max_table_aps_takes_the_truth_table_cover():
    """Up to MAX_TABLE_APS propositions _missing finds a state's missing letters on truth tables, so
    _complete's sink edge is labelled by from_truth_table's irredundant cover of them; here that is
    ``0&2 | 1&2`` (over 3 and exactly 14 propositions), where the cube route, care & ~out, gives the
    equal ``0&2 | !0&1&2``.  (Survivor, full run: _missing's num_aps == MAX_TABLE_APS, `is` and `<`
    for <=.)"""
    from ltlkit.label import truth_table
    x0, x1, x2 = (Label.literal(i) for i in range(3))
    care = (x0 & ~x1) | (x0 & x2) | (~x0 & x1) | (~x0 & ~x2)
    out = ~x2
    for num_aps in (3, MAX_TABLE_APS):
        full, _ = _complete(1, [(0, 0, out)], [True], care, num_aps)
        expected = from_truth_table(truth_table(care, num_aps) & ~truth_table(out, num_aps), num_aps)
        assert expected == (x0 & x2) | (x1 & x2)
        assert full[1] == (0, 1, expected), num_aps


def test_powerset_takes_its_options_by_keyword_only():
    """powerset(aut, *, max_states, care): the automaton may be passed by name, and max_states and care
    only by name.  (Survivor, full run: `/` for `*` in powerset's signature, positional-only aut.)"""
    from ltlkit.wdba import powerset
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 1, a, ()), (0, 0, ~a, ()), (1, 1, Label.true(), ())])
    assert powerset(aut=aut, max_states=10) == powerset(aut, max_states=10)
    with pytest.raises(TypeError):
        powerset(aut, 10)


def test_powerset_max_states_below_one():
    """powerset returns None beyond max_states subsets, also for a bound below 1: the powerset of
    this two-state automaton has 2 subsets, too many for max_states 0 or -1 (and 1), enough for 2.
    (Survivor, full run: len(subsets) == max_states for >=.)"""
    from ltlkit.wdba import powerset
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1, state_based=True,
                    edges=[(0, 1, a, ()), (0, 0, ~a, ()), (1, 1, Label.true(), ())])
    for bound in (-1, 0, 1):
        assert powerset(aut, max_states=bound) is None, bound
    assert len(powerset(aut, max_states=2)[0]) == 2


def test_the_wdba_keeps_a_two_state_accepting_cycle_numbered_above_256():
    """An accepting cycle 0 -a-> 1 -true-> 0 with an exit 0 -!a-> into a rejecting chain of 300
    states: the cycle's SCC closes last, so its label is above 256 (not a cached small int), and its
    sample cycle is found by comparing SCC labels by value: the WDBA accepts (a x)^ω.
    (Survivor, full run: `comp[v] is not c` for `!=` in _lassos.)"""
    from ltlkit.wdba import minimize_wdba
    a, t = Label.literal(0), Label.true()
    n = 302
    edges = [(0, 1, a, (0,)), (1, 0, t, (0,)), (0, 2, ~a, (0,))]
    edges += [(s, min(s + 1, n - 1), t, ()) for s in range(2, n)]
    aut = Automaton(aps=("a",), num_states=n, initial=0, num_sets=1, state_based=True, edges=edges)
    wdba = minimize_wdba(aut, negation=None, obligation=True)
    assert wdba is not None
    assert accepts(wdba, Lasso([], [frozenset({"a"}), frozenset()]))
    assert not accepts(wdba, Lasso([frozenset()], [frozenset({"a"})]))


def test_the_wdba_finds_a_self_loop_listed_after_an_exit():
    """The powerset lists a subset's edges by destination, so the initial subset {1} of
    1 -a-> 0, 1 -!a/{0}-> 1 (0 a rejecting sink) has its exit to {0} before its self-loop: the search
    for its sample cycle skips the exit and goes on to the loop, and the WDBA accepts (!a)^ω.
    (Survivor, full run: `break` for `continue` in _lassos.)"""
    from ltlkit.wdba import minimize_wdba
    a, t = Label.literal(0), Label.true()
    aut = Automaton(aps=("a",), num_states=2, initial=1, num_sets=1, state_based=True,
                    edges=[(1, 0, a, (0,)), (1, 1, ~a, (0,)), (0, 0, t, ())])
    wdba = minimize_wdba(aut, negation=None, obligation=True)
    assert wdba is not None
    assert accepts(wdba, Lasso([], [frozenset()]))
    assert not accepts(wdba, Lasso([frozenset()], [frozenset({"a"})]))


def test_minimizing_beyond_max_table_aps_stops_only_on_a_stable_partition():
    # beyond MAX_TABLE_APS the refinement compares labels by their cubes, whose form depends on the order
    # edges are joined in; a round that split one class and merged two others kept the class count, the
    # refinement stopped on an unstable partition, and the quotient of this 7-state weak deterministic
    # automaton over 15 propositions came out nondeterministic with 6 states (helper h4, WDBA's full run).
    edges = [(2, 5, "!0&1"), (6, 2, "0&1"), (4, 4, "0&!1 | !0&1"), (2, 2, "0&1"), (3, 2, "0&1"), (1, 1, "!0"),
             (1, 6, "0&1"), (3, 5, "0&!1"), (0, 3, "!0&!1"), (4, 5, "!0&!1"), (5, 2, "0"), (5, 1, "!0&1"),
             (2, 0, "0&!1"), (4, 3, "0&1"), (5, 6, "!0&!1"), (0, 2, "!0&1"), (0, 1, "0"), (3, 0, "!0&1"),
             (6, 3, "!0&1")]
    accepting = {4}

    def cubes(text):
        out = []
        for cube in text.split(" | "):
            pos = neg = 0
            for lit in cube.split("&"):
                if lit.startswith("!"):
                    neg |= 1 << int(lit[1:])
                else:
                    pos |= 1 << int(lit)
            out.append((pos, neg))
        return out

    letters = [set(), {"p0"}, {"p1"}, {"p0", "p1"}]
    words = [Lasso(list(p), list(c)) for n in range(3) for p in itertools.product(letters, repeat=n)
             for m in (1, 2) for c in itertools.product(letters, repeat=m)]
    sizes = []
    for k in (15, 2):  # beyond MAX_TABLE_APS (cubes) and within it (truth tables)
        aut = Automaton(aps=tuple(f"p{i}" for i in range(k)), num_states=7, initial=0, num_sets=1,
                        state_based=True,
                        edges=[(s, d, Label(cubes(t)), (0,) if s in accepting else ()) for s, d, t in edges])
        small = minimize_weak_deterministic(aut)
        assert small.is_deterministic(), k
        assert all(accepts(small, w) == accepts(aut, w) for w in words), k
        sizes.append(small.num_states)
    assert sizes == [7, 7]
