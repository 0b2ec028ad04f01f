"""The translator's fast paths agree with the slow ones they replace.

Truth tables stand in for labels up to ``MAX_TABLE_APS`` propositions
(simulation, the WDBA powerset and Moore signatures, the tableau's edge
unions), label operators are cached, small graphs get an iterative Tarjan
search instead of scipy's, and ``simplify`` pairs literals only with temporal
operands.  Each test runs the fast path and the general one on the same
random input: if a fast path were wrong, they would differ.
"""

import numpy as np
import pytest
from hypothesis import assume, example, given, strategies as st
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

from ltlkit import accepts, holds, parse
from ltlkit.automaton import Automaton
from ltlkit.graph import _tarjan, accepting_lasso, strongly_connected
from ltlkit.label import (MAX_TABLE_APS, Label, cover, disjunction, from_truth_table,
                          truth_table)
from ltlkit.product import product
from ltlkit.simplify import _and, _or, simplify
from ltlkit.simulation import _little_brothers, _little_brothers_tables, _preorder
from ltlkit.strategies import automata, formulas, lasso_words
from ltlkit.wdba import _meet, _split, minimize_wdba

N = 4  # propositions of the random labels


@st.composite
def labels(draw, n=N):
    cubes = []
    for _ in range(draw(st.integers(0, 4))):
        pos = draw(st.integers(0, (1 << n) - 1))
        cubes.append((pos, draw(st.integers(0, (1 << n) - 1)) & ~pos))
    return Label(cubes)


def letters_of(label: Label, n: int = N) -> set:
    return {m for m in range(1 << n) if label.evaluate(m)}


@given(st.integers(0, 7), st.data())
def test_truth_tables_round_trip(n, data):
    table = data.draw(st.integers(0, (1 << (1 << n)) - 1))
    label = from_truth_table(table, n)
    assert truth_table(label, n) == table
    assert {m for m in range(1 << n) if label.evaluate(m)} == {m for m in range(1 << n) if table >> m & 1}


@given(labels(), labels())
def test_cached_operators_and_unions_keep_the_letters(a, b):
    for _ in range(2):  # the second round is answered from the caches
        assert letters_of(a & b) == letters_of(a) & letters_of(b)
        assert letters_of(a | b) == letters_of(a) | letters_of(b)
        assert letters_of(~a) == set(range(1 << N)) - letters_of(a)
    assert truth_table(a, N) == sum(1 << m for m in letters_of(a))
    union = letters_of(a) | letters_of(b)
    assert letters_of(disjunction([a, b, a], N)) == union
    assert letters_of(disjunction([a, b])) == union  # without tables
    cubes = list(a.cubes) + list(b.cubes)
    assert letters_of(cover(cubes * 3, N)) == union  # more than 8 cubes: through a table
    if cubes:
        assert letters_of(cover(cubes)) == union


@given(st.integers(1, 12), st.data())
def test_tarjan_finds_scipys_components(n, data):
    m = data.draw(st.integers(0, 3 * n))
    src = data.draw(st.lists(st.integers(0, n - 1), min_size=m, max_size=m))
    dst = data.draw(st.lists(st.integers(0, n - 1), min_size=m, max_size=m))
    ours = _tarjan(n, src, dst)
    g = csr_matrix((np.ones(m, dtype=np.int8), (np.array(src, dtype=np.int64), np.array(dst, dtype=np.int64))),
                   shape=(n, n))
    theirs = connected_components(g, directed=True, connection="strong")[1]
    assert sorted(set(ours)) == list(range(len(set(ours))))
    assert all((ours[i] == ours[j]) == (theirs[i] == theirs[j]) for i in range(n) for j in range(n))
    assert strongly_connected(n, src, dst).tolist() == ours


AUTOMATA = automata(aps=("a", "b", "c"), max_states=5, max_sets=2, max_edges=14)


