"""SCC-aware reductions (ltlkit.sccreduce) and the normal form of weak deterministic automata (ltlkit.wdba)."""

import functools

import pytest
from hypothesis import given

from ltlkit import Lasso, accepting_word, accepts, hoa, holds, parse, translate
from ltlkit import formula as fm
from ltlkit.automaton import Automaton
from ltlkit.graph import strongly_connected
from ltlkit.label import Label, truth_table
from ltlkit.sccreduce import _EXAMPLE, merge_transient, reduce_marks_per_scc, transient_states
from ltlkit.strategies import automata, lasso_words
from ltlkit.wdba import minimize_wdba, minimize_weak_deterministic


def _same_language_on(a: Automaton, b: Automaton, words) -> None:
    extra = [w for w in (accepting_word(a), accepting_word(b)) if w is not None]
    for w in list(words) + extra:
        assert accepts(a, w) == accepts(b, w), w


@given(automata(max_states=5, max_sets=3, max_edges=12), lasso_words(aps=("a", "b")))
def test_per_scc_marks_keep_the_language(aut, w):
    red = reduce_marks_per_scc(aut)
    assert red.num_states == aut.num_states and red.num_sets <= max(1, aut.num_sets)
    _same_language_on(aut, red, [w])
    if aut.num_sets:  # edges between SCCs carry no mark (as in Spot's scc_filter)
        comp = strongly_connected(red.num_states, [e.src for e in red.edges], [e.dst for e in red.edges])
        assert all(not e.marks for e in red.edges if comp[e.src] != comp[e.dst])


@given(automata(max_states=5, max_sets=2, max_edges=12), lasso_words(aps=("a", "b")))
def test_transient_merging_keeps_the_language(aut, w):
    red = merge_transient(aut)
    assert red.num_states <= aut.num_states
    _same_language_on(aut, red, [w])


def test_per_scc_marks_fill_the_sets_an_scc_does_not_need():
    # the GF c component needs one mark, the GF a & GF b one two: c's edges get the second set
    f = "(GF a & GF b) | GF c"
    tgba = translate(f, acceptance="generalized", level="medium")
    red = reduce_marks_per_scc(tgba)
    assert (tgba.num_sets, red.num_sets) == (3, 2)
    for w in (Lasso([], [{"c"}]), Lasso([], [{"a"}, {"b"}]), Lasso([], [{"a"}]), Lasso([], [set(), {"c"}])):
        assert accepts(red, w) == holds(parse(f), w) == accepts(tgba, w)


def test_per_scc_marks_drop_implied_and_constant_marks():
    # one SCC; mark 1 is on every edge, mark 2 implies mark 0: only mark 2 is needed
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=3, edges=[
        (0, 0, Label.literal(0), {0, 1, 2}), (0, 0, Label.literal(0, False), {0, 1})])
    red = reduce_marks_per_scc(aut)
    assert red.num_sets == 1
    assert [sorted(e.marks) for e in red.edges] == [[], [0]]  # Inf(a-edge) remains the condition
    assert accepts(red, Lasso([], [{"a"}])) and not accepts(red, Lasso([], [set()]))


def test_per_scc_marks_empty_a_rejecting_scc():
    # state 0 loops without mark 1: no accepting cycle there, whatever its marks say
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=2, edges=[
        (0, 0, Label.true(), {0}), (0, 1, Label.literal(0), ()), (1, 1, Label.literal(0), {0, 1})])
    red = reduce_marks_per_scc(aut)
    loop = [e for e in red.edges if e.src == e.dst == 0]
    assert loop[0].marks == frozenset()
    assert accepts(red, Lasso([set()], [{"a"}])) and not accepts(red, Lasso([], [set()]))


