"""The vectorised simulation relation and the reductions built on it (ltlkit.simulation).

``_preorder_matrix`` (rounds of numpy reductions over atoms of letters) must
give exactly the relation of ``_preorder`` (pairs of states, one move at a
time): one pair too many or too few fails these tests.  The reductions are
run with the matrix forced (``_SMALL = 0``: it otherwise starts above 64
edges) and checked for language equivalence: on words, natively by emptiness
against the plain tableau of the negation, and by Spot when it is installed.
"""

import warnings

import numpy as np
import pytest
from hypothesis import given, strategies as st

from ltlkit import accepting_word, accepts, degeneralize, hoa, holds, parse, translate
from ltlkit import formula as fm
from ltlkit import simulation
from ltlkit.automaton import Automaton
from ltlkit.label import Label, from_truth_table
from ltlkit.product import product
from ltlkit.simulation import (_allowed, _direct_moves, _preorder, _preorder_matrix, _reverse_moves,
                               reduce_by_simulation)
from ltlkit.strategies import automata, formulas, lasso_words

ABC = ("a", "b", "c")
AUTOMATA = automata(aps=ABC, max_states=7, max_sets=3, max_edges=30)


def _relations(aut: Automaton, moves, allowed) -> tuple[set, set]:
    n = aut.num_states
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # quietly: no numpy warning on the way (a mutant divided booleans)
        fast = _preorder_matrix(n, moves, allowed, len(aut.aps), 1 << 40)
    assert fast is not None and fast.dtype == bool
    slow = _preorder(n, moves, lambda q, p: bool(allowed[q, p]), len(aut.aps))
    return set(zip(*(a.tolist() for a in np.nonzero(fast)))), slow


def _check_both_directions(aut: Automaton) -> None:
    n = aut.num_states
    fast, slow = _relations(aut, _direct_moves(aut), np.ones((n, n), dtype=bool))
    assert fast == slow
    fast, slow = _relations(aut, _reverse_moves(aut), _allowed(aut, reverse=True))
    assert fast == slow


@given(AUTOMATA)
def test_matrix_relation_is_the_pairs_relation(aut):
    _check_both_directions(aut)
    _check_both_directions(degeneralize(aut))  # state-based: reverse simulation compares own marks


@st.composite
def wide_automata(draw):
    """Automata over 7 propositions with labels from random truth tables: often over 64 atoms
    (more than one 64-bit word per label), and equal tables written as different cubes."""
    n = draw(st.integers(1, 6))
    tables = st.integers(1, (1 << 128) - 1)
    edges = []
    for _ in range(draw(st.integers(0, 24))):
        table = draw(tables)
        label = from_truth_table(table, 7)
        if draw(st.booleans()):  # the same letters, other cubes (split on a proposition)
            split = Label.literal(draw(st.integers(0, 6)))
            label = (label & split) | (label & ~split)
        edges.append((draw(st.integers(0, n - 1)), draw(st.integers(0, n - 1)), label,
                      draw(st.frozensets(st.integers(0, 1)))))
    return Automaton(aps=tuple(f"p{i}" for i in range(7)), num_states=n, initial=draw(st.integers(0, n - 1)),
                     edges=edges, num_sets=2)


@given(wide_automata())
def test_matrix_relation_with_many_atoms(aut):
    _check_both_directions(aut)


def test_many_atoms_take_several_words():
    # 8 propositions, a label per letter: 256 atoms, four words per label
    aps = tuple(f"p{i}" for i in range(8))
    edges = [(m % 5, (m * 7) % 5, from_truth_table(1 << m, 8), frozenset({m % 2})) for m in range(256)]
    edges += [(3, 4, from_truth_table((1 << 256) - 1, 8), frozenset({0, 1}))]
    aut = Automaton(aps=aps, num_states=5, initial=0, edges=edges, num_sets=2)
    bits = simulation._atom_bits([1 << m for m in range(256)], 8, 1000)
    singles = {sum(int(w) << (64 * i) for i, w in enumerate(row)) for row in bits}
    assert bits.shape == (256, 4) and len(singles) == 256 and all(x.bit_count() == 1 for x in singles)
    assert simulation._atom_bits([1 << m for m in range(256)], 8, 255) is None
    _check_both_directions(aut)