@given(AUTOMATA)
def test_simulation_on_tables_equals_simulation_on_cubes(aut):
    moves = [[(e.label, e.marks, e.dst) for e in aut.out(s)] for s in range(aut.num_states)]
    fast = _preorder(aut.num_states, moves, lambda q, p: True, len(aut.aps))
    slow = _preorder(aut.num_states, moves, lambda q, p: True, MAX_TABLE_APS + 1)
    assert fast == slow
    # little brothers: the same letters remain on every edge
    for s in range(aut.num_states):
        a = [[e.src, e.dst, e.label, e.marks] for e in aut.out(s)]
        b = [list(e) for e in a]
        _little_brothers_tables(a, fast, len(aut.aps))
        _little_brothers(b, fast, None)
        assert [truth_table(e[2], len(aut.aps)) for e in a] == [truth_table(e[2], len(aut.aps)) for e in b]


def _structure(aut):
    return aut.aps, aut.num_states, aut.initial, aut.edges, aut.num_sets, aut.state_based, aut.origins


# 0 -a-> 1 and 0 -a-> 2, where 2 simulates 1 (1 loops on a, 2 on every letter) but 1 does not
# simulate 2: no two states merge, yet the edge to 1 is a little brother and loses its letters
_BROTHERS = Automaton(aps=("a",), num_states=3, initial=0, num_sets=1, state_based=False, edges=[
    (0, 1, Label.literal(0), frozenset()), (0, 2, Label.literal(0), frozenset()),
    (1, 1, Label.literal(0), frozenset([0])), (2, 2, Label.true(), frozenset([0]))])
# the same destination with fewer marks: also a little brother, with every state its own class
_MARKS = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1, state_based=False, edges=[
    (0, 1, Label.literal(0), frozenset()), (0, 1, Label.true(), frozenset([0])),
    (1, 1, Label.literal(0), frozenset([0]))])


@given(AUTOMATA)
@example(_BROTHERS).via("no merge, a little brother to another state: skipping it fails here")
@example(_MARKS).via("no merge, a little brother with fewer marks")
def test_simulation_steps_that_change_nothing_skip_the_rebuild(aut):
    """A step with every state its own class and no little brother returns ``trim(aut)``;
    forcing the rebuild (``_identity`` never true) must give the same automaton."""
    from unittest import mock

    from ltlkit import simulation

    from ltlkit.postprocess import trim

    def steps(a, trimmed):
        return (simulation._direct_step(a, None, 1 << 40, 1 << 40, trimmed=trimmed),
                simulation._reverse_step(a, 1 << 40, 1 << 40, trimmed=trimmed))
    fast = steps(aut, False) + steps(trim(aut), True)  # a trimmed input is returned as it is
    with mock.patch.object(simulation, "_identity", lambda rep: False):
        slow = steps(aut, False) + steps(trim(aut), True)
    assert [_structure(a) for a in fast] == [_structure(a) for a in slow]


def test_the_little_brother_examples_lose_letters_without_a_merge():
    from ltlkit import simulation

    for aut in (_BROTHERS, _MARKS):
        rel = simulation.direct_simulation(aut)
        assert not any(q != p and (p, q) in rel for q, p in rel)  # no two states merge
        step = simulation._direct_step(aut, None, 1 << 40, 1 << 40, trimmed=False)
        assert _structure(step) != _structure(aut)  # but an edge lost letters


@given(st.lists(st.tuples(labels(), st.integers(0, 3)), max_size=6), labels())
def test_powerset_split_on_tables_equals_split_on_labels(edges, care):
    def canon(regions):
        return sorted((truth_table(lab, N), tuple(sorted(dests))) for lab, dests in regions)

    assert canon(_split(edges, care, N)) == canon(_split(edges, care, MAX_TABLE_APS + 1))


@given(AUTOMATA, AUTOMATA)
def test_on_the_fly_meet_is_the_product_emptiness_check(left, right):
    prod = product(left, right)
    nonempty = accepting_lasso([prod.initial], lambda s: ((e.dst, e.marks, None) for e in prod.out(s)),
                               prod.num_sets) is not None
    assert _meet(left, right) == nonempty


LITERALS = st.lists(st.sampled_from(["a", "!a", "b", "!b", "c", "F a", "G b", "a U c", "X !c", "G F a", "a | b"]),
                    min_size=1, max_size=6)


