"""Translator quality machinery: every reduction preserves the language."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import Automaton, Lasso, accepts, degeneralize, holds, nnf, parse, translate
from ltlkit import formula as fm
from ltlkit.partition import Partition
from ltlkit.postprocess import simplify_acceptance, trim
from ltlkit.product import product
from ltlkit.simplify import (implies, is_eventual, is_syntactic_guarantee, is_syntactic_obligation,
                             is_syntactic_safety, is_universal, simplify)
from ltlkit.simulation import direct_simulation, reduce_by_simulation, reverse_simulation
from ltlkit.strategies import automata, formulas, lasso_words
from ltlkit.wdba import minimize_wdba

AB = ("a", "b")


@given(formulas(max_leaves=12), lasso_words())
def test_simplify_preserves_meaning(f, w):
    assert holds(simplify(f), w) == holds(f, w)


@given(formulas(max_leaves=8), formulas(max_leaves=8), lasso_words())
def test_syntactic_implication_is_sound(f, g, w):
    if implies(nnf(f), nnf(g)) and holds(f, w):
        assert holds(g, w)


@given(formulas(max_leaves=9), lasso_words())
def test_syntactic_classes_are_sound(f, w):
    g = nnf(f)
    if is_eventual(g):
        assert holds(fm.F(f), w) == holds(f, w)
    if is_universal(g):
        assert holds(fm.G(f), w) == holds(f, w)


def test_syntactic_hierarchy_examples():
    assert is_syntactic_safety(nnf(parse("G(a -> X b)")))
    assert is_syntactic_guarantee(nnf(parse("F(a & X b) | a U b")))
    assert is_syntactic_obligation(nnf(parse("G a | F b")))
    assert not is_syntactic_obligation(nnf(parse("G F a")))


@pytest.mark.parametrize("text, expected", [
    ("F a & G F a", "GFa"), ("X G F a", "GFa"), ("(a U b) | G a", "a W b"), ("F(a | X !a)", "1"),
    ("(X a U X b) | !X(a U b)", "1"), ("G(a & X F b)", "G(a & Fb)"), ("a U (a & b)", "b M a"),
])
def test_simplification_examples(text, expected):
    assert str(simplify(parse(text))) == expected


def _from(aut: Automaton, state: int) -> Automaton:
    return Automaton(aps=aut.aps, num_states=aut.num_states, initial=state, edges=aut.edges,
                     num_sets=aut.num_sets)


@given(automata(aps=AB, max_states=4, max_edges=12), lasso_words(aps=AB))
def test_direct_simulation_implies_language_inclusion(aut, w):
    for q, p in direct_simulation(aut):
        if accepts(_from(aut, q), w):
            assert accepts(_from(aut, p), w)


@given(automata(aps=AB, max_states=5, max_edges=14), lasso_words(aps=AB))
def test_simulation_reductions_preserve_language(aut, w):
    assert accepts(reduce_by_simulation(aut), w) == accepts(aut, w)
    assert accepts(reduce_by_simulation(aut, reverse=False), w) == accepts(aut, w)
    assert reverse_simulation(aut) >= {(q, q) for q in range(aut.num_states)}


@given(automata(aps=AB, max_states=5, max_edges=14), lasso_words(aps=AB))
def test_simulation_reductions_preserve_language_of_state_based_automata(aut, w):
    ba = degeneralize(aut)
    assert accepts(reduce_by_simulation(ba), w) == accepts(aut, w)


@given(automata(aps=AB, max_states=4, max_sets=3), lasso_words(aps=AB), st.randoms())
def test_degeneralization_orders_and_acceptance_simplification(aut, w, rnd):
    order = list(range(aut.num_sets))
    rnd.shuffle(order)
    expected = accepts(aut, w)
    assert accepts(degeneralize(aut, order=tuple(order)), w) == expected
    assert accepts(simplify_acceptance(aut), w) == expected
    assert accepts(trim(aut), w) == expected


@given(automata(aps=AB, max_states=3), automata(aps=("b", "c"), max_states=3),
       lasso_words(aps=("a", "b", "c")))
def test_product_is_intersection(a, b, w):
    assert accepts(product(a, b), w) == (accepts(a, w) and accepts(b, w))


@given(formulas(max_leaves=9), lasso_words())
def test_wdba_is_exact_and_deterministic_when_it_exists(f, w):
    tgba = translate(f, acceptance="generalized", level="medium")
    wdba = minimize_wdba(tgba, negation=translate(fm.Not(f), acceptance="generalized", level="medium"))
    if wdba is not None:
        assert wdba.is_deterministic()
        assert accepts(wdba, w) == holds(f, w)


@given(formulas(max_leaves=9))
def test_wdba_with_a_lazy_negation_is_the_eager_result(f):
    tgba = translate(f, acceptance="generalized", level="medium")
    negation = translate(fm.Not(f), acceptance="generalized", level="medium")
    calls = []

    def lazy():
        calls.append(1)
        return negation

    eager, late = minimize_wdba(tgba, negation=negation), minimize_wdba(tgba, negation=lazy)
    assert (eager is None) == (late is None)
    if eager is not None:
        assert (eager.num_states, eager.initial, eager.edges) == (late.num_states, late.initial, late.edges)
        assert calls == [1]  # an exact result needs the complement check
    assert len(calls) <= 1


def test_wdba_skips_the_negation_when_the_powerset_already_fails():
    # F G a: the powerset automaton misses words of the formula, so the complement is never needed
    f = parse("F G a")

    def negation():
        raise AssertionError("negation translated")

    assert minimize_wdba(translate(f, acceptance="generalized"), negation=negation) is None


def test_wdba_refuses_non_obligations():
    f = parse("G F a")
    assert minimize_wdba(translate(f, acceptance="generalized"),
                         negation=translate(fm.Not(f), acceptance="generalized")) is None


@pytest.mark.parametrize("level", ["low", "medium", "high"])
@pytest.mark.parametrize("acceptance", ["buchi", "generalized"])
@given(f=formulas(max_leaves=9), w=lasso_words())
def test_every_level_agrees_with_semantics(level, acceptance, f, w):
    assert accepts(translate(f, level=level, acceptance=acceptance), w) == holds(f, w)


REGIONS = ("A", "B", "C")


@st.composite
def partition_words(draw, exhaustive):
    choices = list(REGIONS) + ([] if exhaustive else [None])
    letter = st.builds(lambda r, x: frozenset(([r] if r else []) + (["x"] if x else [])),
                       st.sampled_from(choices), st.booleans())
    return Lasso(draw(st.lists(letter, max_size=4)), draw(st.lists(letter, min_size=1, max_size=4)))


@pytest.mark.parametrize("exhaustive", [True, False])
@given(data=st.data())
def test_partitioned_translation_agrees_on_partition_words(exhaustive, data):
    f = data.draw(formulas(aps=REGIONS + ("x",), max_leaves=9))
    w = data.draw(partition_words(exhaustive))
    aut = translate(f, exclusive=[set(REGIONS)], exhaustive=exhaustive)
    assert set(REGIONS) <= set(aut.aps)
    assert accepts(aut, w) == holds(f, w)


@given(st.lists(st.tuples(st.integers(0, 15), st.integers(0, 15)), max_size=4), st.booleans())
def test_partition_canonical_form_keeps_allowed_letters(cubes, exhaustive):
    from ltlkit.label import Label
    part = Partition(("A", "B", "C", "x"), [{"A", "B", "C"}], exhaustive=exhaustive)
    lab = Label(cubes)
    canon = part.canonical(lab)
    for letter in range(16):
        regions = bin(letter & 0b111).count("1")
        allowed = regions == 1 if exhaustive else regions <= 1
        if allowed:  # elsewhere the canonical form is unspecified
            assert canon.evaluate(letter) == lab.evaluate(letter)
    assert part.canonical(Label.cube(0b011, 0)).is_false  # A and B together


def test_paper_formula_4_with_its_partition():
    phi = "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))"
    part = dict(exclusive=[{"A", "B", "C", "D"}], exhaustive=True)
    # Five states is the minimum for one initial state: the initial state's
    # language strictly contains that of each of the four "current region" states.
    assert translate(phi, acceptance="generalized", **part).num_states == 5
    assert translate(phi, **part).num_states <= 9 < translate(phi).num_states


def test_partition_options_are_validated():
    from ltlkit import OptionError
    for bad in ["AB", [["A", 3]], [[]], 5]:
        with pytest.raises(OptionError):
            translate("F A", exclusive=bad)
    with pytest.raises(OptionError, match="exhaustive"):
        translate("F A", exhaustive=True)
    with pytest.raises(OptionError, match="native"):
        translate("F A", backend="spot", exclusive=[{"A", "B"}])


def test_scalable_families_translate_correctly():
    gf = " & ".join(f"GF a{i}" for i in range(1, 9))
    seq = "F(a1 & " + " & ".join(f"F(a{i}" for i in range(2, 10)) + " & F a10" + ")" * 9
    chain = " U ".join(f"a{i}" for i in range(1, 9))
    many = " & ".join(f"G(p{i} -> F q{i})" for i in range(6))  # 12 propositions
    assert translate(gf, acceptance="generalized").num_states == 1
    aut = translate(seq)
    assert aut.num_states == 11 and aut.is_deterministic()
    everything = frozenset(f"a{i}" for i in range(1, 11))
    assert accepts(aut, Lasso([], [everything])) and not accepts(aut, Lasso([], [frozenset()]))
    assert accepts(translate(chain), Lasso([{"a1"}, {"a2"}], [{"a8"}]))
    big = translate(many, acceptance="generalized")
    assert big.num_states == 64 and len(big.aps) == 12


def test_paper_formula_4_reaches_six_buchi_states():
    # The only accepting state needed is "just entered A from D" (issue 17).
    phi = "G((A -> A U B) & (B -> B U C) & (C -> C U D) & (D -> D U A))"
    part = dict(exclusive=[{"A", "B", "C", "D"}], exhaustive=True)
    aut = translate(phi, **part)
    assert aut.num_states <= 6
    # a word that visits A, B, C, D in turn forever is accepted; one that stops in D is not
    assert accepts(aut, Lasso([{"A"}], [{"B"}, {"C"}, {"D"}, {"A"}]))
    assert not accepts(aut, Lasso([{"A"}, {"B"}, {"C"}], [{"D"}]))
    assert not accepts(aut, Lasso([], [{"A"}, {"C"}]))


@given(automata(aps=AB, max_states=5, max_edges=14, max_sets=3), lasso_words(aps=AB))
def test_single_mark_keeps_the_language(aut, w):
    from ltlkit.degeneralize import single_mark
    one = single_mark(aut)
    if one is not None:
        assert one.num_sets == 1
        assert accepts(one, w) == accepts(aut, w)
        assert accepts(degeneralize(one), w) == accepts(aut, w)


def test_single_mark_refuses_when_no_edge_set_works():
    from ltlkit.degeneralize import single_mark
    from ltlkit.label import Label
    a = Label.literal(0)
    # one state, two self-loops with marks {0} and {1}: every accepting cycle takes both,
    # but each loop alone lies on a cycle that misses the other set
    aut = Automaton(aps=("a",), num_states=1, initial=0, num_sets=2,
                    edges=[(0, 0, a, {0}), (0, 0, ~a, {1})])
    assert single_mark(aut) is None
    assert accepts(aut, Lasso([], [{"a"}, set()])) and not accepts(aut, Lasso([], [{"a"}]))


@given(formulas(max_leaves=9), lasso_words())
def test_weak_deterministic_minimization_agrees_with_semantics(f, w):
    from ltlkit.wdba import minimize_weak_deterministic
    ba = translate(f, level="medium")
    small = minimize_weak_deterministic(ba)
    if small is not None:
        assert small.is_deterministic() and small.num_states <= ba.num_states
        assert accepts(small, w) == holds(f, w)


def test_weak_deterministic_minimization_of_a_long_chain_is_linear():
    from ltlkit.wdba import minimize_weak_deterministic
    f = fm.Ap("a")
    for _ in range(3000):
        f = fm.X(f)
    aut = translate(f)
    assert aut.num_states == 3002 and aut.is_deterministic()
    assert minimize_weak_deterministic(aut).num_states == 3002  # already minimal
    word = Lasso([set()] * 3000 + [{"a"}], [set()])
    assert accepts(aut, word) and not accepts(aut, Lasso([set()] * 3001, [{"a"}]))


@given(st.lists(st.tuples(*[st.integers(0, 63)] * 4), min_size=0, max_size=120))
def test_vectorised_term_pruning_matches_the_plain_one(terms):
    from ltlkit import ltl2tgba
    distinct = list(dict.fromkeys(terms))
    fast = ltl2tgba._prune_numpy(distinct) if distinct else []
    # reference: a term survives when no other term dominates it
    def dominates(k, t):
        return all(a & ~b == 0 for a, b in zip(k, t))
    slow = [t for t in distinct if not any(k != t and dominates(k, t) for k in distinct)]
    assert set(fast) == set(slow) == set(ltl2tgba._prune(terms))


def _x(n, f):
    for _ in range(n):
        f = fm.X(f)
    return f


@pytest.mark.parametrize("xs, depth", [(1500, 120), pytest.param(5000, 300, marks=pytest.mark.slow)])
def test_translator_internals_do_not_recurse_on_depth(xs, depth):
    # beyond Python's default recursion limit of 1000 frames; the slow case is the parser's limits
    a, b = fm.Ap("a"), fm.Ap("b")
    deep_x = _x(xs, a)
    chain = fm.Ap(f"p{depth}")
    for i in range(depth - 1, -1, -1):
        chain = fm.U(fm.Ap(f"p{i}"), chain)
    nested_f = fm.Ap(f"c{depth}")
    for i in range(depth - 1, -1, -1):
        nested_f = fm.F(fm.And(fm.Ap(f"c{i}"), nested_f))
    wide = fm.And(*[fm.Ap(f"q{i}") for i in range(1000)])  # (label code is parser/formula side)
    for f in (deep_x, chain, nested_f, wide, fm.U(_x(xs, a), _x(xs, b)), fm.And(_x(xs, a), _x(xs, b)),
              fm.G(fm.F(nested_f))):
        g = simplify(f)
        for h in (f, g):
            is_eventual(h), is_universal(h), is_syntactic_obligation(h), implies(h, g)
    from ltlkit.ltl2tgba import ltl_to_tgba
    assert ltl_to_tgba(chain, simplify=simplify).num_states == depth + 1
    assert ltl_to_tgba(wide, simplify=simplify).num_states == 2
    aut = translate(deep_x)
    assert aut.num_states == xs + 2
    assert accepts(aut, Lasso([set()] * xs + [{"a"}], [set()]))
    assert not accepts(aut, Lasso([set()] * (xs + 1), [{"a"}]))
    assert ltl_to_tgba(nested_f, simplify=simplify).num_states == depth + 1