def test_matrix_budget_refuses_large_work():
    aut = translate("G F a & G F b", acceptance="generalized", level="low")
    n = aut.num_states
    assert _preorder_matrix(n, _direct_moves(aut), np.ones((n, n), dtype=bool), len(aut.aps), 1) is None
    # over both budgets, a reduction step is skipped and the automaton comes back unchanged
    assert reduce_by_simulation(aut, budget=1, matrix_budget=1) is aut


@pytest.fixture
def matrix_always(monkeypatch):
    monkeypatch.setattr(simulation, "_SMALL", 0)


def _words_in(aut: Automaton, probes) -> list:
    """Accepted words of ``aut``: its own, and one in each ``aut × probe`` that is not empty."""
    words = [accepting_word(aut)] + [accepting_word(product(aut, p)) for p in probes]
    return [w for w in words if w is not None]


@given(AUTOMATA, lasso_words(aps=ABC))
def test_matrix_reductions_keep_the_language_on_words(aut, w):
    # (fixture-free: hypothesis calls the test many times, so the patch is set here)
    saved = simulation._SMALL
    simulation._SMALL = 0
    try:
        for a in (aut, degeneralize(aut)):
            for red in (reduce_by_simulation(a), reduce_by_simulation(a, reverse=False)):
                assert accepts(red, w) == accepts(a, w)
                for v in _words_in(a, []) + _words_in(red, []):
                    assert accepts(red, v) == accepts(a, v), v
    finally:
        simulation._SMALL = saved


@given(formulas(aps=ABC, max_leaves=10), st.lists(formulas(aps=ABC, max_leaves=4), max_size=3))
def test_matrix_reductions_are_equivalent_natively(f, probes):
    """L(reduced) ⊆ L(f): empty product with the plain tableau of ¬f.  L(f) ⊆ L(reduced): every
    word that the unreduced automaton accepts within f ∧ g, for the probe formulas g, is accepted."""
    saved = simulation._SMALL
    simulation._SMALL = 0
    try:
        negation = translate(fm.Not(f), acceptance="generalized", level="low")
        tgba = translate(f, acceptance="generalized", level="medium")
        for aut in (tgba, degeneralize(tgba)):
            red = reduce_by_simulation(aut)
            w = accepting_word(product(red, negation))
            assert w is None, (f, w, holds(f, w))
            for v in _words_in(aut, [translate(g, acceptance="generalized", level="low") for g in probes]):
                assert holds(f, v) and accepts(red, v), (f, v)
    finally:
        simulation._SMALL = saved


@given(AUTOMATA)
def test_matrix_reductions_are_equivalent_for_spot(aut):
    spot = pytest.importorskip("spot")
    saved = simulation._SMALL
    simulation._SMALL = 0
    try:
        a = spot.automaton(hoa.dumps(aut))
        for red in (reduce_by_simulation(aut), reduce_by_simulation(degeneralize(aut))):
            assert spot.are_equivalent(a, spot.automaton(hoa.dumps(red)))
    finally:
        simulation._SMALL = saved


def test_matrix_reduction_of_a_large_translation(matrix_always):
    # a size-40 formula whose tableau (60 states, ~590 edges) was over the old edges² budget
    f = "G(F((p2 | Gp0 | F(p0 & Fp2)) <-> F(p2 M (p3 & Gp2))) xor !((p3 | Xp2) & (G!p3 M !p2)))"
    tgba = translate(f, acceptance="generalized", level="medium")
    red = reduce_by_simulation(tgba)
    assert red.num_states < tgba.num_states / 2
    negation = translate(fm.Not(parse(f)), acceptance="generalized", level="low")
    assert accepting_word(product(red, negation)) is None
    try:
        import spot
    except ImportError:
        return
    assert spot.are_equivalent(spot.formula(f), spot.automaton(hoa.dumps(red)))