@given(LITERALS, lasso_words(aps=("a", "b", "c")))
def test_literal_shortcut_keeps_the_meaning_of_and_and_or(texts, word):
    kids = [simplify(parse(t)) for t in texts]
    literals = {k for k in kids if k.kind in ("ap", "!")}
    clash = any(simplify(parse(f"!({k})")) in literals for k in literals)
    for build, join in ((_and, " & "), (_or, " | ")):
        got = build(kids)
        assert holds(got, word) == holds(join.join(f"({t})" for t in texts), word)
        if clash:  # k and !k among the operands
            assert got == parse("0" if build is _and else "1")
        elif literals == set(kids):  # literals alone: nothing implies another, none is dropped
            assert set(got.children if len(literals) > 1 else [got]) == literals


def _wdba_both_ways(f):
    """A formula's TGBA and its negation's, as translate() gives minimize_wdba."""
    from ltlkit import formula as fm
    from ltlkit import translate
    tgba = translate(f, acceptance="generalized", level="medium")
    negation = translate(fm.Not(f), acceptance="generalized", level="medium")
    return tgba, negation


@given(formulas(aps=("a", "b"), max_leaves=6), st.lists(lasso_words(aps=("a", "b")), max_size=5))
@example(parse("G F a"), []).via("not an obligation: a lenient classifier fails here")
@example(parse("F G a"), []).via("not an obligation")
@example(parse("G(a -> F b)"), []).via("not an obligation")
@example(parse("G(a -> X b) & F(a U b)"), [])
def test_a_syntactic_obligation_needs_no_exactness_check(f, words):
    """The powerset of a syntactic obligation's automaton is exact (Dax, Eisinger and Klaedtke), so
    ``obligation=True`` skips the check: the result is the checked one, and equivalent to ``f``.  A
    classifier that called a non-obligation (``G F a``) an obligation would fail here."""
    from ltlkit.simplify import is_syntactic_obligation
    from ltlkit.formula import nnf
    assume(is_syntactic_obligation(nnf(f)))
    tgba, negation = _wdba_both_ways(f)
    checked = minimize_wdba(tgba, negation=negation)
    trusted = minimize_wdba(tgba, negation=None, obligation=True)
    assert (checked is None) == (trusted is None)  # None only when the powerset is too large
    if trusted is not None:
        assert (trusted.initial, trusted.edges) == (checked.initial, checked.edges)
        for w in words:
            assert accepts(trusted, w) == holds(f, w), w


@given(formulas(aps=("a", "b"), max_leaves=6))
def test_the_refutation_by_sample_words_only_rejects_inexact_candidates(f):
    """``_refuted`` runs before the negation is translated: whenever it refutes a candidate, the
    full check refutes it too (it found a word the candidate accepts and the formula does not)."""
    import ltlkit.wdba as wdba
    tgba, negation = _wdba_both_ways(f)
    calls = []
    original = wdba._refuted

    def spy(*args):
        calls.append(original(*args))
        return False
    wdba._refuted = spy
    try:
        unfiltered = minimize_wdba(tgba, negation=negation)
    finally:
        wdba._refuted = original
    if calls and calls[0]:
        assert unfiltered is None
    assert (minimize_wdba(tgba, negation=negation) is None) == (unfiltered is None)


@given(formulas(aps=("a", "b"), max_leaves=6))
def test_the_refutation_skips_only_states_whose_word_was_accepted(f):
    """The states whose sample word decided their SCC's acceptance are skipped by ``_refuted``:
    ``aut`` accepts their words, so skipping them gives the verdict of trying every state."""
    from ltlkit import wdba
    tgba, _ = _wdba_both_ways(f)
    built = wdba.powerset(tgba, max_states=64)
    assume(built is not None)
    subsets, edges = built
    comp, lasso = wdba._lassos(tgba, len(subsets), edges)
    accepting, tried = wdba._scc_acceptance(tgba, comp, lasso)
    assert all(accepts(tgba, lasso(s)) == accepting[s] for s in tried)
    assert wdba._refuted(tgba, lasso, accepting, tried) == wdba._refuted(tgba, lasso, accepting)