def test_transient_state_merges_into_its_twin():
    ba = hoa.loads(_EXAMPLE)
    assert transient_states(ba) == [True, False, False, False]
    red = merge_transient(ba)
    assert red.num_states == 3
    f = parse("(p1 U p0) | G !p0")
    for w in (Lasso([], [{"p1"}]), Lasso([{"p1"}], [{"p0"}]), Lasso([set()], [{"p0"}]), Lasso([], [set()])):
        assert accepts(red, w) == holds(f, w) == accepts(ba, w)


def test_states_on_cycles_never_merge_by_their_moves():
    # 1 and 2 move alike, but both lie on cycles with different marks: merging them would be wrong
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1, state_based=True, edges=[
        (0, 0, Label.literal(0), {0}), (0, 1, Label.literal(0, False), {0}),
        (1, 0, Label.literal(0), ()), (1, 1, Label.literal(0, False), ())])
    assert merge_transient(aut) is aut
    # the same with a transient initial state that moves alike too: only it merges
    a, na = Label.literal(0), Label.literal(0, False)
    aut = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1, state_based=True, edges=[
        (0, 1, a, ()), (0, 2, na, ()), (1, 1, a, {0}), (1, 2, na, {0}), (2, 1, a, ()), (2, 2, na, ())])
    red = merge_transient(aut)
    assert red.num_states == 2
    assert accepts(red, Lasso([], [{"a"}])) and not accepts(red, Lasso([], [set()]))
    assert accepts(red, Lasso([], [{"a"}, set()]))


def test_transient_state_joins_the_cycle_state_not_the_reverse():
    # the initial state copies state 1's moves; merged, the class must keep state 1's mark
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1, state_based=True, edges=[
        (0, 1, Label.literal(0), ()), (1, 1, Label.literal(0), {0})])
    red = merge_transient(aut)
    assert red.num_states == 1 and accepts(red, Lasso([], [{"a"}]))


def test_truth_table_keys_identify_equivalent_labels():
    a, b = Label.literal(0), Label.literal(1)
    def keys(lab):
        return truth_table(lab, 2)

    split = a | (~a & b)   # a | !a & b, as other cubes
    assert split.cubes != (a | b).cubes
    assert keys(split) == keys(a | b)
    assert keys(a) != keys(b) and keys(a & b) != keys(a | b)
    assert keys(Label.true()) == keys(a | ~a)


@pytest.mark.parametrize("text, states", [
    ("G(!p0 | (!p2 U (p1 | (!p2 & p3 & X(!p2 U p4)))) | G!p1)", 4),  # dac; 10 without the normal form
    ("(p1 U p0) | G!p0", 3),
    ("F(a & F b)", 3),
])
def test_minimal_weak_deterministic_sizes(text, states):
    f = parse(text)
    w = minimize_wdba(translate(f, acceptance="generalized"), negation=translate(fm.Not(f)), max_states=500)
    assert w is not None and w.is_deterministic()
    assert w.num_states == states
    assert translate(f).num_states == states


_DAC = parse("G(!p0 | (!p2 U (p1 | (!p2 & p3 & X(!p2 U p4)))) | G!p1)")


@functools.lru_cache(maxsize=None)
def _dac_minimal():
    m = minimize_wdba(translate(_DAC, acceptance="generalized"), negation=translate(fm.Not(_DAC)), max_states=500)
    return m, minimize_weak_deterministic(m)


@given(lasso_words(aps=("p0", "p1", "p2", "p3", "p4")))
def test_normal_form_keeps_the_language(w):
    m, again = _dac_minimal()
    assert accepts(m, w) == holds(_DAC, w)
    assert again.num_states == m.num_states and accepts(again, w) == holds(_DAC, w)


@given(automata(max_states=5, max_sets=2, max_edges=12))
def test_reductions_are_equivalent_for_spot(aut):
    spot = pytest.importorskip("spot")
    a = spot.automaton(hoa.dumps(aut))
    assert spot.are_equivalent(a, spot.automaton(hoa.dumps(reduce_marks_per_scc(aut))))
    assert spot.are_equivalent(a, spot.automaton(hoa.dumps(merge_transient(aut))))