@given(formulas(aps=("a", "b"), max_leaves=8), st.integers(0, 6))
def test_the_tableau_gives_up_exactly_beyond_its_state_bound(f, bound):
    from ltlkit.ltl2tgba import ltl_to_tgba

    full = ltl_to_tgba(f)
    bounded = ltl_to_tgba(f, max_states=bound)
    if full.num_states > bound:
        assert bounded is None
    else:
        assert bounded is not None and _structure(bounded) == _structure(full)


@pytest.mark.parametrize("bad", [-1, 2.5, True, "3"])
def test_the_tableau_state_bound_is_validated(bad):
    from ltlkit.errors import OptionError
    from ltlkit.ltl2tgba import ltl_to_tgba
    with pytest.raises(OptionError, match="max_states must be a non-negative integer or None"):
        ltl_to_tgba(parse("F a"), max_states=bad)


@given(formulas(aps=("a", "b"), max_leaves=7))
@example(parse("G(a -> F b)")).via("refuted by sample words: no negation needed")
@example(parse("G((a & F b) -> (a U b))")).via("not a syntactic obligation, but an obligation: the negation proves it")
@example(parse("!(G F a -> G F b)")).via("an inexact candidate that only the negation refutes")
def test_the_plain_negation_gives_the_verdicts_of_the_simplified_one(f):
    """The WDBA check's negation is the bounded plain tableau; forcing the simplified translation
    (the fallback, bound below zero) must give the same automaton."""
    from unittest import mock
    import importlib

    from ltlkit import translate

    module = importlib.import_module("ltlkit.translate")
    plain = translate(f)
    with mock.patch.object(module, "NEGATION_STATES", -(1 << 30)):
        simplified = translate(f)
    assert _structure(plain) == _structure(simplified)


def test_the_second_contradiction_check_runs_only_after_a_merge():
    """``_and`` and ``_or`` test their operands for a contradiction (a tautology) first, and test
    the kept ones again only when a merge made new operands: a subset of the tested operands has no
    new pair.  Skipping the second test after a merge misses ``G(a & b) & F(!a | !b) = 0``."""
    import importlib
    from unittest import mock

    module = importlib.import_module("ltlkit.simplify")
    original = module._complementary
    calls = []

    def spy(kids, test):
        calls.append(tuple(kids))
        return original(kids, test)
    with mock.patch.object(module, "_complementary", spy):
        for op, texts, merged, verdict in (
                (module._and, ["G a", "F b"], None, None),
                (module._or, ["G a", "F b"], None, None),
                (module._and, ["G a", "G b", "F(!a | !b)"], "G(a & b)", "0"),
                (module._or, ["F a", "F b", "G(!a & !b)"], "F(a | b)", "1")):
            calls.clear()
            result = op([parse(t) for t in texts])
            if merged is None:
                assert len(calls) == 1, calls  # nothing merged: no second test
            else:
                assert str(result) == verdict
                assert set(calls[-1]) == {parse(merged), parse(texts[-1])}, calls  # the second test


@given(AUTOMATA, labels(n=3), st.data())
def test_missing_letters_on_tables_equal_missing_letters_on_labels(aut, care, data):
    """``_missing`` (and so the completion and Löding's normal acceptance) finds the same missing
    letters on truth tables as on labels."""
    from ltlkit import wdba
    n = aut.num_states
    edges = [(e.src, e.dst, e.label) for e in aut.edges]
    accepting = data.draw(st.lists(st.booleans(), min_size=n, max_size=n))
    fast = wdba._missing(n, edges, care, len(aut.aps))
    slow = wdba._missing(n, edges, care, None)
    assert [letters_of(x, 3) for x in fast] == [letters_of(x, 3) for x in slow]
    assert [letters_of(x, 3) for x in fast] == [letters_of(care, 3) - set().union(
        *(letters_of(lab, 3) for s2, _, lab in edges if s2 == s)) for s in range(n)]
    assert (wdba._normal_acceptance(n, edges, accepting, care, len(aut.aps))
            == wdba._normal_acceptance(n, edges, accepting, care))
